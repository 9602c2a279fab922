// Gluing tiles (tile_gluing.h): two cells sharing a face with a disc curve glue their caps into
// a sphere; three stacked cells (cap, tube, cap) glue into a sphere; a missing tile leaves the
// surface open and is an error with the reason; degenerate triangles, folded pairs and
// zero-length edges of a hand-made soup are removed with the surface kept closed; a pinch and a
// fold over a curve edge are snapped away; a fan pressed onto a vertex gets the neck or the
// gap its contour's Euler characteristic asks for.
#include "exploration/cell_mesh.h"
#include "surfacing/surface_checks.h"
#include "exploration/tile_candidates.h"
#include "surfacing/tile_extraction.h"
#include "surfacing/tile_gluing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
using Groups = std::vector<std::vector<int>>;

tcr::CellExploration explore(const tcr::CellBoundary& boundary)
{
  tcr::CellExploration e;
  tcr::explore_cell(boundary, tcr::ExplorationOptions(), {}, e);
  return e;
}

tcr::Tile tile_of(const tcr::CellExploration& e, const Groups& groups, int cell)
{
  tcr::Tile tile;
  for (const auto& c : e.candidates)
  {
    if (c.tile.groups == groups)
    {
      std::string error;
      EXPECT_TRUE(tcr::extract_tile(e, c, cell, {}, tile, error)) << error;
      return tile;
    }
  }
  ADD_FAILURE() << "cell " << cell << " has no candidate with the wanted groups";
  return tile;
}

// The curve vertices of a cell by coordinates.
std::set<std::array<double, 3>> curve_points(const tcr::TetMesh& mesh)
{
  std::set<std::array<double, 3>> s;
  for (int v = 0; v < mesh.boundaryVertexCount; ++v)
  {
    if (mesh.curveLoop[v] >= 0)
    {
      s.insert(mesh.points[v]);
    }
  }
  return s;
}

// A hand-made tile: every vertex and triangle of contour 0, tetrahedron 0.
tcr::Tile soup_tile(int cell, std::vector<std::array<double, 3>> points, std::vector<int> vertexEdge,
  std::vector<int> boundaryVertex, std::vector<int> curveEnd,
  std::vector<std::array<int, 3>> triangles)
{
  tcr::Tile tile;
  tile.cell = cell;
  tile.vertexContour.assign(points.size(), 0);
  tile.points = std::move(points);
  tile.vertexEdge = std::move(vertexEdge);
  tile.vertexBoundaryVertex = std::move(boundaryVertex);
  tile.vertexCurveEnd = std::move(curveEnd);
  tile.triangleContour.assign(triangles.size(), 0);
  tile.triangleTet.assign(triangles.size(), 0);
  tile.triangles = std::move(triangles);
  return tile;
}

void expect_curve_flags(const tcr::GluedSurface& g, const std::set<std::array<double, 3>>& curve)
{
  std::size_t flagged = 0;
  for (std::size_t v = 0; v < g.surface.points.size(); ++v)
  {
    const auto& p = g.surface.points[v];
    const bool isCurve = curve.count({ p.x(), p.y(), p.z() }) > 0;
    EXPECT_EQ(isCurve, g.curveVertex[v] != 0) << "vertex " << v;
    flagged += g.curveVertex[v];
  }
  EXPECT_EQ(flagged, curve.size()) << "every curve vertex once";
}
} // namespace

