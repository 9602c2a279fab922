// Gluing tiles (tile_gluing.h): two cells sharing a face with a disc curve glue their caps into
// a sphere; three stacked cells (cap, tube, cap) glue into a sphere; a missing tile leaves the
// surface open and is an error with the reason; degenerate triangles, folded pairs and
// zero-length edges of a hand-made soup are removed with the surface kept closed.
#include "cell_mesh.h"
#include "surface_checks.h"
#include "tile_candidates.h"
#include "tile_extraction.h"
#include "tile_gluing.h"

#include <gtest/gtest.h>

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
  tcr::Tile tile;
  tile.cell = 0;
  tile.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, 1 } };
  tile.vertexEdge = { 0, 1, 2, 3, 4 };
  tile.vertexBoundaryVertex = { -1, -1, -1, -1, -1 };
  tile.vertexContour = { 0, 0, 0, 0, 0 };
  tile.triangles = { { 0, 2, 1 },
    { 0, 1, 3 },
    { 1, 2, 4 },
    { 2, 0, 3 }, // outward, 4 == 3
    { 3, 4, 1 }, // zero-length edge 3-4
    { 0, 0, 2 }, // repeated vertex
    { 0, 1, 2 },
    { 0, 2, 1 } }; // folded pair
  tile.triangleContour.assign(tile.triangles.size(), 0);
  tile.triangleTet.assign(tile.triangles.size(), 0);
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
