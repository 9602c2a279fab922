// The shape prior's implicit function (exploration/curve_implicit.h) on curves whose answer is
// known by hand: a circle, three circles of a sphere, a thin annulus, the curves of crossing
// planes, and its grid against the function itself.
#include "exploration/curve_implicit.h"

#include "pipeline_test_inputs.h"

#include <gtest/gtest.h>

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
const double kPi = 3.14159265358979323846;

// A circle of `radius` around `centre` in the plane z = centre.z, counter-clockwise seen from
// +z (inside on the left) or clockwise (a hole).
tcr::Curve circle(int plane, const Eigen::Vector3d& centre, double radius, bool hole = false, int n = 64)
{
  tcr::Curve c;
  c.plane = plane;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * kPi * (hole ? n - i : i) / n;
    c.points.push_back(centre + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  return c;
}

tcr::Plane z_plane(double z)
{
  tcr::Plane p;
  p.origin = Eigen::Vector3d(0, 0, z);
  return p;
}

// A sphere of radius 10 cut at z = -6, 0, 6.
tcr::CrossSectionSet sphere_sections()
{
  tcr::CrossSectionSet set;
  for (const double z : { -6.0, 0.0, 6.0 })
  {
    set.planes.push_back(z_plane(z));
    set.curves.push_back(circle(static_cast<int>(set.planes.size()) - 1, Eigen::Vector3d(0, 0, z),
      std::sqrt(100.0 - z * z)));
  }
  return set;
}

tcr::CurveImplicit fit(const tcr::CrossSectionSet& set)
{
  tcr::CurveImplicit f;
  std::string error;
  EXPECT_TRUE(tcr::fit_curve_implicit(set, tcr::CurveImplicitOptions(), f, &error)) << error;
  return f;
}
} // namespace

TEST(CurveImplicit, ACircleIsItsZeroSetWithTheInsideNegative)
{
  tcr::CrossSectionSet set;
  set.planes.push_back(z_plane(0.0));
  set.curves.push_back(circle(0, Eigen::Vector3d::Zero(), 10.0));
  const tcr::CurveImplicit f = fit(set);
  for (const Eigen::Vector3d& p : set.curves[0].points)
  {
    EXPECT_NEAR(f.value(p), 0.0, 0.05); // the polygon's corners, between the samples
    const Eigen::Vector3d out = p.normalized();
    EXPECT_GT(f.value(p + 0.2 * out), 0.0);
    EXPECT_LT(f.value(p - 0.2 * out), 0.0);
  }
  EXPECT_LT(f.value(Eigen::Vector3d::Zero()), 0.0);
  EXPECT_GT(f.value(Eigen::Vector3d(25, 0, 0)), 0.0);
}

TEST(CurveImplicit, ThreeCirclesOfASphereGiveTheSphereBetweenThem)
{
  // Between the cuts of sphere_sections(), along x, F changes sign close to the sphere.
  const tcr::CrossSectionSet set = sphere_sections();
  const tcr::CurveImplicit f = fit(set);
  for (const double z : { -3.0, 3.0 })
  {
    const double truth = std::sqrt(100.0 - z * z);
    double lo = 0.0, hi = 20.0; // F(lo) < 0 < F(hi): bisect for the crossing
    ASSERT_LT(f.value(Eigen::Vector3d(lo, 0, z)), 0.0);
    ASSERT_GT(f.value(Eigen::Vector3d(hi, 0, z)), 0.0);
    for (int i = 0; i < 50; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (f.value(Eigen::Vector3d(mid, 0, z)) < 0.0 ? lo : hi) = mid;
    }
    EXPECT_NEAR(lo, truth, 0.05 * truth) << "z = " << z;
  }
}

TEST(CurveImplicit, AThinWallKeepsItsTwoSides)
{
  // An annulus between radii 9.8 and 10 (a hole inside): at the default offset (1 % of a
  // 28 mm diagonal, more than the wall) the inner curve's inside point would lie outside the
  // outer curve, so the offset is cut to the wall; the wall's middle is inside, the hole and
  // the outside are outside.
  tcr::CrossSectionSet set;
  set.planes.push_back(z_plane(0.0));
  set.curves.push_back(circle(0, Eigen::Vector3d::Zero(), 10.0, false, 128));
  set.curves.push_back(circle(0, Eigen::Vector3d::Zero(), 9.8, true, 128));
  const tcr::CurveImplicit f = fit(set);
  for (int i = 0; i < 16; ++i)
  {
    const double a = 2.0 * kPi * (i + 0.5) / 16;
    const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
    EXPECT_LT(f.value(9.9 * d), 0.0) << "the wall";
    EXPECT_GT(f.value(9.6 * d), 0.0) << "just inside the hole";
    EXPECT_GT(f.value(10.2 * d), 0.0) << "just outside";
  }
}

