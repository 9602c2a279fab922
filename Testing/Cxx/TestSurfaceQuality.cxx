// The crease measure (surface_quality.h) on surfaces whose dihedral angles are known by hand.
#include "surfacing/surface_quality.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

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
}
