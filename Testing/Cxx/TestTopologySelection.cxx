// The dynamic programme of topology selection (paper Sec. 5) on hand-built inputs whose answers
// are known, and against a brute-force enumeration of every tile choice, genus by genus.
#include "arrangement/cross_section_arrangement.h"
#include "core/selection_problem.h"
#include "selection_test_problems.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"
#include "selection/topology_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>

using tcr::SelectionMode;
using tcr::SelectionOptions;
using tcr::SelectionProblem;
using tcr::SelectionResult;
using tcr::SelectionStatus;
using tcr_test::tile;

namespace
{

SelectionResult run(const SelectionProblem& p, int genus,
  SelectionMode mode = SelectionMode::ExactGenus, int beam = 0, bool perComponentGenus = false)
{
  SelectionOptions o;
  o.genus = genus;
  o.mode = mode;
  o.beamWidth = beam;
  o.perComponentGenus = perComponentGenus;
  SelectionResult r;
  tcr::select_topology(p, o, r);
  return r;
}

// The chosen tiles must glue to one component of the reported genus with the reported score.
void expect_selection_is(const SelectionProblem& p, const std::vector<int>& chosen, int genus,
  double score, const std::string& what)
{
  std::vector<int> components;
  std::string message;
  ASSERT_TRUE(tcr::evaluate_tiling(p, chosen, components, message)) << what << ": " << message;
  EXPECT_EQ(components, (std::vector<int> { genus })) << what;
  EXPECT_NEAR(tcr_test::selection_score(p, chosen), score, 1e-9) << what;
}

// A ring of n cells around the axis of a torus (planes through the axis): cell i holds the
// torus section on its two bounding half-planes (closed arcs i-1 and i). Candidates: a tube
// (score -1), or two caps (score -1 - breakCost[i]).
SelectionProblem torus_ring(const std::vector<double>& breakCost)
{
  const int n = static_cast<int>(breakCost.size());
  SelectionProblem p;
  p.arcs.resize(n);
  p.cells.resize(n);
  for (int i = 0; i < n; ++i)
  {
    auto& c = p.cells[i];
    c.loops = { { { (i + n - 1) % n }, {} }, { { i }, {} } };
    c.candidates = { tile({ { 0, 1 } }, -1.0), tile({ { 0 }, { 1 } }, -1.0 - breakCost[i]) };
  }
  return p;
}

// Two blobs crossing the line where planes P (z = 0) and Q (x = 0) meet, each cut into four
// quarter balls: per quadrant two loops of two arcs each (one on P, one on Q). Candidates: two
// discs (score -1), or one tube joining the blobs (score -2 - joinCost[cell]).
SelectionProblem two_blobs_across_two_planes(const std::vector<double>& joinCost)
{
  SelectionProblem p;
  p.vertexCount = 4; // blob A crosses the line at vertices 0, 1; blob B at 2, 3
  // a+ a- alpha+ alpha- b+ b- beta+ beta-
  p.arcs = { { 0, 1 }, { 0, 1 }, { 0, 1 }, { 0, 1 }, { 2, 3 }, { 2, 3 }, { 2, 3 }, { 2, 3 } };
  const int pPlus[4] = { 0, 1, 1, 0 };  // P arc of A: a+ for x > 0 cells (0, 3), a- else
  const int qPlus[4] = { 2, 2, 3, 3 };  // Q arc of A: alpha+ for z > 0 cells (0, 1)
  p.cells.resize(4);
  for (int c = 0; c < 4; ++c)
  {
    p.cells[c].loops = { { { pPlus[c], qPlus[c] }, {} }, { { pPlus[c] + 4, qPlus[c] + 4 }, {} } };
    p.cells[c].candidates = { tile({ { 0 }, { 1 } }, -1.0),
      tile({ { 0, 1 } }, -2.0 - joinCost[c]) };
  }
  return p;
}

} // namespace

