// Arcs, loops and face regions of section curves, on hand-made spheres and the paper's examples.
#include "io/contour_format.h"
#include "arrangement/cross_section_arrangement.h"
#include "core/selection_problem.h"
#include "test_support.h"
#include "validation/validate_cross_sections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{

// A circle of the unit sphere on the plane through `origin` with `normal`, counter-clockwise
// about the normal (inside on the left), `n` points starting at angle `phase`.
void add_circle(tcr::CrossSectionSet& set, const Eigen::Vector3d& origin,
  const Eigen::Vector3d& normal, double radius, int n, double phase = 0.1)
{
  tcr::Plane p;
  p.origin = origin;
  p.normal = normal.normalized();
  set.planes.push_back(p);
  Eigen::Vector3d u, v;
  tcr::plane_basis(p.normal, u, v);
  tcr::Curve c;
  c.plane = static_cast<int>(set.planes.size()) - 1;
  for (int i = 0; i < n; ++i)
  {
    const double t = phase + 2 * M_PI * i / n;
    c.points.push_back(origin + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  set.curves.push_back(c);
}

tcr::Arrangement arrange_validated(tcr::CrossSectionSet& set)
{
  set.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(set);
  EXPECT_TRUE(r.ok()) << r.first_error();
  tcr::Arrangement a;
  std::string error;
  EXPECT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error)) << error;
  return a;
}

// The checks every arrangement must pass, including the selection's own contract.
void check_consistent(const tcr::CrossSectionSet& set, const tcr::Arrangement& a)
{
  EXPECT_EQ(tcr::check_arrangement(set, a), "");
  double volume = 0.0;
  for (const tcr::ArrangementCell& c : a.cells.cells)
  {
    EXPECT_GT(c.volume, 0.0);
    volume += c.volume;
  }
  EXPECT_NEAR(volume, a.cells.box_volume(), 1e-9 * a.cells.box_volume());
  // Arc lengths add up to the curve lengths.
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    double curveLength = 0.0, arcLength = 0.0;
    const auto& pts = set.curves[c].points;
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
      curveLength += (pts[(i + 1) % pts.size()] - pts[i]).norm();
    }
    for (int arc : a.curves.curveArcs[c])
    {
      arcLength += a.curves.arcs[arc].length();
    }
    EXPECT_NEAR(arcLength, curveLength, 1e-9 * curveLength) << "curve " << c;
  }
  // Each face with arcs has regions of both labels only where an arc separates them.
  for (std::size_t f = 0; f < a.curves.faces.size(); ++f)
  {
    const tcr::FaceCurves& fc = a.curves.faces[f];
    ASSERT_FALSE(fc.regions.empty()) << "face " << f;
    int inside = 0;
    for (const tcr::FaceRegion& r : fc.regions)
    {
      inside += r.inside ? 1 : 0;
    }
    if (fc.arcs.empty())
    {
      EXPECT_EQ(fc.regions.size(), 1u);
    }
    else
    {
      EXPECT_GT(inside, 0) << "face " << f;
      EXPECT_LT(inside, static_cast<int>(fc.regions.size())) << "face " << f;
    }
  }
  tcr::SelectionProblem problem;
  tcr::to_selection_problem(a, problem);
  std::string message;
  // A cell with loops needs a candidate to be valid: give each the all-separate tile.
  for (tcr::SelectionCell& cell : problem.cells)
  {
    if (!cell.loops.empty())
    {
      tcr::TileCandidate t;
      for (std::size_t l = 0; l < cell.loops.size(); ++l)
      {
        t.groups.push_back({ static_cast<int>(l) });
      }
      cell.candidates.push_back(t);
    }
  }
  EXPECT_TRUE(tcr::validate_selection_problem(problem, message)) << message;
}

} // namespace

