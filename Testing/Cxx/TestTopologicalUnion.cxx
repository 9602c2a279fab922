// The topological union (Eq. 7-10) and the tracing of a known volume's boundary, on tiny
// hand-made arrangements whose answers are known, and against the direct evaluation of the
// glued surface on random arrangements of crossing planes folded in random orders.
#include "core/selection_problem.h"
#include "selection_test_problems.h"
#include "selection/topological_union.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

using tcr::BoundaryLoops;
using tcr::SelectionProblem;
using tcr::SurfaceTopology;
using tcr::UnionStep;
using tcr_test::tile;

namespace
{

// Two crossing planes P (z = 0) and Q (x = 0) and a torus lying in P around the z axis: on P
// two concentric circles, on Q two small circles; all four cross the line P n Q (the y axis) at
// y1 < y2 < y3 < y4 (vertices 0..3). Arcs: o+ o- (outer circle, x > 0 / x < 0), i+ i- (inner),
// L+ L- (Q circle at y < 0, z > 0 / z < 0), R+ R- (Q circle at y > 0). Each quadrant cell has
// one loop of four arcs, turning from P to Q at every vertex; its tile is a quarter torus, a
// disc. Cells: 0 = (+x,+z), 1 = (-x,+z), 2 = (-x,-z), 3 = (+x,-z).
enum
{
  Op, Om, Ip, Im, Lp, Lm, Rp, Rm
};
SelectionProblem torus_across_two_planes()
{
  SelectionProblem p;
  p.vertexCount = 4;
  p.arcs = { { 0, 3 }, { 0, 3 }, { 1, 2 }, { 1, 2 }, { 0, 1 }, { 0, 1 }, { 2, 3 }, { 2, 3 } };
  p.cells.resize(4);
  p.cells[0].loops = { { { Op, Rp, Ip, Lp }, {} } };
  p.cells[1].loops = { { { Om, Rp, Im, Lp }, {} } };
  p.cells[2].loops = { { { Om, Rm, Im, Lm }, {} } };
  p.cells[3].loops = { { { Op, Rm, Ip, Lm }, {} } };
  for (auto& c : p.cells)
  {
    c.candidates = { tile({ { 0 } }, -1.0) };
  }
  return p;
}

std::set<int> arc_set(const std::vector<int>& arcs)
{
  return std::set<int>(arcs.begin(), arcs.end());
}

struct Folder
{
  const SelectionProblem& problem;
  tcr::ArcIncidence incidence;
  std::vector<char> inVolume;
  BoundaryLoops boundary;
  SurfaceTopology topology;
  UnionStep step;

  explicit Folder(const SelectionProblem& p)
    : problem(p)
  {
    std::string message;
    EXPECT_TRUE(tcr::validate_selection_problem(p, incidence, message)) << message;
    inVolume.assign(p.cells.size(), 0);
    EXPECT_TRUE(tcr::trace_boundary_loops(p, incidence, inVolume, boundary));
  }

  // Adds `cell` with candidate `t` (-1: the empty tile); false if the union failed.
  bool add(int cell, int t)
  {
    std::string message;
    if (!tcr::compile_union_step(problem, incidence, inVolume, boundary, cell, step, message))
    {
      ADD_FAILURE() << message;
      return false;
    }
    SurfaceTopology next;
    const tcr::TileCandidate empty;
    const tcr::TileCandidate& tc = t >= 0 ? problem.cells[cell].candidates[t] : empty;
    if (!tcr::topological_union(step, topology, tc, next, message))
    {
      ADD_FAILURE() << "cell " << cell << ": " << message;
      return false;
    }
    topology = next;
    inVolume[cell] = 1;
    boundary = step.newBoundary;
    return true;
  }
};

} // namespace

TEST(TopologicalUnion, EmptyVolumeHasNoBoundaryAndOneCellHasItsOwnLoops)
{
  const SelectionProblem p = torus_across_two_planes();
  Folder f(p);
  EXPECT_TRUE(f.boundary.loops.empty());
  ASSERT_TRUE(f.add(0, 0));
  ASSERT_EQ(f.boundary.loops.size(), 1u);
  EXPECT_EQ(arc_set(f.boundary.loops[0]), (std::set<int> { Op, Rp, Ip, Lp }));
  EXPECT_EQ(f.topology.component, (std::vector<int> { 0 }));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 0 }));
}

