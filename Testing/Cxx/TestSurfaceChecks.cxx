// The output checks on surfaces whose answers are known by hand.
#include "surfacing/surface_checks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
tcr::TriangleSurface tetrahedron(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero())
{
  tcr::TriangleSurface s;
  s.points = { offset + Eigen::Vector3d(0, 0, 0), offset + Eigen::Vector3d(1, 0, 0),
    offset + Eigen::Vector3d(0, 1, 0), offset + Eigen::Vector3d(0, 0, 1) };
  s.triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  return s;
}

// A torus as an n x m grid of quads, each split in two; R major, r minor radius.
tcr::TriangleSurface torus(int n, int m, double R, double r)
{
  tcr::TriangleSurface s;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      s.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      s.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      s.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return s;
}

void append(tcr::TriangleSurface& a, const tcr::TriangleSurface& b)
{
  const int offset = static_cast<int>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (const auto& t : b.triangles)
  {
    a.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
}
}

TEST(SurfaceChecks, TetrahedronIsAClosedSphere)
{
  const tcr::SurfaceReport r = tcr::check_surface(tetrahedron());
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented());
  EXPECT_EQ(r.vertices, 4);
  EXPECT_EQ(r.edges, 6);
  EXPECT_EQ(r.euler, 2);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.selfIntersections, 0);
  EXPECT_TRUE(r.valid(0)) << r.problem(0);
  EXPECT_FALSE(r.valid(1));
  EXPECT_NE(r.problem(1).find("genus 0 instead of 1"), std::string::npos);
}

TEST(SurfaceChecks, GridTorusHasGenusOne)
{
  const tcr::SurfaceReport r = tcr::check_surface(torus(24, 12, 3.0, 1.0));
  EXPECT_EQ(r.euler, 0);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.selfIntersections, 0);
  EXPECT_TRUE(r.valid(1)) << r.problem(1);
}

TEST(SurfaceChecks, SelfIntersectingTorusIsCaught)
{
  // Minor radius larger than the major radius: the tube passes through itself at the axis.
  const tcr::SurfaceReport r = tcr::check_surface(torus(24, 12, 1.0, 1.5));
  EXPECT_EQ(r.genus, 1);
  EXPECT_GT(r.selfIntersections, 0);
  EXPECT_NE(r.problem(1).find("intersect"), std::string::npos) << r.problem(1);
}

TEST(SurfaceChecks, MissingTriangleIsNotClosed)
{
  tcr::TriangleSurface s = tetrahedron();
  s.triangles.pop_back();
  const tcr::SurfaceReport r = tcr::check_surface(s);
  EXPECT_EQ(r.boundaryEdges, 3);
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.genus, -1);
  EXPECT_NE(r.problem(0).find("not closed"), std::string::npos);
}

TEST(SurfaceChecks, TwoComponentsAreCounted)
{
  tcr::TriangleSurface s = tetrahedron();
  append(s, tetrahedron(Eigen::Vector3d(5, 0, 0)));
  const tcr::SurfaceReport r = tcr::check_surface(s);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.euler, 4);
  EXPECT_EQ(r.genus, -1);
  EXPECT_NE(r.problem(0).find("2 connected components"), std::string::npos);
}

TEST(SurfaceChecks, FlippedTriangleBreaksOrientation)
{
  tcr::TriangleSurface s = tetrahedron();
  std::swap(s.triangles[2][0], s.triangles[2][1]);
  const tcr::SurfaceReport r = tcr::check_surface(s);
  EXPECT_EQ(r.inconsistentEdges, 3);
  EXPECT_FALSE(r.valid(0));
}

TEST(SurfaceChecks, TwoTetrahedraSharingAVertexAreNotManifold)
{
  tcr::TriangleSurface s = tetrahedron();
  tcr::TriangleSurface t = tetrahedron(Eigen::Vector3d(1, 0, 0));
  append(s, t);
  // Glue vertex 0 of the second onto vertex 1 of the first.
  for (auto& tri : s.triangles)
  {
    for (int& v : tri)
    {
      v = v == 4 ? 1 : v;
    }
  }
  const tcr::SurfaceReport r = tcr::check_surface(s);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_FALSE(r.manifold());
}

namespace
{
// A double cone over an n-gon (apexes 0 and 1 of valence n): a closed sphere.
tcr::TriangleSurface bipyramid(int n, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero())
{
  tcr::TriangleSurface s;
  s.points = { offset + Eigen::Vector3d(0, 0, 1), offset + Eigen::Vector3d(0, 0, -1) };
  for (int i = 0; i < n; ++i)
  {
    s.points.push_back(offset + Eigen::Vector3d(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0));
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = 2 + i, b = 2 + (i + 1) % n;
    s.triangles.push_back({ 0, a, b });
    s.triangles.push_back({ 1, b, a });
  }
  return s;
}
} // namespace

TEST(SurfaceChecks, HighValenceVerticesAreJudgedAsSmallOnes)
{
  // Links longer than the linear scan's limit (32 edges) take the sorted path: the same answers.
  for (const int n : { 6, 40, 200 })
  {
    const tcr::SurfaceReport sphere = tcr::check_surface(bipyramid(n));
    EXPECT_TRUE(sphere.closed() && sphere.manifold() && sphere.oriented()) << n;
    EXPECT_EQ(sphere.genus, 0) << n;
    // Two of them pinched at an apex: the apex's link is two cycles.
    tcr::TriangleSurface pinched = bipyramid(n);
    append(pinched, bipyramid(n, Eigen::Vector3d(0, 0, 2)));
    const int glued = n + 2 + 1; // the second one's lower apex onto the first one's upper apex
    for (auto& tri : pinched.triangles)
    {
      for (int& v : tri)
      {
        v = v == glued ? 0 : v;
      }
    }
    const tcr::SurfaceReport r = tcr::check_surface(pinched);
    EXPECT_EQ(r.nonManifoldVertices, 1) << n;
    EXPECT_EQ(r.nonManifoldEdges, 0) << n;
    // An open fan: the apex's link is one path, the rim edges are boundary.
    tcr::TriangleSurface fan = bipyramid(n);
    fan.triangles.erase(fan.triangles.begin() + 1, fan.triangles.end());
    for (int i = 1; i < n; ++i)
    {
      fan.triangles.push_back({ 0, 2 + i, 2 + (i + 1) % n });
    }
    fan.triangles.pop_back(); // open the fan
    const tcr::SurfaceReport open = tcr::check_surface(fan);
    EXPECT_EQ(open.nonManifoldVertices, 0) << n;
    EXPECT_GT(open.boundaryEdges, 0) << n;
  }
}

TEST(SurfaceChecks, DegenerateTriangles)
{
  tcr::TriangleSurface s = tetrahedron();
  s.triangles.push_back({ 0, 0, 1 });
  EXPECT_EQ(tcr::check_surface(s).degenerateTriangles, 1);
}

TEST(SurfaceChecks, CurveVerticesOnTheSurface)
{
  tcr::SurfaceCheckOptions o;
  o.curveVertices = { { 0.25, 0.25, 0.0 }, { 0.0, 0.0, 0.5 }, { 0.3, 0.3, 0.3 } };
  o.curveTolerance = 1e-12;
  tcr::SurfaceReport r = tcr::check_surface(tetrahedron(), o);
  // The last point lies inside the tetrahedron, 0.1/sqrt(3) from the slanted face.
  EXPECT_EQ(r.curveVerticesOff, 1);
  EXPECT_NEAR(r.curveDistance, 0.1 / std::sqrt(3.0), 1e-12);
  EXPECT_NE(r.problem(0).find("curve vertices"), std::string::npos);
}