TEST(TopologySelection, StackBetweenParallelDiscsHasOnlyGenusZero)
{
  // Four planes with one disc each. Locally the caps score better than the tubes, but capping
  // an inner slab would split the surface: the only one-component answer is all tubes.
  tcr_test::SlabStack s = tcr_test::slab_stack({ 1, 1, 1, 1 });
  auto& cells = s.problem.cells;
  cells[0].candidates = { tile({ { 0 } }, -1.0) };
  cells[4].candidates = { tile({ { 0 } }, -1.0) };
  for (int c = 1; c <= 3; ++c)
  {
    cells[c].candidates = { tile({ { 0 }, { 1 } }, -0.5), tile({ { 0, 1 } }, -2.0) };
  }
  const SelectionResult r = run(s.problem, 0);
  ASSERT_EQ(r.status, SelectionStatus::Success) << r.message;
  EXPECT_EQ(r.chosen, (std::vector<int> { 0, 1, 1, 1, 0 }));
  EXPECT_NEAR(r.score, -8.0, 1e-12);
  expect_selection_is(s.problem, r.chosen, 0, -8.0, "stack");
  // The greedy order walks up the stack from an outer slab, one loop on the boundary each time.
  EXPECT_EQ(r.report.cellOrder, (std::vector<int> { 0, 1, 2, 3, 4 }));
  EXPECT_EQ(r.report.boundaryLoops, (std::vector<int> { 1, 1, 1, 1, 0 }));

  const SelectionResult r1 = run(s.problem, 1);
  EXPECT_EQ(r1.status, SelectionStatus::Unreachable);
  EXPECT_EQ(r1.report.reachableGenera, (std::vector<int> { 0 }));
  EXPECT_NE(r1.message.find("genus 1"), std::string::npos) << r1.message;
  EXPECT_NE(r1.message.find("reachable genera (searched 0 to 1): 0"), std::string::npos)
    << r1.message;
}

TEST(TopologySelection, RingAroundTorusBreaksWhereItIsCheapest)
{
  const std::vector<double> cost = { 3.0, 2.5, 0.7, 4.0, 1.5, 2.0 };
  const SelectionProblem p = torus_ring(cost);
  const SelectionResult g1 = run(p, 1);
  ASSERT_EQ(g1.status, SelectionStatus::Success) << g1.message;
  EXPECT_EQ(g1.chosen, (std::vector<int>(6, 0)));
  EXPECT_NEAR(g1.score, -6.0, 1e-12);
  expect_selection_is(p, g1.chosen, 1, -6.0, "unbroken ring");

  // Genus 0 only by breaking the ring, once (twice would give two components), at cell 2.
  const SelectionResult g0 = run(p, 0);
  ASSERT_EQ(g0.status, SelectionStatus::Success) << g0.message;
  EXPECT_EQ(g0.chosen, (std::vector<int> { 0, 0, 1, 0, 0, 0 }));
  EXPECT_NEAR(g0.score, -6.7, 1e-12);
  expect_selection_is(p, g0.chosen, 0, -6.7, "broken ring");

  // "Any genus up to 2": both reported, genus 1 wins; genus 2 is out of reach.
  const SelectionResult all = run(p, 2, SelectionMode::AllGenusUpTo);
  ASSERT_EQ(all.status, SelectionStatus::Success) << all.message;
  ASSERT_EQ(all.perGenus.size(), 3u);
  EXPECT_TRUE(all.perGenus[0].reachable);
  EXPECT_NEAR(all.perGenus[0].score, -6.7, 1e-12);
  EXPECT_TRUE(all.perGenus[1].reachable);
  EXPECT_NEAR(all.perGenus[1].score, -6.0, 1e-12);
  EXPECT_FALSE(all.perGenus[2].reachable);
  EXPECT_EQ(all.genus, 1);
  EXPECT_EQ(all.report.reachableGenera, (std::vector<int> { 0, 1 }));

  // When one break costs nothing, the scores favour genus 0.
  std::vector<double> cheap = cost;
  cheap[4] = -0.2;
  const SelectionResult favour = run(torus_ring(cheap), 2, SelectionMode::AllGenusUpTo);
  ASSERT_EQ(favour.status, SelectionStatus::Success);
  EXPECT_EQ(favour.genus, 0);
  EXPECT_EQ(favour.chosen, (std::vector<int> { 0, 0, 0, 0, 1, 0 }));
}

