// Validation and repair: each defect the foundation issue lists, on hand-made sets.
#include "validation/validate_cross_sections.h"

#include "io/cross_section_io.h"
#include "arrangement/cross_section_arrangement.h"
#include "exploration/face_triangulation.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"
#include "pipeline_test_inputs.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
using tcr::CrossSectionSet;
using tcr::Severity;

// A circle of `n` points on the plane through `center` spanned by unit vectors e1, e2,
// counter-clockwise seen from e1 x e2. Vertex 0 is at center + r e1.
std::vector<Eigen::Vector3d> circle(const Eigen::Vector3d& center, const Eigen::Vector3d& e1,
  const Eigen::Vector3d& e2, double r, int n, double phase = 0.0)
{
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i)
  {
    const double a = phase + 2.0 * M_PI * i / n;
    pts.push_back(center + r * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  return pts;
}

int add_plane(CrossSectionSet& s, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal)
{
  s.planes.push_back({ origin, normal });
  return static_cast<int>(s.planes.size()) - 1;
}

void add_curve(CrossSectionSet& s, int plane, std::vector<Eigen::Vector3d> pts)
{
  tcr::Curve c;
  c.plane = plane;
  c.points = std::move(pts);
  s.curves.push_back(std::move(c));
}

// Planes z = 0 (plane 0) and x = 0 (plane 1), which cross along the y axis.
CrossSectionSet axis_planes()
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  return s;
}

// Whether the arrangement of `s` builds, with its error when it does not.
::testing::AssertionResult arranges(const CrossSectionSet& s)
{
  tcr::Arrangement arrangement;
  std::string error;
  if (tcr::build_arrangement(s, tcr::ArrangementOptions(), arrangement, error))
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << error;
}

bool has(const tcr::ValidationReport& r, const std::string& code, Severity s)
{
  for (const tcr::Finding& f : r.findings)
  {
    if (f.code == code && f.severity == s)
    {
      return true;
    }
  }
  return false;
}

const tcr::Finding* find(const tcr::ValidationReport& r, const std::string& code)
{
  for (const tcr::Finding& f : r.findings)
  {
    if (f.code == code)
    {
      return &f;
    }
  }
  return nullptr;
}

// The unit sphere cut by z = 0 and by x = 0 (phase keeps vertices off the common y axis).
CrossSectionSet sphere_two_planes(double shift = 0.0, double phase = 0.1)
{
  CrossSectionSet s;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  add_plane(s, Eigen::Vector3d::Zero(), Z);
  add_plane(s, Eigen::Vector3d::Zero(), X);
  add_curve(s, 0, circle(Eigen::Vector3d::Zero(), X, Y, 1.0, 64, phase));
  add_curve(s, 1, circle(Eigen::Vector3d(0, shift, 0), Y, Z, 1.0, 64, phase));
  return s;
}
}

TEST(ValidateCrossSections, AgreeingCrossingPlanesGetSharedCrossingPoints)
{
  CrossSectionSet s = sphere_two_planes();
  const std::size_t before = s.vertex_count();
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  // The y axis meets each circle twice; each crossing lands in both curves once.
  EXPECT_GE(s.vertex_count(), before);
  int shared = 0;
  for (const Eigen::Vector3d& p : s.curves[0].points)
  {
    for (const Eigen::Vector3d& q : s.curves[1].points)
    {
      shared += p == q ? 1 : 0; // exactly the same coordinates
    }
  }
  EXPECT_EQ(shared, 2);
  for (const Eigen::Vector3d& p : s.curves[0].points)
  {
    if (std::abs(p.x()) < 1e-12)
    {
      EXPECT_EQ(p.z(), 0.0);
      EXPECT_NEAR(std::abs(p.y()), 1.0, 1e-2);
    }
  }
}

// Every repair that changes the user's curves is reported with its numbers (a warning naming
// how many points were inserted, how many vertices moved and how far at most); a second run,
// which changes nothing, reports nothing.
TEST(ValidateCrossSections, CrossingRepairIsReportedWithItsNumbers)
{
  CrossSectionSet s = sphere_two_planes();
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  ASSERT_GT(r.crossingPointsInserted + r.verticesMoved, 0);
  const tcr::Finding* repair = nullptr;
  for (const tcr::Finding& f : r.findings)
  {
    repair = f.code == "crossing-repair" ? &f : repair;
  }
  ASSERT_NE(repair, nullptr);
  EXPECT_EQ(repair->severity, tcr::Severity::Warning);
  EXPECT_NE(repair->message.find(std::to_string(r.crossingPointsInserted) + " crossing points"),
    std::string::npos) << repair->message;
  EXPECT_NE(repair->message.find(std::to_string(r.verticesMoved) + " curve vertices"),
    std::string::npos) << repair->message;
  EXPECT_LE(r.largestMove, 1e-3 * r.diagonal); // within the snap radius
  const tcr::ValidationReport again = tcr::validate_cross_sections(s);
  for (const tcr::Finding& f : again.findings)
  {
    EXPECT_NE(f.code, "crossing-repair") << f.message;
  }
}

