// The random-walk indicator (Eq. 1-2) by its properties: exact on a path, values strictly inside
// (0, 1), no interior extrema, symmetric on a symmetric mesh, and biased by intensities.
#include "exploration_test_meshes.h"
#include "exploration/random_walk.h"
#include "exploration/tet_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

using tcr::random_walk;
using tcr::RandomWalkOptions;
using tcr::RandomWalkReport;

namespace
{
std::vector<std::array<int, 2>> path_edges(int n)
{
  std::vector<std::array<int, 2>> edges;
  for (int i = 0; i + 1 < n; ++i)
  {
    edges.push_back({ i, i + 1 });
  }
  return edges;
}
}

TEST(RandomWalk, PathIsLinear)
{
  const std::vector<int> seed = { 0, -1, -1, -1, 1 };
  std::vector<double> x;
  RandomWalkReport report;
  ASSERT_TRUE(random_walk(5, path_edges(5), seed, {}, RandomWalkOptions(), x, report))
    << report.message;
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_NEAR(x[i], i / 4.0, 1e-12);
  }
  EXPECT_LT(report.relativeResidual, 1e-12);
  EXPECT_EQ(report.unknowns, 3);
}

TEST(RandomWalk, IntensityEdgeHoldsTheWalkerBack)
{
  // A bright step between vertices 2 and 3: the walker rarely crosses it, so 1..2 go to 0 and
  // 3 to 1 as beta grows.
  const std::vector<int> seed = { 0, -1, -1, -1, 1 };
  const std::vector<double> intensity = { 0, 0, 0, 1, 1 };
  double previous2 = 0.5, previous3 = 0.75;
  for (double beta : { 1.0, 10.0, 100.0 })
  {
    RandomWalkOptions options;
    options.beta = beta;
    std::vector<double> x;
    RandomWalkReport report;
    ASSERT_TRUE(random_walk(5, path_edges(5), seed, intensity, options, x, report));
    EXPECT_LT(x[2], previous2) << "beta " << beta;
    EXPECT_GT(x[3], previous3) << "beta " << beta;
    previous2 = x[2];
    previous3 = x[3];
  }
  EXPECT_LT(previous2, 1e-3);
  EXPECT_GT(previous3, 1 - 1e-3);
}

TEST(RandomWalk, CubeGridProperties)
{
  const int n = 8;
  tcr::TetMesh mesh = tcr_test::grid_tet_mesh(n);
  // Seeds: a square patch of the top face labelled 1, the rest of the boundary 0; the patch is
  // symmetric under x <-> y.
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    const auto& p = mesh.points[v];
    if (p[2] == 1.0 && p[0] >= 0.25 && p[0] <= 0.75 && p[1] >= 0.25 && p[1] <= 0.75)
    {
      mesh.seed[v] = 1;
    }
  }
  std::vector<std::array<int, 2>> edges;
  tcr::tet_mesh_edges(mesh.tets, edges);
  std::vector<double> x;
  RandomWalkReport report;
  ASSERT_TRUE(random_walk(
    static_cast<int>(mesh.points.size()), edges, mesh.seed, {}, RandomWalkOptions(), x, report))
    << report.message;
  EXPECT_LT(report.relativeResidual, 1e-10);
  const int m = n + 1;
  for (int k = 1; k < n; ++k)
  {
    for (int j = 1; j < n; ++j)
    {
      for (int i = 1; i < n; ++i)
      {
        const int v = i + m * (j + m * k);
        EXPECT_GT(x[v], 0.0);
        EXPECT_LT(x[v], 1.0);
        EXPECT_NEAR(x[v], x[j + m * (i + m * k)], 1e-10) << "x <-> y symmetry at " << v;
      }
    }
  }
  // Rising towards the patch along the centre line.
  for (int k = 1; k + 1 < n; ++k)
  {
    EXPECT_LT(x[4 + m * (4 + m * k)], x[4 + m * (4 + m * (k + 1))]);
  }
  EXPECT_TRUE(tcr::interior_extrema(static_cast<int>(x.size()), edges, mesh.seed, x).empty());
}

TEST(RandomWalk, ExtremaCheckFindsAPlantedMaximum)
{
  // Path 0 - 1 - 2 with the unknown 1 above both seeds.
  const std::vector<double> values = { 0.0, 0.7, 0.5 };
  const auto extrema = tcr::interior_extrema(3, path_edges(3), { 0, -1, 1 }, values);
  ASSERT_EQ(extrema.size(), 1u);
  EXPECT_EQ(extrema[0], 1);
}

TEST(RandomWalk, RefusesUnknownsWithoutSeed)
{
  // 0 - 1 seeded, 2 - 3 an island of unknowns.
  std::vector<double> x;
  RandomWalkReport report;
  EXPECT_FALSE(random_walk(4, { { 0, 1 }, { 2, 3 } }, { 0, 1, -1, -1 }, {}, RandomWalkOptions(),
    x, report));
  EXPECT_NE(report.message.find("not connected to any seed"), std::string::npos);
}
