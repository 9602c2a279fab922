// Small triangle surfaces with known geometry for the surfacing kernels' tests: a flat grid, a
// latitude-longitude sphere, two parallel sheets, a creased lens (two spherical caps meeting at an angle along a
// circle) and a cube.
#ifndef toporecon_surface_test_meshes_h
#define toporecon_surface_test_meshes_h

#include "surfacing/surface_checks.h"

#include <cmath>
#include <vector>

namespace tcr_test
{
/// An n x n grid of unit squares in z = 0 (vertex (i, j) at index j * n + i), two triangles
/// per square, normals +z. `boundary` gets 1 on the grid's border vertices.
inline tcr::TriangleSurface flat_grid(int n, std::vector<char>* boundary = nullptr)
{
  tcr::TriangleSurface s;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      s.points.emplace_back(i, j, 0.0);
      if (boundary)
      {
        boundary->push_back(i == 0 || j == 0 || i == n - 1 || j == n - 1 ? 1 : 0);
      }
    }
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const int a = j * n + i;
      s.triangles.push_back({ a, a + 1, a + n + 1 });
      s.triangles.push_back({ a, a + n + 1, a + n });
    }
  }
  return s;
}

/// Two parallel n x n flat grids, z = 0 and z = gap (the second's vertices, n^2 on, follow the
/// first's): sheets whose vertices can be pushed through each other.
inline tcr::TriangleSurface two_sheets(double gap, int n = 9)
{
  tcr::TriangleSurface a = flat_grid(n);
  const int count = static_cast<int>(a.points.size());
  const tcr::TriangleSurface b = a;
  for (const Eigen::Vector3d& p : b.points)
  {
    a.points.push_back(p + Eigen::Vector3d(0, 0, gap));
  }
  for (const auto& t : b.triangles)
  {
    a.triangles.push_back({ t[0] + count, t[1] + count, t[2] + count });
  }
  return a;
}

/// A closed surface of revolution about z through the profile (r(theta), z(theta)), theta from
/// 0 (north pole) to pi (south pole) on `rings` rings of `segments` points; outward. `ring`
/// gets each vertex's ring (0 and `rings` for the poles).
template <typename Profile>
tcr::TriangleSurface revolution(int rings, int segments, Profile profile, std::vector<int>* ring = nullptr)
{
  tcr::TriangleSurface s;
  auto id = [&](int r, int k) { return 1 + (r - 1) * segments + (k % segments); };
  auto add = [&](double theta, double phi, int r) {
    const Eigen::Vector2d rz = profile(theta);
    s.points.emplace_back(rz.x() * std::cos(phi), rz.x() * std::sin(phi), rz.y());
    if (ring)
    {
      ring->push_back(r);
    }
  };
  add(0.0, 0.0, 0);
  for (int r = 1; r < rings; ++r)
  {
    for (int k = 0; k < segments; ++k)
    {
      add(M_PI * r / rings, 2 * M_PI * k / segments, r);
    }
  }
  const int south = static_cast<int>(s.points.size());
  add(M_PI, 0.0, rings);
  for (int k = 0; k < segments; ++k)
  {
    s.triangles.push_back({ 0, id(1, k), id(1, k + 1) });
    s.triangles.push_back({ south, id(rings - 1, k + 1), id(rings - 1, k) });
    for (int r = 1; r + 1 < rings; ++r)
    {
      s.triangles.push_back({ id(r, k), id(r + 1, k), id(r + 1, k + 1) });
      s.triangles.push_back({ id(r, k), id(r + 1, k + 1), id(r, k + 1) });
    }
  }
  return s;
}

/// A sphere of radius `radius` about the origin.
inline tcr::TriangleSurface uv_sphere(int rings, int segments, double radius = 1.0, std::vector<int>* ring = nullptr)
{
  return revolution(rings, segments,
    [radius](double t) { return Eigen::Vector2d(radius * std::sin(t), radius * std::cos(t)); }, ring);
}

/// A lens: two cones of half-height `height` on the unit circle of the equator (rings / 2),
/// which meet there at a crease; the equator is the "curve".
inline tcr::TriangleSurface creased_lens(int rings, int segments, double height, std::vector<char>* equator)
{
  std::vector<int> ring;
  tcr::TriangleSurface s = revolution(rings, segments,
    [height](double t) {
      const double u = t / M_PI; // 0 .. 1 from north to south
      const double r = u < 0.5 ? 2.0 * u : 2.0 * (1.0 - u);
      return Eigen::Vector2d(r, height * (1.0 - 2.0 * u));
    },
    &ring);
  for (int r : ring)
  {
    equator->push_back(r == rings / 2 ? 1 : 0);
  }
  return s;
}

/// The volume a closed, outward surface encloses (divergence theorem).
inline double enclosed_volume(const tcr::TriangleSurface& s)
{
  double v = 0.0;
  for (const auto& t : s.triangles)
  {
    v += s.points[t[0]].dot(s.points[t[1]].cross(s.points[t[2]])) / 6.0;
  }
  return v;
}

/// The unit cube [0,1]^3, two triangles a face, outward.
inline tcr::TriangleSurface unit_cube()
{
  tcr::TriangleSurface s;
  for (int k = 0; k < 8; ++k)
  {
    s.points.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    s.triangles.push_back({ q[0], q[1], q[2] });
    s.triangles.push_back({ q[0], q[2], q[3] });
  }
  return s;
}
}

#endif
