// One step of surface-diffusion flow (surface_diffusion_flow.h): a plane is a steady state,
// noise on a plane is damped, fixed vertices stay bit for bit, a crease at a fixed curve is
// smoothed, a sphere stays round and keeps its volume within a few per cent, a long step along
// the normals moves no vertex sideways, and the factorised solve is the conjugate gradients'.
#include "surfacing/surface_diffusion_flow.h"
#include "surfacing/surface_quality.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
tcr::TriangleSurface flow(tcr::TriangleSurface s, const std::vector<char>& fixed, int steps, double time)
{
  tcr::DiffusionFlowOptions options;
  options.time = time;
  for (int i = 0; i < steps; ++i)
  {
    std::vector<Eigen::Vector3d> moved;
    tcr::DiffusionFlowReport report;
    std::string error;
    EXPECT_TRUE(tcr::surface_diffusion_step(s, fixed, options, moved, report, error)) << error;
    s.points = moved;
  }
  return s;
}
} // namespace

TEST(SurfaceDiffusionFlow, APlaneStaysWhereItIs)
{
  // Two fixed rings along the border, so that every free vertex's neighbours have full rings:
  // the cotangent Laplacian of a linear function is zero there, and nothing moves.
  const int n = 9;
  tcr::TriangleSurface grid = tcr_test::flat_grid(n);
  std::vector<char> boundary(grid.points.size(), 0);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      boundary[j * n + i] = std::min(std::min(i, j), std::min(n - 1 - i, n - 1 - j)) < 2 ? 1 : 0;
    }
  }
  const tcr::TriangleSurface moved = flow(grid, boundary, 3, 2.0);
  for (std::size_t v = 0; v < grid.points.size(); ++v)
  {
    EXPECT_NEAR(moved.points[v].z(), 0.0, 1e-9) << "vertex " << v;
    EXPECT_NEAR((moved.points[v] - grid.points[v]).norm(), 0.0, 1e-6) << "vertex " << v;
  }
}

TEST(SurfaceDiffusionFlow, NoiseOnAPlaneIsDampedAndFixedVerticesStayBitForBit)
{
  std::vector<char> boundary;
  tcr::TriangleSurface grid = tcr_test::flat_grid(15, &boundary);
  for (std::size_t v = 0; v < grid.points.size(); ++v)
  {
    grid.points[v].z() = boundary[v] ? 0.0 : 0.2 * (v % 2 == 0 ? 1.0 : -1.0);
  }
  double before = 0.0;
  double after = 0.0;
  const tcr::TriangleSurface moved = flow(grid, boundary, 1, 1.0);
  for (std::size_t v = 0; v < grid.points.size(); ++v)
  {
    before = std::max(before, std::abs(grid.points[v].z()));
    after = std::max(after, std::abs(moved.points[v].z()));
    if (boundary[v])
    {
      EXPECT_EQ(moved.points[v], grid.points[v]) << "fixed vertex " << v;
    }
  }
  EXPECT_LT(after, 0.3 * before) << "the checkerboard wiggle is the highest frequency";
}

TEST(SurfaceDiffusionFlow, ACreaseAtAFixedCurveIsSmoothed)
{
  std::vector<char> equator;
  const tcr::TriangleSurface lens = tcr_test::creased_lens(24, 48, 0.5, &equator);
  const double crease = tcr::measure_surface_quality(lens, equator).curveDihedralMean;
  const tcr::TriangleSurface faired = flow(lens, equator, 10, 2.0);
  const tcr::SurfaceQuality q = tcr::measure_surface_quality(faired, equator);
  EXPECT_LT(q.curveDihedralMean, 0.35 * crease)
    << "crease " << crease << " -> " << q.curveDihedralMean << " degrees";
  for (std::size_t v = 0; v < lens.points.size(); ++v)
  {
    if (equator[v])
    {
      EXPECT_EQ(faired.points[v], lens.points[v]);
    }
  }
}