TEST(TopologySelection, TwoTubesMergingAndSplittingMakeAHandle)
{
  tcr_test::SlabStack s = tcr_test::slab_stack({ 1, 2, 1 });
  auto& cells = s.problem.cells;
  cells[0].candidates = { tile({ { 0 } }, -1.0) };
  cells[1].candidates = { tile({ { 0, 1, 2 } }, -1.0), tile({ { 0, 1 }, { 2 } }, -1.5),
    tile({ { 0, 2 }, { 1 } }, -1.6), tile({ { 0 }, { 1 }, { 2 } }, -3.0) };
  cells[2].candidates = { tile({ { 0, 1, 2 } }, -1.0), tile({ { 0, 2 }, { 1 } }, -1.2),
    tile({ { 1, 2 }, { 0 } }, -1.4), tile({ { 0 }, { 1 }, { 2 } }, -3.0) };
  cells[3].candidates = { tile({ { 0 } }, -1.0) };
  const SelectionResult g1 = run(s.problem, 1);
  ASSERT_EQ(g1.status, SelectionStatus::Success) << g1.message;
  EXPECT_EQ(g1.chosen, (std::vector<int> { 0, 0, 0, 0 }));
  EXPECT_NEAR(g1.score, -4.0, 1e-12);
  const SelectionResult g0 = run(s.problem, 0);
  ASSERT_EQ(g0.status, SelectionStatus::Success) << g0.message;
  EXPECT_EQ(g0.chosen, (std::vector<int> { 0, 0, 1, 0 }));
  EXPECT_NEAR(g0.score, -4.2, 1e-12);
  expect_selection_is(s.problem, g0.chosen, 0, -4.2, "split");
  const SelectionResult g2 = run(s.problem, 2);
  EXPECT_EQ(g2.status, SelectionStatus::Unreachable);
  EXPECT_EQ(g2.report.reachableGenera, (std::vector<int> { 0, 1 }));
  EXPECT_NE(g2.message.find("no selection can exceed genus 1"), std::string::npos) << g2.message;
}

TEST(TopologySelection, FourArcsAtPlaneCrossingsTwoBlobs)
{
  // Genus g needs g + 1 joins (one join makes one sphere of the two, each further one a
  // handle); the cheapest joins win. No join leaves two components.
  const std::vector<double> join = { 0.4, 0.1, 0.9, 0.3 };
  const SelectionProblem p = two_blobs_across_two_planes(join);
  const double expected[4] = { -4 - 1.1, -4 - 2.4, -4 - 3.8, -4 - 5.7 };
  for (int g = 0; g <= 3; ++g)
  {
    const SelectionResult r = run(p, g);
    ASSERT_EQ(r.status, SelectionStatus::Success) << "genus " << g << ": " << r.message;
    EXPECT_NEAR(r.score, expected[g], 1e-12) << "genus " << g;
    expect_selection_is(p, r.chosen, g, expected[g], "genus " + std::to_string(g));
  }
  EXPECT_EQ(run(p, 0).chosen, (std::vector<int> { 0, 1, 0, 0 }));
  // Unreachable: the best score of every genus below is still known (the report shows them).
  const SelectionResult g4 = run(p, 4);
  EXPECT_EQ(g4.status, SelectionStatus::Unreachable);
  ASSERT_EQ(g4.perGenus.size(), 5u);
  for (int g = 0; g <= 3; ++g)
  {
    EXPECT_TRUE(g4.perGenus[g].reachable) << "genus " << g;
    EXPECT_NEAR(g4.perGenus[g].score, expected[g], 1e-12) << "genus " << g;
  }
  EXPECT_FALSE(g4.perGenus[4].reachable);
}

