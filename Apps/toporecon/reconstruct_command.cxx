// `toporecon reconstruct CURVES... --genus G -o OUT`: the whole pipeline (reconstruction.h).
// The output appears only when every stage and every check succeeded: it is written through a
// temporary file and renamed, and nothing is written on failure.
#include "cli_args.h"
#include "cli_io.h"
#include "commands.h"

#include "core/file_utilities.h"
#include "pipeline/label_sets.h"
#include "pipeline/multi_label_reconstruction.h"
#include "pipeline/reconstruction.h"
#include "surfacing/surface_polydata.h"
#include "io/volume_io.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <unistd.h>

namespace toporecon
{

const char* const kReconstructUsage =
  "usage: toporecon reconstruct CURVES... --genus G -o OUT [options]\n"
  "  Reconstructs one closed surface of genus G interpolating the curves (.contour, .csl,\n"
  "  .mrk.json, .vtp, .vtk; several files are merged). OUT: .vtp, .vtk, .stl, .ply, .obj,\n"
  "  or .vtm (a multi-block, one block per label). Exit code 0 done, 2 bad input (including\n"
  "  an unreachable genus, with the reachable genera), 1 internal failure. OUT is written\n"
  "  only on success.\n"
  "  Curves of several labels (organs) give one surface per label: --genus G applies to\n"
  "  every label, --genus 1:0,4:1 sets it per label; OUT.vtm holds them as blocks named by\n"
  "  label, any other OUT is written as OUT-label1.vtp, OUT-label4.vtp, ... beside it.\n"
  "options:\n"
  "  --volume IMAGE       intensity volume guiding the random walk (.nrrd, .nhdr, .nii,\n"
  "                       .nii.gz, .mha, .mhd, .vti), in the curves' world coordinates\n"
  "  --beta B             Eq. 2 weight fall-off for --volume (default 100)\n"
  "  --prior-beta B       without --volume, the random walk is weighted by a smooth implicit\n"
  "                       surface through all the curves, with this beta (default 100; 0:\n"
  "                       uniform weights, as the paper)\n"
  "  --mesh-density D     face triangulation edge length relative to the bounding-box\n"
  "                       diagonal (default 0.04); smaller is finer and slower\n"
  "  --tet-volume F       largest tetrahedron as a fraction of its cell (default 5e-4)\n"
  "  --curve-simplification T\n"
  "                       curves sampled finer than an eighth of the mesh edge are meshed\n"
  "                       simplified to within T mesh edges (default 0.1; 0: as they are);\n"
  "                       every curve point is still a vertex of the output\n"
  "  --level-inset F      a contour whose levels do not reach 0.5 is cut at a level F of its\n"
  "                       range inside its end, blended to 0.5 towards the cell's faces\n"
  "                       (default 0.25; 0: just inside its end, as the paper, which pinches\n"
  "                       tubes through large cells)\n"
  "  --smoothing N        refinement and fairing iterations (default 3; 0 keeps the raw tiles)\n"
  "  --fairing MODE       diffusion (default: surface-diffusion flow, smooth across the\n"
  "                       curves), taubin, fair (CGAL C1 patch), flow (mean curvature), none\n"
  "  --beam K             keep the K best states per selection step (default 0: exact)\n"
  "  --report FILE.json   write stage timings, achieved genus, checks, candidates per cell\n"
  "  --plane-tolerance T, --crossing-tolerance T   as for inspect\n"
  "  --smooth-curves S    smooth each curve in its plane by a Gaussian of width S (in the\n"
  "                       curves' units) first, as for inspect: for jittered or staircase\n"
  "                       curves; the surface then interpolates the smoothed curves\n"
  "  --quiet              no progress bar\n";

namespace
{
// A one-line progress bar on a terminal; silent when stderr is not one (CI logs stay clean).
struct ProgressBar
{
  bool enabled = false;
  int shown = -1;
  bool operator()(double fraction)
  {
    if (!enabled)
    {
      return true;
    }
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (percent != shown)
    {
      shown = percent;
      const int filled = percent / 4;
      std::fprintf(stderr, "\r[%-25s] %3d%%", std::string(filled, '#').c_str(), percent);
      std::fflush(stderr);
    }
    return true;
  }
  void done()
  {
    if (enabled && shown >= 0)
    {
      std::fprintf(stderr, "\n");
    }
  }
};
}

// Writes --report when asked (atomically); false, with the message on stderr, on failure.
bool write_report_text(const Args& args, const std::string& report)
{
  if (!args.has("report"))
  {
    return true;
  }
  std::string error;
  const bool written = tcr::write_text_atomically(args.get("report"), report, &error);
  if (!written)
  {
    std::cerr << "toporecon reconstruct: " << error << "\n";
  }
  return written;
}

bool write_report(const Args& args, const tcr::ReconstructionResult& result,
  const tcr::ReconstructionOptions& options)
{
  return write_report_text(args, tcr::reconstruction_report_json(result, options));
}

// "--genus 2" (every label; genusByLabel stays empty) or "--genus 1:0,4:1" (per label).
std::map<int, int> parse_genus(const std::string& text, int& genus)
{
  const std::string usage = "--genus takes a whole number >= 0, or LABEL:GENUS pairs separated "
                            "by commas (1:0,4:1); got '" + text + "'";
  auto whole = [&](const std::string& word) {
    std::size_t used = 0;
    int value = -1;
    try
    {
      value = std::stoi(word, &used);
    }
    catch (const std::exception&)
    {
      throw UsageError(usage);
    }
    if (used != word.size() || value < 0)
    {
      throw UsageError(usage);
    }
    return value;
  };
  std::map<int, int> byLabel;
  genus = -1;
  if (text.find(':') == std::string::npos)
  {
    genus = whole(text);
    return byLabel;
  }
  std::size_t begin = 0;
  while (begin <= text.size())
  {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string pair = text.substr(begin, end - begin);
    const std::size_t colon = pair.find(':');
    if (colon == std::string::npos)
    {
      throw UsageError(usage);
    }
    const int label = whole(pair.substr(0, colon));
    if (label == 0 || !byLabel.emplace(label, whole(pair.substr(colon + 1))).second)
    {
      throw UsageError(usage + (label == 0 ? " (label 0 is the outside)"
                                           : " (label " + std::to_string(label) + " twice)"));
    }
    begin = end + 1;
  }
  return byLabel;
}

// Several labels: one surface each, written only when every label succeeded.
int reconstruct_each_label(const Args& args, const tcr::CrossSectionSet& set,
  const std::map<int, int>& genusByLabel, const tcr::ReconstructionOptions& options,
  const tcr::IntensitySampler& intensity, ProgressBar& bar, const std::string& output,
  const std::vector<std::string>& readerWarnings)
{
  tcr::MultiLabelResult result;
  tcr::reconstruct_labels(set, genusByLabel, options, intensity, result, std::ref(bar));
  bar.done();
  for (const std::string& w : result.warnings)
  {
    std::cerr << "warning: " << w << "\n";
  }
  result.warnings.insert(result.warnings.begin(), readerWarnings.begin(), readerWarnings.end());
  const std::string report = tcr::multi_label_report_json(result, options);
  if (result.status != tcr::ReconstructionStatus::Success)
  {
    write_report_text(args, report);
    if (result.status == tcr::ReconstructionStatus::InvalidInput ||
      result.status == tcr::ReconstructionStatus::Unreachable)
    {
      throw InputError(result.message);
    }
    std::cerr << "toporecon reconstruct: " << result.message << "\n";
    return 1;
  }
  std::string error;
  std::vector<std::string> written;
  bool ok = true;
  if (tcr::file_format_extension(output) == ".vtm")
  {
    std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> blocks;
    for (const tcr::LabelReconstruction& l : result.labels)
    {
      blocks.emplace_back(std::to_string(l.label), tcr::surface_to_polydata(l.result.surface));
    }
    ok = tcr::write_surface_blocks(blocks, output, &error);
    if (ok)
    {
      written.push_back(output);
    }
  }
  else
  {
    for (const tcr::LabelReconstruction& l : result.labels)
    {
      const std::string path = tcr::label_surface_path(output, l.label);
      ok = tcr::write_surface_file(tcr::surface_to_polydata(l.result.surface), path, &error);
      if (!ok)
      {
        break;
      }
      written.push_back(path);
    }
  }
  if (!ok || !write_report_text(args, report))
  {
    // All or nothing: the labels written so far go too (a .vtm with its folder of blocks).
    for (const std::string& path : written)
    {
      std::error_code ignored;
      if (tcr::file_format_extension(path) == ".vtm")
      {
        std::filesystem::remove_all(tcr::surface_blocks_folder(path), ignored);
      }
      std::filesystem::remove(path, ignored);
    }
    if (!ok)
    {
      std::cerr << "toporecon reconstruct: " << error << "\n";
    }
    return 1;
  }
  for (std::size_t k = 0; k < result.labels.size(); ++k)
  {
    const tcr::LabelReconstruction& l = result.labels[k];
    std::cout << "wrote " << (written.size() == 1 ? written[0] : written[k]) << ": label "
              << l.label << ", genus " << l.result.check.genus << ", " << l.result.check.vertices
              << " vertices, " << l.result.check.triangles << " triangles, " << l.result.cells
              << " cells, " << l.result.totalSeconds << " s\n";
  }
  return 0;
}

int reconstruct_command(const std::vector<std::string>& argv)
{
  const Args args(argv,
    { "genus", "output", "volume", "beta", "prior-beta", "mesh-density", "tet-volume", "curve-simplification",
      "level-inset", "smoothing", "beam",
      "fairing",
      "report", "plane-tolerance", "crossing-tolerance", "smooth-curves" },
    { "quiet" });
  if (args.positional().empty())
  {
    throw UsageError("no input file");
  }
  const std::string output = args.require("output");
  const bool multiBlock = tcr::file_format_extension(output) == ".vtm";
  if (!multiBlock && !tcr::can_write_surface(output))
  {
    throw UsageError("cannot write '" + output + "': use .vtp, .vtk, .stl, .ply, .obj or .vtm");
  }
  tcr::ReconstructionOptions options;
  if (!args.has("genus"))
  {
    throw UsageError("--genus G (a whole number >= 0, or LABEL:G,... per label) is required");
  }
  const std::map<int, int> genusByLabel = parse_genus(args.get("genus"), options.genus);
  options.validation = validation_options(args);
  options.beta = args.get_double("beta", 100.0);
  options.priorBeta = args.get_double("prior-beta", options.priorBeta);
  options.exploration.triangulation.density =
    args.get_double("mesh-density", options.exploration.triangulation.density);
  options.exploration.exploration.mesh.maxVolumeFraction =
    args.get_double("tet-volume", options.exploration.exploration.mesh.maxVolumeFraction);
  options.exploration.triangulation.curveSimplification = args.get_double(
    "curve-simplification", options.exploration.triangulation.curveSimplification);
  const double inset = args.get_double("level-inset", options.extraction.blendInset);
  options.extraction.blendInset = inset;
  options.fairing.iterations = args.get_int("smoothing", options.fairing.iterations);
  options.beamWidth = args.get_int("beam", 0);
  const std::string fairing = args.get("fairing", "diffusion");
  bool knownFairing = false;
  for (const tcr::FairingSmoothing mode : { tcr::FairingSmoothing::SurfaceDiffusion,
         tcr::FairingSmoothing::Taubin, tcr::FairingSmoothing::Fair,
         tcr::FairingSmoothing::MeanCurvatureFlow, tcr::FairingSmoothing::None })
  {
    if (fairing == tcr::to_string(mode))
    {
      options.fairing.smoothing = mode;
      knownFairing = true;
    }
  }
  if (!knownFairing)
  {
    throw UsageError("--fairing takes diffusion, taubin, fair, flow or none");
  }
  if (!(options.exploration.triangulation.density > 0 && options.exploration.triangulation.density < 1) ||
    !(options.exploration.exploration.mesh.maxVolumeFraction > 0) || options.fairing.iterations < 0 ||
    !(options.exploration.triangulation.curveSimplification >= 0 &&
      options.exploration.triangulation.curveSimplification <= 0.5) ||
    options.beamWidth < 0 || !(options.beta >= 0) || !(options.priorBeta >= 0) || !(inset >= 0.0 && inset <= 0.95))
  {
    throw UsageError("--mesh-density in (0, 1), --tet-volume > 0, --curve-simplification in "
                     "[0, 0.5], --level-inset in [0, 0.95], --smoothing >= 0, --beam >= 0, --beta >= 0 and --prior-beta >= 0 are required");
  }

  std::vector<std::string> readerWarnings;
  tcr::CrossSectionSet set = read_input(args.positional(), &readerWarnings);
  tcr::IntensitySampler intensity;
  if (args.has("volume"))
  {
    std::string error;
    intensity = tcr::read_intensity_sampler(args.get("volume"), &error);
    if (!intensity)
    {
      throw InputError(error);
    }
  }

  ProgressBar bar;
  bar.enabled = !args.has("quiet") && ::isatty(STDERR_FILENO);
  if (multiBlock || !genusByLabel.empty() || tcr::material_labels(set).size() > 1)
  {
    return reconstruct_each_label(
      args, set, genusByLabel, options, intensity, bar, output, readerWarnings);
  }
  tcr::ReconstructionResult result;
  tcr::reconstruct(set, options, intensity, result, std::ref(bar));
  bar.done();
  for (const std::string& w : result.warnings)
  {
    std::cerr << "warning: " << w << "\n";
  }
  // The report lists every repair, the readers' first (already printed by read_input).
  result.warnings.insert(result.warnings.begin(), readerWarnings.begin(), readerWarnings.end());
  switch (result.status)
  {
    case tcr::ReconstructionStatus::Success:
      break;
    case tcr::ReconstructionStatus::InvalidInput:
    case tcr::ReconstructionStatus::Unreachable:
      write_report(args, result, options);
      throw InputError(result.message);
    default:
      write_report(args, result, options);
      std::cerr << "toporecon reconstruct: " << result.message << "\n";
      return 1;
  }
  // The surface first, then the report that describes it: a report saying "success" never
  // stands beside a missing surface.
  std::string error;
  if (!tcr::write_surface_file(tcr::surface_to_polydata(result.surface), output, &error))
  {
    std::cerr << "toporecon reconstruct: " << error << "\n";
    return 1;
  }
  if (!write_report(args, result, options))
  {
    return 1;
  }
  std::cout << "wrote " << output << ": genus " << result.check.genus << ", "
            << result.check.vertices << " vertices, " << result.check.triangles << " triangles, "
            << result.cells << " cells, " << result.totalSeconds << " s\n";
  if (!result.fairingMessage.empty())
  {
    // The surface is valid but not (fully) faired: say so where the user looks last.
    std::cerr << "toporecon reconstruct: " << result.fairingMessage << "\n";
  }
  return 0;
}

}
