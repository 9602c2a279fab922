// The exploration of whole cells: the two-disc box gives exactly {two caps} and {one tube}; the
// Figure-5-like box gives the three-tube tiling set; an intensity volume bright along a tube
// raises the tube's score with beta; every score is checked against a brute-force labelling (a
// flood fill of the mesh that stops at the extracted contours); results do not depend on the
// thread count.
#include "exploration/cell_mesh.h"
#include "exploration/contour_topology.h"
#include "exploration/tile_candidates.h"

#include <gtest/gtest.h>

#include <vtkSMPTools.h>

#include <cmath>
#include <queue>
#include <set>

using tcr::CellCandidate;
using tcr::CellExploration;
using tcr::ExplorationOptions;

namespace
{
using Groups = std::vector<std::vector<int>>;

std::set<Groups> candidate_groups(const CellExploration& e)
{
  std::set<Groups> groups;
  for (const auto& c : e.candidates)
  {
    groups.insert(c.tile.groups);
  }
  return groups;
}

const CellCandidate* find_candidate(const CellExploration& e, const Groups& groups)
{
  for (const auto& c : e.candidates)
  {
    if (c.tile.groups == groups)
    {
      return &c;
    }
  }
  return nullptr;
}

// Brute force: flood fill from the seeds across mesh edges that no chosen contour crosses;
// compares the labels and the score with the contour-tree labelling.
void check_by_flood_fill(const CellExploration& e, const ExplorationOptions& options)
{
  const tcr::TetMesh& mesh = e.mesh;
  tcr::TetTopology topology;
  tcr::tet_topology(mesh.tets, topology);
  std::vector<double> weights;
  tcr::tet_vertex_weights(mesh.points, mesh.tets, weights);
  const int V = static_cast<int>(mesh.points.size());
  for (const auto& c : e.candidates)
  {
    std::vector<char> blocked(topology.edges.size(), 0);
    for (const auto& contour : c.contours)
    {
      tcr::LevelSet levelSet;
      tcr::extract_level_set(mesh, topology, e.contourTree.nodeOfVertex,
        e.contourTree.nodeValue, contour.level, levelSet);
      int component = -1;
      for (std::size_t k = 0; k < levelSet.components.size(); ++k)
      {
        if (levelSet.components[k].loops == contour.loops)
        {
          component = static_cast<int>(k);
        }
      }
      ASSERT_GE(component, 0);
      for (std::size_t k = 0; k < blocked.size(); ++k)
      {
        blocked[k] |= levelSet.componentOfEdge[k] == component;
      }
    }
    std::vector<std::vector<int>> adjacent(V);
    for (std::size_t k = 0; k < topology.edges.size(); ++k)
    {
      if (!blocked[k])
      {
        adjacent[topology.edges[k][0]].push_back(topology.edges[k][1]);
        adjacent[topology.edges[k][1]].push_back(topology.edges[k][0]);
      }
    }
    std::vector<int> label(V, -1);
    std::queue<int> queue;
    for (int v = 0; v < V; ++v)
    {
      if (mesh.seed[v] >= 0)
      {
        label[v] = mesh.seed[v];
        queue.push(v);
      }
    }
    while (!queue.empty())
    {
      const int v = queue.front();
      queue.pop();
      for (int w : adjacent[v])
      {
        if (label[w] < 0)
        {
          label[w] = label[v];
          queue.push(w);
        }
        else
        {
          ASSERT_EQ(label[w], label[v]) << "the contours do not separate the labels";
        }
      }
    }
    std::vector<int> arcs, nodeLabel;
    for (const auto& contour : c.contours)
    {
      arcs.push_back(contour.topology);
    }
    ASSERT_TRUE(tcr::tiling_node_labels(e.contourTree, arcs, nodeLabel));
    int unreached = 0;
    std::vector<int> treeLabel(V);
    for (int v = 0; v < V; ++v)
    {
      treeLabel[v] = nodeLabel[e.contourTree.nodeOfVertex[v]];
      if (label[v] < 0)
      {
        ++unreached;
        label[v] = treeLabel[v];
      }
      EXPECT_EQ(label[v], treeLabel[v]) << "vertex " << v;
    }
    EXPECT_EQ(unreached, 0);
    EXPECT_NEAR(tcr::tiling_score(e.probability, weights, label, options.probabilityFloor),
      c.tile.score, 1e-9 * std::abs(c.tile.score));
  }
}

// A 3 x 1 box of the given height: discs 0, 1, 2 on the bottom, 3, 4, 5 above them on the top;
// pair (2, 5) small and apart.
tcr::CellBoundary figure_five_box(double height)
{
  return tcr::box_cell_boundary({ 0, 0, 0 }, { 3, 1, height }, 24,
    { { 4, 0.55, 0.5, 0.3 }, { 4, 1.3, 0.5, 0.3 }, { 4, 2.55, 0.5, 0.16 }, { 5, 0.55, 0.5, 0.3 },
      { 5, 1.3, 0.5, 0.3 }, { 5, 2.55, 0.5, 0.16 } });
}

tcr::CellBoundary two_disc_box(double height, double radius, int n)
{
  return tcr::box_cell_boundary({ 0, 0, 0 }, { 1, 1, height }, n,
    { { 4, 0.5, 0.5, radius }, { 5, 0.5, 0.5, radius } });
}
}