TEST(TopologySelection, FourArcsAtPlaneCrossingsTorus)
{
  // A torus lying in P, cut by Q: four quarter tori, each a disc bounded by one loop of four
  // arcs. All discs give genus 1 (chi = 4 + 4 vertices - 8 arcs = 0); genus 0 is unreachable.
  SelectionProblem p;
  p.vertexCount = 4;
  p.arcs = { { 0, 3 }, { 0, 3 }, { 1, 2 }, { 1, 2 }, { 0, 1 }, { 0, 1 }, { 2, 3 }, { 2, 3 } };
  p.cells.resize(4);
  p.cells[0].loops = { { { 0, 6, 2, 4 }, {} } };
  p.cells[1].loops = { { { 1, 6, 3, 4 }, {} } };
  p.cells[2].loops = { { { 1, 7, 3, 5 }, {} } };
  p.cells[3].loops = { { { 0, 7, 2, 5 }, {} } };
  for (auto& c : p.cells)
  {
    c.candidates = { tile({ { 0 } }, -1.0) };
  }
  p.cells[2].candidates.push_back(tile({ { 0 } }, -5.0, { 1 })); // a disc with a handle
  const SelectionResult g1 = run(p, 1);
  ASSERT_EQ(g1.status, SelectionStatus::Success) << g1.message;
  EXPECT_EQ(g1.chosen, (std::vector<int> { 0, 0, 0, 0 }));
  const SelectionResult g2 = run(p, 2);
  ASSERT_EQ(g2.status, SelectionStatus::Success) << g2.message;
  EXPECT_EQ(g2.chosen, (std::vector<int> { 0, 0, 1, 0 }));
  const SelectionResult g0 = run(p, 0);
  EXPECT_EQ(g0.status, SelectionStatus::Unreachable);
  EXPECT_EQ(g0.report.reachableGenera, (std::vector<int> { 1, 2 }));
  EXPECT_NE(g0.message.find("reachable genera (searched 0 to 2): 1, 2"), std::string::npos)
    << g0.message;
  // The wider search that found genera 1 and 2 gives their best scores too.
  ASSERT_EQ(g0.perGenus.size(), 3u);
  EXPECT_FALSE(g0.perGenus[0].reachable);
  EXPECT_NEAR(g0.perGenus[1].score, -4.0, 1e-12);
  EXPECT_NEAR(g0.perGenus[2].score, -8.0, 1e-12);
  EXPECT_EQ(g0.perGenus[2].chosen, (std::vector<int> { 0, 0, 1, 0 }));
}

