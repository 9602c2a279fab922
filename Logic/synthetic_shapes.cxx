// Synthetic shapes of known genus.
//
// Every shape is built from exact signed distances (sphere, torus, tube around a polyline,
// distance to a surface of revolution's profile) combined by min/max and by a polynomial smooth
// minimum. Both keep the result 1-Lipschitz and close to a distance near the surface, which
// keeps the root finding in the slicer fast and the sections' vertices a known distance off it.
// The genus claims rest on the construction (a tube around a knot is a solid torus; tori fused
// in a chain add their holes) and are checked on a voxel grid by voxel_topology in the tests.
#include "synthetic_shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>

namespace tcr
{
namespace
{

constexpr double pi = 3.14159265358979323846;

// Polynomial smooth minimum (Quilez): equals min(a, b) where |a - b| >= k, and rounds the
// crease of a union within k of it. Never above min(a, b), so it only adds material at creases.
double smooth_min(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

// Signed distance to a torus of ring radius R, tube radius r, centred at c with axis z.
double torus_z(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double R, double r)
{
  const Eigen::Vector3d q = p - c;
  const double rho = std::hypot(q.x(), q.y());
  return std::hypot(rho - R, q.z()) - r;
}

// Distance from a 2D point to a segment.
double segment_distance_2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
  const Eigen::Vector2d& b)
{
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ab).norm();
}

Bounds make_bounds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  Bounds b;
  b.add(lo);
  b.add(hi);
  return b;
}

// Tube of radius r around a closed polyline: the exact distance to the polyline minus r.
// Segments are grouped in chunks with a bounding sphere each, so that one evaluation visits
// only the few chunks near the query point (the trefoil has 1024 segments).
class PolylineTube
{
public:
  PolylineTube(std::vector<Eigen::Vector3d> points, double radius)
    : Points(std::move(points))
    , Radius(radius)
  {
    const int n = static_cast<int>(this->Points.size());
    for (int begin = 0; begin < n; begin += ChunkSize)
    {
      Chunk c;
      c.begin = begin;
      c.end = std::min(begin + ChunkSize, n);
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int i = c.begin; i <= c.end; ++i)
      {
        centre += this->Points[i % n];
      }
      c.centre = centre / (c.end - c.begin + 1);
      c.radius = 0.0;
      for (int i = c.begin; i <= c.end; ++i)
      {
        c.radius = std::max(c.radius, (this->Points[i % n] - c.centre).norm());
      }
      this->Chunks.push_back(c);
    }
  }

  double operator()(const Eigen::Vector3d& p) const
  {
    const int n = static_cast<int>(this->Points.size());
    double best2 = std::numeric_limits<double>::infinity();
    // Visit chunks nearest first so that the culling bound tightens early.
    std::vector<std::pair<double, int>> order;
    order.reserve(this->Chunks.size());
    for (int k = 0; k < static_cast<int>(this->Chunks.size()); ++k)
    {
      const Chunk& c = this->Chunks[k];
      order.emplace_back(std::max((p - c.centre).norm() - c.radius, 0.0), k);
    }
    std::sort(order.begin(), order.end());
    for (const auto& [lower, k] : order)
    {
      if (lower * lower >= best2)
      {
        break;
      }
      const Chunk& c = this->Chunks[k];
      for (int i = c.begin; i < c.end; ++i)
      {
        const Eigen::Vector3d& a = this->Points[i];
        const Eigen::Vector3d& b = this->Points[(i + 1) % n];
        const Eigen::Vector3d ab = b - a;
        const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        best2 = std::min(best2, (p - a - t * ab).squaredNorm());
      }
    }
    return std::sqrt(best2) - this->Radius;
  }

private:
  static constexpr int ChunkSize = 16;
  struct Chunk
  {
    int begin, end;
    Eigen::Vector3d centre;
    double radius;
  };
  std::vector<Eigen::Vector3d> Points;
  double Radius;
  std::vector<Chunk> Chunks;
};

