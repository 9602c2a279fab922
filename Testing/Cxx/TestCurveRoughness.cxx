// The zigzag of curves about their smooth course (curve_roughness.h), on curves whose answer is
// known: a finely sampled circle reads almost 0; the same circle with every other vertex moved
// out by a fifth of the spacing reads about a tenth (the rms of +-0.2 h with the smooth course
// half way); the staircase a segmentation's pixels give reads above the warning's 0.2; curves
// shorter than the minimum are not measured. Validation warns of rough curves with a width
// four times their spacing, and not when smoothing was asked for or the check is off.
#include "validation/curve_roughness.h"
#include "validation/validate_cross_sections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
tcr::Curve circle(int n, double radius, double alternate = 0.0)
{
  tcr::Curve c;
  const double spacing = 2.0 * M_PI * radius / n;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * M_PI * i / n;
    const double r = radius + (i % 2 ? alternate * spacing : 0.0);
    c.points.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  return c;
}

// The outline of the pixels (unit squares) whose centres lie within `radius` of the origin:
// the staircase a label map's contour follows, every pixel corner a vertex.
tcr::Curve pixel_circle(int radius)
{
  auto inside = [&](int i, int j) { return std::hypot(i + 0.5, j + 0.5) <= radius; };
  // Walk the boundary with the inside on the left, starting at the bottom of column 0.
  int j0 = 0;
  while (inside(0, j0 - 1))
  {
    --j0;
  }
  tcr::Curve c;
  int x = 0, y = j0, dx = 1, dy = 0; // at corner (x, y), heading +x along the bottom edge
  do
  {
    c.points.emplace_back(x, y, 0.0);
    x += dx;
    y += dy;
    // Pixels ahead-left and ahead-right of the corner, relative to the heading.
    const int lx = x + (dx - dy - 1) / 2, ly = y + (dy + dx - 1) / 2;
    const int rx = x + (dx + dy - 1) / 2, ry = y + (dy - dx - 1) / 2;
    const bool left = inside(lx, ly), right = inside(rx, ry);
    if (!left)
    {
      std::swap(dx, dy); // turn left: (dx, dy) -> (-dy, dx)
      dx = -dx;
    }
    else if (right)
    {
      std::swap(dx, dy); // turn right: (dx, dy) -> (dy, -dx)
      dy = -dy;
    }
  } while (!(x == 0 && y == j0) && c.points.size() < 100000);
  // Only the corners: drop the vertices in the middle of straight runs.
  tcr::Curve corners;
  const int n = static_cast<int>(c.points.size());
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector3d a = c.points[(i + n - 1) % n], b = c.points[i], d = c.points[(i + 1) % n];
    if ((b - a).cross(d - b).norm() > 1e-12)
    {
      corners.points.push_back(b);
    }
  }
  return corners;
}

tcr::CrossSectionSet one_plane(const std::vector<tcr::Curve>& curves)
{
  tcr::CrossSectionSet set;
  set.planes.push_back(tcr::Plane());
  set.curves = curves;
  return set;
}
} // namespace

TEST(CurveRoughness, ASampledCircleIsSmooth)
{
  const tcr::CurveRoughness r = tcr::measure_curve_roughness(one_plane({ circle(64, 10.0) }));
  EXPECT_EQ(r.curvesMeasured, 1);
  EXPECT_LT(r.medianRatio, 0.03); // the compensated Gaussian still moves a 64-gon a little
  EXPECT_NEAR(r.medianSpacing, 2.0 * 10.0 * std::sin(M_PI / 64), 1e-9);
}

TEST(CurveRoughness, AnAlternatingZigzagReadsItsAmplitude)
{
  const tcr::CurveRoughness r = tcr::measure_curve_roughness(one_plane({ circle(64, 10.0, 0.2) }));
  // Every other vertex 0.2 h out: the smooth course runs half way, 0.1 h from every vertex.
  EXPECT_NEAR(r.medianRatio, 0.1, 0.02);
  EXPECT_EQ(r.roughestCurve, 0);
}

TEST(CurveRoughness, APixelStaircaseIsRough)
{
  const tcr::Curve stairs = pixel_circle(20);
  ASSERT_GT(stairs.points.size(), 60u);
  const tcr::CurveRoughness r = tcr::measure_curve_roughness(one_plane({ stairs }));
  std::printf("[figures] pixel circle of radius 20: %zu corners, roughness %.3f\n",
    stairs.points.size(), r.medianRatio);
  EXPECT_GT(r.medianRatio, 0.2);
}

TEST(CurveRoughness, ShortCurvesAreNotMeasured)
{
  const tcr::CurveRoughness r = tcr::measure_curve_roughness(one_plane({ circle(12, 10.0, 0.4) }));
  EXPECT_EQ(r.curvesMeasured, 0);
  EXPECT_EQ(r.roughestCurve, -1);
  EXPECT_EQ(r.medianRatio, 0.0);
}

TEST(CurveRoughness, ValidationSuggestsAWidthForRoughCurves)
{
  auto rough_findings = [](const tcr::ValidationReport& report) {
    return std::count_if(report.findings.begin(), report.findings.end(),
      [](const tcr::Finding& f) { return f.code == "rough-curves"; });
  };
  // A pixel staircase: spacing about 1.4 (corner to corner), so about 5.7 suggested.
  tcr::CrossSectionSet stairs = one_plane({ pixel_circle(20) });
  const tcr::CurveRoughness measured = tcr::measure_curve_roughness(stairs);
  tcr::ValidationReport report = tcr::validate_cross_sections(stairs);
  EXPECT_TRUE(report.ok()) << report.first_error();
  EXPECT_EQ(rough_findings(report), 1);
  EXPECT_NEAR(report.suggestedSmoothing, 4.0 * measured.medianSpacing, 0.05 * 4.0 * measured.medianSpacing);
  EXPECT_NEAR(report.curveRoughness, measured.medianRatio, 1e-12);
  // Asked to smooth: no warning (the smoothing's own finding instead).
  tcr::CrossSectionSet smoothed = one_plane({ pixel_circle(20) });
  tcr::ValidationOptions options;
  options.curveSmoothing = report.suggestedSmoothing;
  report = tcr::validate_cross_sections(smoothed, options);
  EXPECT_EQ(rough_findings(report), 0);
  EXPECT_EQ(report.suggestedSmoothing, 0.0);
  EXPECT_GT(report.curvesSmoothed, 0);
  // And after the smoothing the curve is smooth.
  EXPECT_LT(tcr::measure_curve_roughness(smoothed).medianRatio, 0.1);
  // The check off, or a smooth curve: no warning.
  tcr::CrossSectionSet again = one_plane({ pixel_circle(20) });
  options = tcr::ValidationOptions();
  options.roughCurvesRatio = 0.0;
  EXPECT_EQ(rough_findings(tcr::validate_cross_sections(again, options)), 0);
  tcr::CrossSectionSet round = one_plane({ circle(64, 10.0) });
  EXPECT_EQ(rough_findings(tcr::validate_cross_sections(round)), 0);
}
