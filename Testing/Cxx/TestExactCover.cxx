// Knuth's Algorithm X with dancing links on covers whose answers are known by hand or by
// counting (Bell numbers), plus the cap, secondary items and refused input.
#include "exploration/exact_cover.h"

#include <gtest/gtest.h>

#include <set>

using tcr::exact_cover;
using tcr::ExactCoverOptions;
using tcr::ExactCoverReport;

namespace
{
std::vector<std::vector<int>> all_covers(int items, const std::vector<std::vector<int>>& rows,
  ExactCoverReport& report, std::size_t cap = 0, int secondary = 0)
{
  ExactCoverOptions options;
  options.maxSolutions = cap;
  options.secondaryCount = secondary;
  std::vector<std::vector<int>> solutions;
  EXPECT_TRUE(exact_cover(items, rows, options, solutions, report)) << report.message;
  return solutions;
}

// All non-empty subsets of {0..n-1} as rows.
std::vector<std::vector<int>> all_subsets(int n)
{
  std::vector<std::vector<int>> rows;
  for (int mask = 1; mask < (1 << n); ++mask)
  {
    std::vector<int> row;
    for (int i = 0; i < n; ++i)
    {
      if (mask & (1 << i))
      {
        row.push_back(i);
      }
    }
    rows.push_back(row);
  }
  return rows;
}
}

TEST(ExactCover, KnuthPaperExampleHasItsUniqueSolution)
{
  // Knuth 2000, Eq. (3): columns A..G = 0..6.
  const std::vector<std::vector<int>> rows = { { 2, 4, 5 }, { 0, 3, 6 }, { 1, 2, 5 }, { 0, 3 },
    { 1, 6 }, { 3, 4, 6 } };
  ExactCoverReport report;
  const auto solutions = all_covers(7, rows, report);
  ASSERT_EQ(solutions.size(), 1u);
  EXPECT_EQ(solutions[0], (std::vector<int>{ 0, 3, 4 }));
  EXPECT_FALSE(report.capped);
  EXPECT_GT(report.updates, 0u);
}

TEST(ExactCover, ThreeSetsByHand)
{
  // {0,1} {2} {1,2} {0}: covers {0,1}+{2} and {1,2}+{0}.
  const std::vector<std::vector<int>> rows = { { 0, 1 }, { 2 }, { 1, 2 }, { 0 } };
  ExactCoverReport report;
  const auto solutions = all_covers(3, rows, report);
  const std::set<std::vector<int>> got(solutions.begin(), solutions.end());
  EXPECT_EQ(got, (std::set<std::vector<int>>{ { 0, 1 }, { 2, 3 } }));
}

TEST(ExactCover, NoSolution)
{
  ExactCoverReport report;
  EXPECT_TRUE(all_covers(3, { { 0, 1 }, { 1, 2 } }, report).empty());
  EXPECT_TRUE(all_covers(2, {}, report).empty());
  EXPECT_EQ(report.solutions, 0u);
}

TEST(ExactCover, NoItemsHaveOneEmptyCover)
{
  ExactCoverReport report;
  const auto solutions = all_covers(0, {}, report);
  ASSERT_EQ(solutions.size(), 1u);
  EXPECT_TRUE(solutions[0].empty());
}

TEST(ExactCover, AllSubsetsGiveTheBellNumbers)
{
  const std::size_t bell[] = { 1, 1, 2, 5, 15, 52, 203, 877 };
  for (int n = 1; n <= 7; ++n)
  {
    ExactCoverReport report;
    const auto solutions = all_covers(n, all_subsets(n), report);
    EXPECT_EQ(solutions.size(), bell[n]) << n << " items";
    // Every solution is a partition, and all are distinct.
    std::set<std::vector<int>> distinct(solutions.begin(), solutions.end());
    EXPECT_EQ(distinct.size(), solutions.size());
  }
}

TEST(ExactCover, CapStopsAndSaysSo)
{
  const auto rows = all_subsets(4);
  ExactCoverReport report;
  auto solutions = all_covers(4, rows, report, 10);
  EXPECT_EQ(solutions.size(), 10u);
  EXPECT_TRUE(report.capped);
  // A cap equal to the number of solutions does not cut.
  solutions = all_covers(4, rows, report, 15);
  EXPECT_EQ(solutions.size(), 15u);
  EXPECT_FALSE(report.capped);
}

TEST(ExactCover, DeterministicOrderAndCallbackStop)
{
  const auto rows = all_subsets(5);
  ExactCoverReport a, b;
  EXPECT_EQ(all_covers(5, rows, a), all_covers(5, rows, b));
  int seen = 0;
  ExactCoverReport report;
  ASSERT_TRUE(exact_cover(5, rows, ExactCoverOptions(),
    [&seen](const std::vector<int>&) { return ++seen < 3; }, report));
  EXPECT_EQ(seen, 3);
  EXPECT_TRUE(report.cancelled);
}

TEST(ExactCover, SecondaryItemsAtMostOnce)
{
  // Primary {0, 1}, secondary {2}: rows {0,2} {1,2} {0} {1}. {0,2}+{1,2} uses 2 twice: refused.
  const std::vector<std::vector<int>> rows = { { 0, 2 }, { 1, 2 }, { 0 }, { 1 } };
  ExactCoverReport report;
  const auto solutions = all_covers(2, rows, report, 0, 1);
  const std::set<std::vector<int>> got(solutions.begin(), solutions.end());
  EXPECT_EQ(got, (std::set<std::vector<int>>{ { 0, 3 }, { 1, 2 }, { 2, 3 } }));
}

TEST(ExactCover, RefusesBadRows)
{
  ExactCoverReport report;
  std::vector<std::vector<int>> solutions;
  EXPECT_FALSE(exact_cover(2, { { 0, 2 } }, ExactCoverOptions(), solutions, report));
  EXPECT_NE(report.message.find("outside"), std::string::npos);
  EXPECT_FALSE(exact_cover(2, { { 1, 1 } }, ExactCoverOptions(), solutions, report));
  EXPECT_NE(report.message.find("repeats"), std::string::npos);
}