TEST(TopologicalUnion, QuarterToriGiveAnnulusThenPuncturedTorusThenTorus)
{
  const SelectionProblem p = torus_across_two_planes();
  Folder f(p);
  ASSERT_TRUE(f.add(0, 0));
  // (+x,-z) shares o+ and i+, which are not consecutive on the loop: two open runs, so
  // e(L) - v(L) = -2, chi = 1 + 1 - 2 = 0; the boundary is the circles L and R: an annulus.
  ASSERT_TRUE(f.add(3, 0));
  EXPECT_EQ(f.step.openRuns, (std::vector<int> { 2 }));
  ASSERT_EQ(f.boundary.loops.size(), 2u);
  std::set<std::set<int>> loops;
  for (const auto& l : f.boundary.loops)
  {
    loops.insert(arc_set(l));
  }
  EXPECT_EQ(loops, (std::set<std::set<int>> { { Lp, Lm }, { Rp, Rm } }));
  EXPECT_EQ(f.topology.component, (std::vector<int> { 0, 0 }));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 0 }));
  // Three quarters of a torus: a torus minus a disc, genus 1 with one loop.
  ASSERT_TRUE(f.add(1, 0));
  ASSERT_EQ(f.boundary.loops.size(), 1u);
  EXPECT_EQ(arc_set(f.boundary.loops[0]), (std::set<int> { Om, Im, Lm, Rm }));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 1 }));
  // The last quarter closes it: one closed component of genus 1.
  ASSERT_TRUE(f.add(2, 0));
  EXPECT_TRUE(f.boundary.loops.empty());
  EXPECT_TRUE(f.topology.genus.empty());
  EXPECT_EQ(f.topology.closedGenus, (std::vector<int> { 1 }));
}

TEST(TopologicalUnion, DiagonalCellsKeepTheirOwnLoopsWhereFourArcsMeet)
{
  // Cells 0 and 2 touch only along the crossing line: at every vertex all four arcs are on the
  // volume's boundary, and only the cells' arc order says that o+ continues into R+ (not into
  // o- or R-). A guess would merge the two loops.
  const SelectionProblem p = torus_across_two_planes();
  Folder f(p);
  ASSERT_TRUE(f.add(0, 0));
  ASSERT_TRUE(f.add(2, 0));
  ASSERT_EQ(f.boundary.loops.size(), 2u);
  std::set<std::set<int>> loops;
  for (const auto& l : f.boundary.loops)
  {
    loops.insert(arc_set(l));
  }
  EXPECT_EQ(loops, (std::set<std::set<int>> { { Op, Rp, Ip, Lp }, { Om, Rm, Im, Lm } }));
  EXPECT_EQ(f.topology.component, (std::vector<int> { 0, 1 }));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 0, 0 }));
  // Cell 1 shares L+ and R+ with the first disc and o- and i- with the second: four open runs,
  // chi = 3 - 4 = -1, one loop left: genus 1, as in the other order.
  ASSERT_TRUE(f.add(1, 0));
  EXPECT_EQ(f.step.openRuns, (std::vector<int> { 2, 2 }));
  ASSERT_EQ(f.boundary.loops.size(), 1u);
  EXPECT_EQ(arc_set(f.boundary.loops[0]), (std::set<int> { Op, Ip, Lm, Rm }));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 1 }));
  ASSERT_TRUE(f.add(3, 0));
  EXPECT_EQ(f.topology.closedGenus, (std::vector<int> { 1 }));
}

TEST(TopologicalUnion, TwoDiscsAlongAWholeCircleMakeASphere)
{
  // One plane with one curve: two outer slabs, each capping it. L is a circle: e - v = 0.
  tcr_test::SlabStack s = tcr_test::slab_stack({ 1 });
  s.problem.cells[0].candidates = { tile({ { 0 } }, -1.0) };
  s.problem.cells[1].candidates = { tile({ { 0 } }, -1.0) };
  Folder f(s.problem);
  ASSERT_TRUE(f.add(0, 0));
  ASSERT_TRUE(f.add(1, 0));
  EXPECT_EQ(f.step.openRuns, (std::vector<int> { 0 }));
  EXPECT_EQ(f.topology.closedGenus, (std::vector<int> { 0 }));
}

