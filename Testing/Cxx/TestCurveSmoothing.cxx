// Opt-in smoothing of curves in their planes (validation/curve_smoothing.h): circles keep their
// radius, a zigzag goes, uneven spacing does not pull, small curves keep their shape, and a
// curve whose smoothed form would cross another curve is kept as it was.
#include "validation/curve_smoothing.h"
#include "validation/validate_cross_sections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
const double kPi = 3.14159265358979323846;

// Points at the given angles on a circle of `radius` about `centre` (z = 0), each at its radius
// times radius(i).
template <class Radius>
std::vector<Eigen::Vector3d> ring(const std::vector<double>& angles, const Eigen::Vector3d& centre, Radius radius)
{
  std::vector<Eigen::Vector3d> p;
  for (std::size_t i = 0; i < angles.size(); ++i)
  {
    p.push_back(centre + radius(i) * Eigen::Vector3d(std::cos(angles[i]), std::sin(angles[i]), 0.0));
  }
  return p;
}

std::vector<double> even_angles(int n)
{
  std::vector<double> a;
  for (int i = 0; i < n; ++i)
  {
    a.push_back(2.0 * kPi * i / n);
  }
  return a;
}

double worst_radius_error(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& centre, double radius)
{
  double worst = 0.0;
  for (const Eigen::Vector3d& x : p)
  {
    worst = std::max(worst, std::abs((x - centre).norm() - radius));
  }
  return worst;
}
} // namespace

TEST(CurveSmoothing, ACircleKeepsItsRadius)
{
  // Radius 10, sigma 1: a plain Gaussian shrinks it by about sigma^2 / (2 R) = 0.05; the
  // compensated one by about sigma^4 / (4 R^3) = 2.5e-5.
  const std::vector<Eigen::Vector3d> circle =
    ring(even_angles(64), Eigen::Vector3d::Zero(), [](std::size_t) { return 10.0; });
  const double compensated = worst_radius_error(tcr::smooth_closed_curve(circle, 1.0), Eigen::Vector3d::Zero(), 10.0);
  const double plain = worst_radius_error(tcr::smooth_closed_curve(circle, 1.0, false), Eigen::Vector3d::Zero(), 10.0);
  EXPECT_LT(compensated, 0.005);
  EXPECT_GT(plain, 0.03);
  EXPECT_EQ(tcr::smooth_closed_curve(circle, 0.0), circle);
}

TEST(CurveSmoothing, AZigzagAlongTheCurveGoes)
{
  // 200 vertices 0.31 apart, every other one 0.3 out and the rest 0.3 in: smoothed by 1, the
  // curve is the circle within a sixth of that.
  const std::vector<Eigen::Vector3d> zigzag = ring(
    even_angles(200), Eigen::Vector3d::Zero(), [](std::size_t i) { return i % 2 == 0 ? 10.3 : 9.7; });
  EXPECT_LT(worst_radius_error(tcr::smooth_closed_curve(zigzag, 1.0), Eigen::Vector3d::Zero(), 10.0), 0.05);
}

TEST(CurveSmoothing, UnevenSpacingDoesNotPullTheCurve)
{
  // 150 vertices on one half of the circle, 30 on the other: each point is weighted by the
  // length it stands for, so the dense half does not drag the mean its way.
  std::vector<double> angles;
  for (int i = 0; i < 150; ++i)
  {
    angles.push_back(kPi * i / 150);
  }
  for (int i = 0; i < 30; ++i)
  {
    angles.push_back(kPi + kPi * i / 30);
  }
  const std::vector<Eigen::Vector3d> circle =
    ring(angles, Eigen::Vector3d::Zero(), [](std::size_t) { return 10.0; });
  EXPECT_LT(worst_radius_error(tcr::smooth_closed_curve(circle, 1.0), Eigen::Vector3d::Zero(), 10.0), 0.01);
}