TEST(CurveArrangement, SphereCutByThreeOrthogonalPlanes)
{
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 48);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 1.0, 48, 0.37);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 48, 0.71);
  const tcr::Arrangement a = arrange_validated(set);
  ASSERT_EQ(a.cells.cells.size(), 8u);
  EXPECT_EQ(a.curves.arcs.size(), 12u);
  EXPECT_EQ(a.curves.vertices.size(), 6u);
  for (const auto& arcs : a.curves.curveArcs)
  {
    EXPECT_EQ(arcs.size(), 4u);
  }
  for (std::size_t c = 0; c < a.cells.cells.size(); ++c)
  {
    ASSERT_EQ(a.curves.cells[c].loops.size(), 1u) << "cell " << c;
    const tcr::Loop& loop = a.curves.cells[c].loops[0];
    EXPECT_EQ(loop.arcs.size(), 3u);
    // The loop turns from plane to plane at each of its three vertices.
    std::set<int> planes;
    for (int arc : loop.arcs)
    {
      planes.insert(a.curves.arcs[arc].plane);
    }
    EXPECT_EQ(planes.size(), 3u);
    EXPECT_EQ(loop.turns.size(), 3u);
  }
  for (const tcr::ArrangementVertex& v : a.curves.vertices)
  {
    EXPECT_EQ(v.planes.size(), 2u);
    EXPECT_NEAR(v.position.norm(), 1.0, 1e-2);
  }
  check_consistent(set, a);
  // Each quarter face with an arc has two regions: the inside one touches the centre.
  for (std::size_t f = 0; f < a.cells.faces.size(); ++f)
  {
    const tcr::FaceCurves& fc = a.curves.faces[f];
    if (fc.arcs.empty())
    {
      continue;
    }
    ASSERT_EQ(fc.regions.size(), 2u);
    for (const tcr::FaceRegion& r : fc.regions)
    {
      double closest = 1e9;
      for (const tcr::RegionStep& s : r.outer)
      {
        for (const Eigen::Vector3d& p : s.boundary)
        {
          closest = std::min(closest, p.norm());
        }
      }
      EXPECT_EQ(r.inside, closest < 1e-9) << "face " << f;
    }
  }
}

TEST(CurveArrangement, TwoOrthogonalPlanes)
{
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 40);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0.3, 0), 1.0, 33);
  const tcr::Arrangement a = arrange_validated(set);
  ASSERT_EQ(a.cells.cells.size(), 4u);
  EXPECT_EQ(a.curves.arcs.size(), 4u);
  for (const tcr::CellLoops& c : a.curves.cells)
  {
    ASSERT_EQ(c.loops.size(), 1u);
    EXPECT_EQ(c.loops[0].arcs.size(), 2u);
  }
  check_consistent(set, a);
}

TEST(CurveArrangement, CrossingPointsAlreadyCurveVertices)
{
  // Phase 0 puts vertices exactly on the other planes' lines.
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 32, 0.0);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 1.0, 32, 0.0);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 32, 0.0);
  const tcr::Arrangement a = arrange_validated(set);
  EXPECT_EQ(a.curves.arcs.size(), 12u);
  check_consistent(set, a);
}

TEST(CurveArrangement, ParallelPlanesGiveClosedArcsInTwoCells)
{
  tcr::CrossSectionSet set;
  for (double z : { -0.5, 0.0, 0.5 })
  {
    add_circle(set, Eigen::Vector3d(0, 0, z), Eigen::Vector3d::UnitZ(), std::sqrt(1 - z * z), 30);
  }
  const tcr::Arrangement a = arrange_validated(set);
  ASSERT_EQ(a.cells.cells.size(), 4u);
  ASSERT_EQ(a.curves.arcs.size(), 3u);
  for (const tcr::Arc& arc : a.curves.arcs)
  {
    EXPECT_TRUE(arc.closed());
  }
  int loops = 0;
  for (const tcr::CellLoops& c : a.curves.cells)
  {
    loops += static_cast<int>(c.loops.size());
    for (const tcr::Loop& l : c.loops)
    {
      EXPECT_EQ(l.arcs.size(), 1u);
    }
  }
  EXPECT_EQ(loops, 6);
  check_consistent(set, a);
  // The middle plane's face: outside region with a hole, inside region of the circle.
  const tcr::Arc& mid = a.curves.arcs[a.curves.curveArcs[1][0]];
  const tcr::FaceCurves& fc = a.curves.faces[mid.face];
  ASSERT_EQ(fc.regions.size(), 2u);
  EXPECT_FALSE(fc.regions[0].inside);
  EXPECT_EQ(fc.regions[0].holes.size(), 1u);
  EXPECT_TRUE(fc.regions[1].inside);
  EXPECT_EQ(fc.regions[1].closedArc, a.curves.curveArcs[1][0]);
}

TEST(CurveArrangement, NestedCurvesMakeNestedRegions)
{
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 40);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5, 40);
  set.planes.pop_back();
  set.curves.back().plane = 0;
  std::reverse(set.curves.back().points.begin(), set.curves.back().points.end()); // a hole
  const tcr::Arrangement a = arrange_validated(set);
  ASSERT_EQ(a.curves.arcs.size(), 2u);
  const tcr::FaceCurves& fc = a.curves.faces[a.curves.arcs[0].face];
  ASSERT_EQ(fc.regions.size(), 3u);
  EXPECT_FALSE(fc.regions[0].inside); // outside the annulus
  EXPECT_TRUE(fc.regions[1].inside != fc.regions[2].inside);
  check_consistent(set, a);
}

