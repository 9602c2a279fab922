// Gluing the cells' tiles into one surface (paper Sec. 6): snapped vertices are the section
// curves' vertices, and neighbouring cells share them bit for bit (tile_extraction.h), so
// merging them by key closes the surface along the curves. What snapping made degenerate is
// removed afterwards.
//
// Passes:
//  1. Merge: every snapped tile vertex (Tile::vertexBoundaryVertex >= 0) is looked up by its
//     TileVertexKey (exact coordinates); interpolated vertices stay distinct per cell.
//  2. Zero-length edges: triangle edges whose two ends have identical coordinates are
//     collapsed (union-find), keeping a curve vertex as the representative when there is one.
//  3. Degenerate triangles: those with a repeated vertex are dropped. Snapping contracts the
//     crossed edges at one curve vertex into that vertex, so each such triangle had one edge
//     contracted and its two other edges now coincide with opposite directions: dropping it
//     keeps every directed edge matched by its reverse.
//  4. Folded pairs: two triangles on the same three vertices with opposite orientations (a
//     quadrilateral folded flat by snapping) are dropped together, for the same reason.
//     Pinch repair: snapping all boundary crossings at a curve vertex c into c pinches the
//     tile when an interior mesh vertex w next to c touches the curve's outside on both sides
//     of a sharp turn (the tile then has an edge (c, v) in four triangles, v on the mesh edge
//     c-w). Such a v is snapped onto c as well, and passes 3-4 run again, until no edge at a
//     curve vertex is in more than two triangles. v moves by less than the edge c-w.
//     Fold repair: a curve edge (a, b) in three or more triangles, where one cell's tile
//     folds over the curve (triangles of the edge on both of its sides with the third vertex
//     interpolated on a mesh edge ending at a or b): those third vertices are snapped onto
//     their curve end, so the fold's triangles become degenerate and go.
//     Bubble collapse: when v is next to the snapped boundary crossings on both sides of a part
//     S of the contour (in c's star, the link triangle o1-o2-w does not bound a tetrahedron
//     (c, o1, o2, w) but encloses more vertices), snapping v closes S into a sphere that touches
//     the rest only at c: two fans at c. Such a sphere (closed, Euler characteristic 2, c its
//     only curve vertex and the only vertex it shares, every other vertex interpolated on a
//     mesh edge ending at c) is snapped onto c as well, so all its triangles are degenerate and
//     go. That is the contraction of S into c: no other triangle changes, so the rest stays
//     closed, oriented and of the same topology, and c stays on it. Then passes 3-4 run again.
//     Pinched vertices, after those repairs: a vertex whose triangles form two or more fans
//     (discs touching only there). Snapping pressed onto it a sheet of one cell's contour
//     that, unsnapped, passed next to it, joined to the sheet through it by a neck or apart
//     from it. The contour's Euler characteristic against the one the selection counted
//     (Tile::contourEuler) says which: one more, and the fan is bridged to that contour's
//     other fan there by two triangles (the neck); one less, and the fan gets its own apex at
//     its ring's centroid (the gap). Only fans of one contour with no curve vertex on their
//     ring change, so no curve vertex moves.
//  5. Unused vertices are removed, and the result is checked (check_surface without the
//     geometric tests): closed, manifold, consistently oriented. Anything else is an error.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_tile_gluing_h
#define tcr_tile_gluing_h

#include "surfacing/surface_checks.h"
#include "surfacing/tile_extraction.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

/// A reconstructed surface with the origin of every element.
struct GluedSurface
{
  TriangleSurface surface;
  std::vector<int> triangleCell;    // #F: the cell (Tile::cell) the triangle was cut in
  std::vector<int> triangleContour; // #F: the contour of that cell's candidate
  std::vector<char> curveVertex;    // #V: 1 on a section curve (held fixed by fairing)
};

struct GlueReport
{
  int tileVertices = 0;               // before merging
  int mergedSnappedVertices = 0;      // tile vertices that became an existing surface vertex
  int zeroLengthEdgesCollapsed = 0;   // vertex merges of pass 2
  int degenerateTrianglesRemoved = 0; // pass 3
  int foldedPairsRemoved = 0;         // pass 4 (pairs)
  int pinchesSnapped = 0;             // pass 4: interpolated vertices snapped to undo a pinch
  int bubblesCollapsed = 0;           // pass 4: vertices of closed bubbles at a curve vertex snapped
  int foldsSnapped = 0;               // pass 4: interpolated vertices snapped to undo a fold over a curve edge
  int pinchesBridged = 0;             // pass 4: fans pressed onto a vertex joined to its other fan (a neck)
  int pinchesSplit = 0;               // pass 4: fans pressed onto a vertex given an apex of their own
  int unsnappedBoundaryCrossings = 0; // summed over the tiles (should be 0)
  SurfaceReport check;                // of the result (no self-intersection test)
};

/// Passes 1-5 without the verdict: merges and cleans any set of tiles (also a single open
/// tile, as the tests do) and checks the result into report.check.
/// @param[in] tiles  extract_tile's output, any number
/// @param[out] glued  the merged, cleaned surface
/// @param[out] report  what was merged and removed, and the check of the result
VTKTOPORECONLOGIC_EXPORT void merge_tiles(const std::vector<Tile>& tiles,
  GluedSurface& glued,
  GlueReport& report);

/// Glues the tiles of all cells into one closed surface (merge_tiles, then the verdict).
/// @param[in] tiles  one per cell (extract_tile), in any order
/// @param[out] glued  the surface, per-triangle cell and contour, per-vertex curve flag
/// @param[out] report  what was merged and removed, and the check of the result
/// @param[out] error  the first failed check, with numbers; empty on success
/// @return false when the result is not a closed, manifold, consistently oriented surface
VTKTOPORECONLOGIC_EXPORT bool glue_tiles(const std::vector<Tile>& tiles,
  GluedSurface& glued,
  GlueReport& report,
  std::string& error);

} // namespace tcr

#endif