// The property the issue asks for: on small random inputs the DP's optimum equals the best of
// all tile choices, genus by genus, in both modes.
TEST(TopologySelection, BruteForceAgreesGenusByGenus)
{
  std::mt19937 rng(7);
  int problems = 0, reachableCases = 0, unreachableCases = 0, crossings = 0, finerStates = 0;
  double combinations = 0.0, cells = 0.0;
  while (problems < 300)
  {
    const bool grid = problems % 3 != 0;
    SelectionProblem p;
    if (grid)
    {
      const int nx = std::uniform_int_distribution<int>(1, 3)(rng);
      const int nz = std::uniform_int_distribution<int>(1, 3)(rng);
      p = tcr_test::crossing_grid(nx, nz, rng, 2, 0.25).problem;
    }
    else
    {
      std::vector<int> curves(std::uniform_int_distribution<int>(1, 4)(rng));
      for (int& c : curves)
      {
        c = std::uniform_int_distribution<int>(1, 3)(rng);
      }
      p = tcr_test::slab_stack(curves).problem;
    }
    tcr_test::random_candidates(p, rng, 4, 0.1);
    double product = 1.0;
    for (const auto& c : p.cells)
    {
      product *= std::max<std::size_t>(1, c.candidates.size());
    }
    if (product > 100000 || p.arcs.empty())
    {
      continue;
    }
    ++problems;
    combinations += product;
    cells += static_cast<double>(p.cells.size());
    crossings += p.vertexCount > 0;
    const auto brute = tcr_test::brute_force_best_per_genus(p);
    const int top = brute.empty() ? 2 : brute.rbegin()->first + 1;
    const SelectionResult all = run(p, top, SelectionMode::AllGenusUpTo);
    if (brute.empty())
    {
      EXPECT_EQ(all.status, SelectionStatus::Unreachable) << "problem " << problems;
      ++unreachableCases;
      continue;
    }
    ASSERT_EQ(all.status, SelectionStatus::Success) << "problem " << problems << all.message;
    // The paper's finer states (genus per component) give the same optimum with more states.
    const SelectionResult fine = run(p, top, SelectionMode::AllGenusUpTo, 0, true);
    ASSERT_EQ(fine.status, SelectionStatus::Success) << fine.message;
    EXPECT_GE(fine.report.peakStates, all.report.peakStates);
    finerStates += fine.report.peakStates > all.report.peakStates;
    for (int g = 0; g <= top; ++g)
    {
      ASSERT_EQ(fine.perGenus[g].reachable, all.perGenus[g].reachable);
      if (fine.perGenus[g].reachable)
      {
        EXPECT_NEAR(fine.perGenus[g].score, all.perGenus[g].score, 1e-9);
      }
    }
    for (int g = 0; g <= top; ++g)
    {
      const auto it = brute.find(g);
      const std::string what = "problem " + std::to_string(problems) + " genus " +
        std::to_string(g);
      ASSERT_EQ(all.perGenus[g].reachable, it != brute.end()) << what;
      const SelectionResult exact = run(p, g);
      if (it == brute.end())
      {
        EXPECT_EQ(exact.status, SelectionStatus::Unreachable) << what;
        continue;
      }
      ++reachableCases;
      EXPECT_NEAR(all.perGenus[g].score, it->second.score, 1e-9) << what;
      expect_selection_is(p, all.perGenus[g].chosen, g, it->second.score, what + " (all)");
      ASSERT_EQ(exact.status, SelectionStatus::Success) << what << ": " << exact.message;
      EXPECT_NEAR(exact.score, it->second.score, 1e-9) << what;
      expect_selection_is(p, exact.chosen, g, it->second.score, what + " (exact)");
    }
  }
  std::cout << problems << " problems, " << cells / problems << " cells and "
            << combinations / problems << " tile choices on average, " << reachableCases
            << " reachable genera, " << unreachableCases << " without any one-component choice\n";
  // Make sure the random inputs were not trivial.
  EXPECT_GT(reachableCases, 300);
  EXPECT_GT(unreachableCases, 5);
  EXPECT_GT(crossings, 60);
  EXPECT_GT(finerStates, 10);
}

TEST(TopologySelection, TrefoilReachesGenusZeroToThreeAndTruthIsGenusOne)
{
  int maxLoops = 0;
  const SelectionProblem p = tcr_test::trefoil_slabs(12, &maxLoops);
  EXPECT_EQ(maxLoops, 8);
  const SelectionResult r = run(p, 3, SelectionMode::AllGenusUpTo);
  ASSERT_EQ(r.status, SelectionStatus::Success) << r.message;
  for (int g = 0; g <= 3; ++g)
  {
    ASSERT_TRUE(r.perGenus[g].reachable) << g;
    expect_selection_is(p, r.perGenus[g].chosen, g, r.perGenus[g].score, "trefoil");
  }
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.chosen, std::vector<int>(p.cells.size(), 0));
  EXPECT_FALSE(r.report.beamUsed);
  const SelectionResult fine = run(p, 3, SelectionMode::AllGenusUpTo, 0, true);
  for (int g = 0; g <= 3; ++g)
  {
    EXPECT_NEAR(fine.perGenus[g].score, r.perGenus[g].score, 1e-9) << g;
  }
  EXPECT_GT(fine.report.peakStates, r.report.peakStates);
}