TEST(ValidateCrossSections, SecondRunInsertsNothing)
{
  CrossSectionSet s = sphere_two_planes();
  ASSERT_TRUE(tcr::validate_cross_sections(s).ok());
  const CrossSectionSet once = s;
  const tcr::ValidationReport again = tcr::validate_cross_sections(s);
  ASSERT_TRUE(again.ok()) << again.first_error();
  EXPECT_EQ(again.crossingPointsInserted, 0);
  ASSERT_EQ(s.curves.size(), once.curves.size());
  for (std::size_t c = 0; c < s.curves.size(); ++c)
  {
    ASSERT_EQ(s.curves[c].points.size(), once.curves[c].points.size());
    for (std::size_t i = 0; i < s.curves[c].points.size(); ++i)
    {
      EXPECT_LT((s.curves[c].points[i] - once.curves[c].points[i]).norm(), 1e-12);
    }
  }
}

TEST(ValidateCrossSections, VertexExactlyOnTheCrossingLineIsSharedNotDuplicated)
{
  // Phase 0 puts vertices 16 and 48 of the first circle exactly on the y axis.
  CrossSectionSet s = sphere_two_planes(0.0, 0.0);
  const std::size_t before0 = s.curves[0].points.size();
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_EQ(s.curves[0].points.size(), before0);
}

TEST(ValidateCrossSections, DisagreeingPlanesAreRefusedNamingBoth)
{
  CrossSectionSet s = sphere_two_planes(0.3);
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_FALSE(r.ok());
  const tcr::Finding* f = find(r, "crossing-mismatch");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->plane, 0);
  EXPECT_EQ(f->otherPlane, 1);
  EXPECT_NE(f->message.find("planes 1 and 2"), std::string::npos) << f->message;
  EXPECT_NE(f->message.find("tolerance"), std::string::npos) << f->message;
}

TEST(ValidateCrossSections, SmallDisagreementIsSnappedWithAWarning)
{
  CrossSectionSet s = sphere_two_planes(0.01); // 0.3% of the box diagonal
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_TRUE(has(r, "crossing-snapped", Severity::Warning));
}

TEST(ValidateCrossSections, CurveOnlyOnOnePlaneOfACrossingIsRefused)
{
  CrossSectionSet s = sphere_two_planes();
  s.curves.pop_back(); // plane x = 0 now says "all outside"
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  EXPECT_TRUE(has(r, "crossing-mismatch", Severity::Error));
}

TEST(ValidateCrossSections, NaNIsNamed)
{
  CrossSectionSet s = sphere_two_planes();
  s.curves[1].points[5].y() = std::nan("");
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  const tcr::Finding* f = find(r, "not-finite");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->curve, 1);
  EXPECT_EQ(f->vertex, 5);
  EXPECT_FALSE(r.ok());
}

TEST(ValidateCrossSections, OffPlanePointIsNamedAndSmallResidualsAreProjected)
{
  CrossSectionSet s = sphere_two_planes();
  s.curves[0].points[7].z() = 1e-6; // within tolerance: projected
  tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  for (const Eigen::Vector3d& p : s.curves[0].points)
  {
    EXPECT_EQ(p.z(), 0.0);
  }
  s = sphere_two_planes();
  s.curves[0].points[7].z() = 0.2;
  r = tcr::validate_cross_sections(s);
  const tcr::Finding* f = find(r, "off-plane");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->vertex, 7);
  EXPECT_NE(f->message.find("vertex 8 of curve 1"), std::string::npos) << f->message;
}

TEST(ValidateCrossSections, DuplicatePointsAreRemovedWithAWarning)
{
  CrossSectionSet s = sphere_two_planes();
  s.curves[0].points.insert(s.curves[0].points.begin() + 3, s.curves[0].points[3]);
  s.curves[0].points.push_back(s.curves[0].points.front()); // closing point repeated
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_TRUE(has(r, "duplicate-points", Severity::Warning));
  EXPECT_GE(s.curves[0].points.size(), 64u);
  EXPECT_LE(s.curves[0].points.size(), 66u); // 64 + at most two crossing points
}

TEST(ValidateCrossSections, FewerThanThreeDistinctPoints)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  add_curve(s, 0, { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 0, 0, 0 } });
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  EXPECT_TRUE(has(r, "too-few-points", Severity::Error));
}

TEST(ValidateCrossSections, SelfIntersectingCurve)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  add_curve(s, 0, { { 0, 0, 0 }, { 2, 2, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }); // a bow tie
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  const tcr::Finding* f = find(r, "self-intersection");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->curve, 0);
}

TEST(ValidateCrossSections, CurveFoldingBackOnItself)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  add_curve(s, 0, { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 } }); // spike at (2,0)
  EXPECT_TRUE(has(tcr::validate_cross_sections(s), "self-intersection", Severity::Error));
}

TEST(ValidateCrossSections, CrossingCurvesOnOnePlane)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  add_curve(s, 0, circle({ 0, 0, 0 }, X, Y, 1.0, 32));
  add_curve(s, 0, circle({ 1.2, 0, 0 }, X, Y, 1.0, 32));
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  const tcr::Finding* f = find(r, "curves-cross"); // r outlives f
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->curve, 0);
  EXPECT_EQ(f->otherCurve, 1);
}

TEST(ValidateCrossSections, NestingDecidesOrientationWhenLabelsAreImplicit)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  add_curve(s, 0, circle({ 0, 0, 0 }, X, -Y, 2.0, 32)); // outer, clockwise: wrong
  add_curve(s, 0, circle({ 0, 0, 0 }, X, Y, 1.0, 32));  // hole, counter-clockwise: wrong
  add_curve(s, 0, circle({ 0, 0, 0 }, X, Y, 0.5, 32));  // island in the hole: right
  s.labelsExplicit = false;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_EQ(r.warnings(), 2);
  EXPECT_GT(tcr::signed_area(s.planes[0], s.curves[0]), 0);
  EXPECT_LT(tcr::signed_area(s.planes[0], s.curves[1]), 0);
  EXPECT_GT(tcr::signed_area(s.planes[0], s.curves[2]), 0);
}