TEST(TopologicalUnion, PantsMergingAndSplittingMakeAHandle)
{
  // Planes with 1, 2, 1 curves. The middle slabs join all three loops (pants): the second pair
  // of pants glued along two whole circles adds a handle (chi = 0 - 1 = -1, one loop: g = 1).
  tcr_test::SlabStack s = tcr_test::slab_stack({ 1, 2, 1 });
  auto& cells = s.problem.cells;
  cells[0].candidates = { tile({ { 0 } }, -1.0) };
  cells[1].candidates = { tile({ { 0, 1, 2 } }, -1.0) };
  cells[2].candidates = { tile({ { 0, 1, 2 } }, -1.0), tile({ { 0, 2 }, { 1 } }, -2.0) };
  cells[3].candidates = { tile({ { 0 } }, -1.0) };
  Folder f(s.problem);
  ASSERT_TRUE(f.add(0, 0));
  ASSERT_TRUE(f.add(1, 0));
  EXPECT_EQ(f.topology.component, (std::vector<int> { 0, 0 }));
  Folder g(s.problem);
  ASSERT_TRUE(g.add(0, 0));
  ASSERT_TRUE(g.add(1, 0));
  ASSERT_TRUE(f.add(2, 0));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 1 }));
  ASSERT_TRUE(f.add(3, 0));
  EXPECT_EQ(f.topology.closedGenus, (std::vector<int> { 1 }));
  // Splitting instead (an annulus to the top and a cap): genus 0 throughout.
  ASSERT_TRUE(g.add(2, 1));
  EXPECT_EQ(g.topology.genus, (std::vector<int> { 0 }));
  ASSERT_TRUE(g.add(3, 0));
  EXPECT_EQ(g.topology.closedGenus, (std::vector<int> { 0 }));
}

TEST(TopologicalUnion, TileGroupsThatShareNoArcStaySeparateComponents)
{
  // Two circles on one plane, slab below holds both caps, slab above one annulus: the union is
  // one component; with caps above too, two spheres.
  tcr_test::SlabStack s = tcr_test::slab_stack({ 2 });
  s.problem.cells[0].candidates = { tile({ { 0 }, { 1 } }, -1.0) };
  s.problem.cells[1].candidates = { tile({ { 0, 1 } }, -1.0), tile({ { 0 }, { 1 } }, -1.0) };
  Folder f(s.problem);
  ASSERT_TRUE(f.add(0, 0));
  EXPECT_EQ(f.topology.component, (std::vector<int> { 0, 1 }));
  Folder g = f;
  ASSERT_TRUE(f.add(1, 0));
  EXPECT_EQ(f.topology.closedGenus, (std::vector<int> { 0 }));
  ASSERT_TRUE(g.add(1, 1));
  EXPECT_EQ(g.topology.closedGenus, (std::vector<int> { 0, 0 }));
}

TEST(TopologicalUnion, GenusOfTileGroupsIsCarried)
{
  tcr_test::SlabStack s = tcr_test::slab_stack({ 1 });
  s.problem.cells[0].candidates = { tile({ { 0 } }, -1.0, { 2 }) };
  s.problem.cells[1].candidates = { tile({ { 0 } }, -1.0, { 1 }) };
  Folder f(s.problem);
  ASSERT_TRUE(f.add(0, 0));
  EXPECT_EQ(f.topology.genus, (std::vector<int> { 2 }));
  ASSERT_TRUE(f.add(1, 0));
  EXPECT_EQ(f.topology.closedGenus, (std::vector<int> { 3 }));
}

TEST(TopologicalUnion, CompiledStepListsGluePairsOnce)
{
  const SelectionProblem p = torus_across_two_planes();
  Folder f(p);
  ASSERT_TRUE(f.add(0, 0));
  ASSERT_TRUE(f.add(3, 0));
  // Cell 1 meets loop L (via L+) and loop R (via R+), both with its only loop.
  std::string message;
  UnionStep step;
  ASSERT_TRUE(tcr::compile_union_step(p, f.incidence, f.inVolume, f.boundary, 1, step, message));
  EXPECT_EQ(step.glue.size(), 2u);
  EXPECT_EQ(step.sharedArcCount, 2);
  EXPECT_EQ(step.openRuns, (std::vector<int> { 1, 1 }));
  // Adding a cell twice is refused.
  EXPECT_FALSE(tcr::compile_union_step(p, f.incidence, f.inVolume, f.boundary, 0, step, message));
  EXPECT_NE(message.find("already"), std::string::npos) << message;
}

