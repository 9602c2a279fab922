// Dihedral angles over the edges of a triangle list (see surface_quality.h). The angle at an
// edge is the one between the two unit normals of its triangles, so 0 on a flat patch and 180
// on a fold; a triangle of zero area has no normal and its edges are left out.
#include "surfacing/surface_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <vtkSMPTools.h>

namespace tcr
{
namespace
{
struct EdgeAngle
{
  std::uint64_t key = 0; // the edge's, for an order that does not depend on the hash table
  double angle = 0.0;
  Eigen::Vector3d midpoint;
  Eigen::Vector3d direction; // unit
  bool curve = false;
};

// The local crease ratio of surface_quality.h: each curve edge against the non-curve edges
// within `radius` that run within 20 degrees of it. A grid of cells of size `radius` over the
// midpoints in a hash table that is only looked up (never walked), and the sums taken in edge
// order, so they do not depend on the table's order.
void local_crease_ratio(const std::vector<EdgeAngle>& edges, double radius, SurfaceQuality& q)
{
  if (!(radius > 0.0))
  {
    return;
  }
  using Cell = std::array<long long, 3>;
  const auto cell_of = [radius](const Eigen::Vector3d& p)
  {
    return Cell{ static_cast<long long>(std::floor(p.x() / radius)),
      static_cast<long long>(std::floor(p.y() / radius)),
      static_cast<long long>(std::floor(p.z() / radius)) };
  };
  struct CellHash
  {
    std::size_t operator()(const Cell& c) const
    {
      return static_cast<std::size_t>(static_cast<unsigned long long>(c[0]) * 73856093ULL ^
        static_cast<unsigned long long>(c[1]) * 19349663ULL ^ static_cast<unsigned long long>(c[2]) * 83492791ULL);
    }
  };
  std::unordered_map<Cell, std::vector<int>, CellHash> grid;
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    if (!edges[i].curve)
    {
      grid[cell_of(edges[i].midpoint)].push_back(static_cast<int>(i));
    }
  }
  const double parallel = std::cos(20.0 * M_PI / 180.0);
  // Each curve edge's neighbours' mean (in parallel, one slot an edge), then the sums in edge
  // order.
  std::vector<double> neighbourMean(edges.size(), -1.0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(edges.size()), 1024, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType i = first; i < last; ++i)
    {
      const EdgeAngle& e = edges[i];
      if (!e.curve)
      {
        continue;
      }
      const Cell c = cell_of(e.midpoint);
      double sum = 0.0;
      int count = 0;
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dz = -1; dz <= 1; ++dz)
          {
            const auto found = grid.find({ c[0] + dx, c[1] + dy, c[2] + dz });
            for (std::size_t k = 0; found != grid.end() && k < found->second.size(); ++k)
            {
              const EdgeAngle& f = edges[found->second[k]];
              if ((f.midpoint - e.midpoint).squaredNorm() < radius * radius &&
                std::abs(f.direction.dot(e.direction)) > parallel)
              {
                sum += f.angle;
                ++count;
              }
            }
          }
      neighbourMean[i] = count > 0 ? sum / count : -1.0;
    }
  });
  double curveSum = 0.0, neighbourSum = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    if (neighbourMean[i] >= 0.0)
    {
      curveSum += edges[i].angle;
      neighbourSum += neighbourMean[i];
      ++q.curveEdgesCompared;
    }
  }
  if (q.curveEdgesCompared > 0)
  {
    q.curveNeighbourDihedralMean = neighbourSum / q.curveEdgesCompared;
    q.curveLocalRatio = neighbourSum > 0.0 ? curveSum / neighbourSum : 0.0;
  }
}
} // namespace