TEST(CurveImplicit, CurvesOfCrossingPlanesAreFittedAtOnce)
{
  // A sphere cut by three orthogonal planes: each pair of curves meets twice on the planes'
  // common line, where samples of both would coincide.
  const tcr::CrossSectionSet set = tcr_test::generated_sections("sphere", "orthogonal:1");
  const tcr::CurveImplicit f = fit(set);
  const tcr::Bounds b = set.bounds();
  double worst = 0.0;
  for (const tcr::Curve& c : set.curves)
  {
    for (const Eigen::Vector3d& p : c.points)
    {
      worst = std::max(worst, std::abs(f.value(p)));
    }
  }
  EXPECT_LT(worst, 0.01 * b.diagonal());
  EXPECT_LT(f.value(0.5 * (b.min + b.max)), 0.0) << "the centre is inside";
}

TEST(CurveImplicit, TheGridHoldsTheFunctionAndTheSameBytesOnAnyThreads)
{
  const tcr::CrossSectionSet set = tcr_test::generated_sections("torus", "oblique:4:1");
  const tcr::CurveImplicit f = fit(set);
  tcr::CurveImplicitOptions options;
  options.gridCells = 12;
  vtkSMPTools::Initialize(1);
  const tcr::NormalisedVolume one = tcr::sample_curve_implicit(f, set.bounds(), options);
  vtkSMPTools::Initialize(2);
  const tcr::NormalisedVolume two = tcr::sample_curve_implicit(f, set.bounds(), options);
  vtkSMPTools::Initialize(0);
  EXPECT_TRUE(one.values == two.values);
  ASSERT_EQ(one.values.size(),
    static_cast<std::size_t>(one.dimensions[0]) * one.dimensions[1] * one.dimensions[2]);
  for (int z = 0; z < one.dimensions[2]; z += 3)
  {
    for (int y = 0; y < one.dimensions[1]; y += 2)
    {
      for (int x = 0; x < one.dimensions[0]; ++x)
      {
        const Eigen::Vector3d p(one.origin[0] + x * one.spacing[0],
          one.origin[1] + y * one.spacing[1], one.origin[2] + z * one.spacing[2]);
        const double v = f.value(p);
        EXPECT_NEAR(one.values[(static_cast<std::size_t>(z) * one.dimensions[1] + y) * one.dimensions[0] + x],
          v, 1e-5 * (1.0 + std::abs(v)));
      }
    }
  }
}

TEST(CurveImplicit, ThePriorIsOneInsideAHalfOnTheCurvesAndZeroOutside)
{
  const tcr::CrossSectionSet set = sphere_sections();
  std::string error;
  const auto prior = tcr::curve_shape_prior(set, tcr::CurveImplicitOptions(), &error);
  ASSERT_TRUE(prior) << error;
  EXPECT_GT(prior({ 0, 0, 0 }), 0.99);
  EXPECT_LT(prior({ 16, 0, 0 }), 0.01);
  EXPECT_NEAR(prior({ 10, 0, 0 }), 0.5, 0.15);
}

TEST(CurveImplicit, NoCurvesIsRefused)
{
  tcr::CrossSectionSet set;
  set.planes.push_back(z_plane(0.0));
  tcr::CurveImplicit f;
  std::string error;
  EXPECT_FALSE(tcr::fit_curve_implicit(set, tcr::CurveImplicitOptions(), f, &error));
  EXPECT_NE(error.find("no curves"), std::string::npos) << error;
  EXPECT_FALSE(tcr::curve_shape_prior(set, tcr::CurveImplicitOptions(), &error));
}

