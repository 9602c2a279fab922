// Face triangulations and cell boundaries: areas, arcs as edges, labels against the face regions,
// sharing between the two cells of a face, closed oriented cell boundaries of the cells' volume,
// loop ids; on a box, spheres cut by planes, rings on parallel planes and the paper's examples.
#include "exploration/cell_boundary.h"
#include "exploration/cell_mesh.h"
#include "io/contour_format.h"
#include "arrangement/cross_section_arrangement.h"
#include "exploration/face_triangulation.h"
#include "test_support.h"
#include "validation/validate_cross_sections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace
{

// A circle on the plane through `origin` with `normal`, counter-clockwise about the normal
// (inside on the left) or clockwise for a hole, `n` points from angle `phase`. Its plane is
// appended unless `plane` names an existing one.
void add_circle(tcr::CrossSectionSet& set,
  const Eigen::Vector3d& origin,
  const Eigen::Vector3d& normal,
  double radius,
  int n,
  double phase = 0.2,
  int plane = -1,
  bool hole = false)
{
  if (plane < 0)
  {
    tcr::Plane p;
    p.origin = origin;
    p.normal = normal.normalized();
    set.planes.push_back(p);
    plane = static_cast<int>(set.planes.size()) - 1;
  }
  Eigen::Vector3d u, v;
  tcr::plane_basis(set.planes[plane].normal, u, v);
  tcr::Curve c;
  c.plane = plane;
  for (int i = 0; i < n; ++i)
  {
    const double t = (hole ? -1.0 : 1.0) * (phase + 2 * M_PI * i / n);
    c.points.push_back(origin + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  set.curves.push_back(c);
}

tcr::Arrangement arrange(tcr::CrossSectionSet& set)
{
  set.labelsExplicit = true;
  const tcr::ValidationReport r = tcr::validate_cross_sections(set);
  EXPECT_TRUE(r.ok()) << r.first_error();
  tcr::Arrangement a;
  std::string error;
  EXPECT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error)) << error;
  return a;
}

Eigen::Vector3d face_normal(const tcr::PlaneArrangement& pa, int face)
{
  Eigen::Vector3d n;
  double offset;
  pa.plane_equation(pa.faces[face].plane, n, offset);
  return n;
}

// Area of a closed 3D polygon on a plane with normal n (positive when counter-clockwise).
double polygon_area(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& n)
{
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    s += (p[i] - p[0]).cross(p[(i + 1) % p.size()] - p[0]);
  }
  return 0.5 * s.dot(n);
}

// Area of a face region from the curve arrangement's description (independent of the mesh).
double region_area(const tcr::Arrangement& a, int face, const tcr::FaceRegion& r)
{
  const tcr::PlaneArrangement& pa = a.cells;
  const Eigen::Vector3d n = face_normal(pa, face);
  double area = 0.0;
  if (r.closedArc >= 0)
  {
    area = std::abs(polygon_area(a.curves.arcs[r.closedArc].points, n));
  }
  else if (r.outer.empty())
  {
    std::vector<Eigen::Vector3d> poly;
    for (int v : pa.faces[face].vertices)
    {
      poly.push_back(pa.vertices[v]);
    }
    area = polygon_area(poly, n);
  }
  else
  {
    std::vector<Eigen::Vector3d> poly;
    for (const tcr::RegionStep& s : r.outer)
    {
      if (s.arc >= 0)
      {
        std::vector<Eigen::Vector3d> pts = a.curves.arcs[s.arc].points;
        if (s.reversed)
        {
          std::reverse(pts.begin(), pts.end());
        }
        poly.insert(poly.end(), pts.begin(), pts.end());
      }
      else
      {
        poly.insert(poly.end(), s.boundary.begin(), s.boundary.end());
      }
    }
    area = polygon_area(poly, n);
  }
  for (int h : r.holes)
  {
    area -= std::abs(polygon_area(a.curves.arcs[h].points, n));
  }
  return area;
}

tcr::ArrangementTriangulation triangulate(const tcr::Arrangement& a,
  tcr::TriangulationOptions options = tcr::TriangulationOptions())
{
  tcr::ArrangementTriangulation t;
  std::string error;
  EXPECT_TRUE(tcr::triangulate_arrangement(a, options, t, error)) << error;
  return t;
}