TEST(ValidateCrossSections, ExplicitLabelsThatContradictNestingAreRefused)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  add_curve(s, 0, circle({ 0, 0, 0 }, X, Y, 2.0, 32));
  add_curve(s, 0, circle({ 0, 0, 0 }, X, Y, 1.0, 32)); // labelled as enclosing inside: wrong
  s.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  const tcr::Finding* f = find(r, "inconsistent-labels");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->curve, 1);
  EXPECT_NE(f->message.find("inside curve 1"), std::string::npos) << f->message;
}

TEST(ValidateCrossSections, CoincidentPlanesWithCurvesAreRefused)
{
  CrossSectionSet s = sphere_two_planes();
  add_plane(s, Eigen::Vector3d(0, 0, 1e-9), -Eigen::Vector3d::UnitZ());
  add_curve(s, 2, circle({ 0, 0, 0 }, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 0.5, 16));
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  const tcr::Finding* f = find(r, "coincident-planes"); // r outlives f
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->plane, 0);
  EXPECT_EQ(f->otherPlane, 2);
}

TEST(ValidateCrossSections, BadIndicesAndLabels)
{
  CrossSectionSet s = sphere_two_planes();
  s.curves[1].plane = 7;
  s.curves[0].label = 0;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  EXPECT_TRUE(has(r, "bad-plane-index", Severity::Error));
  EXPECT_TRUE(has(r, "bad-label", Severity::Error));
}

TEST(ValidateCrossSections, ParallelPlanesNeedNoAgreement)
{
  CrossSectionSet s;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  add_plane(s, { 0, 0, 0 }, Z);
  add_plane(s, { 0, 0, 1 }, Z);
  add_curve(s, 0, circle({ 0, 0, 0 }, X, Y, 1.0, 16));
  add_curve(s, 1, circle({ 5, 0, 1 }, X, Y, 0.2, 16));
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  EXPECT_TRUE(r.ok()) << r.first_error();
  EXPECT_EQ(r.crossingPointsInserted, 0);
}

TEST(ValidateCrossSections, ThreePlanesThroughOneLineShareOnePointPerCrossing)
{
  // The unit sphere cut by three planes through the z axis (pages of a book): every circle
  // meets the axis at the poles, which all three pairs of planes must place as one point.
  CrossSectionSet s;
  const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
  const double angles[] = { 0.0, M_PI / 3, 2 * M_PI / 3 };
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d e(std::cos(angles[k]), std::sin(angles[k]), 0.0);
    add_plane(s, Eigen::Vector3d::Zero(), e.cross(Z));
    add_curve(s, k, circle(Eigen::Vector3d::Zero(), e, Z, 1.0, 40, 0.05));
  }
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  for (const tcr::Curve& c : s.curves)
  {
    int poles = 0;
    const std::size_t n = c.points.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      EXPECT_GT((c.points[i] - c.points[(i + 1) % n]).norm(), 1e-6) << "near-duplicate vertex";
      if (std::abs(c.points[i].x()) < 1e-12 && std::abs(c.points[i].y()) < 1e-12)
      {
        ++poles;
      }
    }
    EXPECT_EQ(poles, 2);
  }
  // The poles are the same coordinates in all three curves.
  std::vector<Eigen::Vector3d> poles;
  for (const Eigen::Vector3d& p : s.curves[0].points)
  {
    if (std::abs(p.x()) < 1e-12 && std::abs(p.y()) < 1e-12)
    {
      poles.push_back(p);
    }
  }
  for (const tcr::Curve& c : s.curves)
  {
    for (const Eigen::Vector3d& pole : poles)
    {
      EXPECT_NE(std::find(c.points.begin(), c.points.end(), pole), c.points.end());
    }
  }
}

namespace
{
// Whether any two curves of plane 0 (or one curve with itself) still meet: validation's own
// verdict after repair.
bool simple_after_repair(CrossSectionSet& s)
{
  tcr::ValidationOptions check;
  check.repair = false;
  CrossSectionSet copy = s;
  const tcr::ValidationReport r = tcr::validate_cross_sections(copy, check);
  return !has(r, "self-intersection", Severity::Error) && !has(r, "curves-cross", Severity::Error);
}

// A unit 64-gon on z = 0 whose vertex 10 becomes a curl that crosses itself: in (t, n)
// coordinates about that vertex (t along the next edge, n outward) the curve runs (0,0) (2h,0)
// (2h,reach) (h,reach) (h,-h) and on, so that segment (h,reach)-(h,-h) crosses (0,0)-(2h,0).
CrossSectionSet circle_with_curl(double h, double reach)
{
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  std::vector<Eigen::Vector3d> pts =
    circle(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1.0, 64);
  const Eigen::Vector3d a = pts[10];
  const Eigen::Vector3d t = (pts[11] - a).normalized(), n = a.normalized();
  const std::vector<Eigen::Vector3d> loop = { a, a + 2 * h * t, a + 2 * h * t + reach * n,
    a + h * t + reach * n, a + h * t - h * n };
  pts.erase(pts.begin() + 10);
  pts.insert(pts.begin() + 10, loop.begin(), loop.end());
  add_curve(s, 0, pts);
  return s;
}
}