TEST(CurveImplicit, ManySmallCurvesStayWithinTheSampleBudget)
{
  // 400 small circles (a segmentation's islands) at 6 samples each would be 2,400 samples and
  // a dense system of 7,200: the samples are thinned to twice the budget.
  tcr::CrossSectionSet set;
  for (int k = 0; k < 20; ++k)
  {
    set.planes.push_back(z_plane(2.0 * k));
    for (int i = 0; i < 20; ++i)
    {
      set.curves.push_back(circle(k, Eigen::Vector3d(3.0 * i, 0.0, 2.0 * k), 1.0, false, 16));
    }
  }
  tcr::CurveImplicitOptions options;
  tcr::CurveImplicit f;
  std::string error;
  ASSERT_TRUE(tcr::fit_curve_implicit(set, options, f, &error)) << error;
  EXPECT_LE(f.curveSamples, 2 * options.maximumSamples);
  EXPECT_GT(f.curveSamples, options.maximumSamples);
  EXPECT_LT(f.value(Eigen::Vector3d(30.0, 0.0, 19.0)), 0.0) << "inside a column of circles";
  EXPECT_GT(f.value(Eigen::Vector3d(31.5, 0.0, 19.0)), 0.0) << "between two columns";
}

TEST(CurveImplicit, AnnuliOnCloseParallelPlanesKeepEveryPlaneAndTheirHoles)
{
  // Ten annuli (radii 10 and 8) on planes 1 mm apart: samples of neighbouring planes lie closer
  // than the crossing-line merge radius, but parallel planes never cross, so none is merged
  // away, and the holes stay outside.
  tcr::CrossSectionSet set;
  for (int k = 0; k < 10; ++k)
  {
    set.planes.push_back(z_plane(k));
    set.curves.push_back(circle(k, Eigen::Vector3d(0, 0, k), 10.0));
    set.curves.push_back(circle(k, Eigen::Vector3d(0, 0, k), 8.0, true));
  }
  const tcr::CurveImplicitOptions options;
  const tcr::CurveImplicit f = fit(set);
  EXPECT_GE(f.curveSamples, options.maximumSamples - 20) << "samples merged across parallel planes";
  for (const double z : { 0.0, 4.5, 9.0 })
  {
    for (int i = 0; i < 8; ++i)
    {
      const double a = 2.0 * kPi * (i + 0.25) / 8;
      const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
      const Eigen::Vector3d up(0, 0, z);
      EXPECT_LT(f.value(9.0 * d + up), 0.0) << "the wall, z = " << z;
      EXPECT_GT(f.value(6.0 * d + up), 0.0) << "the hole, z = " << z;
      EXPECT_GT(f.value(11.5 * d + up), 0.0) << "outside, z = " << z;
    }
  }
}

TEST(CurveImplicit, AnIslandSmallerThanTheOffsetKeepsItsInside)
{
  // A disc of radius 20 and an island of radius 0.3 beside it: the default offset (1 % of a
  // 60 mm diagonal, 0.6 mm) is larger than the island, whose inside point would land past its
  // centre; the offset is cut to the island's width, so its centre stays inside.
  tcr::CrossSectionSet set;
  set.planes.push_back(z_plane(0.0));
  set.curves.push_back(circle(0, Eigen::Vector3d::Zero(), 20.0));
  set.curves.push_back(circle(0, Eigen::Vector3d(30, 0, 0), 0.3, false, 12));
  const tcr::CurveImplicit f = fit(set);
  EXPECT_LT(f.value(Eigen::Vector3d(30, 0, 0)), 0.0);
  EXPECT_GT(f.value(Eigen::Vector3d(30.6, 0, 0)), 0.0);
  EXPECT_LT(f.value(Eigen::Vector3d(0, 0, 0)), 0.0);
}