std::array<int, 3> canonical(std::array<int, 3> t)
{
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

// Every invariant of the face triangulations and the cell boundaries.
// `simplified`: dense arcs may stand for their points (TriangulationOptions::
// curveSimplification), so arcs are shorter and inside areas differ by at most that tolerance
// along the arcs.
void check_all(const tcr::Arrangement& a,
  const tcr::ArrangementTriangulation& tri,
  bool strictSeeds = true,
  double simplified = 0.0)
{
  const tcr::PlaneArrangement& pa = a.cells;
  const double diag = (pa.boxMax - pa.boxMin).norm();
  ASSERT_EQ(tri.faces.size(), pa.faces.size());
  EXPECT_EQ(tri.points.size(), tri.seed.size());
  if (strictSeeds)
  {
    EXPECT_EQ(tri.seedConflicts, 0);
  }
  // Edge subdivisions: from v0 to v1, no piece longer than h.
  for (const tcr::EdgeSubdivision& e : tri.edges)
  {
    ASSERT_GE(e.points.size(), 2u);
    EXPECT_EQ(e.points.front(), e.v0);
    EXPECT_EQ(e.points.back(), e.v1);
    for (std::size_t i = 0; i + 1 < e.points.size(); ++i)
    {
      EXPECT_LE((tri.points[e.points[i + 1]] - tri.points[e.points[i]]).norm(), tri.h * (1 + 1e-9));
    }
  }
  for (std::size_t f = 0; f < pa.faces.size(); ++f)
  {
    const tcr::FaceTriangulation& ft = tri.faces[f];
    const Eigen::Vector3d n = face_normal(pa, static_cast<int>(f));
    std::vector<Eigen::Vector3d> poly;
    for (int v : pa.faces[f].vertices)
    {
      poly.push_back(pa.vertices[v]);
    }
    const double faceArea = polygon_area(poly, n);
    double area = 0.0, insideArea = 0.0;
    std::set<std::pair<int, int>> edges;
    for (std::size_t t = 0; t < ft.triangles.size(); ++t)
    {
      const auto& tr = ft.triangles[t];
      const double ta =
        0.5 *
        (ft.points[tr[1]] - ft.points[tr[0]]).cross(ft.points[tr[2]] - ft.points[tr[0]]).dot(n);
      EXPECT_GT(ta, 0.0) << "face " << f << " triangle " << t << " is not counter-clockwise";
      area += ta;
      insideArea += ft.inside[t] ? ta : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        edges.insert({ tr[k], tr[(k + 1) % 3] });
      }
    }
    EXPECT_NEAR(area, faceArea, 1e-9 * diag * diag) << "face " << f;
    // Points on the plane, shared points equal to the global ones.
    for (std::size_t i = 0; i < ft.points.size(); ++i)
    {
      EXPECT_NEAR(n.dot(ft.points[i] - poly[0]), 0.0, 1e-9 * diag) << "face " << f;
      EXPECT_EQ(ft.points[i], tri.points[ft.pointIds[i]]);
      // A 1 on any face makes the point 1 (a curve touching an edge is 0 on the other plane).
      EXPECT_TRUE(ft.seed[i] == tri.seed[ft.pointIds[i]] || (!strictSeeds && !ft.seed[i]));
    }
    // Arcs: every segment is a triangle edge; pieces add up to each arc's length.
    std::map<int, double> arcLength;
    for (std::size_t e = 0; e < ft.constrainedEdges.size(); ++e)
    {
      const auto& c = ft.constrainedEdges[e];
      EXPECT_TRUE(edges.count({ c[0], c[1] }) || edges.count({ c[1], c[0] }))
        << "face " << f << ": arc segment " << e << " is not a triangle edge";
      arcLength[ft.constrainedEdgeArc[e]] += (ft.points[c[1]] - ft.points[c[0]]).norm();
      EXPECT_EQ(ft.seed[c[0]], 1);
      EXPECT_EQ(ft.seed[c[1]], 1);
    }
    double faceArcLength = 0.0;
    for (int arc : a.curves.faces[f].arcs)
    {
      const double length = a.curves.arcs[arc].length();
      faceArcLength += length;
      if (simplified > 0.0)
      {
        EXPECT_LE(arcLength[arc], length + 1e-8 * diag) << "face " << f << " arc " << arc;
        EXPECT_GE(arcLength[arc], 0.9 * length) << "face " << f << " arc " << arc;
      }
      else
      {
        EXPECT_NEAR(arcLength[arc], length, 1e-8 * diag) << "face " << f << " arc " << arc;
      }
    }
    // Labels against the regions.
    double regionInside = 0.0;
    for (const tcr::FaceRegion& r : a.curves.faces[f].regions)
    {
      regionInside += r.inside ? region_area(a, static_cast<int>(f), r) : 0.0;
    }
    EXPECT_NEAR(insideArea, regionInside, 1e-8 * diag * diag + simplified * tri.h * faceArcLength)
      << "face " << f;
  }

  // Cell boundaries.
  std::vector<tcr::CellBoundary> boundaries(pa.cells.size());
  std::vector<std::vector<int>> ids(pa.cells.size());
  for (std::size_t c = 0; c < pa.cells.size(); ++c)
  {
    std::string error;
    ASSERT_TRUE(tcr::cell_boundary(a, tri, static_cast<int>(c), boundaries[c], ids[c], error))
      << error;
    const tcr::CellBoundary& b = boundaries[c];
    double volume = 0.0;
    EXPECT_EQ(tcr::closed_surface_fault(b.points, b.triangles, &volume), "") << "cell " << c;
    EXPECT_NEAR(volume, pa.cells[c].volume, 1e-9 * pa.box_volume()) << "cell " << c;
    EXPECT_EQ(
      static_cast<long long>(b.points.size()) - static_cast<long long>(b.triangles.size()) / 2, 2)
      << "cell " << c << ": not a sphere";
    // The exploration's own input check (cell_mesh.h).
    EXPECT_TRUE(tcr::validate_cell_boundary(b, tcr::CellMeshOptions(), error))
      << "cell " << c << ": " << error;
    // Seeds of 1 are joined only through inside regions: the exploration's refinement of the
    // boundary has nothing left to split.
    tcr::CellBoundary refined = b;
    tcr::CellMeshReport report;
    tcr::refine_cell_boundary(refined, report);
    EXPECT_EQ(report.boundaryChordsSplit, 0) << "cell " << c;
    EXPECT_EQ(report.boundaryTrianglesSplit, 0) << "cell " << c;
    // Loops: curve edges of loop l form one cycle through exactly the points labelled l.
    const auto& loops = a.curves.cells[c].loops;
    EXPECT_EQ(b.loopCount, static_cast<int>(loops.size()));
    for (int l = 0; l < b.loopCount; ++l)
    {
      std::map<int, int> next;
      for (const auto& e : b.curveEdges)
      {
        if (b.curveLoop[e[0]] == l)
        {
          EXPECT_EQ(b.curveLoop[e[1]], l);
          EXPECT_TRUE(next.emplace(e[0], e[1]).second) << "cell " << c << " loop " << l;
        }
      }
      int onLoop = 0;
      for (int v : b.curveLoop)
      {
        onLoop += v == l ? 1 : 0;
      }
      ASSERT_FALSE(next.empty()) << "cell " << c << " loop " << l;
      EXPECT_EQ(static_cast<int>(next.size()), onLoop);
      int v = next.begin()->first, steps = 0;
      do
      {
        ASSERT_TRUE(next.count(v)) << "cell " << c << " loop " << l << " is open at " << v;
        v = next[v];
        ++steps;
      } while (v != next.begin()->first && steps <= onLoop);
      EXPECT_EQ(steps, onLoop) << "cell " << c << " loop " << l << " is not one cycle";
      // Its length is the loop's arcs' length.
      double length = 0.0, expected = 0.0;
      for (const auto& e : b.curveEdges)
      {
        if (b.curveLoop[e[0]] == l)
        {
          const auto& p = b.points[e[0]];
          const auto& q = b.points[e[1]];
          length += std::sqrt(
            std::pow(p[0] - q[0], 2) + std::pow(p[1] - q[1], 2) + std::pow(p[2] - q[2], 2));
        }
      }
      for (int arc : loops[l].arcs)
      {
        expected += a.curves.arcs[arc].length();
      }
      EXPECT_NEAR(length, expected, 1e-8 * diag + (simplified > 0.0 ? 0.1 * expected : 0.0))
        << "cell " << c << " loop " << l;
    }
    for (std::size_t v = 0; v < b.points.size(); ++v)
    {
      if (b.curveLoop[v] >= 0)
      {
        EXPECT_EQ(b.seed[v], 1);
      }
    }
  }
  // Shared faces: the same triangles in both cells, with opposite orientation.
  for (std::size_t f = 0; f < pa.faces.size(); ++f)
  {
    const auto& cells = pa.faces[f].cells;
    if (cells[0] < 0 || cells[1] < 0)
    {
      continue;
    }
    std::set<std::array<int, 3>> side[2];
    for (int s = 0; s < 2; ++s)
    {
      const tcr::CellBoundary& b = boundaries[cells[s]];
      for (std::size_t t = 0; t < b.triangles.size(); ++t)
      {
        if (b.faceId[t] == static_cast<int>(f))
        {
          std::array<int, 3> g;
          for (int k = 0; k < 3; ++k)
          {
            g[k] = ids[cells[s]][b.triangles[t][k]];
          }
          if (s == 1)
          {
            std::swap(g[1], g[2]);
          }
          side[s].insert(canonical(g));
        }
      }
    }
    EXPECT_FALSE(side[0].empty());
    EXPECT_EQ(side[0], side[1]) << "face " << f << " differs between cells " << cells[0] << " and "
                                << cells[1];
  }
}

} // namespace