TEST(ValidateCrossSections, SmallSelfCrossingLoopIsCutOffWithAWarning)
{
  // A 64-gon with a little curl at vertex 10 (a mouse slip), ~1 % of the length.
  const double h = 0.02;
  CrossSectionSet s = circle_with_curl(h, h);
  {
    CrossSectionSet raw = s;
    tcr::ValidationOptions check;
    check.repair = false;
    ASSERT_TRUE(has(tcr::validate_cross_sections(raw, check), "self-intersection", Severity::Error))
      << "the fixture must cross itself";
  }
  const std::size_t before = s.curves[0].points.size();
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  const tcr::Finding* f = find(r, "small-loop");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_NE(f->message.find("curve 1 on plane 1 crosses itself near"), std::string::npos)
    << f->message;
  EXPECT_LT(s.curves[0].points.size(), before);
  EXPECT_GT(s.curves[0].points.size(), 60u);
  EXPECT_TRUE(simple_after_repair(s));
  EXPECT_GT(tcr::signed_area(s.planes[0], s.curves[0]), 3.0);
}

TEST(ValidateCrossSections, ASpikeLoopOfFewVerticesIsCutOffEvenWhenLong)
{
  // Jitter's spikes run out and back: a 64-gon (edges 0.098) whose vertex 10 becomes a spike
  // reaching 0.4 out; the loop it closes holds 3 of the 68 vertices (under 5 % of them) and
  // about 12 % of the length (over the 5 % the length rule allows).
  const double h = 0.02;
  CrossSectionSet s = circle_with_curl(h, 0.4);
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  const tcr::Finding* f = find(r, "small-loop");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->message.find("the largest 3 vertices"), std::string::npos) << f->message;
  EXPECT_TRUE(simple_after_repair(s));
  // The spike is gone: no vertex left farther out than the circle's own.
  for (const Eigen::Vector3d& p : s.curves[0].points)
  {
    EXPECT_LT(p.norm(), 1.0 + 2.5 * h);
  }
}

TEST(ValidateCrossSections, LargeSelfCrossingIsStillAnError)
{
  // A figure eight: both loops are half the curve.
  CrossSectionSet s;
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  std::vector<Eigen::Vector3d> eight;
  for (int i = 0; i < 64; ++i)
  {
    const double t = 2.0 * M_PI * i / 64 + 0.01;
    eight.emplace_back(std::sin(t), std::sin(t) * std::cos(t), 0.0);
  }
  add_curve(s, 0, eight);
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  EXPECT_TRUE(has(r, "self-intersection", Severity::Error));
  EXPECT_EQ(find(r, "small-loop"), nullptr);
}

TEST(ValidateCrossSections, TouchingCurvesAreMovedApartWithAWarning)
{
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  // 1. Two lobes sharing a vertex (as a .csl component list sharing an index gives them).
  // 2. A vertex of one curve on the middle of the other's segment.
  // 3. A hole touching its outer curve from inside.
  // 4. A lobe touching a curve whose far side comes back close under the touching vertex: of
  //    the two sides to move to, the one with more room would make the curve cross itself.
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> cases = {
    { { { -1, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 }, { -0.5, -0.08, 0 }, { -0.5, -1, 0 },
        { -1.5, -1, 0 }, { -1.5, 0.5, 0 } },
      { { 0, 0, 0 }, { 0.3, 1, 0 }, { -0.3, 1, 0 } } },
    { { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 } },
      { { 2, 2, 0 }, { 4, 2, 0 }, { 4, 4, 0 }, { 2, 4, 0 } } },
    { { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 } },
      { { 2, 1, 0 }, { 4, 0, 0 }, { 4, 2, 0 } } },
    { circle(Eigen::Vector3d::Zero(), X, Y, 2.0, 48),
      { { 2, 0, 0 }, { 1, 0.5, 0 }, { 1, -0.5, 0 } } },
  };
  for (std::size_t k = 0; k < cases.size(); ++k)
  {
    CrossSectionSet s;
    add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
    for (const auto& curve : cases[k])
    {
      add_curve(s, 0, curve);
    }
    const tcr::ValidationReport r = tcr::validate_cross_sections(s);
    ASSERT_TRUE(r.ok()) << "case " << k << ": " << r.first_error();
    const tcr::Finding* f = find(r, "touching-curves");
    ASSERT_NE(f, nullptr) << "case " << k;
    EXPECT_EQ(f->severity, Severity::Warning);
    EXPECT_NE(f->message.find("curves 1 and 2 on plane 1 touch near"), std::string::npos)
      << f->message;
    EXPECT_NE(f->message.find("moved apart"), std::string::npos) << f->message;
    EXPECT_TRUE(simple_after_repair(s)) << "case " << k;
    // The move is small against the curves (orientation repair may have reversed a curve, so
    // each original point is matched to the nearest repaired one).
    double moved = 0.0;
    for (std::size_t c = 0; c < 2; ++c)
    {
      ASSERT_EQ(s.curves[c].points.size(), cases[k][c].size());
      for (const Eigen::Vector3d& x : cases[k][c])
      {
        double nearest = 1e300;
        for (const Eigen::Vector3d& y : s.curves[c].points)
        {
          nearest = std::min(nearest, (x - y).norm());
        }
        moved = std::max(moved, nearest);
      }
    }
    EXPECT_GT(moved, 0.0);
    EXPECT_LE(moved, 0.21) << "case " << k << ": a tenth of the edges there";
  }
}