TEST(TileGluing, TwoCapsAcrossAMiddlePlaneMakeASphere)
{
  // The box [0,1]^2 x [0,1] cut at z = 0.5; the disc lies on the cut. Both cells build the cut
  // face from the same lattice, so their curve vertices are the same doubles.
  const tcr::CellExploration below =
    explore(tcr::box_cell_boundary({ 0, 0, 0 }, { 1, 1, 0.5 }, 10, { { 5, 0.5, 0.5, 0.3 } }));
  const tcr::CellExploration above =
    explore(tcr::box_cell_boundary({ 0, 0, 0.5 }, { 1, 1, 1 }, 10, { { 4, 0.5, 0.5, 0.3 } }));
  ASSERT_TRUE(below.ok) << below.error;
  ASSERT_TRUE(above.ok) << above.error;
  const std::vector<tcr::Tile> tiles = { tile_of(below, { { 0 } }, 0),
    tile_of(above, { { 0 } }, 1) };
  tcr::GluedSurface glued;
  tcr::GlueReport report;
  std::string error;
  ASSERT_TRUE(tcr::glue_tiles(tiles, glued, report, error)) << error;
  EXPECT_EQ(report.check.problem(0), "");
  EXPECT_EQ(report.check.genus, 0);
  EXPECT_EQ(report.unsnappedBoundaryCrossings, 0);
  EXPECT_EQ(report.mergedSnappedVertices, static_cast<int>(curve_points(below.mesh).size()));
  EXPECT_EQ(curve_points(below.mesh), curve_points(above.mesh));
  expect_curve_flags(glued, curve_points(below.mesh));
  std::set<int> cells(glued.triangleCell.begin(), glued.triangleCell.end());
  EXPECT_EQ(cells, (std::set<int> { 0, 1 }));
  // The full check, with the curve vertices and self-intersections.
  tcr::SurfaceCheckOptions checks;
  for (const auto& p : curve_points(below.mesh))
  {
    checks.curveVertices.emplace_back(p[0], p[1], p[2]);
  }
  const tcr::SurfaceReport full = tcr::check_surface(glued.surface, checks);
  EXPECT_EQ(full.curveVerticesOff, 0);
  EXPECT_EQ(full.selfIntersections, 0);
}

TEST(TileGluing, CapTubeCapStackMakesASphere)
{
  const tcr::CellExploration bottom =
    explore(tcr::box_cell_boundary({ 0, 0, 0 }, { 1, 1, 0.5 }, 10, { { 5, 0.5, 0.5, 0.3 } }));
  const tcr::CellExploration middle = explore(tcr::box_cell_boundary(
    { 0, 0, 0.5 }, { 1, 1, 0.75 }, 10, { { 4, 0.5, 0.5, 0.3 }, { 5, 0.5, 0.5, 0.3 } }));
  const tcr::CellExploration top =
    explore(tcr::box_cell_boundary({ 0, 0, 0.75 }, { 1, 1, 1.25 }, 10, { { 4, 0.5, 0.5, 0.3 } }));
  ASSERT_TRUE(bottom.ok && middle.ok && top.ok);
  const std::vector<tcr::Tile> tiles = {
    tile_of(bottom, { { 0 } }, 0), tile_of(middle, { { 0, 1 } }, 1), tile_of(top, { { 0 } }, 2)
  };
  tcr::GluedSurface glued;
  tcr::GlueReport report;
  std::string error;
  ASSERT_TRUE(tcr::glue_tiles(tiles, glued, report, error)) << error;
  const tcr::SurfaceReport full = tcr::check_surface(glued.surface);
  EXPECT_EQ(full.problem(0), "");
  std::set<int> cells(glued.triangleCell.begin(), glued.triangleCell.end());
  EXPECT_EQ(cells, (std::set<int> { 0, 1, 2 }));

  // With the middle cell's two caps instead, the stack is two spheres: glued, but two
  // components (the verdict on components and genus is the caller's, with check_surface).
  const std::vector<tcr::Tile> split = { tiles[0], tile_of(middle, { { 0 }, { 1 } }, 1), tiles[2] };
  ASSERT_TRUE(tcr::glue_tiles(split, glued, report, error)) << error;
  EXPECT_EQ(report.check.components, 2);
}

TEST(TileGluing, AMissingTileIsAnOpenSurfaceError)
{
  const tcr::CellExploration below =
    explore(tcr::box_cell_boundary({ 0, 0, 0 }, { 1, 1, 0.5 }, 8, { { 5, 0.5, 0.5, 0.3 } }));
  ASSERT_TRUE(below.ok) << below.error;
  tcr::GluedSurface glued;
  tcr::GlueReport report;
  std::string error;
  EXPECT_FALSE(tcr::glue_tiles({ tile_of(below, { { 0 } }, 0) }, glued, report, error));
  EXPECT_NE(error.find("not closed"), std::string::npos) << error;
  EXPECT_GT(report.check.boundaryEdges, 0);
}