TEST(FaceTriangulation, BoxWithoutPlanes)
{
  tcr::Arrangement a;
  std::string error;
  ASSERT_TRUE(tcr::build_plane_arrangement(Eigen::Vector3d(0, 0, 0),
    Eigen::Vector3d(1, 2, 3),
    {},
    tcr::PlaneArrangementOptions(),
    a.cells,
    error))
    << error;
  tcr::CrossSectionSet empty;
  ASSERT_TRUE(tcr::build_curve_arrangement(empty, a.cells, a.curves, error)) << error;
  ASSERT_EQ(a.cells.faces.size(), 6u);
  tcr::TriangulationOptions options;
  options.density = 0.1;
  const tcr::ArrangementTriangulation tri = triangulate(a, options);
  check_all(a, tri);
  tcr::CellBoundary b;
  ASSERT_TRUE(tcr::cell_boundary(a, tri, 0, b, error)) << error;
  EXPECT_EQ(b.loopCount, 0);
  for (int s : b.seed)
  {
    EXPECT_EQ(s, 0);
  }
  for (int l : b.curveLoop)
  {
    EXPECT_EQ(l, -1);
  }
  EXPECT_TRUE(b.curveEdges.empty());
  // Refined to about h: a few hundred triangles, each edge at most h long on the box edges.
  EXPECT_GT(b.triangles.size(), 6u * 2u * 25u);
}

