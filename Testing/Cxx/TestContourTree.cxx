// Join, split and contour trees on hand-made graphs with known critical points, tie-breaking by
// index, and a property check on random fields: the number of contours at any level equals the
// number of tree arcs spanning it (level sets extracted by marching tetrahedra).
#include "exploration/contour_topology.h"
#include "exploration/contour_tree.h"
#include "exploration_test_meshes.h"
#include "exploration/random_walk.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

using tcr::contour_tree;
using tcr::ContourTree;

namespace
{
std::vector<std::array<int, 2>> two_tet_edges()
{
  std::vector<std::array<int, 2>> edges;
  tcr::tet_mesh_edges({ { 0, 1, 2, 3 }, { 1, 2, 3, 4 } }, edges);
  return edges;
}
}

TEST(ContourTree, TwoTetsMonotone)
{
  ContourTree tree;
  std::string message;
  ASSERT_TRUE(contour_tree(5, two_tet_edges(), { 0.0, 0.2, 0.5, 0.7, 1.0 }, tree, message))
    << message;
  EXPECT_EQ(tree.nodes, (std::vector<int>{ 0, 4 }));
  ASSERT_EQ(tree.arcs.size(), 1u);
  EXPECT_EQ(tree.arcs[0].lower, 0);
  EXPECT_EQ(tree.arcs[0].upper, 4);
  EXPECT_EQ(tree.arcs[0].vertices, (std::vector<int>{ 1, 2, 3 }));
}

TEST(ContourTree, TwoTetsTwoMaximaAndAJoin)
{
  // 0 and 4 are not adjacent: both are maxima; their superlevel sets join at 3.
  ContourTree tree;
  std::string message;
  ASSERT_TRUE(contour_tree(5, two_tet_edges(), { 3.0, 0.0, 1.0, 2.0, 4.0 }, tree, message));
  EXPECT_EQ(tree.nodes, (std::vector<int>{ 1, 3, 0, 4 }));
  ASSERT_EQ(tree.arcs.size(), 3u);
  EXPECT_EQ(tree.arcs[0].lower, 1);
  EXPECT_EQ(tree.arcs[0].upper, 3);
  EXPECT_EQ(tree.arcs[0].vertices, (std::vector<int>{ 2 }));
  EXPECT_EQ(tree.arcs[1].upper, 0);
  EXPECT_EQ(tree.arcs[2].upper, 4);
  EXPECT_EQ(tree.joinDown[0], 3);
  EXPECT_EQ(tree.joinDown[4], 3);
  EXPECT_EQ(tree.splitUp[1], 2);
}

TEST(ContourTree, TiesAreBrokenByIndex)
{
  // A star with equal values: the centre (index 0) is lowest, the leaves are three maxima.
  ContourTree tree;
  std::string message;
  ASSERT_TRUE(contour_tree(4, { { 0, 1 }, { 0, 2 }, { 0, 3 } }, { 1.0, 1.0, 1.0, 1.0 }, tree,
    message));
  EXPECT_EQ(tree.nodes, (std::vector<int>{ 0, 1, 2, 3 }));
  EXPECT_EQ(tree.arcs.size(), 3u);
  // A path with equal values is monotone in index.
  ASSERT_TRUE(contour_tree(4, { { 2, 3 }, { 0, 1 }, { 1, 2 } }, { 5.0, 5.0, 5.0, 5.0 }, tree,
    message));
  EXPECT_EQ(tree.nodes, (std::vector<int>{ 0, 3 }));
  EXPECT_EQ(tree.arcs[0].vertices, (std::vector<int>{ 1, 2 }));
  // Swapping which end has the lower index swaps the tree.
  ASSERT_TRUE(contour_tree(3, { { 0, 1 }, { 1, 2 } }, { 5.0, 5.0, 5.0 }, tree, message));
  EXPECT_EQ(tree.arcs[0].lower, 0);
}

TEST(ContourTree, RefusesADisconnectedGraph)
{
  ContourTree tree;
  std::string message;
  EXPECT_FALSE(contour_tree(4, { { 0, 1 }, { 2, 3 } }, { 0, 1, 2, 3 }, tree, message));
  EXPECT_NE(message.find("2 connected components"), std::string::npos);
}

TEST(ContourTree, RandomFieldsMatchLevelSetComponents)
{
  const int n = 4;
  tcr::TetMesh mesh = tcr_test::grid_tet_mesh(n);
  std::fill(mesh.seed.begin(), mesh.seed.end(), -1);
  const int V = static_cast<int>(mesh.points.size());
  tcr::TetTopology topology;
  tcr::tet_topology(mesh.tets, topology);
  std::vector<int> identity(V);
  std::iota(identity.begin(), identity.end(), 0);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> level(0, 9); // coarse values: many ties
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<double> values(V);
    for (auto& x : values)
    {
      x = level(random);
    }
    ContourTree tree;
    std::string message;
    ASSERT_TRUE(contour_tree(V, topology.edges, values, tree, message)) << message;
    ASSERT_EQ(tree.arcs.size() + 1, tree.nodes.size()) << "a tree";
    for (int v = 0; v < V; ++v)
    {
      ASSERT_TRUE((tree.arcOfVertex[v] >= 0) != (tree.nodeOfVertex[v] >= 0));
    }
    // Leaves are exactly the local extrema in (value, index) order (the cube is a ball).
    std::vector<int> degree(V, 0);
    for (const auto& a : tree.arcs)
    {
      ++degree[a.lower];
      ++degree[a.upper];
    }
    const auto extrema = tcr::interior_extrema(V, topology.edges, std::vector<int>(V, -1), values);
    int leaves = 0;
    for (int v : tree.nodes)
    {
      leaves += degree[v] == 1 ? 1 : 0;
    }
    EXPECT_EQ(leaves, static_cast<int>(extrema.size()));
    // Contours at every level between two vertex keys = arcs spanning it.
    for (int v = 0; v < V; v += 3)
    {
      tcr::SymbolicLevel at;
      at.value = values[v];
      at.tieBreak = v + 0.5;
      tcr::LevelSet levelSet;
      tcr::extract_level_set(mesh, topology, identity, values, at, levelSet);
      int spanning = 0;
      for (const auto& a : tree.arcs)
      {
        const bool lowBelow = a.lower == v || tcr::sos_below(values, a.lower, v);
        const bool highAbove = tcr::sos_below(values, v, a.upper);
        spanning += (lowBelow && highAbove) ? 1 : 0;
      }
      EXPECT_EQ(static_cast<int>(levelSet.components.size()), spanning)
        << "trial " << trial << " level just above vertex " << v;
    }
  }
}
