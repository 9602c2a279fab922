// Tangential relaxation (tangential_relaxation.h): a displaced vertex of a flat grid goes back
// towards its ring's centroid and stays in the plane; on a sphere every move is tangential;
// fixed vertices do not move.
#include "surfacing/tangential_relaxation.h"
#include "surface_test_meshes.h"

#include <gtest/gtest.h>

TEST(TangentialRelaxation, ADisplacedVertexReturnsTowardsItsRingInThePlane)
{
  std::vector<char> boundary;
  tcr::TriangleSurface grid = tcr_test::flat_grid(5, &boundary);
  const int centre = 2 * 5 + 2;
  grid.points[centre] += Eigen::Vector3d(0.3, -0.2, 0.0);
  const std::vector<Eigen::Vector3d> moved = tcr::relax_tangentially(grid, boundary);
  EXPECT_LT((moved[centre] - Eigen::Vector3d(2, 2, 0)).norm(), 0.5 * std::hypot(0.3, 0.2));
  for (std::size_t v = 0; v < moved.size(); ++v)
  {
    EXPECT_EQ(moved[v].z(), 0.0);
    if (boundary[v])
    {
      EXPECT_EQ(moved[v], grid.points[v]);
    }
  }
}

TEST(TangentialRelaxation, MovesOnASphereAreTangential)
{
  const tcr::TriangleSurface sphere = tcr_test::uv_sphere(12, 24);
  const std::vector<Eigen::Vector3d> moved =
    tcr::relax_tangentially(sphere, std::vector<char>(sphere.points.size(), 0), 0.5);
  for (std::size_t v = 0; v < moved.size(); ++v)
  {
    const Eigen::Vector3d move = moved[v] - sphere.points[v];
    // The vertex normal of a UV sphere is radial up to the ring's asymmetry; a move straight to
    // the ring's centroid would be mostly radial (inwards).
    EXPECT_LT(std::abs(move.dot(sphere.points[v].normalized())), 0.1 * move.norm() + 1e-12)
      << "vertex " << v;
  }
}