ImplicitShape sphere()
{
  // Radius 40 mm. The box margin is deliberately not a round number so that evenly spaced
  // planes rarely land on a tangency by accident.
  const double R = 40.0, m = 7.3;
  ImplicitShape s;
  s.name = "sphere";
  s.genus = 0;
  s.bounds = make_bounds(Eigen::Vector3d::Constant(-R - m), Eigen::Vector3d::Constant(R + m));
  s.f = [R](const Eigen::Vector3d& p) { return p.norm() - R; };
  return s;
}

ImplicitShape torus()
{
  // Ring radius 30, tube radius 12, axis z: 84 x 84 x 24 mm, hole 36 mm across.
  const double R = 30.0, r = 12.0, m = 6.3;
  ImplicitShape s;
  s.name = "torus";
  s.genus = 1;
  s.bounds = make_bounds(Eigen::Vector3d(-R - r - m, -R - r - m, -r - m),
    Eigen::Vector3d(R + r + m, R + r + m, r + m));
  s.f = [R, r](const Eigen::Vector3d& p) { return torus_z(p, Eigen::Vector3d::Zero(), R, r); };
  return s;
}

// Tori of ring radius R and tube radius r with axis z, centred on the x axis at the given x,
// fused by a smooth union of width k. Neighbouring rings must overlap (spacing < 2R) with the
// lens between them thinner than the tube (2R - spacing < 2r), so the junction is solid and
// every torus keeps its own hole; rings two apart must stay apart (2 spacing > 2(R + r)).
ImplicitShape torus_chain(const std::string& name, const std::vector<double>& centres, double R,
  double r, double k)
{
  const double m = 6.3;
  ImplicitShape s;
  s.name = name;
  s.genus = static_cast<int>(centres.size());
  const double x0 = *std::min_element(centres.begin(), centres.end());
  const double x1 = *std::max_element(centres.begin(), centres.end());
  s.bounds = make_bounds(Eigen::Vector3d(x0 - R - r - m, -R - r - m, -r - m),
    Eigen::Vector3d(x1 + R + r + m, R + r + m, r + m));
  s.f = [centres, R, r, k](const Eigen::Vector3d& p)
  {
    double d = std::numeric_limits<double>::infinity();
    for (double cx : centres)
    {
      const double t = torus_z(p, Eigen::Vector3d(cx, 0, 0), R, r);
      d = std::isinf(d) ? t : smooth_min(d, t, k);
    }
    return d;
  };
  return s;
}

ImplicitShape trefoil()
{
  // Tube around the trefoil knot c(t) = S (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t).
  // In units of S the knot's strands come no closer than 1.214 (at the diagram's crossings)
  // and its curvature radius is at least 1.288, so a tube of radius 0.42 S is embedded with
  // 0.37 S between strands: a knotted solid torus, whose surface has genus 1.
  const double S = 14.0, r = 0.42 * S, m = 6.3;
  const int n = 1024; // chord sagitta (L/n)^2 / (8 rho) < 0.002 mm: the polyline is the knot
  // The knot's y range is [-3, 2.06] S; shift it so that the box is centred at the origin.
  const double yShift = 0.47 * S;
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * pi * i / n;
    pts.emplace_back(S * (std::sin(t) + 2.0 * std::sin(2.0 * t)),
      S * (std::cos(t) - 2.0 * std::cos(2.0 * t)) + yShift, -S * std::sin(3.0 * t));
  }
  Bounds b;
  for (const Eigen::Vector3d& p : pts)
  {
    b.add(p);
  }
  ImplicitShape s;
  s.name = "trefoil";
  s.genus = 1;
  s.bounds = make_bounds(b.min - Eigen::Vector3d::Constant(r + m),
    b.max + Eigen::Vector3d::Constant(r + m));
  auto tube = std::make_shared<PolylineTube>(std::move(pts), r);
  s.f = [tube](const Eigen::Vector3d& p) { return (*tube)(p); };
  return s;
}

