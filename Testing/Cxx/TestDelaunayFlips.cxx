// Edge flips towards Delaunay (delaunay_flips.h) on meshes whose answer is known by hand: a
// quad whose diagonal faces two wide angles gets the other diagonal, with the orientation
// kept; a cap lying along a border (the chord that skips a border vertex) is flipped away; a
// held edge, a frozen triangle and a bent quad keep their diagonal; a jittered planar grid of
// stretched cells, all cut along one diagonal, becomes Delaunay on every edge, a disc with the
// same border.
#include "surfacing/delaunay_flips.h"
#include "core/edge_key.h"
#include "surfacing/surface_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace
{
using Triangles = std::vector<std::array<int, 3>>;

std::set<std::array<int, 3>> as_set(const Triangles& triangles)
{
  std::set<std::array<int, 3>> s;
  for (std::array<int, 3> t : triangles)
  {
    // Rotate so that the smallest index comes first: the same triangle, the same orientation.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

Eigen::Vector3d normal(const std::vector<Eigen::Vector3d>& p, const std::array<int, 3>& t)
{
  return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
}

double angle_at(const Eigen::Vector3d& apex, const Eigen::Vector3d& p, const Eigen::Vector3d& q)
{
  const Eigen::Vector3d u = p - apex, v = q - apex;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// a = 0, b = 1 on the x axis, c = 2 and d = 3 close to it on either side: the diagonal a-b
// faces two angles of about 157 degrees.
std::vector<Eigen::Vector3d> flat_quad(double cz = 0.0)
{
  return { { -1.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 }, { 0.0, 0.2, cz }, { 0.0, -0.2, 0.0 } };
}
const Triangles kQuad = { { { 0, 1, 2 } }, { { 1, 0, 3 } } };
} // namespace

TEST(DelaunayFlips, AQuadGetsTheDiagonalThatFacesNarrowAngles)
{
  const std::vector<Eigen::Vector3d> points = flat_quad();
  Triangles triangles = kQuad;
  tcr::DelaunayFlipReport report;
  tcr::flip_to_delaunay(points, triangles, {}, {}, tcr::DelaunayFlipOptions(), report);
  EXPECT_EQ(report.flips, 1);
  EXPECT_EQ(report.capsFlipped, 1); // 157 degrees is a cap at the default 150
  EXPECT_EQ(as_set(triangles), as_set({ { { 0, 3, 2 } }, { { 3, 1, 2 } } }));
  for (const auto& t : triangles)
  {
    EXPECT_GT(normal(points, t).z(), 0.0) << "the orientation is kept";
  }
  // Flipping again would undo it: the new diagonal faces narrow angles, nothing moves.
  tcr::flip_to_delaunay(points, triangles, {}, {}, tcr::DelaunayFlipOptions(), report);
  EXPECT_EQ(report.flips, 0);
}

TEST(DelaunayFlips, ACapAlongABorderIsFlippedAway)
{
  // The border runs 0 -> 1 -> 2 with 1 just off the chord 0-2; the chord's triangle (0, 1, 2)
  // lies flat along the border (178.9 degrees at 1), as CGAL's valence flips left it beside
  // the curves. The flip fans the border from the apex 3 instead.
  const std::vector<Eigen::Vector3d> points = {
    { -1.0, 0.0, 0.0 }, { 0.1, -0.01, 0.0 }, { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.2 } };
  Triangles triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
  tcr::DelaunayFlipReport report;
  tcr::flip_to_delaunay(points, triangles, {}, {}, tcr::DelaunayFlipOptions(), report);
  EXPECT_EQ(report.capsFlipped, 1);
  EXPECT_EQ(as_set(triangles), as_set({ { { 0, 1, 3 } }, { { 1, 2, 3 } } }));
  double smallest = M_PI;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      smallest = std::min(smallest, angle_at(points[t[k]], points[t[(k + 1) % 3]], points[t[(k + 2) % 3]]));
    }
  }
  EXPECT_GT(smallest * 180.0 / M_PI, 5.0) << "no sliver left";
}

TEST(DelaunayFlips, HeldEdgesFrozenTrianglesAndBentQuadsKeepTheirDiagonal)
{
  tcr::DelaunayFlipReport report;
  {
    Triangles triangles = kQuad;
    tcr::flip_to_delaunay(flat_quad(), triangles, {}, { tcr::edge_key(1, 0) }, tcr::DelaunayFlipOptions(), report);
    EXPECT_EQ(report.flips, 0) << "held";
    EXPECT_EQ(triangles, kQuad);
  }
  {
    for (const std::vector<char> frozen : { std::vector<char>{ 1, 0 }, std::vector<char>{ 0, 1 } })
    {
      Triangles triangles = kQuad;
      tcr::flip_to_delaunay(flat_quad(), triangles, frozen, {}, tcr::DelaunayFlipOptions(), report);
      EXPECT_EQ(report.flips, 0) << "frozen";
      EXPECT_EQ(triangles, kQuad);
    }
  }
  {
    // c lifted: the two triangles meet at about 56 degrees and neither is a cap (140 and 127
    // degrees), so the flip would change the shape.
    std::vector<Eigen::Vector3d> points = flat_quad(0.3);
    points[3] = { 0.0, -0.5, 0.0 };
    Triangles triangles = kQuad;
    tcr::flip_to_delaunay(points, triangles, {}, {}, tcr::DelaunayFlipOptions(), report);
    EXPECT_EQ(report.flips, 0) << "bent";
    EXPECT_EQ(triangles, kQuad);
    // Flat (and c as far off the diagonal as d), the same quad is flipped.
    points[2] = { 0.0, 0.5, 0.0 };
    tcr::flip_to_delaunay(points, triangles, {}, {}, tcr::DelaunayFlipOptions(), report);
    EXPECT_EQ(report.flips, 1);
    EXPECT_EQ(report.capsFlipped, 0);
  }
}

TEST(DelaunayFlips, AJitteredGridBecomesDelaunayOnEveryEdge)
{
  const int n = 9;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      // Stretched in x: the jitter then makes one diagonal of most cells the wrong one, and
      // the Delaunay edges reach across cells.
      const bool border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      points.emplace_back(3.0 * i + (border ? 0.0 : jitter(random)), j + (border ? 0.0 : jitter(random)), 0.0);
    }
  }
  Triangles triangles;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      triangles.push_back({ { a, b, c } }); // the long diagonal a-c everywhere
      triangles.push_back({ { a, c, d } });
    }
  }
  tcr::DelaunayFlipReport report;
  tcr::flip_to_delaunay(points, triangles, {}, {}, tcr::DelaunayFlipOptions(), report);
  EXPECT_GT(report.flips, 0);
  EXPECT_LT(report.passes, tcr::DelaunayFlipOptions().maxPasses) << "it converged";
  // Every interior edge faces angles summing to at most 180 degrees.
  std::map<std::uint64_t, std::vector<double>> facing;
  for (const auto& t : triangles)
  {
    EXPECT_GT(normal(points, t).z(), 0.0);
    for (int k = 0; k < 3; ++k)
    {
      facing[tcr::edge_key(t[k], t[(k + 1) % 3])].push_back(
        angle_at(points[t[(k + 2) % 3]], points[t[k]], points[t[(k + 1) % 3]]));
    }
  }
  int interior = 0;
  for (const auto& [key, angles] : facing)
  {
    ASSERT_LE(angles.size(), 2u);
    if (angles.size() == 2)
    {
      ++interior;
      EXPECT_LE(angles[0] + angles[1], M_PI * (1.0 + 1e-6));
    }
  }
  EXPECT_EQ(interior, 3 * (n - 1) * (n - 1) - 2 * (n - 1));
  tcr::TriangleSurface disc{ points, triangles };
  const tcr::SurfaceReport check = tcr::check_surface(disc, tcr::SurfaceCheckOptions());
  EXPECT_TRUE(check.manifold());
  EXPECT_TRUE(check.oriented());
  EXPECT_EQ(check.boundaryEdges, 4 * (n - 1));
  EXPECT_EQ(check.degenerateTriangles, 0);
}