TEST(TileGluing, DegenerateTrianglesFoldedPairsAndZeroEdgesAreRemoved)
{
  // A tetrahedron's surface (0 1 2 3) as one tile, plus what snapping leaves behind: a
  // triangle with a repeated vertex, a folded pair on (0 1 2), and vertex 4, a copy of vertex 3
  // joined to it by a zero-length edge and used by a sliver fan.
  const tcr::Tile tile = soup_tile(0,
    { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, 1 } }, { 0, 1, 2, 3, 4 },
    { -1, -1, -1, -1, -1 }, {},
    { { 0, 2, 1 },
      { 0, 1, 3 },
      { 1, 2, 4 },
      { 2, 0, 3 }, // outward, 4 == 3
      { 3, 4, 1 }, // zero-length edge 3-4
      { 0, 0, 2 }, // repeated vertex
      { 0, 1, 2 },
      { 0, 2, 1 } }); // folded pair
  tcr::GluedSurface glued;
  tcr::GlueReport report;
  std::string error;
  ASSERT_TRUE(tcr::glue_tiles({ tile }, glued, report, error)) << error;
  EXPECT_EQ(report.zeroLengthEdgesCollapsed, 1);
  EXPECT_EQ(report.degenerateTrianglesRemoved, 2);
  EXPECT_EQ(report.foldedPairsRemoved, 1);
  EXPECT_EQ(glued.surface.points.size(), 4u);
  EXPECT_EQ(glued.surface.triangles.size(), 4u);
  EXPECT_EQ(tcr::check_surface(glued.surface).problem(0), "");
}

TEST(TileGluing, AFoldOverACurveEdgeIsSnappedOntoTheCurve)
{
  // A tetrahedron (0 1 2 3) whose edge 0-1 is a curve edge, and a second tile that folds over
  // that edge: a closed tetrahedron (0 1 4 5) with 4 and 5 interpolated on mesh edges ending
  // at curve vertex 1, as the soak run's cup (9 oblique planes) had it. Edge 0-1 is in four
  // triangles and no edge (curve vertex, interpolated vertex) is over-used, so the pinch
  // repair does not apply and the bubble collapse rejects the group (two curve vertices).
  // Snapping 4 and 5 onto 1 makes every triangle of the fold degenerate.
  const tcr::Tile main = soup_tile(0, { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { -1, -1, 2, 3 }, { 10, 11, -1, -1 }, { -1, -1, -1, -1 },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } });
  const tcr::Tile fold = soup_tile(1,
    { { 0, 0, 0 }, { 1, 0, 0 }, { 0.9, -0.05, -0.02 }, { 0.9, -0.02, -0.05 } }, { -1, -1, 7, 8 },
    { 10, 11, -1, -1 }, { -1, -1, 11, 11 }, { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } });

  tcr::GluedSurface glued;
  tcr::GlueReport report;
  std::string error;
  ASSERT_TRUE(tcr::glue_tiles({ main, fold }, glued, report, error)) << error;
  EXPECT_EQ(report.foldsSnapped, 2);
  EXPECT_EQ(report.pinchesSnapped, 0);
  EXPECT_EQ(report.bubblesCollapsed, 0);
  EXPECT_EQ(glued.surface.points.size(), 4u);
  EXPECT_EQ(glued.surface.triangles.size(), 4u);
  EXPECT_EQ(tcr::check_surface(glued.surface).problem(0), "");
  EXPECT_EQ(std::count(glued.curveVertex.begin(), glued.curveVertex.end(), 1), 2);
}