TEST(ValidateCrossSections, EachLabelIsNestedAndCrossedOnItsOwn)
{
  // Plane z = 0: label 1 a disc of radius 1 around the origin, label 2 a disc of radius 0.3
  // around (3, 0): each is outermost for its own label. Plane x = 3 crosses only label 2's
  // disc; its curve there is label 2 and agrees with it. The label-1 disc is not inside any
  // label-2 curve and must not be taken for a hole.
  CrossSectionSet s;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  add_plane(s, Eigen::Vector3d::Zero(), Z);
  add_plane(s, Eigen::Vector3d(3, 0, 0), X);
  add_curve(s, 0, circle(Eigen::Vector3d::Zero(), X, Y, 1.0, 32, 0.1));
  add_curve(s, 0, circle(Eigen::Vector3d(3, 0, 0), X, Y, 0.3, 32, 0.1));
  s.curves[1].label = 2;
  add_curve(s, 1, circle(Eigen::Vector3d(3, 0, 0), Y, Z, 0.3, 32, 0.1));
  s.curves[2].label = 2;
  s.labelsExplicit = true;
  tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_GT(r.crossingPointsInserted, 0);

  // A label-2 curve around the label-1 disc is another material's outline, not its hole:
  // both stay counter-clockwise.
  CrossSectionSet nested;
  add_plane(nested, Eigen::Vector3d::Zero(), Z);
  add_curve(nested, 0, circle(Eigen::Vector3d::Zero(), X, Y, 2.0, 32));
  add_curve(nested, 0, circle(Eigen::Vector3d::Zero(), X, Y, 1.0, 32));
  nested.curves[0].label = 2;
  nested.labelsExplicit = true;
  r = tcr::validate_cross_sections(nested);
  EXPECT_TRUE(r.ok()) << r.first_error();

  // But label 1 on plane z = 0 disagreeing with a label-1 curve on x = 0.5 is a mismatch,
  // whatever label 2 does there.
  CrossSectionSet mismatch = s;
  mismatch.planes[1].origin = Eigen::Vector3d(0.5, 0, 0);
  mismatch.curves[2].points = circle(Eigen::Vector3d(0.5, 0, 0), Y, Z, 0.3, 32, 0.1);
  mismatch.curves[2].label = 1;
  r = tcr::validate_cross_sections(mismatch);
  EXPECT_TRUE(has(r, "crossing-mismatch", Severity::Error));
}

TEST(ValidateCrossSections, CrossingSidesAreTheArrangementsAndSurviveAFileRoundTrip)
{
  // Two generated sets the soak test found (Docs/Robustness.md). In both, a curve runs along a
  // crossing line for a stretch, and validation used to break the tie of a vertex on the line
  // towards the other side than the arrangement does: the first set then passed validation and
  // failed in the arrangement ("the loop ... does not continue"); the second, once written and
  // read back (its planes from the file's equations, so its snapped vertices a rounding off the
  // line), failed validation with a sliver interval. Sides now follow the arrangement's rule.
  struct Case
  {
    const char* shape;
    const char* spec;
    double resolution;
  };
  for (const Case& c : { Case{ "genus3", "parallel:2:0.580,0.801,0.148+oblique:4:12052", 0.0113 },
         Case{ "genus3", "oblique:7:62865", 0.0104 } })
  {
    tcr::SliceOptions options;
    options.relativeResolution = c.resolution;
    std::string error;
    const tcr::CrossSectionSet set =
      tcr::generate_cross_sections(tcr::make_shape(c.shape), c.spec, options, &error);
    ASSERT_TRUE(error.empty()) << c.spec << ": " << error;
    tcr::CrossSectionSet again = set;
    const tcr::ValidationReport r = tcr::validate_cross_sections(again);
    ASSERT_TRUE(r.ok()) << c.spec << ": " << r.first_error();
    tcr::Arrangement arrangement;
    ASSERT_TRUE(tcr::build_arrangement(again, tcr::ArrangementOptions(), arrangement, error))
      << c.spec << ": " << error;
    for (const char* ext : { ".contour", ".csl" })
    {
      const std::string path = tcr_test::temporary_folder() + "/set" + ext;
      ASSERT_TRUE(tcr::write_cross_sections(set, path, &error)) << error;
      tcr::CrossSectionSet read;
      ASSERT_TRUE(tcr::read_cross_sections({ path }, read, &error)) << error;
      const tcr::ValidationReport rr = tcr::validate_cross_sections(read);
      ASSERT_TRUE(rr.ok()) << c.spec << ext << ": " << rr.first_error();
      ASSERT_TRUE(tcr::build_arrangement(read, tcr::ArrangementOptions(), arrangement, error))
        << c.spec << ext << ": " << error;
    }
  }
}