ImplicitShape cup()
{
  // A thin-walled open cup with a handle. The wall is every point within t/2 of an open
  // surface of revolution about the cup's axis (x = cx, y = 0, along z) whose profile in the
  // (r, z) half-plane is the bottom z = zb for r <= Rm - rc, a quarter circle of radius rc
  // round the corner, and the side r = Rm up to zt. The distance to that profile gives a wall of
  // uniform thickness t with a rounded rim, rounded inside and outside at the bottom edge
  // (radii rc -+ t/2), so that no plane meets a crease.
  // The handle is a torus in the xz plane, clipped to r >= Rm: its ends stop on the wall's
  // mid-surface, inside the wall, so it attaches to the outer wall only and never reaches
  // the cavity (which starts at r = Rm - t/2). The smooth union's width k < t/2 keeps the
  // rounding off the inner wall. Open cup (a ball) plus one handle: genus 1.
  const double Rm = 30.0, t = 4.0, zb = -35.0, zt = 35.0, rc = 8.0;
  const double c = 5.0, Rh = 20.0, rh = 4.5, k = 1.5, m = 6.3;
  // Outer extent in x from cx - Rm - t/2 to cx + Rm + c + Rh + rh: centre it at 0.
  const double cx = -0.5 * ((Rm + c + Rh + rh) - (Rm + 0.5 * t));
  ImplicitShape s;
  s.name = "cup";
  s.genus = 1;
  const double xr = Rm + c + Rh + rh + cx;
  s.bounds = make_bounds(Eigen::Vector3d(-xr - m, -Rm - 0.5 * t - m, zb - 0.5 * t - m),
    Eigen::Vector3d(xr + m, Rm + 0.5 * t + m, zt + 0.5 * t + m));
  s.f = [=](const Eigen::Vector3d& p)
  {
    const double x = p.x() - cx;
    const double rho = std::hypot(x, p.y());
    const Eigen::Vector2d q(rho, p.z());
    const double side = segment_distance_2d(q, { Rm, zb + rc }, { Rm, zt });
    const double bottom = segment_distance_2d(q, { 0.0, zb }, { Rm - rc, zb });
    // The corner arc: centre (Rm - rc, zb + rc), the quadrant towards +r and -z. Outside that
    // quadrant the nearest profile point is on a segment (or an arc end, which they share).
    const Eigen::Vector2d e = q - Eigen::Vector2d(Rm - rc, zb + rc);
    const double arc = (e.x() >= 0 && e.y() <= 0) ? std::abs(e.norm() - rc)
                                                  : std::numeric_limits<double>::infinity();
    const double wall = std::min({ side, bottom, arc }) - 0.5 * t;
    // Handle: ring of radius Rh about the point (Rm + c, 0, 0), axis y.
    const double hx = x - (Rm + c);
    const double ring = std::hypot(std::hypot(hx, p.z()) - Rh, p.y()) - rh;
    const double handle = std::max(ring, Rm - rho);
    return smooth_min(wall, handle, k);
  };
  return s;
}

} // namespace

std::vector<std::string> shape_names()
{
  return { "sphere", "torus", "double-torus", "trefoil", "genus3", "cup" };
}

ImplicitShape side_by_side(
  const std::vector<ImplicitShape>& shapes, double gap, std::vector<ImplicitShape>* placed)
{
  double width = gap * (shapes.empty() ? 0.0 : static_cast<double>(shapes.size() - 1));
  for (const ImplicitShape& s : shapes)
  {
    width += s.bounds.max.x() - s.bounds.min.x();
  }
  std::vector<ImplicitShape> moved;
  ImplicitShape row;
  double cursor = -0.5 * width;
  for (const ImplicitShape& s : shapes)
  {
    const Eigen::Vector3d offset(cursor - s.bounds.min.x(), 0.0, 0.0);
    ImplicitShape m = s;
    m.bounds.min += offset;
    m.bounds.max += offset;
    m.f = [f = s.f, offset](const Eigen::Vector3d& x) { return f(x - offset); };
    cursor += s.bounds.max.x() - s.bounds.min.x() + gap;
    row.name += (row.name.empty() ? "" : "+") + s.name;
    row.genus += s.genus;
    row.bounds.add(m.bounds.min);
    row.bounds.add(m.bounds.max);
    moved.push_back(std::move(m));
  }
  row.f = [moved](const Eigen::Vector3d& x) {
    double value = std::numeric_limits<double>::infinity();
    for (const ImplicitShape& m : moved)
    {
      value = std::min(value, m.f(x));
    }
    return value;
  };
  if (placed)
  {
    *placed = std::move(moved);
  }
  return row;
}

