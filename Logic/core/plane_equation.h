// A plane from a stated equation a x + b y + c z + d = 0 checked against the vertices that
// should lie on it, shared by the .contour and .csl readers.
#ifndef tcr_plane_equation_h
#define tcr_plane_equation_h

#include "core/cross_section_set.h"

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

/// Tolerances of plane_from_equation, relative to the bounding-box diagonal of the plane's
/// vertices (the curves' own size, not the whole set's).
struct PlaneEquationTolerances
{
  // The stated equation (either sign of d) fits when every vertex is this close to it.
  double stated = 1e-4;
  // Otherwise the least-squares plane is used when every vertex is this close to it: real
  // planes carry noise (rounded coordinates, curves drawn on resampled slices), and 1 % of a
  // curve's size is far below a bend anyone would draw on purpose.
  double noise = 1e-2;
  // ... and when its normal is within ~8 degrees of (a, b, c): a stated normal that far off is
  // a wrong equation, not noise.
  double normalCosine = 0.99;
};

/// Chooses the plane for an equation and its vertices. The normal is the unit (a, b, c) (its
/// direction decides which side of a curve is left); the origin is the point of the plane nearest
/// to the world origin. See PlaneEquationTolerances for when the stated equation, the flipped
/// sign of d or the least-squares plane is used. A Refitted plane leaves the vertices off it by
/// up to the noise tolerance: the caller projects them (project_onto_plane) and says so.
/// @param[in]  abc, d      the stated equation; abc must not be zero
/// @param[in]  vertices    #V points that belong to the plane (may be empty: the equation is used)
/// @param[out] plane       the chosen plane (also set for Mismatch, to the stated equation)
/// @param[out] detail      for Refitted and Mismatch, the distances found, for a message
VTKTOPORECONLOGIC_EXPORT PlaneEquationFit plane_from_equation(const Eigen::Vector3d& abc, double d,
  const std::vector<Eigen::Vector3d>& vertices, const PlaneEquationTolerances& tolerances,
  Plane& plane, std::string* detail = nullptr);

/// Moves every point onto `plane` along its normal; returns the longest move.
VTKTOPORECONLOGIC_EXPORT double project_onto_plane(
  const Plane& plane, std::vector<Eigen::Vector3d>& points);

} // namespace tcr

#endif