TEST(FaceTriangulation, SphereOnThreeOrthogonalPlanes)
{
  tcr::CrossSectionSet set;
  const int n = 48;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, n, 0.1);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 1.0, n, 0.37);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, n, 0.71);
  const tcr::Arrangement a = arrange(set);
  ASSERT_EQ(a.cells.cells.size(), 8u);
  const tcr::ArrangementTriangulation tri = triangulate(a);
  check_all(a, tri);
  // Each quarter face with an arc: inside area = a quarter of the (polygonal) disc.
  for (std::size_t f = 0; f < a.cells.faces.size(); ++f)
  {
    if (a.curves.faces[f].arcs.empty())
    {
      continue;
    }
    const tcr::FaceTriangulation& ft = tri.faces[f];
    const Eigen::Vector3d nn = face_normal(a.cells, static_cast<int>(f));
    double inside = 0.0;
    for (std::size_t t = 0; t < ft.triangles.size(); ++t)
    {
      const auto& tr = ft.triangles[t];
      inside += ft.inside[t] ? 0.5 * (ft.points[tr[1]] - ft.points[tr[0]])
                                       .cross(ft.points[tr[2]] - ft.points[tr[0]])
                                       .dot(nn)
                             : 0.0;
    }
    EXPECT_NEAR(inside, M_PI / 4, 0.01) << "face " << f;
  }
  // Every cell: one loop through its three arcs, all the loop's points labelled 1.
  for (std::size_t c = 0; c < a.cells.cells.size(); ++c)
  {
    tcr::CellBoundary b;
    std::string error;
    ASSERT_TRUE(tcr::cell_boundary(a, tri, static_cast<int>(c), b, error)) << error;
    EXPECT_EQ(b.loopCount, 1);
    int onLoop = 0;
    for (int l : b.curveLoop)
    {
      onLoop += l == 0 ? 1 : 0;
    }
    EXPECT_GE(onLoop, 3 * n / 4);
  }
}

TEST(FaceTriangulation, ParallelAndSerialRunsAgree)
{
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0.2, 0), 1.0, 40, 0.1);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0.3), 1.0, 40, 0.2);
  add_circle(set, Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d::UnitZ(), std::sqrt(1 - 0.09), 40);
  const tcr::Arrangement a = arrange(set);
  tcr::TriangulationOptions serial;
  serial.parallel = false;
  const tcr::ArrangementTriangulation t0 = triangulate(a, serial);
  const tcr::ArrangementTriangulation t1 = triangulate(a);
  check_all(a, t1);
  ASSERT_EQ(t0.points.size(), t1.points.size());
  EXPECT_EQ(t0.points, t1.points);
  for (std::size_t f = 0; f < t0.faces.size(); ++f)
  {
    EXPECT_EQ(t0.faces[f].triangles, t1.faces[f].triangles) << "face " << f;
    EXPECT_EQ(t0.faces[f].pointIds, t1.faces[f].pointIds) << "face " << f;
  }
}

