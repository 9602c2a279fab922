// Geometry helpers of the data model. Kept free of VTK so the kernels and tests use them directly.
#include "core/cross_section_set.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace tcr
{

void Bounds::add(const Eigen::Vector3d& p)
{
  if (!valid)
  {
    min = max = p;
    valid = true;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

int CrossSectionSet::curves_on_plane(int plane) const
{
  int n = 0;
  for (const Curve& c : curves)
  {
    n += c.plane == plane ? 1 : 0;
  }
  return n;
}

std::size_t CrossSectionSet::vertex_count() const
{
  std::size_t n = 0;
  for (const Curve& c : curves)
  {
    n += c.points.size();
  }
  return n;
}

Bounds CrossSectionSet::bounds() const
{
  Bounds b;
  for (const Curve& c : curves)
  {
    for (const Eigen::Vector3d& p : c.points)
    {
      b.add(p);
    }
  }
  return b;
}

void plane_basis(const Eigen::Vector3d& normal, Eigen::Vector3d& u, Eigen::Vector3d& v)
{
  // Start from the world axis least aligned with the normal, so the basis is well conditioned.
  const Eigen::Vector3d n = normal.normalized();
  Eigen::Index k = 0;
  n.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(k);
  u = (a - n * n.dot(a)).normalized();
  v = n.cross(u);
}

std::vector<Eigen::Vector2d> project_to_plane(
  const Plane& plane, const std::vector<Eigen::Vector3d>& points)
{
  Eigen::Vector3d u, v;
  plane_basis(plane.normal, u, v);
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points)
  {
    const Eigen::Vector3d d = p - plane.origin;
    out.emplace_back(d.dot(u), d.dot(v));
  }
  return out;
}

std::vector<double> closed_arc_lengths(const std::vector<Eigen::Vector3d>& points)
{
  std::vector<double> arc(1, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    arc.push_back(arc.back() + (points[(i + 1) % points.size()] - points[i]).norm());
  }
  return arc;
}

double signed_area(const std::vector<Eigen::Vector2d>& polygon)
{
  // Shoelace formula about the first vertex, which keeps the sums small and accurate.
  double a = 0.0;
  const std::size_t n = polygon.size();
  if (n < 3)
  {
    return 0.0;
  }
  const Eigen::Vector2d& o = polygon[0];
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const Eigen::Vector2d p = polygon[i] - o;
    const Eigen::Vector2d q = polygon[i + 1] - o;
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

double signed_area(const Plane& plane, const Curve& curve)
{
  return signed_area(project_to_plane(plane, curve.points));
}

Plane fit_plane(const std::vector<Eigen::Vector3d>& points, double* maxResidual)
{
  Plane plane;
  if (points.empty())
  {
    if (maxResidual)
    {
      *maxResidual = 0.0;
    }
    return plane;
  }
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points)
  {
    c += p;
  }
  c /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points)
  {
    const Eigen::Vector3d d = p - c;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(0).normalized();
  Eigen::Index k = 0;
  n.cwiseAbs().maxCoeff(&k);
  if (n[k] < 0)
  {
    n = -n;
  }
  plane.origin = c;
  plane.normal = n;
  if (maxResidual)
  {
    double r = 0.0;
    for (const Eigen::Vector3d& p : points)
    {
      r = std::max(r, std::abs((p - c).dot(n)));
    }
    *maxResidual = r;
  }
  return plane;
}

bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()))
    {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x)
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

} // namespace tcr
