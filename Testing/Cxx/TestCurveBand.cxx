// The band along the curves (curve_band.h) on a flat grid of unit squares, whose edge-path
// lengths are known by hand: from the first column, a vertex of column i is i away (a diagonal
// costs sqrt(2) for one column); from one corner, the diagonal neighbour is sqrt(2) away.
#include "surfacing/curve_band.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
constexpr int kN = 6; // vertices per side

std::vector<char> first_column(int n)
{
  std::vector<char> fixed(n * n, 0);
  for (int j = 0; j < n; ++j)
  {
    fixed[j * n] = 1;
  }
  return fixed;
}
} // namespace

TEST(CurveBand, DistancesFromTheFirstColumnAreTheColumnNumbers)
{
  const tcr::TriangleSurface grid = tcr_test::flat_grid(kN);
  const std::vector<double> d = tcr::distance_to_fixed(grid, first_column(kN), 3.5);
  for (int j = 0; j < kN; ++j)
  {
    for (int i = 0; i < kN; ++i)
    {
      const double expected = i <= 3 ? i : std::numeric_limits<double>::infinity();
      EXPECT_EQ(d[j * kN + i], expected) << "vertex (" << i << ", " << j << ")";
    }
  }
}

TEST(CurveBand, ADiagonalEdgeIsTheShortestPathWhereItIsOne)
{
  const tcr::TriangleSurface grid = tcr_test::flat_grid(kN);
  std::vector<char> fixed(kN * kN, 0);
  fixed[0] = 1; // the corner (0, 0)
  const std::vector<double> d = tcr::distance_to_fixed(grid, fixed, 10.0);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[1], 1.0);                     // (1, 0)
  EXPECT_DOUBLE_EQ(d[kN], 1.0);                    // (0, 1)
  EXPECT_DOUBLE_EQ(d[kN + 1], std::sqrt(2.0));     // (1, 1), along the diagonal
  EXPECT_DOUBLE_EQ(d[kN + 2], std::sqrt(2.0) + 1); // (2, 1)
  EXPECT_DOUBLE_EQ(d[2 * kN + 2], 2 * std::sqrt(2.0));
}

TEST(CurveBand, TheOrderOfTheTrianglesDoesNotMatter)
{
  tcr::TriangleSurface grid = tcr_test::flat_grid(kN);
  std::vector<char> fixed(kN * kN, 0);
  fixed[2 * kN + 3] = 1;
  fixed[5 * kN + 1] = 1;
  const std::vector<double> d = tcr::distance_to_fixed(grid, fixed, 4.0);
  std::reverse(grid.triangles.begin(), grid.triangles.end());
  for (auto& t : grid.triangles)
  {
    std::rotate(t.begin(), t.begin() + 1, t.end());
  }
  EXPECT_EQ(tcr::distance_to_fixed(grid, fixed, 4.0), d);
}

TEST(CurveBand, TheBandIsTheTrianglesWithinReachOfTheCurve)
{
  const tcr::TriangleSurface grid = tcr_test::flat_grid(kN);
  std::vector<char> excluded(grid.triangles.size(), 0);
  // Columns 0-2 lie within 2.5: the two columns of squares between them, two triangles each.
  EXPECT_EQ(tcr::mark_curve_band(grid, first_column(kN), 2.5, excluded), 4 * (kN - 1));
  for (std::size_t f = 0; f < grid.triangles.size(); ++f)
  {
    int maxColumn = 0;
    for (const int v : grid.triangles[f])
    {
      maxColumn = std::max(maxColumn, v % kN);
    }
    EXPECT_EQ(excluded[f], maxColumn <= 2 ? 1 : 0) << "triangle " << f;
  }
  // Marking again adds nothing; triangles left out before stay left out.
  EXPECT_EQ(tcr::mark_curve_band(grid, first_column(kN), 2.5, excluded), 0);
  std::vector<char> none(grid.triangles.size(), 0);
  none.back() = 1;
  EXPECT_EQ(tcr::mark_curve_band(grid, first_column(kN), 0.0, none), 0);
  EXPECT_EQ(none.back(), 1);
}

TEST(CurveBand, APartWithoutCurvesIsOutOfReach)
{
  // Two sheets, only the lower one fixed on its first column: the upper one is never reached.
  tcr::TriangleSurface sheets = tcr_test::two_sheets(1.0, kN);
  std::vector<char> fixed = first_column(kN);
  fixed.resize(sheets.points.size(), 0);
  const std::vector<double> d = tcr::distance_to_fixed(sheets, fixed, 100.0);
  for (std::size_t v = kN * kN; v < d.size(); ++v)
  {
    EXPECT_TRUE(std::isinf(d[v]));
  }
  EXPECT_DOUBLE_EQ(d[kN - 1], kN - 1.0);
}
