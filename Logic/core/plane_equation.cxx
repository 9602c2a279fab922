// Plane equations checked against their vertices; see plane_equation.h.
#include "core/plane_equation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tcr
{

PlaneEquationFit plane_from_equation(const Eigen::Vector3d& abc, double d,
  const std::vector<Eigen::Vector3d>& vertices, const PlaneEquationTolerances& tolerances,
  Plane& plane, std::string* detail)
{
  const double scale = abc.norm();
  const Eigen::Vector3d n = abc / scale;
  const double dn = d / scale;
  plane.normal = n;
  plane.origin = -dn * n;
  if (vertices.empty())
  {
    return PlaneEquationFit::Stated;
  }
  Bounds box;
  double plus = 0.0, minus = 0.0;
  for (const Eigen::Vector3d& x : vertices)
  {
    box.add(x);
    plus = std::max(plus, std::abs(n.dot(x) + dn));
    minus = std::max(minus, std::abs(n.dot(x) - dn));
  }
  // A single point or coincident points have no extent: fall back to an absolute scale.
  const double size = std::max(box.diagonal(), 1e-12);
  const double tolerance = tolerances.stated * size;
  if (plus <= tolerance)
  {
    return PlaneEquationFit::Stated;
  }
  if (minus <= tolerance)
  {
    plane.origin = dn * n;
    return PlaneEquationFit::FlippedD;
  }
  double residual = 0.0;
  Plane fitted = fit_plane(vertices, &residual);
  if (fitted.normal.dot(n) < 0)
  {
    fitted.normal = -fitted.normal;
  }
  std::ostringstream text;
  text << "vertices are up to " << std::min(plus, minus)
       << " from the plane with either sign of d (tolerance " << tolerance << ")";
  const double noise = tolerances.noise * size;
  const double cosine = std::clamp(fitted.normal.dot(n), -1.0, 1.0);
  const bool ok = residual <= noise && cosine >= tolerances.normalCosine;
  text << "; the best-fit plane through them has normal (" << fitted.normal.x() << ", "
       << fitted.normal.y() << ", " << fitted.normal.z() << "), "
       << std::acos(cosine) * 180.0 / 3.14159265358979323846
       << " degrees from the stated one, and residual " << residual;
  if (!ok)
  {
    text << " (noise tolerance " << noise << " = " << tolerances.noise
         << " of the curves' size, and at most "
         << std::acos(tolerances.normalCosine) * 180.0 / 3.14159265358979323846
         << " degrees): the curve is not planar or the equation is wrong";
  }
  if (detail)
  {
    *detail = text.str();
  }
  if (!ok)
  {
    return PlaneEquationFit::Mismatch;
  }
  plane = fitted;
  return PlaneEquationFit::Refitted;
}

double project_onto_plane(const Plane& plane, std::vector<Eigen::Vector3d>& points)
{
  double longest = 0.0;
  for (Eigen::Vector3d& x : points)
  {
    const double distance = plane.normal.dot(x - plane.origin);
    longest = std::max(longest, std::abs(distance));
    x -= distance * plane.normal;
  }
  return longest;
}

} // namespace tcr