TEST(CurveSmoothing, ASmallCurveKeepsItsShape)
{
  // sigma 100 on a circle of radius 1 is cut to a twentieth of its length.
  const std::vector<Eigen::Vector3d> circle =
    ring(even_angles(48), Eigen::Vector3d(5, 5, 0), [](std::size_t) { return 1.0; });
  EXPECT_LT(worst_radius_error(tcr::smooth_closed_curve(circle, 100.0), Eigen::Vector3d(5, 5, 0), 1.0), 0.01);
}

namespace
{
tcr::Curve curve_on_plane_0(const std::vector<Eigen::Vector3d>& points)
{
  tcr::Curve c;
  c.plane = 0;
  c.points = points;
  return c;
}

// Whether `points` are `form` with at most a few vertices left out (the flat ones the pass
// removes), in order.
bool form_with_few_left_out(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& form)
{
  std::size_t j = 0;
  for (const Eigen::Vector3d& p : points)
  {
    while (j < form.size() && form[j] != p)
    {
      ++j;
    }
    if (j == form.size())
    {
      return false;
    }
    ++j;
  }
  return points.size() + 4 >= form.size();
}

std::string smoothing_warning(const tcr::ValidationReport& report)
{
  for (const tcr::Finding& f : report.findings)
  {
    if (f.code == "curve-smoothing")
    {
      return f.message;
    }
  }
  return "";
}
} // namespace

TEST(CurveSmoothing, ACurveThatWouldCrossAnotherTakesTheNextForm)
{
  // A circle of radius 10 with a notch 1 deep and 11 degrees wide. Smoothed by 1 with the
  // compensation its rim bulges out to 10.065 beside the notch (13 degrees off it) and its
  // floor sinks to 8.91; the plain Gaussian pulls the rim in to 9.93 and lifts the floor to
  // 9.12. A small circle just outside the rim there (nearest point 10.03) forbids the first
  // form, one just above the floor (nearest point 9.05) the second.
  std::vector<double> angles;
  for (int i = 0; i < 360; ++i)
  {
    angles.push_back(kPi * (i - 180) / 180);
  }
  const tcr::Curve notched = curve_on_plane_0(ring(angles, Eigen::Vector3d::Zero(),
    [&](std::size_t i) { return std::abs(angles[i]) < 5.5 * kPi / 180 ? 9.0 : 10.0; }));
  const double rim = -13.0 * kPi / 180;
  const tcr::Curve besideRim = curve_on_plane_0(ring(even_angles(32),
    10.33 * Eigen::Vector3d(std::cos(rim), std::sin(rim), 0), [](std::size_t) { return 0.3; }));
  const tcr::Curve inNotch = curve_on_plane_0(
    ring(even_angles(32), Eigen::Vector3d(9.35, 0, 0), [](std::size_t) { return 0.3; }));
  tcr::ValidationOptions options;
  options.curveSmoothing = 1.0;
  tcr::CrossSectionSet set;
  set.planes.emplace_back();

  set.curves = { notched };
  tcr::ValidationReport report = tcr::validate_cross_sections(set, options);
  ASSERT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(report.curvesSmoothed, 1);
  EXPECT_TRUE(form_with_few_left_out(set.curves[0].points, tcr::smooth_closed_curve(notched.points, 1.0)));

  set.curves = { notched, besideRim };
  report = tcr::validate_cross_sections(set, options);
  ASSERT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(report.curvesSmoothed, 2);
  EXPECT_TRUE(form_with_few_left_out(set.curves[0].points, tcr::smooth_closed_curve(notched.points, 1.0, false)));
  EXPECT_NE(smoothing_warning(report).find("1 of them without the shrinkage compensation"),
    std::string::npos) << smoothing_warning(report);

  set.curves = { notched, besideRim, inNotch };
  report = tcr::validate_cross_sections(set, options);
  ASSERT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(report.curvesSmoothed, 2);
  EXPECT_EQ(set.curves[0].points, notched.points);
  EXPECT_NE(set.curves[1].points, besideRim.points);
  EXPECT_NE(set.curves[2].points, inNotch.points);
  EXPECT_NE(smoothing_warning(report).find("1 curves were kept as they were"), std::string::npos)
    << smoothing_warning(report);
}

