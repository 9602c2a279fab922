// Accuracy against an implicit shape (shape_accuracy.h): a fine mesh of the shape itself is
// close in every figure; the same mesh scaled by 1.2 is 0.2 R away with an overlap of 1/1.2^3.
#include "fixtures/shape_accuracy.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

namespace
{
tcr::ImplicitShape ball(double radius)
{
  tcr::ImplicitShape s;
  s.name = "ball";
  s.f = [radius](const Eigen::Vector3d& p) { return p.norm() - radius; };
  s.bounds.add(Eigen::Vector3d::Constant(-1.3 * radius));
  s.bounds.add(Eigen::Vector3d::Constant(1.3 * radius));
  return s;
}
} // namespace

TEST(ShapeAccuracy, AMeshOfTheShapeMatchesIt)
{
  const double radius = 40.0;
  const tcr::TriangleSurface sphere = tcr_test::uv_sphere(48, 96, radius);
  const tcr::ShapeAccuracy a = tcr::compare_with_shape(sphere, ball(radius), 1.0);
  EXPECT_LT(a.meanDistance, 0.05);
  EXPECT_LT(a.hausdorff, 0.2);
  EXPECT_GT(a.volumeOverlap, 0.97);
  EXPECT_LT(a.normalDeviationDegrees, 1.0);
  EXPECT_NEAR(a.volume, 4.0 / 3.0 * M_PI * radius * radius * radius, 0.01 * a.volume);
  EXPECT_GT(a.shapeSamples, 1000);
}

TEST(ShapeAccuracy, AScaledMeshIsFarByTheScale)
{
  const double radius = 40.0;
  tcr::TriangleSurface sphere = tcr_test::uv_sphere(48, 96, radius * 1.2);
  const tcr::ShapeAccuracy a = tcr::compare_with_shape(sphere, ball(radius), 1.0);
  EXPECT_NEAR(a.meanDistance, 0.2 * radius, 0.05 * radius);
  EXPECT_NEAR(a.shapeToSurfaceMean, 0.2 * radius, 0.05 * radius);
  EXPECT_NEAR(a.volumeOverlap, 1.0 / (1.2 * 1.2 * 1.2), 0.02);
  EXPECT_LT(a.normalDeviationDegrees, 1.0) << "concentric spheres have the same normals";
}