TEST(ValidateCrossSections, ASliverPokeAcrossACrossingLineIsMovedBack)
{
  // Plane z = 0 holds a curve whose one vertex pokes 0.0005 across the line x = 0 (where plane
  // x = 0 crosses it), a sliver of inside 0.0002 long that the other plane's curve, away from
  // the line, does not have: noise, not a disagreement.
  CrossSectionSet s;
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  add_plane(s, Eigen::Vector3d::Zero(), Z);
  add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  add_curve(s, 0, { { -2, -1, 0 }, { -1, -1, 0 }, { -1, -0.2, 0 }, { 0.0005, 0, 0 },
                    { -1, 0.2, 0 }, { -1, 1, 0 }, { -2, 1, 0 } });
  add_curve(s, 1, circle(Eigen::Vector3d(0, 5, 3), Y, Z, 1.0, 32));
  s.labelsExplicit = true;
  {
    CrossSectionSet raw = s;
    tcr::ValidationOptions check;
    check.repair = false;
    EXPECT_TRUE(has(tcr::validate_cross_sections(raw, check), "crossing-mismatch", Severity::Error));
  }
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  const tcr::Finding* f = find(r, "crossing-sliver");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->message.find("a curve on plane 1 crosses the line where it meets plane 2"),
    std::string::npos)
    << f->message;
  EXPECT_LT(s.curves[0].points[3].x(), 0.0) << "the poke is back on its neighbours' side";
  EXPECT_GT(s.curves[0].points[3].x(), -0.01) << "by a small move";
  EXPECT_EQ(r.verticesMoved, 1);
  EXPECT_TRUE(arranges(s));
}

namespace
{
int count_findings(const tcr::ValidationReport& r, const std::string& code)
{
  return static_cast<int>(std::count_if(r.findings.begin(), r.findings.end(),
    [&](const tcr::Finding& f) { return f.code == code; }));
}

// Plane z = 0 with a curve on the negative side of plane x = 0 whose two vertices graze
// across the line x = 0 (the y axis) at y = -0.1 and 0.1, 0.004 deep: a poke 0.23 long.
void add_grazing_curve(CrossSectionSet& s)
{
  add_curve(s, 0, { { -2, -1, 0 }, { -1, -1, 0 }, { -0.05, -0.3, 0 }, { 0.004, -0.1, 0 },
                    { 0.004, 0.1, 0 }, { -0.05, 0.3, 0 }, { -1, 1, 0 }, { -2, 1, 0 } });
}
} // namespace

TEST(ValidateCrossSections, AShallowPokeLongerThanTheSnapRadiusIsMovedBack)
{
  // A curve grazing another plane's line at a small angle crosses it over a stretch many times
  // its depth: here 0.23 along the line (28 snap radii of this set) and 0.004 deep (half of
  // one), where plane x = 0's curve stays away from the line. Noise, not a disagreement.
  CrossSectionSet s = axis_planes();
  add_grazing_curve(s);
  add_curve(s, 1, circle(Eigen::Vector3d(0, 5, 3), Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ(), 1.0, 32));
  s.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_EQ(count_findings(r, "crossing-sliver"), 1);
  EXPECT_LT(s.curves[0].points[3].x(), 0.0);
  EXPECT_LT(s.curves[0].points[4].x(), 0.0);
  EXPECT_GT(s.curves[0].points[3].x(), -0.01) << "by a small move";
  EXPECT_EQ(s.curves[0].points[3].y(), -0.1) << "across the line only";
  tcr::Arrangement arrangement;
  std::string error;
  EXPECT_TRUE(tcr::build_arrangement(s, tcr::ArrangementOptions(), arrangement, error)) << error;

  // Deeper than the sliver tolerance (1 % of the diagonal) it is a disagreement.
  CrossSectionSet deep = s;
  deep.curves[0].points[3].x() = deep.curves[0].points[4].x() = 0.2;
  EXPECT_TRUE(has(tcr::validate_cross_sections(deep), "crossing-mismatch", Severity::Error));
}

TEST(ValidateCrossSections, PokesOnBothPlanesAreMovedBackTogether)
{
  // Noise on both planes: plane z = 0's curve grazes the y axis near y = 0, plane x = 0's near
  // y = 3, each where the other plane has nothing. Either plane's pokes alone leave the two
  // planes disagreeing; both together make them agree (no crossing at all).
  CrossSectionSet s = axis_planes();
  add_grazing_curve(s);
  add_curve(s, 1, { { 0, 2.7, 0.05 }, { 0, 2.9, -0.004 }, { 0, 3.1, -0.004 }, { 0, 3.3, 0.05 },
                    { 0, 4, 1 }, { 0, 3, 2 }, { 0, 2, 1 } });
  s.labelsExplicit = true;
  {
    CrossSectionSet raw = s;
    tcr::ValidationOptions check;
    check.repair = false;
    EXPECT_TRUE(has(tcr::validate_cross_sections(raw, check), "crossing-mismatch", Severity::Error));
  }
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_EQ(count_findings(r, "crossing-sliver"), 2);
  EXPECT_LT(s.curves[0].points[3].x(), 0.0);
  EXPECT_GE(s.curves[1].points[1].z(), 0.0) << "back on its neighbours' (positive) side";
  EXPECT_GE(s.curves[1].points[2].z(), 0.0);
  EXPECT_TRUE(arranges(s));
}

