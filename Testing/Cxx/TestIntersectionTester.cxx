// The repeated self-intersection test (intersection_tester.h): after random moves of a few
// vertices of two close sheets, the pairs found by re-testing only the moved triangles equal a
// full test of the moved surface; a test within a range finds exactly the full test's pairs
// inside it; a mesh with a non-finite point or a bad index is refused.
#include "surfacing/intersection_tester.h"
#include "surfacing/surface_checks.h"
#include "surface_test_meshes.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <cstdint>

namespace
{
// The sheets are 0.1 apart, so that moves of +-0.3 make and remove crossings.
const double Gap = 0.1;

struct Random
{
  std::uint64_t state = 2026;
  double uniform()
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

tcr::TrianglePairs full_test(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles)
{
  tcr::TrianglePairs pairs;
  EXPECT_TRUE(tcr::self_intersecting_pairs(tcr::TriangleSurface{ points, triangles }, pairs));
  return pairs;
}
} // namespace

TEST(IntersectionTester, ReTestingTheMovedTrianglesEqualsAFullTest)
{
  const tcr::TriangleSurface s = tcr_test::two_sheets(Gap);
  tcr::IntersectionTester tester;
  ASSERT_TRUE(tester.build(s.points, s.triangles));
  std::vector<std::vector<int>> trianglesOf(s.points.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    for (const int v : s.triangles[t])
    {
      trianglesOf[v].push_back(static_cast<int>(t));
    }
  }
  std::vector<Eigen::Vector3d> points = s.points;
  tcr::TrianglePairs pairs;
  tester.all_pairs(pairs);
  EXPECT_TRUE(pairs.empty());
  Random random;
  int crossings = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    std::vector<int> moved;
    for (int k = 0; k < 3; ++k)
    {
      const int v = static_cast<int>(random.uniform() * static_cast<double>(points.size()));
      points[v].z() += 0.6 * (random.uniform() - 0.5);
      moved.insert(moved.end(), trianglesOf[v].begin(), trianglesOf[v].end());
    }
    ASSERT_TRUE(tester.set_points(points));
    tcr::TrianglePairs next;
    tester.pairs_after_move(moved, pairs, next);
    const tcr::TrianglePairs expected = full_test(points, s.triangles);
    EXPECT_EQ(next, expected) << "trial " << trial;
    crossings += expected.empty() ? 0 : 1;
    pairs = next;
  }
  EXPECT_GE(crossings, 10) << "the moves must make crossings for the test to mean anything";
}

TEST(IntersectionTester, ARangeFindsTheFullTestsPairsInsideIt)
{
  tcr::TriangleSurface s = tcr_test::two_sheets(Gap);
  s.points[81 + 4 * 9 + 4].z() = -0.3; // the upper sheet's centre through the lower one
  tcr::IntersectionTester tester;
  ASSERT_TRUE(tester.build(s.points, s.triangles));
  tcr::TrianglePairs all;
  tester.all_pairs(all);
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all, full_test(s.points, s.triangles));
  std::vector<int> range;
  for (int t = 0; t < static_cast<int>(s.triangles.size()); t += 2)
  {
    range.push_back(t);
  }
  tcr::TrianglePairs within;
  tester.pairs_within(range, within);
  tcr::TrianglePairs expected;
  for (const auto& pair : all)
  {
    if (pair.first % 2 == 0 && pair.second % 2 == 0)
    {
      expected.push_back(pair);
    }
  }
  EXPECT_EQ(within, expected);
  EXPECT_LT(within.size(), all.size());
}

TEST(IntersectionTester, ALargeSurfaceTestedInSlabsGivesEveryPairOnce)
{
  // 25 k triangles: the full test shares them out into slabs (one or two a thread); the
  // pairs after a move are tested on the few triangles near the move, in one slab. The
  // upper sheet's diagonal goes through the lower one, so crossings lie on every slab's seam.
  const int n = 80;
  const tcr::TriangleSurface flat = tcr_test::two_sheets(Gap, n);
  ASSERT_GT(flat.triangles.size(), 20000u);
  std::vector<Eigen::Vector3d> points = flat.points;
  std::vector<char> pushed(points.size(), 0);
  Random random;
  for (int i = 0; i < n; ++i)
  {
    pushed[n * n + i * n + i] = 1;
    pushed[n * n + static_cast<int>(random.uniform() * n * n)] = 1;
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    points[v].z() -= pushed[v] ? 0.3 : 0.0;
  }
  std::vector<int> moved;
  for (std::size_t t = 0; t < flat.triangles.size(); ++t)
  {
    const auto& tri = flat.triangles[t];
    if (pushed[tri[0]] || pushed[tri[1]] || pushed[tri[2]])
    {
      moved.push_back(static_cast<int>(t));
    }
  }
  tcr::IntersectionTester tester;
  ASSERT_TRUE(tester.build(flat.points, flat.triangles));
  ASSERT_TRUE(tester.set_points(points));
  tcr::TrianglePairs local;
  tester.pairs_after_move(moved, {}, local);
  vtkSMPTools::Initialize(2);
  const tcr::TrianglePairs two = full_test(points, flat.triangles);
  vtkSMPTools::Initialize(1);
  const tcr::TrianglePairs one = full_test(points, flat.triangles);
  vtkSMPTools::Initialize(0);
  EXPECT_GT(local.size(), static_cast<std::size_t>(2 * n));
  EXPECT_EQ(two, local);
  EXPECT_EQ(one, local);
  EXPECT_TRUE(std::adjacent_find(two.begin(), two.end()) == two.end()); // each pair once
}

TEST(IntersectionTester, RefusesNonFinitePointsAndBadIndices)
{
  tcr::TriangleSurface s = tcr_test::two_sheets(Gap);
  tcr::IntersectionTester tester;
  ASSERT_TRUE(tester.build(s.points, s.triangles));
  std::vector<Eigen::Vector3d> points = s.points;
  points[3].x() = std::nan("");
  EXPECT_FALSE(tester.set_points(points));
  EXPECT_FALSE(tester.set_points({ Eigen::Vector3d::Zero() }));
  EXPECT_FALSE(tester.build(points, s.triangles));
  s.triangles[5][1] = static_cast<int>(s.points.size());
  EXPECT_FALSE(tester.build(s.points, s.triangles));
}