TEST(CurveImplicit, JaggedCurvesGiveTheShapeOfTheirMeanCurve)
{
  // The sphere's three circles at 256 vertices (0.2-0.25 apart) with every vertex moved in its
  // plane by up to 0.2 each way, as much as their spacing, as drawn or segmented curves wiggle:
  // a segment then points almost anywhere. The samples' normals come from the chord over half
  // a sample spacing, so the zero set between the cuts stays on the sphere (within 1.6 % of
  // its radius, 2.1 % without the refits of the crossing angle; 0.2 % without the jitter). With the segments' own normals F was negative 10
  // radii out (an inside turned outwards).
  tcr::CrossSectionSet set;
  for (const double z : { -6.0, 0.0, 6.0 })
  {
    set.planes.push_back(z_plane(z));
    set.curves.push_back(circle(static_cast<int>(set.planes.size()) - 1, Eigen::Vector3d(0, 0, z),
      std::sqrt(100.0 - z * z), false, 256));
  }
  const double amplitude = 0.2;
  for (std::size_t k = 0; k < set.curves.size(); ++k)
  {
    for (std::size_t i = 0; i < set.curves[k].points.size(); ++i)
    {
      // Deterministic on every platform: no random-number distribution.
      const double a = std::sin(12.9898 * (i + 1) + 78.233 * (k + 1)) * 43758.5453;
      const double b = std::sin(39.3468 * (i + 1) + 11.135 * (k + 1)) * 24634.6345;
      set.curves[k].points[i] += amplitude *
        Eigen::Vector3d(2.0 * (a - std::floor(a)) - 1.0, 2.0 * (b - std::floor(b)) - 1.0, 0.0);
    }
  }
  const tcr::CurveImplicit f = fit(set);
  double worst = 0.0;
  for (const double angle : { 0.0, 1.0, 2.0, 3.0, 4.0, 5.0 })
  {
    const Eigen::Vector3d ray(std::cos(angle), std::sin(angle), 0.0);
    for (const double z : { -3.0, 3.0 })
    {
      const double truth = std::sqrt(100.0 - z * z);
      double lo = 0.0, hi = 20.0;
      ASSERT_LT(f.value(Eigen::Vector3d(0, 0, z)), 0.0);
      ASSERT_GT(f.value(hi * ray + Eigen::Vector3d(0, 0, z)), 0.0);
      for (int i = 0; i < 50; ++i)
      {
        const double mid = 0.5 * (lo + hi);
        (f.value(mid * ray + Eigen::Vector3d(0, 0, z)) < 0.0 ? lo : hi) = mid;
      }
      worst = std::max(worst, std::abs(lo - truth) / truth);
    }
  }
  std::printf("[figures] jagged sphere sections: zero set within %.4f of the radius\n", worst);
  EXPECT_LT(worst, 0.03);
}

namespace
{
// The mean |f| of the truth (about the distance to it) at F's zero set along 200 rays from the
// centre of `shape` (a star-shaped solid), found by bisection between the centre and twice the
// bounding box.
double zero_set_distance(const tcr::ImplicitShape& shape, const tcr::CurveImplicit& F)
{
  const Eigen::Vector3d centre = 0.5 * (shape.bounds.min + shape.bounds.max);
  const double reach = shape.bounds.diagonal();
  double sum = 0.0;
  const int rays = 200;
  for (int i = 0; i < rays; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / rays, a = kPi * (3.0 - std::sqrt(5.0)) * i;
    const double rho = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d d(rho * std::cos(a), rho * std::sin(a), z);
    double lo = 0.0, hi = reach;
    EXPECT_LT(F.value(centre), 0.0);
    EXPECT_GT(F.value(centre + hi * d), 0.0);
    for (int k = 0; k < 50; ++k)
    {
      const double mid = 0.5 * (lo + hi);
      (F.value(centre + mid * d) < 0.0 ? lo : hi) = mid;
    }
    sum += std::abs(shape.f(centre + lo * d));
  }
  return sum / rays;
}
} // namespace

TEST(CurveImplicit, RefitsAskForTheSlopeAtWhichTheSurfaceCrossesObliquePlanes)
{
  // A sphere on 8 oblique planes: each plane cuts the sphere at an angle its curve cannot show,
  // and offset points asking for a slope of 1 along the in-plane normal overstate it by
  // 1 / cos of that angle. The refits take the angle from the previous fit; their zero set lies
  // closer to the sphere between the planes.
  std::string error;
  const tcr::ImplicitShape sphere = tcr::make_shape("sphere", &error);
  const tcr::CrossSectionSet set = tcr_test::generated_sections("sphere", "oblique:8:1");
  tcr::CurveImplicitOptions inPlaneOptions;
  inPlaneOptions.tiltPasses = 0;
  tcr::CurveImplicit inPlane, refitted;
  ASSERT_TRUE(tcr::fit_curve_implicit(set, inPlaneOptions, inPlane, &error)) << error;
  ASSERT_TRUE(tcr::fit_curve_implicit(set, tcr::CurveImplicitOptions(), refitted, &error)) << error;
  const double before = zero_set_distance(sphere, inPlane);
  const double after = zero_set_distance(sphere, refitted);
  std::printf("[figures] sphere oblique:8:1 zero set from the sphere: %.4f in-plane, %.4f refitted "
              "(diagonal %.1f)\n", before, after, set.bounds().diagonal());
  EXPECT_LT(after, 0.7 * before);
}
