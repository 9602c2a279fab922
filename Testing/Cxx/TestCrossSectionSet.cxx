// The data model's geometry helpers on inputs whose answers are known by hand.
#include "core/cross_section_set.h"

#include <gtest/gtest.h>

using tcr::Plane;

TEST(CrossSectionSet, PlaneBasisIsOrthonormalAndRightHanded)
{
  for (const Eigen::Vector3d n : { Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0),
         Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 2, 3).normalized() })
  {
    Eigen::Vector3d u, v;
    tcr::plane_basis(n, u, v);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_NEAR(u.dot(n), 0.0, 1e-12);
    EXPECT_NEAR(u.dot(v), 0.0, 1e-12);
    EXPECT_NEAR((u.cross(v) - n).norm(), 0.0, 1e-12);
  }
}

TEST(CrossSectionSet, SignedAreaOfUnitSquareSeenFromNormal)
{
  tcr::Curve c;
  c.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  Plane up; // normal +z: the square runs counter-clockwise
  EXPECT_NEAR(tcr::signed_area(up, c), 1.0, 1e-12);
  Plane down;
  down.normal = { 0, 0, -1 };
  EXPECT_NEAR(tcr::signed_area(down, c), -1.0, 1e-12);
}

TEST(CrossSectionSet, FitPlaneRecoversTiltedPlane)
{
  const Eigen::Vector3d n = Eigen::Vector3d(1, -2, 2).normalized();
  Eigen::Vector3d u, v;
  tcr::plane_basis(n, u, v);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 12; ++i)
  {
    const double a = i * 0.5;
    pts.push_back(Eigen::Vector3d(3, 4, 5) + std::cos(a) * u * 2 + std::sin(a) * v);
  }
  double residual = 1;
  const Plane p = tcr::fit_plane(pts, &residual);
  EXPECT_LT(residual, 1e-12);
  EXPECT_NEAR(std::abs(p.normal.dot(n)), 1.0, 1e-12);
  EXPECT_NEAR((p.origin - Eigen::Vector3d(3, 4, 5)).dot(n), 0.0, 1e-12);
}

TEST(CrossSectionSet, PointInPolygon)
{
  const std::vector<Eigen::Vector2d> square = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  EXPECT_TRUE(tcr::point_in_polygon({ 1, 1 }, square));
  EXPECT_FALSE(tcr::point_in_polygon({ 3, 1 }, square));
  EXPECT_FALSE(tcr::point_in_polygon({ -0.1, 1 }, square));
}

TEST(CrossSectionSet, CountsAndBounds)
{
  tcr::CrossSectionSet s;
  s.planes.resize(2);
  s.curves.resize(3);
  s.curves[0].plane = 0;
  s.curves[1].plane = 1;
  s.curves[2].plane = 1;
  s.curves[0].points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  s.curves[1].points = { { -1, 5, 2 } };
  EXPECT_EQ(s.curves_on_plane(1), 2);
  EXPECT_EQ(s.vertex_count(), 4u);
  const tcr::Bounds b = s.bounds();
  EXPECT_TRUE(b.valid);
  EXPECT_EQ(b.min, Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(b.max, Eigen::Vector3d(1, 5, 2));
}