TEST(ValidateCrossSections, OfThreeCrossingsCloseTogetherThePokeIsThePairTheOtherPlaneLeaves)
{
  // Plane z = 0's curve grazes the y axis from y = -1.3 to -0.9 and crosses it three times
  // there (y = -1.22, -1.10, -0.95), both pairs shallow and short enough to be a poke; plane
  // x = 0's curve crosses it once there, at y = -1.2. Only dropping the second pair makes the
  // planes agree; pairing the crossings in order from the start (the first two) left them
  // apart, and the set was refused.
  CrossSectionSet s = axis_planes();
  add_curve(s, 0, { { -2, -1.6, 0 }, { -0.05, -1.6, 0 }, { 0.003, -1.2, 0 }, { -0.003, -0.995, 0 },
                    { 0.003, -0.9, 0 }, { 1, -0.5, 0 }, { 1, 1.2, 0 }, { -2, 0.8, 0 } });
  const double top = 1.2 - 0.4 / 3.0; // where plane z = 0's curve crosses the axis above
  add_curve(s, 1, { { 0, -1.2, -0.5 }, { 0, top, -0.5 }, { 0, top, 0.5 }, { 0, -1.2, 0.5 } });
  s.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_EQ(count_findings(r, "crossing-sliver"), 1);
  // The shared crossing below is the two planes' midpoint, about -1.211, not near -0.95.
  const auto shared_below = [](const tcr::Curve& c) {
    for (const Eigen::Vector3d& p : c.points)
    {
      if (p.x() == 0.0 && p.z() == 0.0 && p.y() < 0.0)
      {
        return p.y();
      }
    }
    return 0.0;
  };
  EXPECT_NEAR(shared_below(s.curves[0]), -1.211, 0.01);
  EXPECT_EQ(shared_below(s.curves[0]), shared_below(s.curves[1]));
  EXPECT_GE(s.curves[0].points[3].x(), 0.0) << "the middle vertex moved back across the line";
  EXPECT_TRUE(arranges(s));
}

TEST(ValidateCrossSections, ACurveRunningAlongTheLineIsReroutedThroughTheSharedCrossing)
{
  // From a torus on 8 oblique planes jittered by 0.2 mm: plane z = 0's curve crosses the y axis
  // at y = -2.64 and then runs along it just off it (x = 0.001-0.06) to y = -3.97; plane
  // x = 0's curve comes down onto the axis near y = -2.92 and crosses it at y = -3.09. A detour
  // from either curve's crossing to a point more than a little way towards the other's meets
  // the curve's own next segments, and no move of the crossing segment's ends avoids that:
  // the set was refused ("intersects itself ... after the crossing points were snapped").
  // Rerouting a curve through the shared point, without the vertices next to the line it
  // passes under, keeps both simple.
  CrossSectionSet s = axis_planes();
  add_curve(s, 0, { { -0.45, -1.84, 0 }, { 0.0128, -2.66, 0 }, { 0.0011, -2.75, 0 },
                    { 0.0375, -3.59, 0 }, { 0.058, -3.97, 0 }, { 0.229, -3.82, 0 },
                    { 0.69, -4.30, 0 }, { 30, -5, 0 }, { 30, 3, 0 }, { -0.5, 2, 0 }, { -1, 0, 0 } });
  add_curve(s, 1, { { 0, -1.82, 0.907 }, { 0, -2.9166, 0.0451 }, { 0, -3.0829, 0.1041 },
                    { 0, -3.1135, -0.331 }, { 0, -3, -1 }, { 0, 2.2, -1 }, { 0, 2.2, 1 },
                    { 0, -1.5, 1 } });
  s.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  EXPECT_GT(r.verticesRemoved, 0);
  EXPECT_LE(r.verticesRemoved, 3);
  EXPECT_EQ(count_findings(r, "crossing-repair"), 1);
  // Both curves hold the same point of the axis near y = -2.6 to -3.1.
  int shared = 0;
  for (const Eigen::Vector3d& p : s.curves[0].points)
  {
    if (p.x() == 0.0 && p.z() == 0.0 && p.y() < -2.5 && p.y() > -3.2)
    {
      shared += static_cast<int>(std::count(s.curves[1].points.begin(), s.curves[1].points.end(), p));
    }
  }
  EXPECT_EQ(shared, 1);
  EXPECT_TRUE(arranges(s));
}

TEST(ValidateCrossSections, SnappingLaysNoSegmentAlongTheLine)
{
  // Plane z = 0's curve pokes across the y axis at one vertex, 0.002 beyond it, and plane
  // x = 0's thin curve agrees: both are inside on about [0.9996, 1.0004]. Snapping the first
  // crossing moved the poke's vertex, within the snap radius, onto the axis; the second
  // crossing was then at that vertex, and its snap put a point beside it on the axis: a
  // segment along the line, which the face triangulation cannot tell from the edge between
  // faces (jittered tori: "no tiling set of contour topologies"). The vertex stays where it
  // is and both points go into the segments beside it.
  CrossSectionSet s = axis_planes();
  add_curve(s, 0, { { -2, 0, 0 }, { -0.5, 0.9, 0 }, { 0.002, 1.0, 0 }, { -0.5, 1.1, 0 }, { -2, 2, 0 } });
  add_curve(s, 1, { { 0, 0.9995, -1 }, { 0, 1.0005, -1 }, { 0, 1.0005, 1 }, { 0, 0.9995, 1 } });
  s.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  const std::vector<Eigen::Vector3d>& a = s.curves[0].points;
  int onLine = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const bool here = std::abs(a[i].x()) < 1e-12;
    onLine += here ? 1 : 0;
    EXPECT_FALSE(here && std::abs(a[(i + 1) % a.size()].x()) < 1e-12)
      << "segment " << i << " lies along the line";
  }
  EXPECT_EQ(onLine, 2);
  EXPECT_TRUE(arranges(s));
}