TEST(TopologySelection, BeamIsReportedAndExactWhenWideEnough)
{
  const SelectionProblem p = tcr_test::trefoil_slabs(20);
  const SelectionResult exact = run(p, 3);
  ASSERT_EQ(exact.status, SelectionStatus::Success);
  const int peak = static_cast<int>(exact.report.peakStates);
  const SelectionResult wide = run(p, 3, SelectionMode::ExactGenus, peak);
  ASSERT_EQ(wide.status, SelectionStatus::Success);
  EXPECT_TRUE(wide.report.beamUsed);
  EXPECT_FALSE(wide.report.beamCut);
  EXPECT_EQ(wide.chosen, exact.chosen);
  EXPECT_NEAR(wide.score, exact.score, 1e-12);
  const SelectionResult narrow = run(p, 3, SelectionMode::ExactGenus, 2);
  EXPECT_TRUE(narrow.report.beamCut);
  for (std::size_t s = 0; s < narrow.report.states.size(); ++s)
  {
    EXPECT_LE(narrow.report.states[s], 2u);
  }
  if (narrow.status == SelectionStatus::Success)
  {
    EXPECT_LE(narrow.score, exact.score + 1e-12);
    EXPECT_NE(narrow.message.find("may not be optimal"), std::string::npos) << narrow.message;
  }
  EXPECT_NE(tcr::format_selection_report(narrow).find("cut states"), std::string::npos);
}

