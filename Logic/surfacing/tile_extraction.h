// The geometry of one cell's chosen tile (paper Sec. 6, first paragraph): marching tetrahedra of
// each contour of the chosen tiling set at its own symbolic level, with the contour's boundary
// snapped onto the section curves.
//
// Rules (tile_extraction.cxx has the reasons):
//  - Which part of the level set: extract_level_set at the contour's SymbolicLevel gives the
//    level set's components, each with the sorted loops whose boundary strip it crosses. The
//    contour is every component whose loops equal TilingContour::loops. Each loop has exactly
//    one contour next to it at every level (contour_topology.h), so this is one component; none
//    is an error.
//  - Crossings: an edge is crossed when its ends lie on opposite sides of the symbolic level
//    (the node order of contour_topology.h). The vertex is at the linear interpolation of the
//    level between the ends' values (CellContourTree::nodeValue), clamped to [delta, 1 - delta]
//    along the edge so that a level equal to a vertex value (a tie) does not put several contour
//    vertices on one mesh vertex. The tie-break only decides crossings.
//  - Triangles: one per tetrahedron with one vertex on one side, two (the quadrilateral split
//    along its shorter diagonal) with two on each side. Normals point from inside (above the
//    level, f near 1) to outside.
//  - Snapping: a crossed edge on the cell boundary with exactly one end on a section curve
//    (TetMesh::curveLoop >= 0) gets that end as its vertex: same coordinates, bit for bit, and
//    one tile vertex per snapped boundary vertex. Triangles that snapping makes degenerate are
//    kept here (the glue step removes them, tile_gluing.h), so the tile still records every
//    crossed tetrahedron.
//  - Keys across cells: neighbouring cells share their face triangulations, so a curve vertex
//    has the same coordinates in both cells' meshes (bit for bit: both are copies of one global
//    point, ArrangementTriangulation::points). The exploration does not keep global point ids,
//    so snapped vertices are merged by their exact coordinates (TileVertexKey).
// Kernel header: no VTK, no CGAL.
#ifndef tcr_tile_extraction_h
#define tcr_tile_extraction_h

#include "exploration/contour_topology.h"
#include "exploration/tet_mesh.h"
#include "exploration/tile_candidates.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

struct TileExtractionOptions
{
  // Snap boundary crossings onto the section curves (paper Sec. 6). Off gives the unsnapped
  // contours of the paper's Figure 8 (b), for comparison and tests.
  bool snap = true;
  // Smallest position of an interpolated vertex along its edge, as a fraction of the edge
  // (see the header comment: ties). In [0, 0.5).
  double delta = 1e-3;
  // Contours whose stretch does not reach 0.5 sit at a level just inside its end (paper
  // Sec. 4.3), next to the critical point where the contour changes: a tube through a cell is
  // pinched to a thread there. With blendInset > 0 such a contour is extracted instead at the
  // level 0.5 + (l' - 0.5) psi(x), psi the depth below the cell boundary (0 on it, 1 from
  // blendDepth of the cell's largest depth on), l' blendInset of the stretch inside its end
  // (0: the paper's levels);
  // kept only when it has the same loops, components and Euler characteristic, else the plain
  // level (the whole tile falls back, so its contours cannot cross). Only contours with two or
  // more loops are blended (a tile with a one-loop contour short of 0.5 keeps the plain levels).
  double blendInset = 0.25;
  double blendDepth = 0.5;
};

/// One cell's tile as a triangle soup that remembers where everything came from.
struct Tile
{
  int cell = -1;                             // the cell (copied from the caller)
  std::vector<std::array<double, 3>> points; // #P
  std::vector<std::array<int, 3>> triangles; // #F, outward (inside -> outside)
  std::vector<int> triangleContour;          // #F: index into CellCandidate::contours
  std::vector<int> triangleTet;              // #F: mesh tetrahedron it was cut from
  // #P: the mesh edge (TetTopology::edges index) an interpolated vertex lies on, -1 if snapped.
  std::vector<int> vertexEdge;
  // #P: the mesh vertex (a boundary vertex on a section curve) a snapped vertex is, else -1.
  std::vector<int> vertexBoundaryVertex;
  // #P: the contour (CellCandidate::contours index) that made the vertex.
  std::vector<int> vertexContour;
  // #P: for an interpolated vertex on an edge with exactly one end on a section curve, that
  // end (mesh vertex), else -1. The glue step may snap such a vertex too, where snapping the
  // boundary crossings alone pinches the tile (tile_gluing.h, pass 4).
  std::vector<int> vertexCurveEnd;
  // Crossed boundary edges with no end or both ends on a curve: not snapped (should be 0 on an
  // arrangement cell; the glue step then cannot match them with the neighbour).
  int unsnappedBoundaryCrossings = 0;
  // Per contour (CellCandidate::contours): 2 - 2 genus - loops, the Euler characteristic the
  // selection counted; the glue step checks pinched vertices against it.
  std::vector<int> contourEuler;
  // TileExtractionOptions::blendInset: Plain when every contour is at 0.5 (or blending is
  // off), Blended, or Refused (the blended contours differed in topology: the plain levels).
  enum class Levels
  {
    Plain,
    Blended,
    Refused
  };
  Levels levels = Levels::Plain;
};

/// The key under which a tile vertex is merged with the other cells' vertices: its exact
/// coordinates for snapped vertices. Interpolated vertices are never merged across cells.
using TileVertexKey = std::array<double, 3>;

/// Marching tetrahedra of one contour: the components of the level set at `contour.level`
/// whose loops equal `contour.loops`, appended to `tile` (vertices, triangles tagged with
/// `contourIndex`).
/// @param[in] mesh  the cell mesh (points, tets, curveLoop, boundaryVertexCount)
/// @param[in] topology  tet_topology(mesh.tets)
/// @param[in] tree  the cell's contour tree (nodeOfVertex, nodeValue)
/// @param[in] contour  what to extract
/// @param[in] contourIndex  recorded in triangleContour / vertexContour
/// @param[in] options  snapping, delta
/// @param[in,out] tile  appended to
/// @param[out] error  names the contour when no component matches
/// @return false when no level-set component is bounded by exactly the contour's loops
VTKTOPORECONLOGIC_EXPORT bool extract_contour(const TetMesh& mesh,
  const TetTopology& topology,
  const CellContourTree& tree,
  const TilingContour& contour,
  int contourIndex,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error);

/// The tile of one cell for a chosen candidate: extract_contour for each of its contours.
/// @param[in] exploration  the explored cell (mesh, contourTree)
/// @param[in] candidate  the chosen tiling set (one of exploration.candidates)
/// @param[in] cell  recorded in tile.cell and in messages
/// @param[in] options  snapping, delta
/// @param[out] tile  points, triangles and their origins
/// @param[out] error  names the cell and the contour on failure
/// @return false when a contour cannot be found at its level
VTKTOPORECONLOGIC_EXPORT bool extract_tile(const CellExploration& exploration,
  const CellCandidate& candidate,
  int cell,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error);

/// \overload reusing a TetTopology of exploration.mesh already built
VTKTOPORECONLOGIC_EXPORT bool extract_tile(const CellExploration& exploration,
  const TetTopology& topology,
  const CellCandidate& candidate,
  int cell,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error);

} // namespace tcr

#endif