// Property: folding the chosen tiles in any order (including orders where cells meet only along
// crossing lines) ends in the same closed surfaces as gluing them all at once.
TEST(TopologicalUnion, RandomFoldsAgreeWithDirectEvaluation)
{
  std::mt19937 rng(20150801);
  int checked = 0, withHandles = 0, multiComponent = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const int nx = std::uniform_int_distribution<int>(0, 3)(rng);
    const int nz = std::uniform_int_distribution<int>(1, 3)(rng);
    tcr_test::CrossingGrid g = tcr_test::crossing_grid(nx, nz, rng, 2, 0.2);
    tcr_test::random_candidates(g.problem, rng, 3, 0.1);
    const SelectionProblem& p = g.problem;
    std::string message;
    ASSERT_TRUE(tcr::validate_selection_problem(p, message)) << "trial " << trial << ": "
                                                            << message;
    std::vector<int> chosen(p.cells.size());
    for (std::size_t c = 0; c < p.cells.size(); ++c)
    {
      const int n = static_cast<int>(p.cells[c].candidates.size());
      chosen[c] = n ? std::uniform_int_distribution<int>(0, n - 1)(rng) : -1;
    }
    std::vector<int> expected;
    ASSERT_TRUE(tcr::evaluate_tiling(p, chosen, expected, message)) << message;
    std::vector<int> order(p.cells.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Folder f(p);
    for (int c : order)
    {
      ASSERT_TRUE(f.add(c, chosen[c])) << "trial " << trial;
    }
    EXPECT_TRUE(f.boundary.loops.empty());
    EXPECT_TRUE(f.topology.genus.empty());
    std::vector<int> got = f.topology.closedGenus;
    std::sort(got.begin(), got.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(got, expected) << "trial " << trial;
    ++checked;
    withHandles += std::any_of(expected.begin(), expected.end(), [](int x) { return x > 0; });
    multiComponent += expected.size() > 1;
  }
  EXPECT_EQ(checked, 400);
  // The random inputs must exercise handles and several components, or the test proves little.
  EXPECT_GT(withHandles, 40);
  EXPECT_GT(multiComponent, 40);
}

TEST(TopologicalUnion, ValidationNamesTheFault)
{
  std::string message;
  SelectionProblem p = torus_across_two_planes();
  ASSERT_TRUE(tcr::validate_selection_problem(p, message)) << message;

  SelectionProblem broken = p;
  broken.cells[0].loops[0].arcs = { Op, Ip, Rp, Lp }; // o+ then i+: no common endpoint
  EXPECT_FALSE(tcr::validate_selection_problem(broken, message));
  EXPECT_NE(message.find("cell 0 loop 0"), std::string::npos) << message;

  broken = p;
  broken.cells[3].loops[0].arcs = { Op, Rm, Ip, Lp }; // L+ in three cells, L- in one
  EXPECT_FALSE(tcr::validate_selection_problem(broken, message));
  EXPECT_NE(message.find("arc"), std::string::npos) << message;

  broken = p;
  broken.cells[1].candidates = { tile({ { 0 }, { 0 } }, -1.0) };
  EXPECT_FALSE(tcr::validate_selection_problem(broken, message));
  EXPECT_NE(message.find("cell 1 candidate 0 uses loop 0 2 times"), std::string::npos)
    << message;

  broken = p;
  broken.cells[2].candidates.clear();
  EXPECT_FALSE(tcr::validate_selection_problem(broken, message));
  EXPECT_NE(message.find("no candidate"), std::string::npos) << message;

  // Orientation: neighbouring cells run a shared arc in opposite directions.
  SelectionProblem oriented = p;
  // Loop 0 of each cell as listed: o+ 0->3, R+ 3->2, i+ 2->1, L+ 1->0, etc.
  oriented.cells[0].loops[0].reversed = { false, true, true, true };
  oriented.cells[3].loops[0].reversed = { false, true, true, true };
  EXPECT_FALSE(tcr::validate_selection_problem(oriented, message));
  EXPECT_NE(message.find("same direction"), std::string::npos) << message;
  oriented.cells[3].loops[0].arcs = { Lm, Ip, Rm, Op }; // the reverse cycle: 0->1->2->3->0
  oriented.cells[3].loops[0].reversed = { false, false, false, true };
  EXPECT_TRUE(tcr::validate_selection_problem(oriented, message)) << message;
}

TEST(TopologicalUnion, EvaluateTilingOfHandMadeSurfaces)
{
  std::vector<int> genus;
  std::string message;
  const SelectionProblem torus = torus_across_two_planes();
  ASSERT_TRUE(tcr::evaluate_tiling(torus, { 0, 0, 0, 0 }, genus, message)) << message;
  EXPECT_EQ(genus, (std::vector<int> { 1 }));
  EXPECT_FALSE(tcr::evaluate_tiling(torus, { 0, 0, 1, 0 }, genus, message));
  EXPECT_NE(message.find("cell 2"), std::string::npos) << message;
}