SurfaceQuality measure_surface_quality(
  const TriangleSurface& surface, const std::vector<char>& curveVertex)
{
  SurfaceQuality q;
  const int nv = static_cast<int>(surface.points.size());
  const int nf = static_cast<int>(surface.triangles.size());
  std::vector<Eigen::Vector3d> normal(nf, Eigen::Vector3d::Zero());
  std::vector<char> hasNormal(nf, 0);
  double minAngle = 180.0;
  double lengthSum = 0.0;
  long long lengthCount = 0;
  for (int t = 0; t < nf; ++t)
  {
    const auto& tri = surface.triangles[t];
    if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0 || tri[0] >= nv || tri[1] >= nv || tri[2] >= nv)
    {
      continue;
    }
    const Eigen::Vector3d& a = surface.points[tri[0]];
    const Eigen::Vector3d& b = surface.points[tri[1]];
    const Eigen::Vector3d& c = surface.points[tri[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    if (!(length > 0.0))
    {
      continue;
    }
    normal[t] = n / length;
    hasNormal[t] = 1;
    const Eigen::Vector3d* p[3] = { &a, &b, &c };
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d u = *p[(k + 1) % 3] - *p[k];
      const Eigen::Vector3d v = *p[(k + 2) % 3] - *p[k];
      const double angle = std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
      minAngle = std::min(minAngle, angle);
      lengthSum += u.norm();
      ++lengthCount;
    }
  }

  // Edge -> the triangles using it (the first two, and how many).
  struct Use
  {
    int first = -1;
    int second = -1;
    int count = 0;
  };
  std::unordered_map<std::uint64_t, Use> edges;
  edges.reserve(static_cast<std::size_t>(nf) * 2);
  for (int t = 0; t < nf; ++t)
  {
    if (!hasNormal[t])
    {
      continue;
    }
    const auto& tri = surface.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int a = std::min(tri[k], tri[(k + 1) % 3]);
      const int b = std::max(tri[k], tri[(k + 1) % 3]);
      Use& u = edges[(static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint32_t>(a)];
      (u.count == 0 ? u.first : u.second) = t;
      ++u.count;
    }
  }

  std::vector<double> angles;
  angles.reserve(edges.size());
  std::vector<EdgeAngle> records;
  records.reserve(edges.size());
  double curveSum = 0.0;
  double otherSum = 0.0;
  for (const auto& [key, use] : edges)
  {
    if (use.count != 2)
    {
      continue;
    }
    const double cosine = std::max(-1.0, std::min(1.0, normal[use.first].dot(normal[use.second])));
    const double angle = std::acos(cosine) * 180.0 / M_PI;
    angles.push_back(angle);
    const int a = static_cast<int>(key & 0xffffffffu);
    const int b = static_cast<int>(key >> 32);
    const bool curve = a < static_cast<int>(curveVertex.size()) &&
      b < static_cast<int>(curveVertex.size()) && curveVertex[a] && curveVertex[b];
    (curve ? curveSum : otherSum) += angle;
    q.curveEdges += curve ? 1 : 0;
    const Eigen::Vector3d& pa = surface.points[a];
    const Eigen::Vector3d& pb = surface.points[b];
    const double length = (pb - pa).norm();
    if (length > 0.0)
    {
      records.push_back({ key, angle, 0.5 * (pa + pb), (pb - pa) / length, curve });
    }
  }
  q.edges = static_cast<int>(angles.size());
  if (q.edges == 0)
  {
    return q;
  }
  std::sort(angles.begin(), angles.end());
  double sum = 0.0;
  for (double a : angles)
  {
    sum += a;
  }
  q.dihedralMean = sum / q.edges;
  q.dihedralP95 = angles[std::min<std::size_t>(angles.size() - 1,
    static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(angles.size()))) - 1)];
  q.dihedralMax = angles.back();
  q.curveDihedralMean = q.curveEdges > 0 ? curveSum / q.curveEdges : 0.0;
  q.otherDihedralMean = q.edges > q.curveEdges ? otherSum / (q.edges - q.curveEdges) : 0.0;
  q.minAngle = minAngle;
  q.meanEdgeLength = lengthCount > 0 ? lengthSum / static_cast<double>(lengthCount) : 0.0;
  if (q.curveEdges > 0)
  {
    std::sort(records.begin(), records.end(),
      [](const EdgeAngle& x, const EdgeAngle& y) { return x.key < y.key; });
    local_crease_ratio(records, 3.0 * q.meanEdgeLength, q);
  }
  return q;
}

} // namespace tcr
