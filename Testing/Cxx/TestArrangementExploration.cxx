// Exploration of whole arrangements, then selection: the combinatorial half of the pipeline
// end to end on shapes of known genus and on the paper's examples.
#include "exploration/arrangement_exploration.h"
#include "io/contour_format.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"
#include "test_support.h"
#include "selection/topology_selection.h"
#include "validation/validate_cross_sections.h"

#include "pipeline_test_inputs.h"

#include <gtest/gtest.h>

#include <atomic>

namespace
{
struct Explored
{
  tcr::Arrangement arrangement;
  tcr::ArrangementExploration exploration;
};

void arrange(tcr::CrossSectionSet set, tcr::Arrangement& arrangement)
{
  const tcr::ValidationReport report = tcr::validate_cross_sections(set);
  ASSERT_TRUE(report.ok()) << report.first_error();
  std::string error;
  ASSERT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), arrangement, error)) << error;
}

void explore(tcr::CrossSectionSet set, Explored& e)
{
  ASSERT_NO_FATAL_FAILURE(arrange(std::move(set), e.arrangement));
  std::string error;
  ASSERT_TRUE(tcr::explore_arrangement(e.arrangement, tcr::ArrangementExplorationOptions(),
    tcr::IntensitySampler(), e.exploration, error))
    << error;
}

tcr::SelectionResult select(const tcr::SelectionProblem& problem, int genus)
{
  tcr::SelectionOptions options;
  options.genus = genus;
  tcr::SelectionResult result;
  tcr::select_topology(problem, options, result);
  return result;
}

}

TEST(ArrangementExploration, EveryCellWithLoopsGetsCandidatesOverItsLoops)
{
  Explored e;
  explore(tcr_test::generated_sections("torus", "orthogonal"), e);
  const tcr::SelectionProblem& p = e.exploration.problem;
  ASSERT_EQ(p.cells.size(), 8u);
  for (std::size_t c = 0; c < p.cells.size(); ++c)
  {
    // A quarter torus in each octant: one loop, one tile (a disc through it).
    ASSERT_EQ(p.cells[c].loops.size(), 1u) << "cell " << c;
    ASSERT_GE(p.cells[c].candidates.size(), 1u) << "cell " << c;
    EXPECT_EQ(p.cells[c].candidates[0].groups, std::vector<std::vector<int>>{ { 0 } });
    EXPECT_LT(p.cells[c].candidates[0].score, 0.0);
    EXPECT_GT(e.exploration.cells[c].mesh.tets.size(), 100u);
  }
}

TEST(ArrangementExploration, TorusReachesGenusOneAndOnlyGenusOne)
{
  Explored e;
  explore(tcr_test::generated_sections("torus", "orthogonal"), e);
  const tcr::SelectionResult one = select(e.exploration.problem, 1);
  EXPECT_EQ(one.status, tcr::SelectionStatus::Success) << one.message;
  const tcr::SelectionResult zero = select(e.exploration.problem, 0);
  EXPECT_EQ(zero.status, tcr::SelectionStatus::Unreachable);
  EXPECT_NE(zero.message.find("1"), std::string::npos) << zero.message;
}

TEST(ArrangementExploration, SphereWithParallelAndObliquePlanesReachesGenusZero)
{
  Explored e;
  explore(tcr_test::generated_sections("sphere", "parallel:3:z+oblique:2:5"), e);
  const tcr::SelectionResult r = select(e.exploration.problem, 0);
  EXPECT_EQ(r.status, tcr::SelectionStatus::Success) << r.message;
}

TEST(ArrangementExploration, ParallelTorusSlicesOfferBothGenera)
{
  // Parallel planes across the torus axis: each slab between two rings can join them as
  // tubes or cap them off, so the selection can reach genus 0 and genus 1.
  Explored e;
  explore(tcr_test::generated_sections("torus", "parallel:4:x"), e);
  EXPECT_EQ(select(e.exploration.problem, 1).status, tcr::SelectionStatus::Success);
  EXPECT_EQ(select(e.exploration.problem, 0).status, tcr::SelectionStatus::Success);
}

TEST(ArrangementExploration, CancelStopsBetweenBatches)
{
  tcr::Arrangement arrangement;
  ASSERT_NO_FATAL_FAILURE(arrange(tcr_test::generated_sections("torus", "orthogonal"), arrangement));
  std::string error;
  tcr::ArrangementExploration exploration;
  int calls = 0;
  EXPECT_FALSE(tcr::explore_arrangement(arrangement, tcr::ArrangementExplorationOptions(),
    tcr::IntensitySampler(), exploration, error, [&](double) { return ++calls < 1; }));
  EXPECT_EQ(error, "cancelled");
  EXPECT_EQ(calls, 1);
}

TEST(ArrangementExploration, ACancelFlagStopsInsideABatch)
{
  // The flag is polled by the workers before each cell: once it is set, no further cell starts,
  // even in the middle of a batch, and the run ends "cancelled" before any progress report.
  tcr::Arrangement arrangement;
  ASSERT_NO_FATAL_FAILURE(arrange(tcr_test::generated_sections("torus", "orthogonal"), arrangement));
  std::string error;
  tcr::ArrangementExplorationOptions options;
  std::atomic<int> polls{ 0 };
  options.cancelRequested = [&polls]() { return ++polls > 1; }; // one cell, then cancel
  tcr::ArrangementExploration exploration;
  int reports = 0;
  EXPECT_FALSE(tcr::explore_arrangement(arrangement, options, tcr::IntensitySampler(), exploration,
    error, [&](double) { return ++reports > 0; }));
  EXPECT_EQ(error, "cancelled");
  EXPECT_EQ(reports, 0);
  int explored = 0, withLoops = 0;
  for (std::size_t c = 0; c < exploration.cells.size(); ++c)
  {
    explored += exploration.cells[c].mesh.tets.empty() ? 0 : 1;
    withLoops += exploration.boundaries[c].loopCount > 0 ? 1 : 0;
  }
  EXPECT_LE(explored, 2) << "at most the cells already started (one per thread)";
  EXPECT_GT(withLoops, 4) << "the cells a batch would have explored";
}

// The paper's examples with the genus their authors asked for (data README).
class PaperExampleExploration : public ::testing::TestWithParam<std::pair<const char*, int>>
{
};

TEST_P(PaperExampleExploration, ReachesTheAuthorsGenus)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, GetParam().first);
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_contour(path, set, &error)) << error;
  Explored e;
  explore(set, e);
  const tcr::SelectionResult r = select(e.exploration.problem, GetParam().second);
  EXPECT_EQ(r.status, tcr::SelectionStatus::Success) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperExampleExploration,
  tcr_test::paper_examples_with_genus(), tcr_test::PaperExampleName());