TEST(TopologySelection, MemoryBudgetStopsWithAClearMessage)
{
  const SelectionProblem p = tcr_test::trefoil_slabs(30);
  SelectionOptions o;
  o.genus = 3;
  o.memoryBudgetBytes = 4096;
  SelectionResult r;
  tcr::select_topology(p, o, r);
  EXPECT_EQ(r.status, SelectionStatus::MemoryBudgetExceeded);
  EXPECT_NE(r.message.find("beam width"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("states at step"), std::string::npos) << r.message;
}

TEST(TopologySelection, ProgressIsMonotoneAndCancelStops)
{
  const SelectionProblem p = tcr_test::trefoil_slabs(10);
  SelectionOptions o;
  o.genus = 1;
  std::vector<double> seen;
  o.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  SelectionResult r;
  tcr::select_topology(p, o, r);
  ASSERT_EQ(r.status, SelectionStatus::Success);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_NEAR(seen.back(), 1.0, 1e-12);
  int calls = 0;
  o.progress = [&](double) { return ++calls < 3; };
  tcr::select_topology(p, o, r);
  EXPECT_EQ(r.status, SelectionStatus::Cancelled);
  EXPECT_EQ(calls, 3);
}

TEST(TopologySelection, InvalidAndEmptyInputs)
{
  SelectionProblem p = torus_ring({ 1, 1, 1 });
  p.cells[1].loops[0].arcs = { 7 };
  SelectionResult r = run(p, 1);
  EXPECT_EQ(r.status, SelectionStatus::InvalidInput);
  EXPECT_NE(r.message.find("arc 7"), std::string::npos) << r.message;

  SelectionProblem empty;
  empty.cells.resize(3);
  r = run(empty, 0);
  EXPECT_EQ(r.status, SelectionStatus::Unreachable);
  EXPECT_NE(r.message.find("no section curve"), std::string::npos) << r.message;

  // Loop-less cells take the empty tile (-1) and do not disturb the answer.
  SelectionProblem ring = torus_ring({ 1, 1, 1 });
  ring.cells.emplace_back();
  ring.cells.back().neighbours = { 0 };
  ring.cells[0].neighbours = { 3 };
  r = run(ring, 1);
  ASSERT_EQ(r.status, SelectionStatus::Success) << r.message;
  EXPECT_EQ(r.chosen, (std::vector<int> { 0, 0, 0, -1 }));
}

TEST(TopologySelection, GreedyOrderPrefersFewestBoundaryLoops)
{
  // Planes with 3, 1, 2 curves: starting from the outer slab under the 3 curves would leave 3
  // loops; the cell with fewest loops (the top outer slab, 2) starts, then the walk goes down.
  const tcr_test::SlabStack s = tcr_test::slab_stack({ 3, 1, 2 });
  std::vector<int> order, loops;
  std::string message;
  SelectionProblem p = s.problem;
  for (auto& c : p.cells)
  {
    std::vector<std::vector<int>> all(1);
    for (std::size_t l = 0; l < c.loops.size(); ++l)
    {
      all[0].push_back(static_cast<int>(l));
    }
    c.candidates = { tile(all, -1.0) };
  }
  ASSERT_TRUE(tcr::greedy_cell_order(p, order, loops, message)) << message;
  EXPECT_EQ(order, (std::vector<int> { 3, 2, 1, 0 }));
  EXPECT_EQ(loops, (std::vector<int> { 2, 1, 3, 0 }));
}

// End to end with the arrangement's real output (to_selection_problem): synthetic shapes of
// known genus sliced by crossing planes, every partition of each cell's loops as a candidate
// (genus-0 groups, random scores). The problems must validate, and the shape's genus must be
// among the reachable ones, since its true tiles are among the candidates.
TEST(TopologySelection, ArrangementOfSyntheticShapesReachesTheirGenus)
{
  std::mt19937 rng(3);
  int checked = 0;
  for (const std::string name : { "sphere", "torus", "double-torus", "trefoil" })
  {
    for (const std::string spec : { "orthogonal", "parallel:3:z+parallel:2:x" })
    {
      const std::string what = name + " / " + spec;
      std::string error;
      const tcr::ImplicitShape shape = tcr::make_shape(name);
      const tcr::CrossSectionSet set =
        tcr::generate_cross_sections(shape, spec, tcr::SliceOptions(), &error);
      ASSERT_TRUE(error.empty()) << what << ": " << error;
      tcr::Arrangement arrangement;
      ASSERT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), arrangement, error))
        << what << ": " << error;
      SelectionProblem p;
      tcr::to_selection_problem(arrangement, p);
      bool allSingleLoop = true;
      for (auto& cell : p.cells)
      {
        const int k = static_cast<int>(cell.loops.size());
        ASSERT_LE(k, 6) << what;
        allSingleLoop = allSingleLoop && k <= 1;
        if (k == 0)
        {
          continue;
        }
        // Every set partition of the k loops, as restricted growth strings.
        std::vector<int> label(k, 0);
        for (;;)
        {
          tcr::TileCandidate t;
          const int groups = *std::max_element(label.begin(), label.end()) + 1;
          t.groups.resize(groups);
          for (int l = 0; l < k; ++l)
          {
            t.groups[label[l]].push_back(l);
          }
          t.score = -std::uniform_real_distribution<double>(0.0, 1.0)(rng) * groups;
          cell.candidates.push_back(t);
          int i = k - 1;
          for (; i > 0; --i)
          {
            const int bound = *std::max_element(label.begin(), label.begin() + i) + 1;
            if (label[i] < bound)
            {
              ++label[i];
              std::fill(label.begin() + i + 1, label.end(), 0);
              break;
            }
          }
          if (i == 0)
          {
            break;
          }
        }
      }
      std::string message;
      ASSERT_TRUE(tcr::validate_selection_problem(p, message)) << what << ": " << message;
      const SelectionResult r = run(p, shape.genus + 2, SelectionMode::AllGenusUpTo);
      ASSERT_EQ(r.status, SelectionStatus::Success) << what << ": " << r.message;
      const auto& reach = r.report.reachableGenera;
      EXPECT_NE(std::find(reach.begin(), reach.end(), shape.genus), reach.end()) << what;
      if (allSingleLoop)
      {
        // One loop per cell leaves one tile per cell: the shape itself.
        EXPECT_EQ(reach, (std::vector<int> { shape.genus })) << what;
      }
      expect_selection_is(p, r.perGenus[shape.genus].chosen, shape.genus,
        r.perGenus[shape.genus].score, what);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8);
}