TEST(FaceTriangulation, RingsOnParallelPlanes)
{
  // An annulus (outer circle and a clockwise hole) on three parallel planes: closed arcs only.
  tcr::CrossSectionSet set;
  for (double z : { -0.4, 0.0, 0.4 })
  {
    add_circle(set, Eigen::Vector3d(0, 0, z), Eigen::Vector3d::UnitZ(), 1.0, 40);
    add_circle(set,
      Eigen::Vector3d(0, 0, z),
      Eigen::Vector3d::UnitZ(),
      0.5,
      32,
      0.3,
      static_cast<int>(set.planes.size()) - 1,
      true);
  }
  const tcr::Arrangement a = arrange(set);
  ASSERT_EQ(a.cells.cells.size(), 4u);
  const tcr::ArrangementTriangulation tri = triangulate(a);
  check_all(a, tri);
  const double ring =
    0.5 * 40 * std::sin(2 * M_PI / 40) - 0.25 * 0.5 * 32 * std::sin(2 * M_PI / 32);
  int ringFaces = 0;
  for (std::size_t f = 0; f < a.cells.faces.size(); ++f)
  {
    if (a.curves.faces[f].arcs.size() != 2)
    {
      continue;
    }
    ++ringFaces;
    const tcr::FaceTriangulation& ft = tri.faces[f];
    double inside = 0.0;
    for (std::size_t t = 0; t < ft.triangles.size(); ++t)
    {
      const auto& tr = ft.triangles[t];
      inside += ft.inside[t] ? 0.5 * (ft.points[tr[1]] - ft.points[tr[0]])
                                       .cross(ft.points[tr[2]] - ft.points[tr[0]])
                                       .norm()
                             : 0.0;
    }
    EXPECT_NEAR(inside, ring, 1e-9) << "face " << f;
  }
  EXPECT_EQ(ringFaces, 3);
  // The two middle cells see two loops (outer and hole) on each of their two ring faces.
  for (std::size_t c = 0; c < a.cells.cells.size(); ++c)
  {
    tcr::CellBoundary b;
    std::string error;
    ASSERT_TRUE(tcr::cell_boundary(a, tri, static_cast<int>(c), b, error)) << error;
    EXPECT_EQ(b.loopCount, static_cast<int>(a.curves.cells[c].loops.size()));
    EXPECT_TRUE(b.loopCount == 2 || b.loopCount == 4) << "cell " << c;
  }
}

TEST(FaceTriangulation, CrossingPointsAlreadyCurveVerticesAndPagesOfABook)
{
  {
    tcr::CrossSectionSet set;
    add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 32, 0.0);
    add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 1.0, 32, 0.0);
    add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 32, 0.0);
    const tcr::Arrangement a = arrange(set);
    check_all(a, triangulate(a));
  }
  {
    // Three planes through the z axis: the poles are triple points, i.e. arrangement vertices.
    tcr::CrossSectionSet set;
    for (int k = 0; k < 3; ++k)
    {
      const double t = k * M_PI / 3.0;
      add_circle(
        set, Eigen::Vector3d::Zero(), Eigen::Vector3d(std::cos(t), std::sin(t), 0), 1.0, 36, 0.05);
    }
    const tcr::Arrangement a = arrange(set);
    ASSERT_EQ(a.cells.cells.size(), 6u);
    check_all(a, triangulate(a));
  }
}

TEST(FaceTriangulation, CoarseAndFineDensity)
{
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 24, 0.1);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 24, 0.3);
  const tcr::Arrangement a = arrange(set);
  std::size_t counts[2];
  int i = 0;
  for (double density : { 0.2, 0.01 })
  {
    tcr::TriangulationOptions o;
    o.density = density;
    const tcr::ArrangementTriangulation tri = triangulate(a, o);
    check_all(a, tri);
    counts[i++] = tri.points.size();
  }
  EXPECT_GT(counts[1], 20 * counts[0]);
}

// The coordinates of every face's points.
std::set<std::array<double, 3>> face_points(const tcr::ArrangementTriangulation& tri)
{
  std::set<std::array<double, 3>> points;
  for (const tcr::FaceTriangulation& ft : tri.faces)
  {
    for (const Eigen::Vector3d& p : ft.points)
    {
      points.insert({ p.x(), p.y(), p.z() });
    }
  }
  return points;
}

