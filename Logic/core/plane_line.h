// The line where two planes cross, and where closed polygons on one of them cross that line.
// Validation (crossing agreement) and the synthetic generator (conditioning of crossing lines)
// must apply exactly the same rule, so both call these functions.
#ifndef tcr_plane_line_h
#define tcr_plane_line_h

#include "core/cross_section_set.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace tcr
{

/// The line p0 + t d (d unit, along nA x nB) where planes a and b cross.
/// @return false (outputs untouched) when |nA x nB| <= parallelTolerance
VTKTOPORECONLOGIC_EXPORT bool plane_line(const Plane& a, const Plane& b, double parallelTolerance,
  Eigen::Vector3d& p0, Eigen::Vector3d& d);

/// Whether x lies on `plane`'s positive side as the crossings below count it: a point within
/// eps of the plane (its signed distance >= -eps) is on the positive side.
inline bool positive_side(const Plane& plane, const Eigen::Vector3d& x, double eps)
{
  return (x - plane.origin).dot(plane.normal) >= -eps;
}

/// One crossing of a closed polygon with a line.
struct PolygonLineCrossing
{
  double t = 0.0;  // parameter along the line
  int polygon = 0; // index into the polygon list
  int segment = 0; // segment [segment, segment + 1) (cyclically) that crosses
  double along = 0.0; // position in the segment, 0..1
};

/// Crossings of closed polygons lying on `plane` with the line p0 + t d (on the plane), sorted by
/// t. A vertex exactly on the line counts as lying on its positive side (offset along
/// plane.normal x d): a symbolic perturbation, so a polygon touching the line adds nothing.
VTKTOPORECONLOGIC_EXPORT std::vector<PolygonLineCrossing> polygon_line_crossings(
  const std::vector<const std::vector<Eigen::Vector3d>*>& polygons, const Plane& plane,
  const Eigen::Vector3d& p0, const Eigen::Vector3d& d);

/// \overload The side of a vertex is its signed distance to `other`, the plane crossing `plane`
/// in the line, and a vertex within `eps` of `other` counts as lying on its positive side: the
/// rule of the arrangement (curve_arrangement.h), so that validation and arrangement see the same
/// crossings, also where rounding leaves a snapped vertex a hair off the line.
VTKTOPORECONLOGIC_EXPORT std::vector<PolygonLineCrossing> polygon_line_crossings(
  const std::vector<const std::vector<Eigen::Vector3d>*>& polygons, const Plane& other,
  double eps, const Eigen::Vector3d& p0, const Eigen::Vector3d& d);

} // namespace tcr

#endif