ImplicitShape make_shape(const std::string& name, std::string* error)
{
  if (name == "sphere")
  {
    return sphere();
  }
  if (name == "torus")
  {
    return torus();
  }
  if (name == "double-torus")
  {
    // Rings 42 mm apart: 2R - 42 = 6 mm lens < 2r = 18 mm, holes 30 mm across.
    return torus_chain(name, { -21.0, 21.0 }, 24.0, 9.0, 4.0);
  }
  if (name == "genus3")
  {
    // Three rings in a row, 35 mm apart: lens 5 mm < 15 mm, outer rings 70 > 55 mm apart.
    return torus_chain(name, { -35.0, 0.0, 35.0 }, 20.0, 7.5, 3.0);
  }
  if (name == "trefoil")
  {
    return trefoil();
  }
  if (name == "cup")
  {
    return cup();
  }
  if (error)
  {
    std::string known;
    for (const std::string& n : shape_names())
    {
      known += (known.empty() ? "" : ", ") + n;
    }
    *error = "unknown shape '" + name + "'; known shapes: " + known;
  }
  return ImplicitShape();
}

VoxelTopology voxel_topology(const ImplicitShape& shape, double spacing)
{
  VoxelTopology topo;
  if (!shape.f || !shape.bounds.valid || !(spacing > 0))
  {
    return topo;
  }
  const Eigen::Vector3d ext = shape.bounds.max - shape.bounds.min;
  const int nx = static_cast<int>(std::ceil(ext.x() / spacing)) + 1;
  const int ny = static_cast<int>(std::ceil(ext.y() / spacing)) + 1;
  const int nz = static_cast<int>(std::ceil(ext.z() / spacing)) + 1;
  auto id = [&](int i, int j, int k) { return (static_cast<long long>(k) * ny + j) * nx + i; };
  std::vector<char> in(static_cast<std::size_t>(nx) * ny * nz, 0);
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const Eigen::Vector3d p = shape.bounds.min + spacing * Eigen::Vector3d(i, j, k);
        in[id(i, j, k)] = shape.f(p) < 0.0 ? 1 : 0;
      }
    }
  }
  auto at = [&](int i, int j, int k) -> bool
  {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && in[id(i, j, k)];
  };
  // Count each cell at its lowest corner: edges along +x/+y/+z, squares in the three
  // coordinate planes, cubes.
  long long V = 0, E = 0, F = 0, C = 0;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        if (!at(i, j, k))
        {
          continue;
        }
        ++V;
        const bool x = at(i + 1, j, k), y = at(i, j + 1, k), z = at(i, j, k + 1);
        E += x + y + z;
        const bool xy = x && y && at(i + 1, j + 1, k);
        const bool xz = x && z && at(i + 1, j, k + 1);
        const bool yz = y && z && at(i, j + 1, k + 1);
        F += xy + xz + yz;
        C += (xy && xz && yz && at(i + 1, j + 1, k + 1)) ? 1 : 0;
      }
    }
  }
  topo.euler = V - E + F - C;
  // Components by breadth-first search over grid edges, the 1-skeleton of the complex.
  std::vector<char> seen(in.size(), 0);
  for (long long s = 0; s < static_cast<long long>(in.size()); ++s)
  {
    if (!in[s] || seen[s])
    {
      continue;
    }
    ++topo.components;
    std::queue<long long> queue;
    queue.push(s);
    seen[s] = 1;
    while (!queue.empty())
    {
      const long long v = queue.front();
      queue.pop();
      const int i = static_cast<int>(v % nx);
      const int j = static_cast<int>((v / nx) % ny);
      const int k = static_cast<int>(v / (static_cast<long long>(nx) * ny));
      const int d[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
        { 0, 0, -1 } };
      for (const auto& o : d)
      {
        const int a = i + o[0], b = j + o[1], c = k + o[2];
        if (at(a, b, c) && !seen[id(a, b, c)])
        {
          seen[id(a, b, c)] = 1;
          queue.push(id(a, b, c));
        }
      }
    }
  }
  topo.genus = static_cast<int>(topo.components - topo.euler);
  return topo;
}

} // namespace tcr