// Every point of every arc is a face point or a point a simplified segment stands for, bit for
// bit; each left-out point lies within the tolerance of its segment, in order along it, and the
// segments are no longer than h.
void check_simplified_segments(const tcr::Arrangement& a, const tcr::ArrangementTriangulation& tri,
  double tolerance)
{
  const std::set<std::array<double, 3>> facePoints = face_points(tri);
  std::set<std::array<double, 3>> leftOut;
  int dropped = 0;
  for (const tcr::SimplifiedCurveSegment& segment : tri.simplified)
  {
    EXPECT_TRUE(facePoints.count({ segment.a.x(), segment.a.y(), segment.a.z() }));
    EXPECT_TRUE(facePoints.count({ segment.b.x(), segment.b.y(), segment.b.z() }));
    EXPECT_LE((segment.b - segment.a).norm(), 0.5 * tri.h * (1 + 1e-9));
    const Eigen::Vector3d e = (segment.b - segment.a).normalized();
    double last = 0.0;
    for (const Eigen::Vector3d& p : segment.dropped)
    {
      const double t = (p - segment.a).dot(e);
      EXPECT_GT(t, last);
      last = t;
      EXPECT_LE((p - segment.a - t * e).norm(), tolerance * tri.h * (1 + 1e-9));
      leftOut.insert({ p.x(), p.y(), p.z() });
      ++dropped;
    }
  }
  EXPECT_EQ(dropped, tri.droppedCurvePoints);
  for (const tcr::Arc& arc : a.curves.arcs)
  {
    for (const Eigen::Vector3d& p : arc.points)
    {
      const std::array<double, 3> key{ p.x(), p.y(), p.z() };
      EXPECT_TRUE(facePoints.count(key) || leftOut.count(key)) << "arc point lost";
    }
  }
}

TEST(FaceTriangulation, DenseArcsAreMeshedSimplifiedAndTheirPointsKept)
{
  // Two orthogonal circles of 800 points (a segment is 0.04 h): open arcs between crossing
  // points, simplified to segments within 0.1 h of the curve and at most h / 2 long.
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 800, 0.1);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 800, 0.3);
  const tcr::Arrangement a = arrange(set);
  tcr::TriangulationOptions exact;
  exact.curveSimplification = 0.0;
  const tcr::ArrangementTriangulation whole = triangulate(a, exact);
  EXPECT_TRUE(whole.simplified.empty());
  EXPECT_EQ(whole.droppedCurvePoints, 0);
  const tcr::ArrangementTriangulation tri = triangulate(a);
  check_all(a, tri, true, 0.1);
  check_simplified_segments(a, tri, 0.1);
  EXPECT_GT(tri.droppedCurvePoints, 1300);
  EXPECT_EQ(tri.simplificationsUndone, 0);
  auto arc_segments = [](const tcr::ArrangementTriangulation& t) {
    std::size_t n = 0;
    for (const tcr::FaceTriangulation& ft : t.faces)
    {
      n += ft.constrainedEdges.size();
    }
    return n;
  };
  EXPECT_LT(arc_segments(tri), arc_segments(whole) / 5);
  EXPECT_LT(tri.points.size(), whole.points.size());
  // Curves sampled as the paper's are (a segment of 0.25 h) are left as they are.
  tcr::CrossSectionSet coarse;
  add_circle(coarse, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 160, 0.1);
  const tcr::Arrangement b = arrange(coarse);
  EXPECT_EQ(triangulate(b).droppedCurvePoints, 0);
}

TEST(FaceTriangulation, ASimplificationThatWouldCrossAnotherArcIsNotMade)
{
  // A dense ring whose hole is 0.0005 inside it: a chord of the outer circle (up to h / 2 = 0.1
  // long) cuts up to 0.00125 in, across the hole, so the outer circle keeps all its points (the
  // hole's chords cut inwards, away from it); a dense circle beside them is simplified as usual.
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 800, 0.1);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.9995, 800, 0.2, 0, true);
  add_circle(set, Eigen::Vector3d(2.5, 0, 0), Eigen::Vector3d::UnitZ(), 0.5, 400, 0.1, 0);
  const tcr::Arrangement a = arrange(set);
  const tcr::ArrangementTriangulation tri = triangulate(a);
  check_all(a, tri, true, 0.1);
  check_simplified_segments(a, tri, 0.1);
  EXPECT_GE(tri.simplificationsUndone, 1);
  const std::set<std::array<double, 3>> facePoints = face_points(tri);
  int outerKept = 0;
  for (const Eigen::Vector3d& p : set.curves[0].points)
  {
    outerKept += facePoints.count({ p.x(), p.y(), p.z() }) ? 1 : 0;
  }
  EXPECT_EQ(outerKept, 800);
  EXPECT_GT(tri.droppedCurvePoints, 1000); // the hole's and the third circle's
}

