// TopoRecon as a 3D Slicer command-line module (SlicerExecutionModel, GenerateCLP): the same
// pipeline as `toporecon reconstruct`, on the files Slicer writes for a CLI: each closed-curve
// markups node as a .mrk.json (LPS), the scalar volume as a NRRD (LPS), the output model as a
// path Slicer reads back. Our coordinates are RAS inside and the model file says so ("SPACE=RAS",
// which vtkMRMLModelStorageNode honours), so the same input gives the same bytes as the command
// line.
//
// Slicer's conventions: <filter-progress> lines on stdout move its progress bar; a non-zero exit
// marks the run as failed and shows stderr. Exit 2 is bad input (an unreadable or invalid curve,
// an unreachable genus: the message lists the genera that can be reached), 1 an internal failure.
// GenerateCLP does not enforce the XML's constraints, so the values are checked here.
#include "TopoReconCLICLP.h"

#include "io/cross_section_io.h"
#include "core/file_utilities.h"
#include "pipeline/reconstruction.h"
#include "surfacing/surface_polydata.h"
#include "io/volume_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int kBadInput = 2;
constexpr int kFailure = 1;

int fail(int code, const std::string& message)
{
  std::cerr << "TopoRecon: " << message << std::endl;
  return code;
}

// Progress for Slicer's bar, at most once per percent.
struct FilterProgress
{
  int shown = -1;
  bool operator()(double fraction)
  {
    if (!(fraction >= 0.0))
    {
      return true;
    }
    const int percent = static_cast<int>(std::min(fraction, 1.0) * 100.0);
    if (percent != shown)
    {
      shown = percent;
      std::printf("<filter-progress>%.2f</filter-progress>\n", percent / 100.0);
      std::fflush(stdout);
    }
    return true;
  }
};

bool write_report(const std::string& path, const tcr::ReconstructionResult& result,
  const tcr::ReconstructionOptions& options)
{
  std::string error;
  if (path.empty() ||
    tcr::write_text_atomically(path, tcr::reconstruction_report_json(result, options), &error))
  {
    return true;
  }
  std::cerr << "TopoRecon: " << error << std::endl;
  return false;
}
} // namespace

int main(int argc, char* argv[])
{
  PARSE_ARGS;

  if (curves.empty())
  {
    return fail(kBadInput, "no closed curves given (--curves FILE.mrk.json, one per curve)");
  }
  if (outputModel.empty())
  {
    return fail(kBadInput, "no output model given (--outputModel FILE.vtk)");
  }
  if (!tcr::can_write_surface(outputModel))
  {
    return fail(kBadInput, outputModel + ": cannot write this format; use .vtk, .vtp, .stl, .ply or .obj");
  }
  if (genus < 0 || !(beta >= 0.0) || !(priorBeta >= 0.0) || !(meshDensity > 0.0 && meshDensity < 1.0) || smoothing < 0 ||
    beam < 0 || !(curveSmoothing >= 0.0 && std::isfinite(curveSmoothing)))
  {
    return fail(kBadInput,
      "genus >= 0, beta >= 0, prior beta >= 0, mesh density in (0, 1), smoothing >= 0, beam >= 0 "
      "and curve smoothing >= 0 are required");
  }

  tcr::ReconstructionOptions options;
  options.genus = genus;
  options.beta = beta;
  options.priorBeta = priorBeta;
  options.validation.curveSmoothing = curveSmoothing;
  options.exploration.triangulation.density = meshDensity;
  options.fairing.iterations = smoothing;
  options.beamWidth = beam;

  std::printf("<filter-start><filter-name>TopoRecon</filter-name><filter-comment>reconstructing "
              "a surface of genus %d from %zu curves</filter-comment></filter-start>\n",
    genus, curves.size());
  std::fflush(stdout);

  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  if (!tcr::read_cross_sections(curves, set, &error, &warnings))
  {
    return fail(kBadInput, error);
  }
  tcr::IntensitySampler intensity;
  if (!inputVolume.empty())
  {
    intensity = tcr::read_intensity_sampler(inputVolume, &error);
    if (!intensity)
    {
      return fail(kBadInput, error);
    }
  }

  tcr::ReconstructionResult result;
  try
  {
    tcr::reconstruct(set, options, intensity, result, FilterProgress());
  }
  catch (const std::exception& e)
  {
    // Out of memory or an internal error: a message, never std::terminate.
    return fail(kFailure, std::string("internal error: ") + e.what());
  }
  for (const std::string& w : result.warnings)
  {
    std::cerr << "TopoRecon warning: " << w << std::endl;
  }
  result.warnings.insert(result.warnings.begin(), warnings.begin(), warnings.end());
  switch (result.status)
  {
    case tcr::ReconstructionStatus::Success:
      break;
    case tcr::ReconstructionStatus::InvalidInput:
    case tcr::ReconstructionStatus::Unreachable:
      write_report(outputReport, result, options);
      return fail(kBadInput, result.message);
    default:
      write_report(outputReport, result, options);
      return fail(kFailure, result.message);
  }
  // The model first, then the report that describes it (as the command line does).
  if (!tcr::write_surface_file(tcr::surface_to_polydata(result.surface), outputModel, &error))
  {
    return fail(kFailure, error);
  }
  if (!write_report(outputReport, result, options))
  {
    return kFailure;
  }
  std::printf("<filter-end><filter-name>TopoRecon</filter-name><filter-time>%.2f</filter-time>"
              "</filter-end>\n",
    result.totalSeconds);
  std::cout << "genus " << result.check.genus << ", " << result.check.triangles << " triangles, "
            << result.cells << " cells, " << result.totalSeconds << " s" << std::endl;
  if (!result.fairingMessage.empty())
  {
    std::cerr << "TopoRecon: " << result.fairingMessage << std::endl;
  }
  return 0;
}
