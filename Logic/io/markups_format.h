// Reader (and a small writer) of 3D Slicer markups files (.mrk.json) holding closed curves.
//
// What is read: every markup of `type` "ClosedCurve" in the `markups` array of each file.
// - `coordinateSystem` "LPS" (Slicer's default for files) or "RAS"; LPS is converted to our
//   RAS by (x, y, z) -> (-x, -y, z). `coordinateUnits`, when present, must be "mm".
// - Control points whose `positionStatus` is present and not "defined" (e.g. "undefined",
//   "preview") carry no usable position and are skipped, with a warning naming the markup.
// - The curve is the polygon of the control points, not the spline Slicer draws through them:
//   the control points are what the user placed, the polygon interpolates them exactly, and
//   it needs no resampling parameter. Place points densely where the shape bends. A closed
//   curve needs at least kMinimumControlPoints (4) defined points: Slicer shows a round loop
//   through 3, whose polygon would be a triangle.
// - Parent transforms are not applied (a .mrk.json does not store them); harden them in Slicer
//   before saving.
// - An open curve (`type` "Curve") is an error, since a cross-section must be closed; other
//   markup types (points, lines, angles, planes, ROIs) are skipped with a warning.
// - Curves carry no plane: each one is fitted (fit_plane) and coplanar curves, from all the
//   files given together, are merged onto one plane (group_curves_by_plane.h). Orientation and
//   inside/outside come later from nesting (labelsExplicit = false; every label is 1).
#ifndef tcr_markups_format_h
#define tcr_markups_format_h

#include "io/group_curves_by_plane.h"

#include <string>
#include <vector>

namespace tcr
{

/// Fewest defined control points of a ClosedCurve markup.
inline constexpr std::size_t kMinimumControlPoints = 4;

/// Reads the closed curves of one markups JSON text without grouping them.
/// @param[in]  text      the JSON document
/// @param[in]  source    names it in messages (the file path)
/// @param[out] curves    appended with one LooseCurve per ClosedCurve markup, in RAS mm
/// @param[out] error     "source: markup k ('name'): message" on failure
/// @param[out] warnings  appended with skipped markups and control points
VTKTOPORECONLOGIC_EXPORT bool read_markups_curves(const std::string& text,
  const std::string& source, std::vector<LooseCurve>& curves, std::string* error = nullptr,
  std::vector<std::string>* warnings = nullptr);

/// Reads one or more .mrk.json files into `set` (replaced on success): all their closed curves
/// are grouped onto planes together, so curves of one slice saved in different files share a
/// plane.
VTKTOPORECONLOGIC_EXPORT bool read_markups(const std::vector<std::string>& paths,
  CrossSectionSet& set, std::string* error = nullptr,
  std::vector<std::string>* warnings = nullptr,
  const PlaneGroupingOptions& options = PlaneGroupingOptions());

/// Writes every curve of `set` as one ClosedCurve markup (coordinateSystem "RAS", control
/// points in curve order) into one .mrk.json file, atomically. Planes and labels are not stored:
/// reading the file back regroups the curves by their fitted planes, and planes without curves
/// are lost (use .contour or .vtp to keep them).
VTKTOPORECONLOGIC_EXPORT bool write_markups(
  const CrossSectionSet& set, const std::string& path, std::string* error = nullptr);

} // namespace tcr

#endif
