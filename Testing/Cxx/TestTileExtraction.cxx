// Marching tetrahedra with snapping (tile_extraction.h): every sign pattern of one tetrahedron
// in both vertex orders gives the right number of triangles, oriented against the gradient; a
// sphere level set on a grid is a closed outward genus-0 surface; on the two-disc box the tube
// is an open cylinder bounded exactly by the disc curves and the two caps are two discs, every
// snapped vertex being a curve vertex bit for bit.
#include "exploration_test_meshes.h"
#include "surfacing/surface_checks.h"
#include "exploration/tile_candidates.h"
#include "surfacing/tile_extraction.h"
#include "surfacing/tile_gluing.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>

namespace
{
using Vec = Eigen::Vector3d;

Vec vec(const std::array<double, 3>& p)
{
  return Vec(p[0], p[1], p[2]);
}

// A contour tree that only orders vertices: node = vertex, value = f.
tcr::CellContourTree identity_tree(const std::vector<double>& f)
{
  tcr::CellContourTree tree;
  for (std::size_t v = 0; v < f.size(); ++v)
  {
    tree.nodeOfVertex.push_back(static_cast<int>(v));
    tree.nodeValue.push_back(f[v]);
  }
  return tree;
}

tcr::TetMesh interior_mesh(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 4>>& tets)
{
  tcr::TetMesh mesh;
  mesh.points = points;
  mesh.tets = tets;
  mesh.seed.assign(points.size(), -1);
  mesh.curveLoop.assign(points.size(), -1);
  return mesh;
}

double volume(const tcr::TriangleSurface& s)
{
  double v = 0.0;
  for (const auto& t : s.triangles)
  {
    v += s.points[t[0]].dot(s.points[t[1]].cross(s.points[t[2]])) / 6.0;
  }
  return v;
}

tcr::TriangleSurface to_surface(const tcr::Tile& tile)
{
  tcr::TriangleSurface s;
  for (const auto& p : tile.points)
  {
    s.points.push_back(vec(p));
  }
  s.triangles = tile.triangles;
  return s;
}
} // namespace

TEST(TileExtraction, EverySignPatternOfOneTetrahedron)
{
  const std::vector<std::array<double, 3>> base = {
    { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.2, 0.3, 1 }
  };
  // Both vertex orders (even and odd permutations of a positive tetrahedron), made positive.
  for (const std::array<int, 4>& order : { std::array<int, 4> { 0, 1, 2, 3 },
         std::array<int, 4> { 1, 0, 3, 2 },
         std::array<int, 4> { 2, 0, 1, 3 },
         std::array<int, 4> { 3, 2, 1, 0 } })
  {
    std::array<int, 4> tet = order;
    if (tcr::tet_volume(base[tet[0]], base[tet[1]], base[tet[2]], base[tet[3]]) < 0)
    {
      std::swap(tet[2], tet[3]);
    }
    const tcr::TetMesh mesh = interior_mesh(base, { tet });
    tcr::TetTopology topology;
    tcr::tet_topology(mesh.tets, topology);
    for (int pattern = 0; pattern < 16; ++pattern)
    {
      std::vector<double> f(4);
      int up = 0;
      for (int v = 0; v < 4; ++v)
      {
        const bool above = (pattern >> v) & 1;
        f[v] = above ? 0.7 + 0.1 * v : 0.1 + 0.05 * v;
        up += above ? 1 : 0;
      }
      const tcr::CellContourTree tree = identity_tree(f);
      tcr::TilingContour contour; // no loops: interior tetrahedron
      tcr::Tile tile;
      std::string error;
      const bool found = tcr::extract_contour(mesh, topology, tree, contour, 0, {}, tile, error);
      // No crossing: the level set is empty, so no component has the contour's loops.
      ASSERT_EQ(found, up != 0 && up != 4) << error;
      const std::size_t expected = (up == 0 || up == 4) ? 0 : (up == 2 ? 2 : 1);
      ASSERT_EQ(tile.triangles.size(), expected) << "pattern " << pattern;
      EXPECT_EQ(tile.points.size(), up * (4 - up)) << "one vertex per crossed edge";
      // Gradient of the linear interpolant: solve [p_i - p_0] g = f_i - f_0.
      Eigen::Matrix3d m;
      Eigen::Vector3d rhs;
      for (int i = 1; i < 4; ++i)
      {
        m.row(i - 1) = (vec(base[i]) - vec(base[0])).transpose();
        rhs[i - 1] = f[i] - f[0];
      }
      const Vec gradient = m.fullPivLu().solve(rhs);
      for (const auto& t : tile.triangles)
      {
        const Vec n = (vec(tile.points[t[1]]) - vec(tile.points[t[0]]))
                        .cross(vec(tile.points[t[2]]) - vec(tile.points[t[0]]));
        EXPECT_LT(n.dot(gradient), 0.0) << "pattern " << pattern << ": normal must point "
                                        << "from inside (f above) to outside";
      }
      for (std::size_t i = 0; i < tile.points.size(); ++i)
      {
        const auto& e = topology.edges[tile.vertexEdge[i]];
        const double t = (0.5 - f[e[0]]) / (f[e[1]] - f[e[0]]);
        const Vec expect = vec(base[e[0]]) + t * (vec(base[e[1]]) - vec(base[e[0]]));
        EXPECT_LT((vec(tile.points[i]) - expect).norm(), 1e-12) << "linear interpolation";
      }
    }
  }
}