TEST(SurfaceDiffusionFlow, ASphereKeepsItsVolume)
{
  const tcr::TriangleSurface sphere = tcr_test::uv_sphere(24, 48);
  std::vector<char> none(sphere.points.size(), 0);
  const double v0 = tcr_test::enclosed_volume(sphere);
  const tcr::TriangleSurface faired = flow(sphere, none, 5, 2.0);
  // Five steps shrink it by a few per cent (the flow is linearised per step; the UV sphere's
  // pole fans are its least regular part), and it stays round.
  EXPECT_NEAR(tcr_test::enclosed_volume(faired) / v0, 1.0, 0.05);
  double low = 1e9;
  double high = 0.0;
  for (const Eigen::Vector3d& p : faired.points)
  {
    low = std::min(low, p.norm());
    high = std::max(high, p.norm());
  }
  EXPECT_LT(high - low, 0.03);
}

TEST(SurfaceDiffusionFlow, RefusesNonFiniteInput)
{
  tcr::TriangleSurface s = tcr_test::flat_grid(4);
  s.points[5].y() = std::nan("");
  std::vector<Eigen::Vector3d> moved;
  tcr::DiffusionFlowReport report;
  std::string error;
  EXPECT_FALSE(tcr::surface_diffusion_step(s, {}, tcr::DiffusionFlowOptions(), moved, report, error));
  EXPECT_NE(error.find("finite"), std::string::npos) << error;
}

namespace
{
// A sphere whose free vertices are pushed radially by a deterministic wiggle.
tcr::TriangleSurface wiggled_sphere(std::vector<char>& fixed)
{
  std::vector<int> ring;
  tcr::TriangleSurface s = tcr_test::uv_sphere(16, 32, 1.0, &ring);
  fixed.assign(s.points.size(), 0);
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    fixed[v] = ring[v] == 8 ? 1 : 0;
    if (!fixed[v])
    {
      s.points[v] *= 1.0 + 0.05 * std::sin(7.0 * static_cast<double>(v));
    }
  }
  return s;
}
} // namespace

TEST(SurfaceDiffusionFlow, ANormalOnlyStepMovesNoVertexSideways)
{
  std::vector<char> fixed;
  const tcr::TriangleSurface s = wiggled_sphere(fixed);
  std::vector<Eigen::Vector3d> normal(s.points.size(), Eigen::Vector3d::Zero());
  for (const std::array<int, 3>& t : s.triangles)
  {
    const Eigen::Vector3d n = (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]);
    for (int v : t)
    {
      normal[v] += n;
    }
  }
  tcr::DiffusionFlowOptions options;
  options.lengthScale = 0.5; // a long step: half the radius
  options.normalOnly = true;
  options.factorize = true;
  std::vector<Eigen::Vector3d> moved;
  tcr::DiffusionFlowReport report;
  std::string error;
  ASSERT_TRUE(tcr::surface_diffusion_step(s, fixed, options, moved, report, error)) << error;
  EXPECT_GT(report.largestMove, 0.01);
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    const Eigen::Vector3d d = moved[v] - s.points[v];
    if (fixed[v])
    {
      EXPECT_EQ(moved[v], s.points[v]);
      continue;
    }
    EXPECT_LT(d.cross(normal[v].normalized()).norm(), 1e-12 + 1e-9 * d.norm()) << "vertex " << v;
  }
}

TEST(SurfaceDiffusionFlow, TheFactorisedSolveGivesTheConjugateGradientsStep)
{
  std::vector<char> fixed;
  const tcr::TriangleSurface s = wiggled_sphere(fixed);
  tcr::DiffusionFlowOptions options;
  options.time = 2.0;
  options.tolerance = 1e-12;
  std::vector<Eigen::Vector3d> iterated, factorised;
  tcr::DiffusionFlowReport report;
  std::string error;
  ASSERT_TRUE(tcr::surface_diffusion_step(s, fixed, options, iterated, report, error)) << error;
  options.factorize = true;
  ASSERT_TRUE(tcr::surface_diffusion_step(s, fixed, options, factorised, report, error)) << error;
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    EXPECT_NEAR((iterated[v] - factorised[v]).norm(), 0.0, 1e-9) << "vertex " << v;
  }
}

