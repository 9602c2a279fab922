// Validation and repair: each defect the foundation issue lists, on hand-made sets.
#include "validate_cross_sections.h"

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
  const tcr::Finding* f = find(tcr::validate_cross_sections(s), "curves-cross");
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
  const tcr::Finding* f = find(tcr::validate_cross_sections(s), "coincident-planes");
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
