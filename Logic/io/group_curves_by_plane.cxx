/*
 * Plane grouping of loose curves. Greedy and order-preserving, so that the result is
 * reproducible: curve k is tested against planes 0, 1, ... and joins the first that it lies on.
 * Joining refits the plane through all its points, so the test is repeated on the refit: a
 * chain of slightly tilted curves cannot drag a plane away from its first members.
 * Existing planes of the set (from explicit formats) are never refitted: they keep their stated
 * equation, and a curve joins one only when it lies on it as stated.
 */
#include "io/group_curves_by_plane.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tcr
{

namespace
{
double max_distance(const Plane& plane, const std::vector<Eigen::Vector3d>& points)
{
  double r = 0.0;
  for (const Eigen::Vector3d& p : points)
  {
    r = std::max(r, std::abs((p - plane.origin).dot(plane.normal)));
  }
  return r;
}
}

bool group_curves_by_plane(const std::vector<LooseCurve>& curves, CrossSectionSet& set,
  std::string* error, const PlaneGroupingOptions& options)
{
  auto failed = [error](const std::string& message) {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  std::vector<std::vector<Eigen::Vector3d>> cleaned;
  cleaned.reserve(curves.size());
  Bounds box = set.bounds();
  for (const LooseCurve& curve : curves)
  {
    std::vector<Eigen::Vector3d> points = curve.points;
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      if (!points[k].allFinite())
      {
        return failed(curve.name + ": point " + std::to_string(k) + " is not finite");
      }
      box.add(points[k]);
    }
    if (points.size() > 1 && points.front() == points.back())
    {
      points.pop_back();
    }
    if (points.size() < 3)
    {
      return failed(curve.name + ": " + std::to_string(points.size()) +
        " points; a closed curve needs at least 3");
    }
    cleaned.push_back(std::move(points));
  }
  const double diagonal = box.diagonal();
  const double tolerance = options.planeTolerance * diagonal;

  CrossSectionSet result = set;
  const std::size_t fixedPlanes = result.planes.size();
  std::vector<std::vector<Eigen::Vector3d>> planePoints(result.planes.size());
  for (std::size_t c = 0; c < cleaned.size(); ++c)
  {
    double residual = 0.0;
    const Plane own = fit_plane(cleaned[c], &residual);
    if (residual > tolerance)
    {
      std::ostringstream s;
      s << curves[c].name << ": the curve is not planar: a point is " << residual
        << " mm from its best-fit plane (tolerance " << tolerance << " mm = "
        << options.planeTolerance << " of the bounding-box diagonal)";
      return failed(s.str());
    }
    // fit_plane returns some normal even for collinear points; the enclosed area tells.
    if (std::abs(signed_area(project_to_plane(own, cleaned[c]))) <= 1e-12 * diagonal * diagonal)
    {
      return failed(curves[c].name + ": the curve encloses no area (are all points on a line?)");
    }
    int chosen = -1;
    for (std::size_t p = 0; p < result.planes.size() && chosen < 0; ++p)
    {
      if (max_distance(result.planes[p], cleaned[c]) > tolerance)
      {
        continue;
      }
      if (p < fixedPlanes)
      {
        chosen = static_cast<int>(p);
        break;
      }
      std::vector<Eigen::Vector3d> merged = planePoints[p];
      merged.insert(merged.end(), cleaned[c].begin(), cleaned[c].end());
      double mergedResidual = 0.0;
      const Plane refit = fit_plane(merged, &mergedResidual);
      if (mergedResidual <= tolerance)
      {
        result.planes[p] = refit;
        planePoints[p] = std::move(merged);
        chosen = static_cast<int>(p);
      }
    }
    if (chosen < 0)
    {
      chosen = static_cast<int>(result.planes.size());
      result.planes.push_back(own);
      planePoints.push_back(cleaned[c]);
    }
    Curve curve;
    curve.plane = chosen;
    curve.label = 1;
    curve.points = std::move(cleaned[c]);
    result.curves.push_back(std::move(curve));
  }
  set = std::move(result);
  return true;
}

} // namespace tcr
