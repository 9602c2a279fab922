// Local repair of a step (intersection_repair.h): a step that pushes one vertex of a sheet
// through another sheet is undone near that vertex only; a harmless move elsewhere is kept; a
// step without defects is untouched; intersections the surface already had are allowed.
#include "surfacing/intersection_repair.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

TEST(IntersectionRepair, APiercingVertexGoesBackAndAFarMoveStays)
{
  const tcr::TriangleSurface s = tcr_test::two_sheets(1.0);
  const int centre = 81 + 4 * 9 + 4; // the upper sheet's centre
  const int corner = 81 + 80;        // the upper sheet's far corner
  std::vector<Eigen::Vector3d> after = s.points;
  after[centre].z() = -0.5;          // through the lower sheet
  after[corner].z() = 1.2;           // harmless
  tcr::IntersectionRepairReport report;
  tcr::repair_step_defects(s.triangles, s.points, after, tcr::IntersectionRepairOptions(), report);
  EXPECT_GT(report.defects, 0);
  EXPECT_EQ(report.pairsAfter, 0);
  EXPECT_GT(after[centre].z(), 0.0) << "the centre is back above the lower sheet";
  EXPECT_EQ(after[corner].z(), 1.2) << "the far move is kept";
  EXPECT_GE(report.verticesDamped, 1);
  EXPECT_LE(report.verticesDamped, 2) << "only vertices that moved can be damped";
  tcr::TriangleSurface repaired{ after, s.triangles };
  std::vector<std::pair<int, int>> pairs;
  ASSERT_TRUE(tcr::self_intersecting_pairs(repaired, pairs));
  EXPECT_TRUE(pairs.empty());
}

TEST(IntersectionRepair, AStepWithoutDefectsIsUntouched)
{
  const tcr::TriangleSurface s = tcr_test::two_sheets(1.0);
  std::vector<Eigen::Vector3d> after = s.points;
  for (std::size_t v = 81; v < after.size(); ++v)
  {
    after[v].z() += 0.3;
  }
  const std::vector<Eigen::Vector3d> stepped = after;
  tcr::IntersectionRepairReport report;
  tcr::repair_step_defects(s.triangles, s.points, after, tcr::IntersectionRepairOptions(), report);
  EXPECT_EQ(report.defects, 0);
  EXPECT_EQ(report.verticesDamped, 0);
  EXPECT_EQ(after, stepped);
}

TEST(IntersectionRepair, IntersectionsThatWereThereBeforeAreAllowed)
{
  tcr::TriangleSurface s = tcr_test::two_sheets(1.0);
  const int centre = 81 + 4 * 9 + 4;
  s.points[centre].z() = -0.5; // the surface already pierces itself
  std::vector<Eigen::Vector3d> after = s.points;
  after[81].z() = 1.1; // an unrelated move
  tcr::IntersectionRepairReport report;
  tcr::repair_step_defects(s.triangles, s.points, after, tcr::IntersectionRepairOptions(), report);
  EXPECT_EQ(report.defects, 0);
  EXPECT_GT(report.pairsAfter, 0);
  EXPECT_EQ(after[81].z(), 1.1);
}

TEST(IntersectionRepair, ASquashedTriangleIsADefect)
{
  const tcr::TriangleSurface s = tcr_test::flat_grid(5);
  std::vector<Eigen::Vector3d> after = s.points;
  const int centre = 2 * 5 + 2;
  after[centre] = after[centre + 1]; // every triangle at the edge centre - centre+1 collapses
  tcr::IntersectionRepairReport report;
  tcr::repair_step_defects(s.triangles, s.points, after, tcr::IntersectionRepairOptions(), report);
  EXPECT_GT(report.defects, 0);
  EXPECT_NE(after[centre], after[centre + 1]);
}

TEST(IntersectionRepair, KnownPairsBeforeALocalStepGiveTheSameRepair)
{
  // The surface already pierces itself at one vertex; a local step pushes two more through
  // and moves one harmlessly. Told the pairs before the step, the repair tests the moved
  // triangles only: the same repair, the same pairs after.
  tcr::TriangleSurface s = tcr_test::two_sheets(1.0);
  s.points[81 + 2 * 9 + 2].z() = -0.5;
  std::vector<std::pair<int, int>> before;
  ASSERT_TRUE(tcr::self_intersecting_pairs(s, before));
  ASSERT_FALSE(before.empty());
  std::vector<Eigen::Vector3d> step = s.points;
  step[81 + 4 * 9 + 4].z() = -0.5;
  step[81 + 6 * 9 + 5].z() = -0.4;
  step[81 + 80].z() = 1.2;
  std::vector<Eigen::Vector3d> full = step, local = step;
  tcr::IntersectionRepairReport fullReport, localReport;
  tcr::repair_step_defects(s.triangles, s.points, full, tcr::IntersectionRepairOptions(), fullReport);
  tcr::repair_step_defects(
    s.triangles, s.points, local, tcr::IntersectionRepairOptions(), localReport, &before);
  EXPECT_GT(fullReport.defects, 0);
  EXPECT_EQ(local, full);
  EXPECT_EQ(localReport.defects, fullReport.defects);
  EXPECT_EQ(localReport.verticesDamped, fullReport.verticesDamped);
  EXPECT_EQ(localReport.pairs, fullReport.pairs);
  EXPECT_EQ(localReport.pairs, before) << "only the pairs the surface had before are left";
  EXPECT_EQ(localReport.pairsAfter, static_cast<int>(before.size()));
}