TEST(TileGluing, APinchThatCutsOffABubbleAtACurveVertexIsCollapsed)
{
  // The star of one curve vertex c (vertex 0) in a thin cell of the paper's vertebrae example
  // (cell 68, mesh vertex 378), copied from the mesh: c's boundary link is 1-3-4-5-2 (faces
  // c13, c34, c45, c52, c21), 4 and 5 are its outside neighbours, 1-3 its inside ones; 6 is a
  // boundary vertex of the opposite face joined to c through the cell, 7-11 are interior.
  // Interior vertex 9 is next to both 4 and 5, but (c, 4, 5, 9) is not a tetrahedron: the
  // triangle 4-5-9 of c's link encloses 10, 11 and 6. Snapping the boundary crossings c-4 and
  // c-5 onto c (paper Sec. 6) gives edge (c, v9) four triangles; the pinch repair snaps v9 onto
  // c too, and the contour around 10, 11, 6 (4 triangles) becomes a closed sphere touching the
  // rest only at c: the "two fans at a curve vertex" that made hand_dense and vertebrae fail.
  // Only c is a curve vertex here (its neighbours on the curve, 2 and 3, are not marked, so
  // that the star's own outer faces do not snap anything else).
  tcr::TetMesh mesh;
  mesh.points = { { 0.405870559, -0.0369456966, 0.224277993 },
    { 0.406728908, -0.0446305306, 0.2888856 }, { 0.405898468, -0.0165225972, 0.236280994 },
    { 0.406023528, -0.0608453968, 0.224999993 }, { 0.40554083, -0.0498888231, 0.191845563 },
    { 0.405544334, 0.0176996214, 0.224499163 }, { 0.35703478, 0.0129828123, 0.18342625 },
    { 0.36302728, -0.0352458414, 0.244861785 }, { 0.363394656, -0.0726947915, 0.184239177 },
    { 0.348218199, -0.0193165896, 0.208870738 }, { 0.381287805, -0.0184530054, 0.187635906 },
    { 0.381289557, 0.0153412168, 0.203962706 } };
  mesh.tets = { { 3, 1, 0, 7 }, { 2, 0, 1, 7 }, { 2, 0, 7, 9 }, { 5, 11, 0, 9 }, { 11, 6, 0, 9 },
    { 6, 10, 0, 9 }, { 10, 4, 0, 9 }, { 0, 3, 7, 8 }, { 3, 0, 4, 8 }, { 5, 11, 10, 0 },
    { 11, 6, 10, 0 }, { 5, 10, 4, 0 }, { 0, 4, 8, 9 }, { 7, 0, 8, 9 }, { 0, 2, 5, 9 } };
  mesh.boundaryVertexCount = 7;
  mesh.seed = { 1, 1, 1, 1, 0, 0, 0, -1, -1, -1, -1, -1 };
  mesh.curveLoop = { 0, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1 };
  mesh.loopCount = 1;
  const std::vector<double> f = { 1, 1, 1, 1, 0, 0, 0, 0.859321, 0.398225, 0.475167, 0.240197,
    0.287328 };
  tcr::CellContourTree tree;
  for (std::size_t v = 0; v < f.size(); ++v)
  {
    tree.nodeOfVertex.push_back(static_cast<int>(v));
    tree.nodeValue.push_back(f[v]);
  }
  tcr::TetTopology topology;
  tcr::tet_topology(mesh.tets, topology);
  tcr::TilingContour contour;
  contour.loops = { 0 };
  contour.level.value = 0.5;
  tcr::Tile tile;
  tile.cell = 68;
  std::string error;
  ASSERT_TRUE(tcr::extract_contour(mesh, topology, tree, contour, 0, {}, tile, error)) << error;
  ASSERT_EQ(std::count(tile.vertexBoundaryVertex.begin(), tile.vertexBoundaryVertex.end(), 0), 1);

  tcr::GluedSurface glued;
  tcr::GlueReport report;
  tcr::merge_tiles({ tile }, glued, report);
  EXPECT_EQ(report.pinchesSnapped, 1);     // v9
  EXPECT_EQ(report.bubblesCollapsed, 3);   // v10, v11, v6: the sphere around 10, 11, 6
  const tcr::SurfaceReport& r = report.check;
  EXPECT_EQ(r.nonManifoldVertices, 0);     // was 1: c with two fans
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.inconsistentEdges, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.euler, 1);                   // an open disc, as the contour in c's star is
  // c is still on the surface, the only curve vertex.
  EXPECT_EQ(std::count(glued.curveVertex.begin(), glued.curveVertex.end(), 1), 1);
  for (std::size_t v = 0; v < glued.surface.points.size(); ++v)
  {
    if (glued.curveVertex[v])
    {
      EXPECT_EQ(glued.surface.points[v], Eigen::Vector3d(0.405870559, -0.0369456966, 0.224277993));
    }
  }
}

