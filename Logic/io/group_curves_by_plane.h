// Assigning free-standing closed curves (Slicer markups, polylines drawn in other programs) to
// planes: each curve gets its best-fit plane, and curves whose planes coincide share one plane.
#ifndef tcr_group_curves_by_plane_h
#define tcr_group_curves_by_plane_h

#include "core/cross_section_set.h"

#include <string>
#include <vector>

namespace tcr
{

/// A closed curve without a plane yet.
struct LooseCurve
{
  std::vector<Eigen::Vector3d> points; // closed polygon, last point != first
  std::string name;                    // for messages: "a.mrk.json, markup 2 ('CC_1')"
};

struct PlaneGroupingOptions
{
  /// Largest distance of a curve point from its plane, relative to the bounding-box diagonal of
  /// all curves (the same scale as ValidationOptions::planeTolerance, whose default it copies).
  /// A curve farther from its own best-fit plane is an error; a curve whose points all lie
  /// within it of an existing plane joins that plane.
  double planeTolerance = 1e-3;
};

/// Appends `curves` to `set`. Each curve joins the first plane of `set` (existing planes first,
/// then those created here, in order) on which all its points lie within the tolerance and
/// whose refit with the curve still holds every point of that plane within it; otherwise it
/// starts a new plane. Planes created here are the least-squares fit of their curves (normal
/// sign as in fit_plane); curves keep their point order and get label 1 (orientation is left to
/// validation, which orients by nesting when labelsExplicit is false).
/// @param[in]     curves   #C curves, each with >= 3 points (after dropping a repeated closing
///                         point, which is done here)
/// @param[in,out] set      planes and curves are appended; untouched on failure
/// @param[out]    error    names the curve and the distances on failure
/// @return false when a curve has fewer than 3 points, non-finite points, or is not planar
VTKTOPORECONLOGIC_EXPORT bool group_curves_by_plane(const std::vector<LooseCurve>& curves,
  CrossSectionSet& set, std::string* error = nullptr,
  const PlaneGroupingOptions& options = PlaneGroupingOptions());

} // namespace tcr

#endif