TEST(FaceTriangulation, AnArcInTheStripASimplificationCutsOffKeepsItsSide)
{
  // A tiny hole in the strip between a dense circle and one of its simplified chords: it would
  // end up outside the simplified circle without any segment crossing, so the circle keeps its
  // points and the labels stay right.
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 800, 0.1);
  double gap = 0.0;
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();
  {
    tcr::CrossSectionSet alone = set;
    const tcr::ArrangementTriangulation t = triangulate(arrange(alone));
    for (const tcr::SimplifiedCurveSegment& segment : t.simplified)
    {
      const Eigen::Vector3d e = (segment.b - segment.a).normalized();
      for (const Eigen::Vector3d& p : segment.dropped)
      {
        const Eigen::Vector3d foot = segment.a + (p - segment.a).dot(e) * e;
        if ((p - foot).norm() > gap)
        {
          gap = (p - foot).norm();
          middle = 0.5 * (p + foot);
        }
      }
    }
  }
  ASSERT_GT(gap, 0.0);
  add_circle(set, middle, Eigen::Vector3d::UnitZ(), 0.25 * gap, 8, 0.0, 0, true);
  const tcr::Arrangement a = arrange(set);
  const tcr::ArrangementTriangulation tri = triangulate(a);
  check_all(a, tri, true, 0.1);
  check_simplified_segments(a, tri, 0.1);
  EXPECT_GE(tri.simplificationsUndone, 1);
  const std::set<std::array<double, 3>> facePoints = face_points(tri);
  for (const Eigen::Vector3d& p : set.curves[0].points)
  {
    EXPECT_TRUE(facePoints.count({ p.x(), p.y(), p.z() }));
  }
}

TEST(FaceTriangulation, NearlyParallelPlanesAndObliquePlanes)
{
  {
    // Planes 1e-3 rad apart through the centre: thin wedge cells with short faces.
    tcr::CrossSectionSet set;
    add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 64);
    add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 0, 1), 1.0, 64, 0.3);
    const tcr::Arrangement a = arrange(set);
    ASSERT_EQ(a.cells.cells.size(), 4u);
    check_all(a, triangulate(a));
  }
  // Sphere circles on random oblique planes (many cells, triple points inside the sphere); the
  // seed is advanced until the set validates, as in BenchmarkArrangement.
  int tested = 0;
  for (unsigned seed = 1; seed < 50 && tested < 2; ++seed)
  {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> offset(-0.5, 0.5);
    tcr::CrossSectionSet set;
    set.labelsExplicit = true;
    for (int k = 0; k < 6; ++k)
    {
      const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const double d = offset(rng);
      add_circle(set, d * n, n, std::sqrt(1 - d * d), 64, 0.05);
    }
    if (!tcr::validate_cross_sections(set).ok())
    {
      continue;
    }
    tcr::Arrangement a;
    std::string error;
    if (!tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error))
    {
      continue; // the arrangement's own limits are tested in TestCurveArrangement
    }
    ++tested;
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GT(a.cells.cells.size(), 20u);
    check_all(a, triangulate(a), false);
  }
  EXPECT_EQ(tested, 2);
}

class FaceTriangulationPaperExample : public ::testing::TestWithParam<const char*>
{
};

