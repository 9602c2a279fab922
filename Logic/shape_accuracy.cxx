// Accuracy against an implicit shape, see shape_accuracy.h.
#include "shape_accuracy.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace tcr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle3 = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle3>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Eigen::Vector3d gradient(const ImplicitShape& shape, const Eigen::Vector3d& p, double h)
{
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k)
  {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[k] = h;
    g[k] = (shape.f(p + d) - shape.f(p - d)) / (2.0 * h);
  }
  return g;
}

// Newton steps along grad f onto {f = 0}.
Eigen::Vector3d project(const ImplicitShape& shape, Eigen::Vector3d p, double h)
{
  for (int i = 0; i < 8; ++i)
  {
    const double f = shape.f(p);
    const Eigen::Vector3d g = gradient(shape, p, h);
    const double g2 = g.squaredNorm();
    if (!(g2 > 1e-12) || std::abs(f) < 1e-9)
    {
      break;
    }
    p -= f / g2 * g;
  }
  return p;
}
} // namespace

ShapeAccuracy compare_with_shape(
  const TriangleSurface& surface, const ImplicitShape& shape, double spacing)
{
  ShapeAccuracy a;
  if (surface.triangles.empty() || !shape.f || !(spacing > 0.0))
  {
    return a;
  }
  const double h = 1e-3 * spacing;

  // Surface -> shape, and normals.
  double areaSum = 0.0;
  double distanceSum = 0.0;
  double angleSum = 0.0;
  std::vector<Triangle3> triangles;
  triangles.reserve(surface.triangles.size());
  for (const std::array<int, 3>& t : surface.triangles)
  {
    const Eigen::Vector3d& p0 = surface.points[t[0]];
    const Eigen::Vector3d& p1 = surface.points[t[1]];
    const Eigen::Vector3d& p2 = surface.points[t[2]];
    triangles.emplace_back(Kernel::Point_3(p0.x(), p0.y(), p0.z()),
      Kernel::Point_3(p1.x(), p1.y(), p1.z()), Kernel::Point_3(p2.x(), p2.y(), p2.z()));
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const double area = 0.5 * n.norm();
    a.volume += p0.dot(p1.cross(p2)) / 6.0;
    if (!(area > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d c = (p0 + p1 + p2) / 3.0;
    const Eigen::Vector3d q = project(shape, c, h);
    const double d = (q - c).norm();
    distanceSum += area * d;
    a.surfaceToShapeMax = std::max(a.surfaceToShapeMax, d);
    const Eigen::Vector3d g = gradient(shape, q, h);
    if (g.norm() > 0.0)
    {
      const double cosine = std::max(-1.0, std::min(1.0, n.normalized().dot(g.normalized())));
      angleSum += area * std::acos(cosine) * 180.0 / M_PI;
    }
    areaSum += area;
  }
  for (const Eigen::Vector3d& p : surface.points)
  {
    a.surfaceToShapeMax = std::max(a.surfaceToShapeMax, (project(shape, p, h) - p).norm());
  }
  a.meanDistance = areaSum > 0.0 ? distanceSum / areaSum : 0.0;
  a.normalDeviationDegrees = areaSum > 0.0 ? angleSum / areaSum : 0.0;

  // The grid over both boxes.
  Bounds box = shape.bounds;
  for (const Eigen::Vector3d& p : surface.points)
  {
    box.add(p);
  }
  const Eigen::Vector3d extent = box.max - box.min;
  const Eigen::Vector3i n = (extent / spacing).array().ceil().cast<int>().max(1);
  auto at = [&](int i, int j, int k) {
    return Eigen::Vector3d(box.min.x() + (i + 0.5) * spacing, box.min.y() + (j + 0.5) * spacing,
      box.min.z() + (k + 0.5) * spacing);
  };
  std::vector<double> f(static_cast<std::size_t>(n.x()) * n.y() * n.z());
  auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * n.y() + j) * n.x() + i;
  };
  for (int k = 0; k < n.z(); ++k)
  {
    for (int j = 0; j < n.y(); ++j)
    {
      for (int i = 0; i < n.x(); ++i)
      {
        f[index(i, j, k)] = shape.f(at(i, j, k));
      }
    }
  }

  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();

  // Shape -> surface.
  double shapeSum = 0.0;
  for (int k = 0; k + 1 < n.z(); ++k)
  {
    for (int j = 0; j + 1 < n.y(); ++j)
    {
      for (int i = 0; i + 1 < n.x(); ++i)
      {
        bool inside = false;
        bool outside = false;
        for (int c = 0; c < 8; ++c)
        {
          const double v = f[index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          inside = inside || v < 0.0;
          outside = outside || v >= 0.0;
        }
        if (!(inside && outside))
        {
          continue;
        }
        const Eigen::Vector3d q = project(shape, at(i, j, k) + 0.5 * Eigen::Vector3d::Constant(spacing), h);
        const double d =
          std::sqrt(tree.squared_distance(Kernel::Point_3(q.x(), q.y(), q.z())));
        shapeSum += d;
        a.shapeToSurfaceMax = std::max(a.shapeToSurfaceMax, d);
        ++a.shapeSamples;
      }
    }
  }
  a.shapeToSurfaceMean = a.shapeSamples > 0 ? shapeSum / a.shapeSamples : 0.0;
  a.hausdorff = std::max(a.surfaceToShapeMax, a.shapeToSurfaceMax);

  // Volume overlap: inside the surface by the parity of crossings along a z line per column
  // (the line is nudged off the grid so that it misses vertices and edges).
  long long both = 0;
  long long either = 0;
  long long shapeCount = 0;
  const double nudge = 1e-4 * spacing;
  for (int j = 0; j < n.y(); ++j)
  {
    for (int i = 0; i < n.x(); ++i)
    {
      const Eigen::Vector3d base = at(i, j, 0) + Eigen::Vector3d(nudge * 0.7071, nudge * 0.3183, 0.0);
      const Kernel::Line_3 line(Kernel::Point_3(base.x(), base.y(), 0.0), Kernel::Vector_3(0, 0, 1));
      std::vector<Tree::Intersection_and_primitive_id<Kernel::Line_3>::Type> hits;
      tree.all_intersections(line, std::back_inserter(hits));
      std::vector<double> z;
      for (const auto& hit : hits)
      {
        if (const Kernel::Point_3* p = boost::get<Kernel::Point_3>(&hit.first))
        {
          z.push_back(p->z());
        }
      }
      std::sort(z.begin(), z.end());
      std::size_t crossed = 0;
      for (int k = 0; k < n.z(); ++k)
      {
        const double zk = at(i, j, k).z();
        while (crossed < z.size() && z[crossed] < zk)
        {
          ++crossed;
        }
        const bool inSurface = crossed % 2 == 1;
        const bool inShape = f[index(i, j, k)] < 0.0;
        both += inSurface && inShape ? 1 : 0;
        either += inSurface || inShape ? 1 : 0;
        shapeCount += inShape ? 1 : 0;
      }
    }
  }
  a.volumeOverlap = either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
  a.shapeVolume = static_cast<double>(shapeCount) * spacing * spacing * spacing;
  return a;
}

} // namespace tcr
