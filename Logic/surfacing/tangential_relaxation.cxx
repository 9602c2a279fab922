// Tangential relaxation, see tangential_relaxation.h. The vertex normal is the area-weighted
// sum of its triangles' normals; the target is the area-weighted mean of their centroids.
#include "surfacing/tangential_relaxation.h"

namespace tcr
{

std::vector<Eigen::Vector3d> relax_tangentially(
  const TriangleSurface& surface, const std::vector<char>& fixed, double weight)
{
  const std::size_t nv = surface.points.size();
  std::vector<Eigen::Vector3d> normal(nv, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> centroidSum(nv, Eigen::Vector3d::Zero());
  std::vector<double> areaSum(nv, 0.0);
  for (const std::array<int, 3>& tri : surface.triangles)
  {
    const Eigen::Vector3d& a = surface.points[tri[0]];
    const Eigen::Vector3d& b = surface.points[tri[1]];
    const Eigen::Vector3d& c = surface.points[tri[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a); // |n| = 2 area
    const double area = 0.5 * n.norm();
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    for (int v : tri)
    {
      normal[v] += n;
      centroidSum[v] += area * centroid;
      areaSum[v] += area;
    }
  }
  std::vector<Eigen::Vector3d> moved = surface.points;
  for (std::size_t v = 0; v < nv; ++v)
  {
    if ((v < fixed.size() && fixed[v]) || !(areaSum[v] > 0.0))
    {
      continue;
    }
    const double length = normal[v].norm();
    if (!(length > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d n = normal[v] / length;
    Eigen::Vector3d move = centroidSum[v] / areaSum[v] - surface.points[v];
    move -= n.dot(move) * n;
    if (move.allFinite())
    {
      moved[v] = surface.points[v] + weight * move;
    }
  }
  return moved;
}

} // namespace tcr
