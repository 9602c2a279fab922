#include "core/plane_line.h"

#include <algorithm>

namespace tcr
{

bool plane_line(const Plane& a, const Plane& b, double parallelTolerance, Eigen::Vector3d& p0,
  Eigen::Vector3d& d)
{
  const Eigen::Vector3d u = a.normal.cross(b.normal);
  if (u.norm() <= parallelTolerance)
  {
    return false;
  }
  d = u.normalized();
  // The point of the line nearest the world origin, from n.x = h on both planes (unit normals).
  const double hA = a.normal.dot(a.origin), hB = b.normal.dot(b.origin);
  const double c = a.normal.dot(b.normal);
  p0 = ((hA - hB * c) * a.normal + (hB - hA * c) * b.normal) / (1.0 - c * c);
  return true;
}

namespace
{
// The crossings of the polygons with the line p0 + t d, where `side` gives a vertex's signed
// offset across the line and an offset >= -eps counts as positive (a symbolic perturbation).
template <class Side>
std::vector<PolygonLineCrossing> crossings(
  const std::vector<const std::vector<Eigen::Vector3d>*>& polygons, const Side& side, double eps,
  const Eigen::Vector3d& p0, const Eigen::Vector3d& d)
{
  std::vector<PolygonLineCrossing> out;
  for (int k = 0; k < static_cast<int>(polygons.size()); ++k)
  {
    const std::vector<Eigen::Vector3d>& pts = *polygons[k];
    const int n = static_cast<int>(pts.size());
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector3d& a = pts[i];
      const Eigen::Vector3d& b = pts[(i + 1) % n];
      const double sa = side(a), sb = side(b);
      if ((sa >= -eps) == (sb >= -eps))
      {
        continue;
      }
      // The positive end may lie up to eps below the line: keep the point in the segment.
      const double w = std::clamp(sa / (sa - sb), 0.0, 1.0);
      const double ta = (a - p0).dot(d), tb = (b - p0).dot(d);
      out.push_back({ ta + w * (tb - ta), k, i, w });
    }
  }
  std::sort(out.begin(), out.end(),
    [](const PolygonLineCrossing& x, const PolygonLineCrossing& y) { return x.t < y.t; });
  return out;
}
} // namespace

std::vector<PolygonLineCrossing> polygon_line_crossings(
  const std::vector<const std::vector<Eigen::Vector3d>*>& polygons, const Plane& plane,
  const Eigen::Vector3d& p0, const Eigen::Vector3d& d)
{
  // Zero counts as positive: a vertex on the line is nudged off it symbolically.
  const Eigen::Vector3d m = plane.normal.cross(d);
  return crossings(polygons, [&](const Eigen::Vector3d& x) { return (x - p0).dot(m); }, 0.0, p0, d);
}

std::vector<PolygonLineCrossing> polygon_line_crossings(
  const std::vector<const std::vector<Eigen::Vector3d>*>& polygons, const Plane& other,
  double eps, const Eigen::Vector3d& p0, const Eigen::Vector3d& d)
{
  return crossings(polygons,
    [&](const Eigen::Vector3d& x) { return (x - other.origin).dot(other.normal); }, eps, p0, d);
}

} // namespace tcr
