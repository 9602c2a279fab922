// A plane from a stated equation a x + b y + c z + d = 0 checked against the vertices that
// should lie on it, shared by the .contour and .csl readers.
#ifndef tcr_plane_equation_h
#define tcr_plane_equation_h

#include "cross_section_set.h"

#include <string>
#include <vector>

namespace tcr
{

enum class PlaneEquationFit
{
  Stated,   // the equation as written fits the vertices
  FlippedD, // the equation fits with the opposite sign of d (some tools write -d)
  Refitted, // neither fits; the plane was fitted to the vertices (warn the user)
  Mismatch  // neither fits and no acceptable refit exists (an error)
};

/// Chooses the plane for an equation and its vertices. The normal is the unit (a, b, c) (its
/// direction decides which side of a curve is left); the origin is the point of the plane nearest
/// to the world origin. A sign of d fits when every vertex is within `relativeTolerance` times the
/// vertices' bounding-box diagonal; otherwise the least-squares plane is used when it fits within
/// that tolerance and its normal is within ~8 degrees of (a, b, c) (cosine >= 0.99).
/// @param[in]  abc, d      the stated equation; abc must not be zero
/// @param[in]  vertices    #V points that belong to the plane (may be empty: the equation is used)
/// @param[out] plane       the chosen plane (also set for Mismatch, to the stated equation)
/// @param[out] detail      for Refitted and Mismatch, the distances found, for a message
VTKTOPORECONLOGIC_EXPORT PlaneEquationFit plane_from_equation(const Eigen::Vector3d& abc, double d,
  const std::vector<Eigen::Vector3d>& vertices, double relativeTolerance, Plane& plane,
  std::string* detail = nullptr);

} // namespace tcr

#endif
