// Input and output steps shared by the subcommands.
#ifndef toporecon_cli_io_h
#define toporecon_cli_io_h

#include "cli_args.h"

#include "core/cross_section_set.h"
#include "validation/validate_cross_sections.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace toporecon
{
/// Reads and merges cross-section files; an InputError names the file and the fault. The
/// readers' warnings (what they repaired) go to stderr and, when given, to `warnings`.
tcr::CrossSectionSet read_input(
  const std::vector<std::string>& paths, std::vector<std::string>* warnings = nullptr);

/// Validation options from --plane-tolerance and --crossing-tolerance.
tcr::ValidationOptions validation_options(const Args& args);

/// Validates with repair; prints warnings to stderr; an InputError carries every error.
tcr::ValidationReport validate_or_throw(tcr::CrossSectionSet& set, const tcr::ValidationOptions& o);

/// Writes cross-sections by extension, atomically; an InputError on failure.
void write_output(const tcr::CrossSectionSet& set, const std::string& path);

/// Polydata to draw: a surface or curves from .vtp/.vtk/.stl/.ply/.obj, or curves from any
/// cross-section format.
vtkSmartPointer<vtkPolyData> read_render_input(const std::string& path);
}

#endif