TEST(TileExtraction, SphereLevelSetIsClosedAndOutward)
{
  const tcr::TetMesh mesh = tcr_test::grid_tet_mesh(8);
  std::vector<double> f;
  for (const auto& p : mesh.points)
  {
    const double r = (vec(p) - Vec(0.5, 0.52, 0.47)).norm();
    f.push_back(1.0 / (1.0 + r)); // highest at the centre: inside is the ball
  }
  tcr::TetTopology topology;
  tcr::tet_topology(mesh.tets, topology);
  tcr::TilingContour contour;
  contour.level.value = 1.0 / 1.3; // radius 0.3
  tcr::Tile tile;
  std::string error;
  ASSERT_TRUE(tcr::extract_contour(mesh, topology, identity_tree(f), contour, 0, {}, tile, error))
    << error;
  const tcr::SurfaceReport r = tcr::check_surface(to_surface(tile));
  EXPECT_EQ(r.problem(0), "");
  EXPECT_EQ(r.euler, 2);
  const double v = volume(to_surface(tile));
  EXPECT_GT(v, 0.0) << "outward orientation gives a positive volume";
  EXPECT_NEAR(v, 4.0 / 3.0 * M_PI * 0.027, 0.2 * 4.0 / 3.0 * M_PI * 0.027);
  for (int c : tile.triangleContour)
  {
    EXPECT_EQ(c, 0);
  }
}

namespace
{
using Groups = std::vector<std::vector<int>>;

tcr::CellBoundary two_disc_box()
{
  return tcr::box_cell_boundary(
    { 0, 0, 0 }, { 1, 1, 0.3 }, 10, { { 4, 0.5, 0.5, 0.35 }, { 5, 0.5, 0.5, 0.35 } });
}

const tcr::CellCandidate* find_candidate(const tcr::CellExploration& e, const Groups& groups)
{
  for (const auto& c : e.candidates)
  {
    if (c.tile.groups == groups)
    {
      return &c;
    }
  }
  return nullptr;
}

// The mesh's curve vertices by coordinates, with their loop.
std::map<std::array<double, 3>, int> curve_vertices(const tcr::TetMesh& mesh)
{
  std::map<std::array<double, 3>, int> curve;
  for (int v = 0; v < mesh.boundaryVertexCount; ++v)
  {
    if (mesh.curveLoop[v] >= 0)
    {
      curve[mesh.points[v]] = mesh.curveLoop[v];
    }
  }
  return curve;
}

// Boundary edges of a surface (used once) as coordinate pairs, sorted.
std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> boundary_edges(
  const tcr::TriangleSurface& s)
{
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++count[{ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }];
    }
  }
  std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> edges;
  for (const auto& [e, c] : count)
  {
    if (c == 1)
    {
      std::array<double, 3> a, b;
      for (int k = 0; k < 3; ++k)
      {
        a[k] = s.points[e.first][k];
        b[k] = s.points[e.second][k];
      }
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  return edges;
}

void check_snapped_vertices(const tcr::Tile& tile, const tcr::TetMesh& mesh)
{
  for (std::size_t i = 0; i < tile.points.size(); ++i)
  {
    const int b = tile.vertexBoundaryVertex[i];
    if (b >= 0)
    {
      ASSERT_LT(b, mesh.boundaryVertexCount);
      EXPECT_GE(mesh.curveLoop[b], 0) << "snapped onto a vertex that is not on a curve";
      EXPECT_EQ(tile.points[i], mesh.points[b]) << "snapped vertex must be bit-identical";
      EXPECT_EQ(tile.vertexEdge[i], -1);
    }
    else
    {
      EXPECT_GE(tile.vertexEdge[i], 0);
    }
  }
  EXPECT_EQ(tile.unsnappedBoundaryCrossings, 0);
}
} // namespace

