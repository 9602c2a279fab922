// Putting the points of simplified curve segments back into a glued surface: fans from the
// opposite corner, a centroid fan where a triangle has two split sides, topology and tags kept,
// and the failure when a segment is not an edge.
#include "surfacing/curve_point_reinsertion.h"
#include "surfacing/surface_checks.h"

#include <gtest/gtest.h>

#include <set>

namespace
{

// An octahedron (outward triangles) whose equator (+x, +y, -x, -y) is a curve; cells 0 above,
// 1 below.
tcr::GluedSurface octahedron()
{
  tcr::GluedSurface g;
  g.surface.points = { { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  for (int k = 0; k < 4; ++k)
  {
    const int a = k, b = (k + 1) % 4;
    g.surface.triangles.push_back({ a, b, 4 });
    g.triangleCell.push_back(0);
    g.triangleContour.push_back(0);
    g.surface.triangles.push_back({ b, a, 5 });
    g.triangleCell.push_back(1);
    g.triangleContour.push_back(0);
  }
  g.curveVertex = { 1, 1, 1, 1, 0, 0 };
  return g;
}

// A tetrahedron on four curve vertices, its triangle t in cell t; triangle 0 (0, 2, 1) lies in
// the plane z = 0.
tcr::GluedSurface tetrahedron()
{
  tcr::GluedSurface g;
  g.surface.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  g.surface.triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  g.triangleCell = { 0, 1, 2, 3 };
  g.triangleContour = { 0, 0, 0, 0 };
  g.curveVertex = { 1, 1, 1, 1 };
  return g;
}

// Points on the unit circle strictly between the equator's corners k and k + 1.
tcr::SimplifiedCurveSegment quarter(const tcr::GluedSurface& g, int k, int n)
{
  tcr::SimplifiedCurveSegment s;
  s.a = g.surface.points[k];
  s.b = g.surface.points[(k + 1) % 4];
  for (int i = 1; i <= n; ++i)
  {
    const double t = (k + static_cast<double>(i) / (n + 1)) * M_PI / 2;
    s.dropped.emplace_back(std::cos(t), std::sin(t), 0.0);
  }
  return s;
}

void expect_sphere(const tcr::GluedSurface& g)
{
  const tcr::SurfaceReport r = tcr::check_surface(g.surface);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented());
  EXPECT_EQ(r.degenerateTriangles, 0);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.selfIntersections, 0);
  EXPECT_EQ(g.curveVertex.size(), g.surface.points.size());
  EXPECT_EQ(g.triangleCell.size(), g.surface.triangles.size());
  EXPECT_EQ(g.triangleContour.size(), g.surface.triangles.size());
}
} // namespace

TEST(CurvePointReinsertion, PointsGoBackAlongTheirSegmentAsCurveVertices)
{
  tcr::GluedSurface g = octahedron();
  const std::vector<tcr::SimplifiedCurveSegment> segments = { quarter(g, 0, 3), quarter(g, 2, 1) };
  tcr::CurveReinsertionReport report;
  std::string error;
  ASSERT_TRUE(tcr::reinsert_curve_points(segments, g, report, error)) << error;
  EXPECT_EQ(report.segments, 2);
  EXPECT_EQ(report.pointsInserted, 4);
  EXPECT_EQ(report.centroidFans, 0);
  // Each split side's two triangles become fans of (points + 1) triangles from their apex.
  EXPECT_EQ(g.surface.points.size(), 10u);
  EXPECT_EQ(g.surface.triangles.size(), 8u + 2 * 3 + 2 * 1);
  expect_sphere(g);
  for (std::size_t v = 6; v < 10; ++v)
  {
    EXPECT_TRUE(g.curveVertex[v]);
    EXPECT_NEAR(g.surface.points[v].norm(), 1.0, 1e-15);
  }
  // Tags follow the triangle they were cut from: as many above as below.
  int above = 0;
  for (std::size_t t = 0; t < g.surface.triangles.size(); ++t)
  {
    const bool up = g.surface.points[g.surface.triangles[t][0]].z() > 0.5 ||
      g.surface.points[g.surface.triangles[t][1]].z() > 0.5 ||
      g.surface.points[g.surface.triangles[t][2]].z() > 0.5;
    EXPECT_EQ(g.triangleCell[t], up ? 0 : 1);
    above += up ? 1 : 0;
  }
  EXPECT_EQ(above, 8);
}