namespace
{
// A tube closed by two cones whose apexes are one curve vertex c (0): a sphere with two points
// made one, as snapping leaves a contour it pressed onto c. Top ring 1-4 on the curve, bottom
// ring 5-8 interpolated: the bottom fan is the one pressed onto c.
tcr::Tile pinched_sphere_tile(int expectedEuler)
{
  std::vector<std::array<double, 3>> points = { { 0, 0, 0 } };
  for (const double z : { 1.0, -1.0 })
  {
    for (int i = 0; i < 4; ++i)
    {
      points.push_back({ std::cos(i * M_PI / 2), std::sin(i * M_PI / 2), z });
    }
  }
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < 4; ++i)
  {
    const int r = 1 + i, rn = 1 + (i + 1) % 4, s = 5 + i, sn = 5 + (i + 1) % 4;
    triangles.push_back({ 0, r, rn });  // top cone
    triangles.push_back({ r, s, sn });  // tube
    triangles.push_back({ r, sn, rn });
    triangles.push_back({ 0, sn, s });  // bottom cone, apex pressed onto c
  }
  tcr::Tile tile = soup_tile(3, points, { -1, -1, -1, -1, -1, 0, 1, 2, 3 },
    { 0, 1, 2, 3, 4, -1, -1, -1, -1 }, std::vector<int>(9, -1), triangles);
  tile.contourEuler = { expectedEuler };
  return tile;
}
} // namespace

TEST(TileGluing, AFanPressedOntoAVertexGetsTheNeckOrTheGapItsContourHad)
{
  // Euler characteristic 1 as glued: a torus pinched across its tube (the contour the
  // selection counted had Euler 0) or a sphere pressed onto itself (Euler 2).
  const auto glue = [](const tcr::Tile& tile, tcr::GluedSurface& glued)
  {
    tcr::GlueReport report;
    tcr::merge_tiles({ tile }, glued, report);
    return report;
  };
  {
    tcr::GluedSurface glued;
    const tcr::GlueReport report = glue(pinched_sphere_tile(0), glued);
    EXPECT_EQ(report.pinchesBridged, 1);
    EXPECT_EQ(report.pinchesSplit, 0);
    EXPECT_EQ(report.check.problem(1), "");
    EXPECT_EQ(report.check.genus, 1);
    EXPECT_EQ(glued.surface.points.size(), 9u); // no vertex added, c kept
    EXPECT_EQ(glued.surface.triangles.size(), 18u);
  }
  {
    tcr::GluedSurface glued;
    const tcr::GlueReport report = glue(pinched_sphere_tile(2), glued);
    EXPECT_EQ(report.pinchesBridged, 0);
    EXPECT_EQ(report.pinchesSplit, 1);
    EXPECT_EQ(report.check.problem(0), "");
    EXPECT_EQ(report.check.genus, 0);
    ASSERT_EQ(glued.surface.points.size(), 10u); // the bottom cone's own apex
    // The curve vertices are where they were; the new apex is the bottom ring's centre.
    EXPECT_EQ(std::count(glued.curveVertex.begin(), glued.curveVertex.end(), 1), 5);
    const auto apex = std::find_if(glued.surface.points.begin(), glued.surface.points.end(),
      [](const Eigen::Vector3d& p) { return p.z() == -1 && std::abs(p.x()) < 1e-12; });
    EXPECT_NE(apex, glued.surface.points.end());
  }
  // Neither one more nor one less than the contour: not a pinch snapping made; left as it is.
  {
    tcr::GluedSurface glued;
    const tcr::GlueReport report = glue(pinched_sphere_tile(1), glued);
    EXPECT_EQ(report.pinchesBridged + report.pinchesSplit, 0);
    EXPECT_EQ(report.check.nonManifoldVertices, 1);
  }
}