TEST(CurveArrangement, TouchingFromThePositiveSideIsNotASplit)
{
  // A triangle on z = 0 touching the line x = 0 (an empty plane) at one vertex from x > 0.
  tcr::CrossSectionSet set;
  tcr::Plane pz, px;
  px.normal = Eigen::Vector3d::UnitX();
  set.planes = { pz, px };
  tcr::Curve c;
  c.points = { Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 0, 0) };
  set.curves.push_back(c);
  tcr::Arrangement a;
  std::string error;
  ASSERT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error)) << error;
  EXPECT_EQ(a.curves.arcs.size(), 1u);
  EXPECT_TRUE(a.curves.arcs[0].closed());
  EXPECT_EQ(a.curves.touchingVertices, 1);
  check_consistent(set, a);
}

TEST(CurveArrangement, TouchingFromTheNegativeSideIsAnError)
{
  tcr::CrossSectionSet set;
  tcr::Plane pz, px;
  px.normal = Eigen::Vector3d::UnitX();
  set.planes = { pz, px };
  tcr::Curve c;
  c.points = { Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-1, 1, 0) };
  set.curves.push_back(c);
  tcr::Arrangement a;
  std::string error;
  EXPECT_FALSE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error));
  // Planes, curves and vertices counted from 1, as the validation and the files count them.
  EXPECT_NE(error.find("curve 1 on plane 1 touches the line where it meets plane 2 at its vertex 2"),
    std::string::npos)
    << error;
}

TEST(CurveArrangement, CrossingWithoutAVertexIsAnError)
{
  tcr::CrossSectionSet set;
  tcr::Plane pz, px;
  px.normal = Eigen::Vector3d::UnitX();
  set.planes = { pz, px };
  tcr::Curve c;
  c.points = { Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(0.2, 1, 0) };
  set.curves.push_back(c);
  tcr::Arrangement a;
  std::string error;
  EXPECT_FALSE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error));
  EXPECT_NE(error.find("curve 1 on plane 1 crosses plane 2 between its vertices 1 and 2 without a "
              "vertex"),
    std::string::npos)
    << error;
}

TEST(CurveArrangement, InconsistentLabelsAtACrossingAreReported)
{
  // Two circles crossing correctly, but one of them reversed without validation: the cell
  // loops cannot be oriented.
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 40);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 40);
  set.labelsExplicit = true;
  ASSERT_TRUE(tcr::validate_cross_sections(set).ok());
  std::reverse(set.curves[1].points.begin(), set.curves[1].points.end());
  tcr::Arrangement a;
  std::string error;
  EXPECT_FALSE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error));
  EXPECT_FALSE(error.empty());
}

TEST(CurveArrangement, ThreePlanesThroughOneLineMeetAtTriplePoints)
{
  // Pages of a book through the z axis: every circle passes through both poles, which lie on all
  // three planes; each of the 6 wedges has one loop of 2 arcs turning at the poles.
  tcr::CrossSectionSet set;
  for (int k = 0; k < 3; ++k)
  {
    const double t = k * M_PI / 3.0;
    add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d(std::cos(t), std::sin(t), 0), 1.0,
      36, 0.05);
  }
  const tcr::Arrangement a = arrange_validated(set);
  ASSERT_EQ(a.cells.cells.size(), 6u);
  EXPECT_EQ(a.curves.arcs.size(), 6u);
  ASSERT_EQ(a.curves.vertices.size(), 2u);
  for (const tcr::ArrangementVertex& v : a.curves.vertices)
  {
    EXPECT_EQ(v.planes.size(), 3u);
  }
  for (const tcr::CellLoops& c : a.curves.cells)
  {
    ASSERT_EQ(c.loops.size(), 1u);
    EXPECT_EQ(c.loops[0].arcs.size(), 2u);
  }
  check_consistent(set, a);
}

TEST(CurveArrangement, NearlyParallelCrossingPlanes)
{
  // Two circles on planes 1e-3 rad apart crossing through the sphere's centre.
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 64);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 0, 1), 1.0, 64, 0.3);
  const tcr::Arrangement a = arrange_validated(set);
  ASSERT_EQ(a.cells.cells.size(), 4u);
  EXPECT_EQ(a.curves.arcs.size(), 4u);
  check_consistent(set, a);
}

class PaperExample : public ::testing::TestWithParam<const char*>
{
};

TEST_P(PaperExample, ArrangesConsistently)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, GetParam());
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_contour(path, set, &error)) << error;
  const tcr::ValidationReport r = tcr::validate_cross_sections(set);
  ASSERT_TRUE(r.ok()) << r.first_error();
  tcr::Arrangement a;
  ASSERT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error)) << error;
  EXPECT_GE(a.cells.cells.size(), set.planes.size() + 1);
  check_consistent(set, a);
}

INSTANTIATE_TEST_SUITE_P(CycleGrouping, PaperExample,
  ::testing::Values("chick_dense.contour", "chick_sparse.contour", "hand_dense.contour",
    "hand_sparse.contour", "hip.contour", "knot.contour", "mug.contour", "vertebrae.contour"),
  [](const ::testing::TestParamInfo<const char*>& info)
  {
    std::string s = info.param;
    return s.substr(0, s.find('.'));
  });
