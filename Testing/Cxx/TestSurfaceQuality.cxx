// The crease measure (surface_quality.h) on surfaces whose dihedral angles are known by hand.
#include "surfacing/surface_quality.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(SurfaceQuality, CubeEdgesAreRightAnglesAndFaceDiagonalsFlat)
{
  const tcr::TriangleSurface cube = tcr_test::unit_cube();
  const tcr::SurfaceQuality q = tcr::measure_surface_quality(cube, {});
  EXPECT_EQ(q.edges, 18); // 12 cube edges at 90 degrees, 6 face diagonals at 0
  EXPECT_NEAR(q.dihedralMean, 60.0, 1e-9);
  EXPECT_NEAR(q.dihedralP95, 90.0, 1e-9);
  EXPECT_NEAR(q.dihedralMax, 90.0, 1e-9);
  EXPECT_NEAR(q.minAngle, 45.0, 1e-9);
  EXPECT_EQ(q.curveEdges, 0);
  EXPECT_EQ(q.curveDihedralMean, 0.0);
}

TEST(SurfaceQuality, CurveEdgesAreTheEdgesBetweenTwoCurveVertices)
{
  const tcr::TriangleSurface cube = tcr_test::unit_cube();
  // The top face's four vertices: its 4 edges (90 degrees) and its diagonal (0) are curve edges.
  const std::vector<char> top = { 0, 0, 0, 0, 1, 1, 1, 1 };
  const tcr::SurfaceQuality q = tcr::measure_surface_quality(cube, top);
  EXPECT_EQ(q.curveEdges, 5);
  EXPECT_NEAR(q.curveDihedralMean, 4 * 90.0 / 5, 1e-9);
  EXPECT_NEAR(q.otherDihedralMean, (8 * 90.0) / 13, 1e-9);
}

TEST(SurfaceQuality, AFlatGridHasNoDihedralAngle)
{
  const tcr::SurfaceQuality q = tcr::measure_surface_quality(tcr_test::flat_grid(5), {});
  EXPECT_EQ(q.edges, 40); // 56 edges of which 16 on the border
  EXPECT_NEAR(q.dihedralMean, 0.0, 1e-12);
  EXPECT_NEAR(q.minAngle, 45.0, 1e-9);
}

TEST(SurfaceQuality, ACreaseShowsAlongTheCurveOnly)
{
  std::vector<char> equator;
  const tcr::TriangleSurface lens = tcr_test::creased_lens(24, 48, 0.5, &equator);
  const tcr::SurfaceQuality q = tcr::measure_surface_quality(lens, equator);
  EXPECT_EQ(q.curveEdges, 48);
  // Each cone's normal at the equator is atan(1 / 0.5) from the plane's: the crease (the angle
  // between the two normals) is twice that.
  EXPECT_NEAR(q.curveDihedralMean, 2.0 * std::atan(2.0) * 180.0 / M_PI, 0.5);
  EXPECT_LT(q.otherDihedralMean, 0.2 * q.curveDihedralMean);
  // Against the edges that run along the equator next to it, the crease stands out as well.
  EXPECT_EQ(q.curveEdgesCompared, 48);
  EXPECT_GT(q.curveLocalRatio, 4.0);
}

TEST(SurfaceQuality, ATorusBentMostAcrossItsCurvesHasNoLocalCrease)
{
  // An exact torus (ring radius 3, tube radius 1) on a grid of 96 x 32 vertices; the curves
  // are 4 of its rings around the axis, as planes normal to the axis cut them. The tube bends
  // across those rings 3-4 times as much as the ring bends along them, so the curve edges'
  // mean is well above the overall mean although nothing marks the curves: the local ratio,
  // against the ring edges next to them, is 1.
  const int nu = 96, nv = 32;
  tcr::TriangleSurface torus;
  std::vector<char> curve;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double u = 2.0 * M_PI * i / nu, v = 2.0 * M_PI * j / nv;
      torus.points.emplace_back((3.0 + std::cos(v)) * std::cos(u), (3.0 + std::cos(v)) * std::sin(u),
        std::sin(v));
      curve.push_back(j % 8 == 2 ? 1 : 0);
    }
  }
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu;
      const int c = ((j + 1) % nv) * nu + (i + 1) % nu, d = ((j + 1) % nv) * nu + i;
      torus.triangles.push_back({ a, b, c });
      torus.triangles.push_back({ a, c, d });
    }
  }
  const tcr::SurfaceQuality q = tcr::measure_surface_quality(torus, curve);
  EXPECT_EQ(q.curveEdges, 4 * nu);
  EXPECT_EQ(q.curveEdgesCompared, 4 * nu);
  EXPECT_GT(q.curveDihedralMean, 1.4 * q.dihedralMean);
  EXPECT_NEAR(q.curveLocalRatio, 1.0, 0.1);
}