TEST(ValidateCrossSections, NoisyCurvesOfCrossingPlanesAreRepairedNotRefused)
{
  // Drawn and segmented curves are noisy. A torus cut by 8 oblique planes with every vertex
  // moved in its plane by up to 0.2 mm in each direction (the shape is 110 mm across), and a
  // double torus on 3 planes an axis whose curves each plane wobbles by 0.5 mm: their curves
  // cross the planes' common lines in pokes the other plane does not have, shallow but longer
  // than the snap radius (the double torus: 5 mm along the line), and snapping a crossing to
  // the midpoint of the two planes' crossings folded a jagged curve. Both used to be refused;
  // both validate and arrange. At 0.25-0.4 mm the torus was still refused: a poke next to
  // the point where three of its planes meet held vertices already shared with the third
  // (pokes are now moved on every line before any crossing is snapped), three crossings close
  // together were paired the wrong way (OfThreeCrossingsCloseTogether...), a one-vertex poke
  // moved back crossed its curve's next segment (it is removed instead), and snapping a
  // crossing onto a jagged curve folded it (other places on the line and other ways of
  // putting the point in are tried).
  struct Case
  {
    const char* shape;
    const char* planes;
    int genus;
    double jitter, wobble;
  };
  for (const Case& c : { Case{ "torus", "oblique:8:1", 1, 0.2, 0.0 },
         Case{ "torus", "oblique:8:1", 1, 0.3, 0.0 }, Case{ "torus", "oblique:8:1", 1, 0.4, 0.0 },
         Case{ "double-torus", "orthogonal:3", 2, 0.0, 0.5 } })
  {
    SCOPED_TRACE(std::string(c.shape) + " " + c.planes + " jitter " + std::to_string(c.jitter));
    std::string error;
    tcr::SliceOptions options;
    CrossSectionSet set =
      tcr::generate_cross_sections(tcr::make_shape(c.shape), c.planes, options, &error);
    ASSERT_TRUE(error.empty()) << error;
    tcr_test::add_curve_noise(set, c.jitter, c.wobble);
    CrossSectionSet raw = set;
    tcr::ValidationOptions check;
    check.repair = false;
    EXPECT_FALSE(tcr::validate_cross_sections(raw, check).ok()) << "the noise should disagree";
    const tcr::ValidationReport r = tcr::validate_cross_sections(set);
    ASSERT_TRUE(r.ok()) << r.first_error();
    EXPECT_GT(count_findings(r, "crossing-sliver"), 0);
    tcr::Arrangement arrangement;
    EXPECT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), arrangement, error)) << error;
  }
}

TEST(ValidateCrossSections, AVertexTouchingACrossingLineIsLiftedOffIt)
{
  // Plane z = 0 holds a curve on the positive side of plane x = 0 that touches their common
  // line (the y axis) at its vertex (0, 0, 0) without crossing it; plane x = 0's curve stays
  // away from the line. The face triangulation made that vertex a point of the line shared by
  // the four faces around it: a curve point on the faces it lies on, an outside point on the
  // other two, so the cells on the negative side saw an inside region bounded by none of their
  // loops (the soak run's genus-3 shape on 7 oblique planes: "no tiling set"). The repair lifts
  // it into the positive side, where the side rule already put it.
  const auto make = []() {
    CrossSectionSet s;
    add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
    add_plane(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
    add_curve(s, 0, { { 1, -1, 0 }, { 2, -1, 0 }, { 2, 1, 0 }, { 1, 1, 0 }, { 0, 0, 0 } });
    add_curve(s, 1, circle(Eigen::Vector3d(0, 5, 3), Eigen::Vector3d::UnitY(),
      Eigen::Vector3d::UnitZ(), 1.0, 32));
    s.labelsExplicit = true;
    return s;
  };
  const auto seed_conflicts = [](const CrossSectionSet& s) {
    tcr::Arrangement arrangement;
    tcr::ArrangementTriangulation triangulation;
    std::string error;
    EXPECT_TRUE(tcr::build_arrangement(s, tcr::ArrangementOptions(), arrangement, error)) << error;
    EXPECT_TRUE(tcr::triangulate_arrangement(arrangement, tcr::TriangulationOptions(),
      triangulation, error)) << error;
    return triangulation.seedConflicts;
  };
  {
    CrossSectionSet raw = make();
    tcr::ValidationOptions check;
    check.repair = false;
    ASSERT_TRUE(tcr::validate_cross_sections(raw, check).ok());
    EXPECT_EQ(seed_conflicts(raw), 1) << "the touching vertex: seed 1 on one face, 0 on others";
  }
  CrossSectionSet s = make();
  const tcr::ValidationReport r = tcr::validate_cross_sections(s);
  ASSERT_TRUE(r.ok()) << r.first_error();
  const tcr::Finding* f = find(r, "crossing-touch");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_NE(f->message.find("1 curve vertices"), std::string::npos) << f->message;
  const Eigen::Vector3d& lifted = s.curves[0].points[4];
  EXPECT_GT(lifted.x(), 1e-4) << "off the line, on the positive side";
  EXPECT_LT(lifted.x(), 0.01) << "by a small move";
  EXPECT_EQ(lifted.y(), 0.0);
  EXPECT_EQ(lifted.z(), 0.0);
  EXPECT_EQ(r.verticesMoved, 1);
  EXPECT_EQ(seed_conflicts(s), 0);
}
