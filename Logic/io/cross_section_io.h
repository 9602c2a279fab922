// One entry point for reading and writing cross-sections in every supported format, chosen by
// file name extension (case-insensitive):
//   .contour         Ctr2Suf / CycleGrouping (contour_format.h), labels explicit
//   .csl             Bermano / OReX (csl_format.h), orientation from nesting
//   .mrk.json, .json 3D Slicer markups closed curves (markups_format.h), grouped by plane fit
//   .vtp, .vtk       polydata in our layout, or foreign closed polylines/polygons grouped by
//                    plane fit (cross_section_polydata.h)
// No VTK type appears here, so that kernels, the CLI and tests can use it directly.
#ifndef tcr_cross_section_io_h
#define tcr_cross_section_io_h

#include "io/group_curves_by_plane.h"

#include <string>
#include <vector>

namespace tcr
{

/// Reads and merges `paths` into `set` (replaced on success, untouched on failure).
/// Files with planes (.contour, .csl, .vtp/.vtk with our arrays) contribute their planes in the
/// order given; the curves of all files without planes (markups, foreign polydata) are then
/// grouped together by plane fit, first onto the planes already read when they lie on them,
/// otherwise onto new planes. labelsExplicit is true only when every file states its labels.
/// @param[out] error     the first error, naming the file (and line, plane, curve, vertex)
/// @param[out] warnings  appended with non-fatal findings
VTKTOPORECONLOGIC_EXPORT bool read_cross_sections(const std::vector<std::string>& paths,
  CrossSectionSet& set, std::string* error = nullptr,
  std::vector<std::string>* warnings = nullptr,
  const PlaneGroupingOptions& options = PlaneGroupingOptions());

/// Writes `set` to `path` by extension: .contour, .vtp, .vtk (legacy binary), .csl, .mrk.json.
/// Always through a temporary file in the same folder renamed into place, so that a failure
/// never leaves a half-written file and keeps an existing one.
VTKTOPORECONLOGIC_EXPORT bool write_cross_sections(
  const CrossSectionSet& set, const std::string& path, std::string* error = nullptr);

/// Whether read_cross_sections / write_cross_sections know the extension of `path`.
VTKTOPORECONLOGIC_EXPORT bool can_read_cross_sections(const std::string& path);
VTKTOPORECONLOGIC_EXPORT bool can_write_cross_sections(const std::string& path);

} // namespace tcr

#endif