TEST(TileExtraction, TubeIsACylinderBoundedExactlyByTheDiscCurves)
{
  const tcr::CellBoundary boundary = two_disc_box();
  tcr::CellExploration e;
  tcr::explore_cell(boundary, tcr::ExplorationOptions(), {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  const tcr::CellCandidate* tube = find_candidate(e, { { 0, 1 } });
  ASSERT_NE(tube, nullptr);
  tcr::Tile tile;
  std::string error;
  ASSERT_TRUE(tcr::extract_tile(e, *tube, 7, {}, tile, error)) << error;
  EXPECT_EQ(tile.cell, 7);
  check_snapped_vertices(tile, e.mesh);

  tcr::GluedSurface cleaned;
  tcr::GlueReport report;
  tcr::merge_tiles({ tile }, cleaned, report);
  EXPECT_GT(report.degenerateTrianglesRemoved, 0) << "snapping contracts strip triangles";
  const tcr::SurfaceReport& r = report.check;
  EXPECT_EQ(r.components, 1);
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented());
  EXPECT_EQ(r.euler, 0) << "an open cylinder";

  // Its boundary is exactly the two curves: the boundary vertices are the curve vertices and
  // the boundary edges are the boundary's curve edges.
  const auto curve = curve_vertices(e.mesh);
  std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> curveEdges;
  for (const auto& ce : boundary.curveEdges)
  {
    const auto& a = boundary.points[ce[0]];
    const auto& b = boundary.points[ce[1]];
    curveEdges.insert({ std::min(a, b), std::max(a, b) });
  }
  EXPECT_EQ(boundary_edges(cleaned.surface), curveEdges);
  int curveFlags = 0;
  for (std::size_t v = 0; v < cleaned.surface.points.size(); ++v)
  {
    const Vec& p = cleaned.surface.points[v];
    const bool isCurve = curve.count({ p.x(), p.y(), p.z() }) > 0;
    EXPECT_EQ(isCurve, cleaned.curveVertex[v] != 0);
    curveFlags += cleaned.curveVertex[v];
  }
  EXPECT_EQ(curveFlags, static_cast<int>(curve.size())) << "every curve vertex is on the tile";
}

TEST(TileExtraction, TwoCapsAreTwoDiscs)
{
  tcr::CellExploration e;
  tcr::explore_cell(two_disc_box(), tcr::ExplorationOptions(), {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  const tcr::CellCandidate* caps = find_candidate(e, { { 0 }, { 1 } });
  ASSERT_NE(caps, nullptr);
  tcr::Tile tile;
  std::string error;
  ASSERT_TRUE(tcr::extract_tile(e, *caps, 0, {}, tile, error)) << error;
  check_snapped_vertices(tile, e.mesh);
  std::set<int> contours(tile.triangleContour.begin(), tile.triangleContour.end());
  EXPECT_EQ(contours, (std::set<int> { 0, 1 }));

  tcr::GluedSurface cleaned;
  tcr::GlueReport report;
  tcr::merge_tiles({ tile }, cleaned, report);
  EXPECT_EQ(report.check.components, 2);
  EXPECT_EQ(report.check.euler, 2) << "two discs";
  EXPECT_TRUE(report.check.manifold());
  // Each cap is bounded by the curve of its own disc (the loop of its contour).
  const auto curve = curve_vertices(e.mesh);
  for (std::size_t t = 0; t < cleaned.surface.triangles.size(); ++t)
  {
    for (int v : cleaned.surface.triangles[t])
    {
      if (cleaned.curveVertex[v])
      {
        const Vec& p = cleaned.surface.points[v];
        const int loop = curve.at({ p.x(), p.y(), p.z() });
        EXPECT_EQ(loop, caps->contours[cleaned.triangleContour[t]].loops.front());
      }
    }
  }
}

TEST(TileExtraction, WithoutSnappingTheContourMissesTheCurves)
{
  tcr::CellExploration e;
  tcr::explore_cell(two_disc_box(), tcr::ExplorationOptions(), {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  const tcr::CellCandidate* tube = find_candidate(e, { { 0, 1 } });
  ASSERT_NE(tube, nullptr);
  tcr::TileExtractionOptions options;
  options.snap = false;
  tcr::Tile tile;
  std::string error;
  ASSERT_TRUE(tcr::extract_tile(e, *tube, 0, options, tile, error)) << error;
  const auto curve = curve_vertices(e.mesh);
  for (std::size_t i = 0; i < tile.points.size(); ++i)
  {
    EXPECT_EQ(tile.vertexBoundaryVertex[i], -1);
    EXPECT_EQ(curve.count(tile.points[i]), 0u);
  }
  const tcr::SurfaceReport r = tcr::check_surface(to_surface(tile));
  EXPECT_EQ(r.degenerateTriangles, 0);
  EXPECT_EQ(r.euler, 0);
  EXPECT_EQ(r.boundaryEdges > 0, true);
}

TEST(TileExtraction, UnknownLoopsAreAnError)
{
  tcr::CellExploration e;
  tcr::explore_cell(two_disc_box(), tcr::ExplorationOptions(), {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  tcr::CellCandidate wrong = e.candidates.front();
  wrong.contours.front().loops = { 5 };
  tcr::Tile tile;
  std::string error;
  EXPECT_FALSE(tcr::extract_tile(e, wrong, 3, {}, tile, error));
  EXPECT_NE(error.find("cell 3"), std::string::npos) << error;
  EXPECT_NE(error.find("loops {5}"), std::string::npos) << error;
}

namespace
{
// The tile's smallest distance from the box's axis (x = y = 0.5) between a third and two
// thirds of its height: the radius of a tube's neck.
double neck_radius(const tcr::Tile& tile, double height)
{
  double radius = std::numeric_limits<double>::infinity();
  for (const auto& p : tile.points)
  {
    if (p[2] > height / 3.0 && p[2] < 2.0 * height / 3.0)
    {
      radius = std::min(radius, std::hypot(p[0] - 0.5, p[1] - 0.5));
    }
  }
  return radius;
}
} // namespace

// Discs at the two ends of a tall box: the random walk's tube between them is only found
// below 0.5 (its arc ends at the saddle in the middle where the two caps meet), and at the
// paper's level just inside that end its neck is a thread. The blended level gives the same
// cylinder (loops, Euler characteristic) on the same curve vertices, with a neck of the
// curves' order.
TEST(TileExtraction, ATubeShortOfHalfIsNotPinchedAtItsSaddle)
{
  const double height = 0.8; // the tube's arc ends at 0.32
  const tcr::CellBoundary boundary = tcr::box_cell_boundary(
    { 0, 0, 0 }, { 1, 1, height }, 10, { { 4, 0.5, 0.5, 0.3 }, { 5, 0.5, 0.5, 0.3 } });
  tcr::CellExploration e;
  tcr::explore_cell(boundary, tcr::ExplorationOptions(), {}, e);
  ASSERT_TRUE(e.ok) << e.error;
  const tcr::CellCandidate* tube = find_candidate(e, { { 0, 1 } });
  ASSERT_NE(tube, nullptr);
  ASSERT_LT(tube->contours[0].level.value, 0.5) << "the fixture's tube must not reach 0.5";

  tcr::TileExtractionOptions paper;
  paper.blendInset = 0.0;
  tcr::Tile plain, blended;
  std::string error;
  ASSERT_TRUE(tcr::extract_tile(e, *tube, 0, paper, plain, error)) << error;
  ASSERT_TRUE(tcr::extract_tile(e, *tube, 0, {}, blended, error)) << error;
  EXPECT_EQ(plain.levels, tcr::Tile::Levels::Plain);
  ASSERT_EQ(blended.levels, tcr::Tile::Levels::Blended);
  check_snapped_vertices(blended, e.mesh);
  for (const tcr::Tile* tile : { &plain, &blended })
  {
    tcr::GluedSurface cleaned;
    tcr::GlueReport report;
    tcr::merge_tiles({ *tile }, cleaned, report);
    EXPECT_EQ(report.check.components, 1);
    EXPECT_EQ(report.check.euler, 0) << "an open cylinder";
    EXPECT_TRUE(report.check.manifold());
    EXPECT_TRUE(report.check.oriented());
  }
  const double thin = neck_radius(plain, height), thick = neck_radius(blended, height);
  std::cout << "[figures] neck radius: paper's level " << thin << ", blended " << thick
            << " (curves 0.3)\n";
  EXPECT_LT(thin, 0.05) << "the fixture must pinch at the paper's level";
  EXPECT_GT(thick, 4.0 * thin);
  EXPECT_GT(thick, 0.1);
  EXPECT_LT(thick, 0.5) << "inside the box";

  // The faces are untouched: the same snapped curve vertices, and no interpolated vertex on a
  // boundary edge in either tile.
  const auto snapped = [](const tcr::Tile& tile) {
    std::set<int> s;
    for (const int b : tile.vertexBoundaryVertex)
    {
      if (b >= 0)
      {
        s.insert(b);
      }
    }
    return s;
  };
  EXPECT_EQ(snapped(blended), snapped(plain));
  EXPECT_EQ(blended.unsnappedBoundaryCrossings, 0);
}