TEST(SurfaceDiffusionFlow, AFactorisationKeptForTheNextStepGivesTheSameBytes)
{
  // Three factorised steps chained on one mesh, with and without the kept analysis: the same
  // positions bit for bit, one analysis for the three; another mesh is analysed afresh.
  std::vector<char> fixed;
  const tcr::TriangleSurface s = wiggled_sphere(fixed);
  tcr::DiffusionFlowOptions options;
  options.time = 100.0;
  options.factorize = true;
  options.curvatureSmoothing = 0.1;
  tcr::DiffusionFactorisation kept;
  tcr::TriangleSurface fresh = s, reused = s;
  for (int step = 0; step < 3; ++step)
  {
    std::vector<Eigen::Vector3d> a, b;
    tcr::DiffusionFlowReport report;
    std::string error;
    ASSERT_TRUE(tcr::surface_diffusion_step(fresh, fixed, options, a, report, error)) << error;
    ASSERT_TRUE(tcr::surface_diffusion_step(reused, fixed, options, b, report, error, &kept)) << error;
    fresh.points = a;
    reused.points = b;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t v = 0; v < a.size(); ++v)
    {
      ASSERT_EQ(a[v], b[v]) << "step " << step << ", vertex " << v;
    }
    EXPECT_NE(a, s.points); // the steps move the surface
  }
  EXPECT_EQ(kept.analyses, 1);
  EXPECT_EQ(kept.factorisations, 3);
  std::vector<char> sphereFixed;
  const tcr::TriangleSurface other = tcr_test::uv_sphere(8, 16);
  sphereFixed.assign(other.points.size(), 0);
  sphereFixed[0] = 1;
  std::vector<Eigen::Vector3d> moved;
  tcr::DiffusionFlowReport report;
  std::string error;
  ASSERT_TRUE(tcr::surface_diffusion_step(other, sphereFixed, options, moved, report, error, &kept)) << error;
  EXPECT_EQ(kept.analyses, 2);
  EXPECT_EQ(kept.factorisations, 4);
}

namespace
{
// The farthest any vertex is from the unit sphere after one long step of the flow with the
// equator fixed, with or without the curvature target.
double long_step_off_the_sphere(double curvatureSmoothing)
{
  std::vector<int> ring;
  const tcr::TriangleSurface s = tcr_test::uv_sphere(24, 48, 1.0, &ring);
  std::vector<char> equator(s.points.size(), 0);
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    equator[v] = ring[v] == 12 ? 1 : 0;
  }
  tcr::DiffusionFlowOptions options;
  options.lengthScale = 0.5; // t = 0.06 R^4, about 200 h^4: far past the facets' scale
  options.factorize = true;
  options.curvatureSmoothing = curvatureSmoothing;
  std::vector<Eigen::Vector3d> moved;
  tcr::DiffusionFlowReport report;
  std::string error;
  EXPECT_TRUE(tcr::surface_diffusion_step(s, equator, options, moved, report, error)) << error;
  double off = 0.0;
  for (const Eigen::Vector3d& p : moved)
  {
    off = std::max(off, std::abs(p.norm() - 1.0));
  }
  return off;
}
} // namespace

TEST(SurfaceDiffusionFlow, WithTheCurvatureTargetALongStepKeepsASphereThroughItsEquator)
{
  // Towards L x = 0 the sphere flattens towards the minimal surface its equator spans (two
  // discs): the poles sink. Towards its own, constant, curvature the sphere is a fixed point.
  const double flattened = long_step_off_the_sphere(0.0);
  const double kept = long_step_off_the_sphere(3.0 * 2.0 * M_PI / 48.0);
  EXPECT_GT(flattened, 0.1) << "the poles should sink without the target";
  EXPECT_LT(kept, 0.01) << "off the sphere by " << kept;
}