TEST(CurvePointReinsertion, ATriangleWithTwoSplitSidesIsFannedFromItsCentroid)
{
  // A tetrahedron on four curve vertices; sides 0-1 and 1-2 of triangle (0, 1, 2) are split.
  tcr::GluedSurface g = tetrahedron();
  tcr::SimplifiedCurveSegment s01, s12;
  s01.a = g.surface.points[0];
  s01.b = g.surface.points[1];
  s01.dropped = { { 0.3, -0.01, 0 }, { 0.6, -0.01, 0 } };
  s12.a = g.surface.points[1];
  s12.b = g.surface.points[2];
  s12.dropped = { { 0.5, 0.49, 0 } };
  tcr::CurveReinsertionReport report;
  std::string error;
  ASSERT_TRUE(tcr::reinsert_curve_points({ s01, s12 }, g, report, error)) << error;
  EXPECT_EQ(report.pointsInserted, 3);
  EXPECT_EQ(report.centroidFans, 1);
  expect_sphere(g);
  // 4 + 3 points + 1 centroid (free); the bottom is a fan of 6 triangles about it, the two other
  // split triangles fans of 3 and 2.
  ASSERT_EQ(g.surface.points.size(), 8u);
  EXPECT_FALSE(g.curveVertex[7]);
  EXPECT_EQ(g.surface.triangles.size(), 6u + 3 + 2 + 1);
  std::multiset<int> cells(g.triangleCell.begin(), g.triangleCell.end());
  EXPECT_EQ(cells.count(0), 6u);
  EXPECT_EQ(cells.count(1), 3u);
  EXPECT_EQ(cells.count(2), 2u);
  EXPECT_EQ(cells.count(3), 1u);
}

TEST(CurvePointReinsertion, ASegmentThatIsNotAnEdgeLeavesTheSurfaceAsItWas)
{
  tcr::GluedSurface g = octahedron();
  const tcr::GluedSurface before = g;
  tcr::SimplifiedCurveSegment across; // +x to -x: a chord through the octahedron, not an edge
  across.a = g.surface.points[0];
  across.b = g.surface.points[2];
  across.dropped = { { 0, 0.01, 0 } };
  tcr::CurveReinsertionReport report;
  std::string error;
  EXPECT_FALSE(tcr::reinsert_curve_points({ across }, g, report, error));
  EXPECT_NE(error.find("not an edge"), std::string::npos) << error;
  tcr::SimplifiedCurveSegment offSurface = across;
  offSurface.a = Eigen::Vector3d(0.5, 0.5, 0.0);
  EXPECT_FALSE(tcr::reinsert_curve_points({ offSurface }, g, report, error));
  EXPECT_NE(error.find("not a surface vertex"), std::string::npos) << error;
  EXPECT_EQ(g.surface.points, before.surface.points);
  EXPECT_EQ(g.surface.triangles, before.surface.triangles);
  EXPECT_TRUE(tcr::reinsert_curve_points({}, g, report, error));
  EXPECT_EQ(g.surface.triangles, before.surface.triangles);
}

TEST(CurvePointReinsertion, AFanThatWouldTurnOverIsRefused)
{
  // A flat tile triangle on three curve vertices, and a left-out point of its side 0-1 beyond
  // its far corner 2: the fan from 2 would have a triangle facing the other way.
  tcr::GluedSurface g = tetrahedron();
  const tcr::GluedSurface before = g;
  tcr::SimplifiedCurveSegment s01;
  s01.a = g.surface.points[0];
  s01.b = g.surface.points[1];
  s01.dropped = { { 0.5, 0.8, 0 } };
  tcr::CurveReinsertionReport report;
  std::string error;
  EXPECT_FALSE(tcr::reinsert_curve_points({ s01 }, g, report, error));
  EXPECT_NE(error.find("turning over"), std::string::npos) << error;
  EXPECT_EQ(g.surface.triangles, before.surface.triangles);
  // Just inside, it is taken.
  s01.dropped = { { 0.5, 0.4, 0 } };
  EXPECT_TRUE(tcr::reinsert_curve_points({ s01 }, g, report, error)) << error;
}