TEST(CurveSmoothing, ACurveThatWouldLeaveAnIslandOutsideIsKeptAsItWas)
{
  // A circle of radius 10 with a finger 0.4 wide reaching out to 13, and a small hole in the
  // finger's tip. Smoothed by 2 the finger draws back past the hole without touching it (its
  // tip to 12.72 with the compensation, 11.68 without): no segments meet, but the hole would
  // lie outside. The outer curve is kept, the hole smoothed.
  std::vector<Eigen::Vector3d> outer;
  for (int i = 0; i < 360; ++i)
  {
    const double a = kPi * (i + 1.5) / 180; // from just past the finger round to just before it
    if (a > 2.0 * kPi - 1.2 / 10.0)
    {
      break;
    }
    outer.emplace_back(10.0 * std::cos(a), 10.0 * std::sin(a), 0.0);
  }
  for (int k = 0; k <= 30; ++k) // out along y = -0.2, round the tip, back along y = 0.2
  {
    outer.emplace_back(10.0 + 0.1 * k, -0.2, 0.0);
  }
  for (int k = 30; k >= 0; --k)
  {
    outer.emplace_back(10.0 + 0.1 * k, 0.2, 0.0);
  }
  tcr::CrossSectionSet set;
  set.planes.emplace_back();
  const tcr::Curve finger = curve_on_plane_0(outer);
  const tcr::Curve hole = curve_on_plane_0(ring(even_angles(16), Eigen::Vector3d(12.95, 0, 0), [](std::size_t) { return 0.03; }));
  set.curves = { finger, hole };
  tcr::ValidationOptions options;
  options.curveSmoothing = 2.0;
  tcr::CrossSectionSet alone = set;
  alone.curves = { finger };
  tcr::validate_cross_sections(alone, options);
  ASSERT_FALSE(tcr::point_in_polygon(Eigen::Vector2d(12.95, 0.0), tcr::project_to_plane(alone.planes[0], alone.curves[0].points)))
    << "the smoothed finger no longer reaches the hole (the case under test)";
  const tcr::ValidationReport report = tcr::validate_cross_sections(set, options);
  ASSERT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(report.curvesSmoothed, 1);
  EXPECT_EQ(set.curves[0].points, finger.points);
  EXPECT_NE(smoothing_warning(report).find("1 curves were kept as they were"), std::string::npos)
    << smoothing_warning(report);
}

TEST(CurveSmoothing, VerticesThatCarryNoShapeAreRemoved)
{
  // A circle whose vertex 10 comes with two more 2e-5 after it, as marching squares leaves them
  // where a contour passes by a grid node. Smoothed, the three lie in a line, and the face
  // triangulation made a zero-area triangle of them: the two extra ones are removed.
  std::vector<double> angles = even_angles(64);
  angles.insert(angles.begin() + 11, { angles[10] + 2e-6, angles[10] + 4e-6 });
  tcr::CrossSectionSet set;
  set.planes.emplace_back();
  set.curves = { curve_on_plane_0(ring(angles, Eigen::Vector3d::Zero(), [](std::size_t) { return 10.0; })) };
  tcr::ValidationOptions options;
  options.curveSmoothing = 0.5;
  const tcr::ValidationReport report = tcr::validate_cross_sections(set, options);
  ASSERT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(set.curves[0].points.size(), 64u);
  EXPECT_NE(smoothing_warning(report).find("2 vertices the smoothing left"), std::string::npos)
    << smoothing_warning(report);
  EXPECT_LT(worst_radius_error(set.curves[0].points, Eigen::Vector3d::Zero(), 10.0), 0.01);
}