TEST(TileCandidates, TwoParallelDiscsGiveTwoCapsAndOneTube)
{
  ExplorationOptions options;
  CellExploration e;
  tcr::explore_cell(two_disc_box(0.3, 0.35, 10), options, {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  EXPECT_EQ(e.contourTree.interiorExtrema, 0);
  EXPECT_EQ(candidate_groups(e), (std::set<Groups>{ { { 0 }, { 1 } }, { { 0, 1 } } }));
  for (const auto& c : e.candidates)
  {
    EXPECT_EQ(c.tile.genus, std::vector<int>(c.tile.groups.size(), 0));
    EXPECT_LT(c.tile.score, 0.0);
  }
  EXPECT_FALSE(e.capped);
  check_by_flood_fill(e, options);
  // A short box with wide discs prefers the tube; a tall one with small discs the caps.
  EXPECT_EQ(e.candidates.front().tile.groups, (Groups{ { 0, 1 } }));
  CellExploration tall;
  tcr::explore_cell(two_disc_box(3.0, 0.15, 10), options, {}, tall);
  ASSERT_TRUE(tall.ok) << tall.error;
  EXPECT_EQ(tall.candidates.front().tile.groups, (Groups{ { 0 }, { 1 } }));
}

TEST(TileCandidates, FigureFiveLikeCellHasTheThreeTubeTilingSet)
{
  const tcr::CellBoundary b = figure_five_box(0.35);
  ExplorationOptions options;
  CellExploration e;
  tcr::explore_cell(b, options, {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  EXPECT_EQ(e.contourTree.interiorExtrema, 0);
  std::string listed;
  for (const auto& c : e.candidates)
  {
    for (const auto& g : c.tile.groups)
    {
      listed += "{";
      for (int l : g)
      {
        listed += std::to_string(l) + " ";
      }
      listed += "}";
    }
    listed += " " + std::to_string(c.tile.score) + "\n";
  }
  EXPECT_NE(find_candidate(e, { { 0, 3 }, { 1, 4 }, { 2, 5 } }), nullptr) << listed;
  check_by_flood_fill(e, options);
}

TEST(TileCandidates, BrightTubeRaisesTheJoinedScoreWithBeta)
{
  const tcr::CellBoundary b = two_disc_box(2.0, 0.2, 10);
  // Bright (1) inside the cylinder joining the two discs, dark (0) elsewhere, smooth edge.
  const tcr::IntensitySampler bright = [](const std::array<double, 3>& p)
  {
    const double r = std::hypot(p[0] - 0.5, p[1] - 0.5);
    return 1.0 / (1.0 + std::exp((r - 0.25) / 0.03));
  };
  double previous = -1e300;
  bool tubeWins = false;
  for (double beta : { 0.0, 10.0, 100.0, 1000.0 })
  {
    ExplorationOptions options;
    options.randomWalk.beta = beta;
    CellExploration e;
    tcr::explore_cell(b, options, bright, e);
    ASSERT_TRUE(e.ok) << e.error;
    const CellCandidate* tube = find_candidate(e, { { 0, 1 } });
    const CellCandidate* caps = find_candidate(e, { { 0 }, { 1 } });
    std::string topologies;
    for (const auto& t : e.contourTree.topologies)
    {
      topologies += "arc " + std::to_string(t.arc) + " loops " + std::to_string(t.loops.size()) +
        " genus " + std::to_string(t.genus) + " [" + std::to_string(t.low) + ", " +
        std::to_string(t.high) + "] chi " + std::to_string(t.euler) + " b " +
        std::to_string(t.boundaryCurves) + "\n";
    }
    for (const auto& w : e.warnings)
    {
      topologies += w + "\n";
    }
    ASSERT_TRUE(tube && caps) << "beta " << beta << "\n" << topologies;
    const double lead = tube->tile.score - caps->tile.score;
    EXPECT_GT(lead, previous) << "beta " << beta;
    previous = lead;
    tubeWins = lead > 0;
  }
  EXPECT_TRUE(tubeWins);
}

TEST(TileCandidates, SameResultsWhateverTheThreadCount)
{
  std::vector<tcr::CellBoundary> cells = { two_disc_box(1.0, 0.3, 8), two_disc_box(2.0, 0.2, 8),
    two_disc_box(1.5, 0.25, 9) };
  ExplorationOptions options;
  std::vector<CellExploration> one, many;
  vtkSMPTools::Initialize(1);
  tcr::explore_cells(cells, options, {}, one);
  vtkSMPTools::Initialize(2);
  tcr::explore_cells(cells, options, {}, many);
  ASSERT_EQ(one.size(), many.size());
  for (std::size_t i = 0; i < one.size(); ++i)
  {
    ASSERT_TRUE(one[i].ok && many[i].ok) << one[i].error << many[i].error;
    EXPECT_EQ(one[i].probability, many[i].probability);
    ASSERT_EQ(one[i].candidates.size(), many[i].candidates.size());
    for (std::size_t k = 0; k < one[i].candidates.size(); ++k)
    {
      EXPECT_EQ(one[i].candidates[k].tile.groups, many[i].candidates[k].tile.groups);
      EXPECT_EQ(one[i].candidates[k].tile.score, many[i].candidates[k].tile.score);
    }
  }
}

TEST(TileCandidates, GenusRuleIsAParameter)
{
  ExplorationOptions options;
  options.maxGenus = -1;
  CellExploration e;
  tcr::explore_cell(two_disc_box(1.0, 0.3, 8), options, {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  EXPECT_GE(e.candidates.size(), 2u);
}

// Rounding can make an interior value exactly 1 (or 0) where every neighbour is a seed of one
// label. Such a vertex used to tie with its region and push the region into the middle of a
// contour-tree arc, where the Euler-change measure read outside its arrays (a SIGSEGV in the
// soak run, sphere cut by 10 oblique planes). The values must now be held strictly inside.
TEST(TileCandidates, InteriorValuesOfExactlyZeroOrOneKeepTheRegionsExtremal)
{
  ExplorationOptions options;
  CellExploration e;
  tcr::explore_cell(two_disc_box(0.3, 0.35, 10), options, {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  std::vector<double> f = e.probability;
  int ones = 0, zeros = 0;
  for (std::size_t v = 0; v < f.size(); ++v)
  {
    if (e.mesh.seed[v] < 0 && f[v] > 0.5 && ones < 5)
    {
      f[v] = 1.0;
      ++ones;
    }
    else if (e.mesh.seed[v] < 0 && f[v] < 0.5 && zeros < 5)
    {
      f[v] = 0.0;
      ++zeros;
    }
  }
  ASSERT_EQ(ones, 5);
  ASSERT_EQ(zeros, 5);
  tcr::CellContourTree tree;
  std::string message;
  ASSERT_TRUE(tcr::cell_contour_tree(e.mesh, f, tree, message)) << message;
  // Every region node is still an extremum: no arc passes through one.
  for (const auto& arc : tree.tree.arcs)
  {
    for (int n : arc.vertices)
    {
      EXPECT_GE(n, tree.regionCount) << "region node " << n << " inside an arc";
    }
  }
  bool anyInterior = false;
  for (std::size_t v = 0; v < f.size(); ++v)
  {
    if (e.mesh.seed[v] < 0)
    {
      f[v] = std::nan("");
      anyInterior = true;
      break;
    }
  }
  ASSERT_TRUE(anyInterior);
  EXPECT_FALSE(tcr::cell_contour_tree(e.mesh, f, tree, message));
  EXPECT_NE(message.find("not finite"), std::string::npos) << message;
}

// The genus of every stretch is measured by walking one contour per arc and carrying its Euler
// characteristic across the cuts; here a noisy indicator makes arcs with many cuts, and every
// stretch must agree with a full marching-tetrahedra extraction at its own level.
TEST(TileCandidates, EveryStretchsGenusIsThatOfItsOwnContour)
{
  const tcr::CellBoundary b = figure_five_box(0.6);
  ExplorationOptions options;
  CellExploration e;
  tcr::explore_cell(b, options, {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  std::vector<double> f = e.probability;
  std::uint64_t state = 12345;
  for (std::size_t v = 0; v < f.size(); ++v)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double noise = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
    if (e.mesh.seed[v] < 0)
    {
      f[v] = std::min(0.99, std::max(0.01, f[v] + 0.08 * noise));
    }
  }
  tcr::CellContourTree tree;
  std::string message;
  ASSERT_TRUE(tcr::cell_contour_tree(e.mesh, f, tree, message)) << message;
  tcr::TetTopology topology;
  tcr::tet_topology(e.mesh.tets, topology);
  int carried = 0, measured = 0;
  for (std::size_t i = 0; i < tree.topologies.size(); ++i)
  {
    const tcr::ContourTopology& t = tree.topologies[i];
    carried += i > 0 && tree.topologies[i - 1].arc == t.arc ? 1 : 0;
    tcr::LevelSet levelSet;
    tcr::extract_level_set(
      e.mesh, topology, tree.nodeOfVertex, tree.nodeValue, t.level, levelSet);
    const tcr::LevelSetComponent* match = nullptr;
    for (const auto& c : levelSet.components)
    {
      if (!match && c.loops == t.loops)
      {
        match = &c;
      }
    }
    if (!match || t.loops.empty())
    {
      EXPECT_EQ(t.genus, -1) << "stretch " << i;
      continue;
    }
    ++measured;
    EXPECT_EQ(t.euler, match->euler()) << "stretch " << i;
    EXPECT_EQ(t.boundaryCurves, match->boundaryCurves) << "stretch " << i;
    EXPECT_EQ(t.genus, t.boundaryCurves == static_cast<int>(t.loops.size()) ? match->genus() : -1)
      << "stretch " << i;
  }
  EXPECT_GE(carried, 20) << tree.topologies.size() << " stretches";
  EXPECT_GE(measured, 20);
}