TEST_P(FaceTriangulationPaperExample, EveryCellBoundaryIsClosed)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, GetParam());
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_contour(path, set, &error)) << error;
  ASSERT_TRUE(tcr::validate_cross_sections(set).ok());
  tcr::Arrangement a;
  ASSERT_TRUE(tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error)) << error;
  const auto t0 = std::chrono::steady_clock::now();
  tcr::ArrangementTriangulation tri;
  ASSERT_TRUE(tcr::triangulate_arrangement(a, tcr::TriangulationOptions(), tri, error)) << error;
  const auto t1 = std::chrono::steady_clock::now();
  std::size_t triangles = 0;
  for (std::size_t c = 0; c < a.cells.cells.size(); ++c)
  {
    tcr::CellBoundary b;
    ASSERT_TRUE(tcr::cell_boundary(a, tri, static_cast<int>(c), b, error)) << error;
    triangles += b.triangles.size();
  }
  const auto t2 = std::chrono::steady_clock::now();
  // Shape, for Docs/FaceTriangulation.md: share of triangles with a smallest angle under 20.7
  // degrees (CGAL's bound B = 0.125, not enforced next to constraints).
  std::size_t faceTriangles = 0, poor = 0;
  for (const tcr::FaceTriangulation& ft : tri.faces)
  {
    for (const auto& t : ft.triangles)
    {
      double smallest = M_PI;
      for (int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d e1 = ft.points[t[(k + 1) % 3]] - ft.points[t[k]];
        const Eigen::Vector3d e2 = ft.points[t[(k + 2) % 3]] - ft.points[t[k]];
        smallest = std::min(smallest, std::atan2(e1.cross(e2).norm(), e1.dot(e2)));
      }
      ++faceTriangles;
      poor += smallest < 20.7 * M_PI / 180 ? 1 : 0;
    }
  }
  std::cout << "[ timing   ] " << GetParam() << ": " << a.cells.faces.size() << " faces, "
            << tri.points.size() << " points, " << triangles << " cell-boundary triangles; "
            << "faces " << std::chrono::duration<double, std::milli>(t1 - t0).count()
            << " ms, cell boundaries " << std::chrono::duration<double, std::milli>(t2 - t1).count()
            << " ms"
            << ", seed conflicts " << tri.seedConflicts << ", face triangles " << faceTriangles
            << " (" << 100.0 * poor / std::max<std::size_t>(faceTriangles, 1) << "% under 20.7 deg)"
            << std::endl;
  check_all(a, tri, false);
}

INSTANTIATE_TEST_SUITE_P(CycleGrouping,
  FaceTriangulationPaperExample,
  ::testing::Values("chick_dense.contour",
    "chick_sparse.contour",
    "hand_dense.contour",
    "hand_sparse.contour",
    "hip.contour",
    "knot.contour",
    "mug.contour",
    "vertebrae.contour"),
  [](const ::testing::TestParamInfo<const char*>& info)
  {
    std::string s = info.param;
    return s.substr(0, s.find('.'));
  });

TEST(FaceTriangulation, BrokenBoundaryIsReportedWithTheCell)
{
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 24);
  const tcr::Arrangement a = arrange(set);
  tcr::ArrangementTriangulation tri = triangulate(a);
  const int f = a.cells.cells[1].faces[0];
  ASSERT_FALSE(tri.faces[f].triangles.empty());
  tri.faces[f].triangles.pop_back(); // a hole in a face shared by cells 0 and 1 (or the box)
  tri.faces[f].inside.pop_back();
  tcr::CellBoundary b;
  std::string error;
  EXPECT_FALSE(tcr::cell_boundary(a, tri, 1, b, error));
  EXPECT_NE(error.find("cell 1"), std::string::npos) << error;
  EXPECT_NE(error.find("hole"), std::string::npos) << error;
  // Flipping one triangle: an edge used twice in one direction.
  tri = triangulate(a);
  std::swap(tri.faces[f].triangles[0][1], tri.faces[f].triangles[0][2]);
  EXPECT_FALSE(tcr::cell_boundary(a, tri, 1, b, error));
  EXPECT_NE(error.find("same direction"), std::string::npos) << error;
}

TEST(FaceTriangulation, CellBoundariesTetrahedralize)
{
  // The next stage's contract, end to end: TetGen -p -Y meshes every cell of the sphere on three
  // planes, keeping its boundary (tetrahedralize_cell checks that it came back unchanged).
  tcr::CrossSectionSet set;
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 24, 0.1);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 1.0, 24, 0.37);
  add_circle(set, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 24, 0.71);
  const tcr::Arrangement a = arrange(set);
  tcr::TriangulationOptions o;
  o.density = 0.08;
  const tcr::ArrangementTriangulation tri = triangulate(a, o);
  tcr::CellMeshOptions meshOptions;
  meshOptions.maxVolumeFraction = 1e-2;
  for (std::size_t c = 0; c < a.cells.cells.size(); ++c)
  {
    tcr::CellBoundary b;
    std::string error;
    ASSERT_TRUE(tcr::cell_boundary(a, tri, static_cast<int>(c), b, error)) << error;
    tcr::TetMesh mesh;
    tcr::CellMeshReport report;
    ASSERT_TRUE(tcr::tetrahedralize_cell(b, meshOptions, mesh, report, error)) << error;
    EXPECT_EQ(mesh.boundaryVertexCount, static_cast<int>(b.points.size())) << "cell " << c;
    EXPECT_EQ(mesh.loopCount, 1) << "cell " << c;
    double volume = 0.0;
    for (const auto& t : mesh.tets)
    {
      volume +=
        tcr::tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    }
    EXPECT_NEAR(volume, a.cells.cells[c].volume, 1e-9 * a.cells.box_volume()) << "cell " << c;
  }
}