namespace
{
// The largest turn (degrees) between consecutive segments of a closed curve.
double largest_turn(const std::vector<Eigen::Vector3d>& p)
{
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Eigen::Vector3d a = p[i] - p[(i + p.size() - 1) % p.size()];
    const Eigen::Vector3d b = p[(i + 1) % p.size()] - p[i];
    worst = std::max(worst, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi);
  }
  return worst;
}
} // namespace

TEST(CurveSmoothing, CrossingPlanesCurvesAreBroughtTogetherSmoothly)
{
  // A circle of radius 10 on z = 0 and one on x = 0 shifted 0.3 along y: on their common line
  // (the y axis) they cross at +-10 and at 10.3 and -9.7. The crossing pass would snap each to
  // the midpoint with a kink (the largest turn 79 degrees, at a point put in beside a vertex).
  // Smoothed, the move is spread along both curves first (over 4 widths): they agree on the
  // line (no "crossing-snapped" warning) and turn by at most 8.2 degrees (a 64-gon's own turn
  // is 5.6).
  tcr::CrossSectionSet set;
  set.planes.resize(2);
  set.planes[1].normal = Eigen::Vector3d(1, 0, 0);
  tcr::Curve flat = curve_on_plane_0(ring(even_angles(64), Eigen::Vector3d::Zero(), [](std::size_t) { return 10.0; }));
  tcr::Curve upright;
  upright.plane = 1;
  for (const double a : even_angles(64))
  {
    upright.points.emplace_back(0.0, 0.3 + 10.0 * std::cos(a + 0.02), 10.0 * std::sin(a + 0.02));
  }
  set.curves = { flat, upright };
  tcr::ValidationOptions options;
  options.curveSmoothing = 1.0;
  tcr::CrossSectionSet asGiven = set;
  const tcr::ValidationReport unsmoothed = tcr::validate_cross_sections(asGiven);
  ASSERT_TRUE(unsmoothed.ok()) << unsmoothed.first_error();
  const tcr::ValidationReport report = tcr::validate_cross_sections(set, options);
  ASSERT_TRUE(report.ok()) << report.first_error();
  for (const tcr::Finding& f : report.findings)
  {
    EXPECT_NE(f.code, "crossing-snapped") << f.message;
  }
  const double before = std::max(largest_turn(asGiven.curves[0].points), largest_turn(asGiven.curves[1].points));
  const double after = std::max(largest_turn(set.curves[0].points), largest_turn(set.curves[1].points));
  std::printf("[figures] largest turn at the crossings: %.1f deg snapped as given, %.1f smoothed\n", before, after);
  EXPECT_LT(after, 9.0);
  EXPECT_GT(before, 12.0);
}

TEST(CurveSmoothing, APlaneWithoutCurvesIsPassedOver)
{
  // Generated stacks list planes beyond the shape, with no curves on them (it crashed).
  tcr::CrossSectionSet set;
  set.planes.resize(2);
  set.planes[1].origin = Eigen::Vector3d(0, 0, 5);
  set.curves = { curve_on_plane_0(ring(even_angles(64), Eigen::Vector3d::Zero(), [](std::size_t) { return 10.0; })) };
  tcr::ValidationOptions options;
  options.curveSmoothing = 1.0;
  const tcr::ValidationReport report = tcr::validate_cross_sections(set, options);
  EXPECT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(report.curvesSmoothed, 1);
}

TEST(CurveSmoothing, OffUnlessAsked)
{
  tcr::CrossSectionSet set;
  set.planes.emplace_back();
  tcr::Curve c;
  c.plane = 0;
  c.points = ring(even_angles(100), Eigen::Vector3d::Zero(), [](std::size_t i) { return i % 2 ? 9.8 : 10.2; });
  set.curves = { c };
  const tcr::ValidationReport report = tcr::validate_cross_sections(set);
  EXPECT_TRUE(report.ok());
  EXPECT_EQ(report.curvesSmoothed, 0);
  EXPECT_EQ(set.curves[0].points, c.points);
}
