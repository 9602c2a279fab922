#include "cli_io.h"

#include "io/cross_section_io.h"
#include "io/cross_section_polydata.h"
#include "core/file_utilities.h"

#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkSTLReader.h>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace toporecon
{

tcr::CrossSectionSet read_input(
  const std::vector<std::string>& paths, std::vector<std::string>* readerWarnings)
{
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  if (!tcr::read_cross_sections(paths, set, &error, &warnings))
  {
    throw InputError(error);
  }
  for (const std::string& w : warnings)
  {
    std::cerr << "warning: " << w << "\n";
  }
  if (readerWarnings)
  {
    readerWarnings->insert(readerWarnings->end(), warnings.begin(), warnings.end());
  }
  return set;
}

tcr::ValidationOptions validation_options(const Args& args)
{
  tcr::ValidationOptions o;
  o.planeTolerance = args.get_double("plane-tolerance", o.planeTolerance);
  o.crossingTolerance = args.get_double("crossing-tolerance", o.crossingTolerance);
  o.curveSmoothing = args.get_double("smooth-curves", o.curveSmoothing);
  if (!(o.planeTolerance > 0) || !(o.crossingTolerance > 0))
  {
    throw UsageError("tolerances must be positive");
  }
  if (!(o.curveSmoothing >= 0) || !std::isfinite(o.curveSmoothing))
  {
    throw UsageError("--smooth-curves takes a width >= 0 (in the curves' units, e.g. mm)");
  }
  return o;
}

tcr::ValidationReport validate_or_throw(tcr::CrossSectionSet& set, const tcr::ValidationOptions& o)
{
  const tcr::ValidationReport report = tcr::validate_cross_sections(set, o);
  std::string errors;
  for (const tcr::Finding& f : report.findings)
  {
    if (f.severity == tcr::Severity::Warning)
    {
      std::cerr << "warning: " << f.message << "\n";
    }
    else
    {
      errors += (errors.empty() ? "" : "\n") + std::string("error: ") + f.message;
    }
  }
  if (!report.ok())
  {
    throw InputError("the input is invalid\n" + errors);
  }
  return report;
}

void write_output(const tcr::CrossSectionSet& set, const std::string& path)
{
  std::string error;
  if (!tcr::can_write_cross_sections(path))
  {
    throw UsageError("cannot write '" + path + "': use .contour, .vtp, .vtk, .csl or .mrk.json");
  }
  if (!tcr::write_cross_sections(set, path, &error))
  {
    throw InputError(error);
  }
}

vtkSmartPointer<vtkPolyData> read_render_input(const std::string& path)
{
  const std::string ext = tcr::file_format_extension(path);
  std::string error;
  if (ext == ".vtp" || ext == ".vtk")
  {
    vtkSmartPointer<vtkPolyData> data = tcr::read_polydata_file(path, &error);
    if (!data)
    {
      throw InputError(error);
    }
    return data;
  }
  if (!std::filesystem::exists(path))
  {
    throw InputError(path + ": no such file");
  }
  auto read_with = [&](auto reader) -> vtkSmartPointer<vtkPolyData> {
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
    if (!data || data->GetNumberOfPoints() == 0)
    {
      throw InputError(path + ": could not read a surface");
    }
    return data;
  };
  if (ext == ".stl")
  {
    return read_with(vtkSmartPointer<vtkSTLReader>::New());
  }
  if (ext == ".ply")
  {
    return read_with(vtkSmartPointer<vtkPLYReader>::New());
  }
  if (ext == ".obj")
  {
    return read_with(vtkSmartPointer<vtkOBJReader>::New());
  }
  return tcr::to_polydata(read_input({ path }));
}

}
