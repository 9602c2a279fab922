// The tetrahedral mesh of one arrangement cell (paper Sec. 4.1): TetGen's constrained Delaunay
// tetrahedralisation of the cell, keeping the given boundary triangulation unchanged (-Y) so that
// the meshes of two cells sharing a face match on it, followed by the split of inconsistent
// edges. Debian's TetGen segfaults or loops on bad input, so the input is validated first and
// TetGen runs, by default, in a child process with a time limit.
#ifndef tcr_cell_mesh_h
#define tcr_cell_mesh_h

#include "exploration/tet_mesh.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

/// A convex cell's boundary: a closed, outward-oriented triangulation whose triangles are grouped
/// into planar faces, with the section curves drawn on it as chains of triangle edges.
struct CellBoundary
{
  int cellId = -1;                              // used in messages only
  std::vector<std::array<double, 3>> points;    // #V
  std::vector<std::array<int, 3>> triangles;    // #F, outward (counter-clockwise from outside)
  std::vector<int> faceId;                      // #F: planar face of the cell holding it
  std::vector<int> triangleInside;              // #F: 1 in an inside region, 0 outside
  std::vector<int> seed;                        // #V: 1 inside or on a curve, 0 outside
  std::vector<int> curveLoop;                   // #V: loop of a curve vertex, else -1
  std::vector<std::array<int, 2>> curveEdges;   // section-curve segments (triangle edges)
  int loopCount = 0;
};

struct CellMeshOptions
{
  // TetGen -a: largest tetrahedron volume, as a fraction of the cell volume. The default gives
  // a few thousand tetrahedra per cell; Docs/Exploration.md has the timings per density.
  double maxVolumeFraction = 5e-4;
  // TetGen -q: radius-edge ratio bound (0 turns quality refinement off).
  double radiusEdgeRatio = 2.0;
  // TetGen -S: cap on Steiner points, so that refinement terminates on any input (0: no cap).
  int maxSteinerPoints = 200000;
  // Run TetGen in a forked child process: a crash or a hang then becomes an error for this
  // cell. In-process runs are serialised by a mutex (TetGen keeps global predicate state).
  bool isolate = true;
  // CPU-time limit for the cell, shared equally by `attempts` runs with different point orders
  // (a run that hangs in boundary recovery often finishes at once with the points reordered).
  // CPU time in the child, not wall time, so that the load does not decide which attempt
  // answers; each share is rounded up to whole seconds (RLIMIT_CPU). Wall time is limited
  // only as a safety net (10 times a share, at least 60 s), and running out of it is an error.
  // An empty mesh (TetGen's exterior removal took every tetrahedron) is retried in other orders
  // too. When the orders end in a crash or an empty mesh, two more runs in rotated frames get
  // one share each. In-process runs (isolate false) make one attempt.
  double timeoutSeconds = 30.0;
  int attempts = 3;
  // Largest distance of a vertex from its face's plane, relative to the bounding-box diagonal.
  double planarityTolerance = 1e-9;
};

struct CellMeshReport
{
  std::string switches;           // the TetGen command line used
  int boundaryChordsSplit = 0;    // boundary edges joining curve vertices across an outside region
  int boundaryTrianglesSplit = 0; // outside triangles with only label-1 corners
  int steinerPoints = 0;          // interior points added by TetGen
  int inconsistentEdgesSplit = 0;
  int attempts = 0;               // TetGen runs made (more than 1: earlier runs hung or crashed)
  int rotatedFrames = 0;          // 1: meshed in a rotated frame after every order crashed
  double cellVolume = 0.0;
};

/// Checks everything TetGen relies on: indices and labels in range, non-degenerate triangles,
/// a closed, consistently oriented 2-manifold of genus 0 with positive volume, planar faces with
/// outward triangles, a convex cell, no overlapping triangles within a face (area check), and
/// curve edges that are triangle edges between curve vertices.
/// @return false with `error` naming the cell and the fault
VTKTOPORECONLOGIC_EXPORT bool validate_cell_boundary(
  const CellBoundary& boundary, const CellMeshOptions& options, std::string& error);

/// Refines the boundary so that every boundary edge joining two label-1 vertices lies in an
/// inside region (paper Sec. 4.1 on the boundary): chords across outside regions are split at
/// their midpoints (label 0), and outside triangles with three label-1 corners get their centroid
/// (label 0). Depends only on each triangle's data, so both cells of a face refine it alike,
/// except for chords along a cell edge: the arrangement should not produce those.
VTKTOPORECONLOGIC_EXPORT void refine_cell_boundary(CellBoundary& boundary, CellMeshReport& report);

/// Splits every inconsistent edge at its midpoint with its tetrahedra: an edge joining two seeds
/// of the same label that is not a boundary edge (so it runs through the interior, where f must
/// lie strictly between 0 and 1). Midpoints are interior vertices (seed -1). The splits are
/// applied per tetrahedron in a global edge order, so shared faces are split alike.
/// @return the number of edges split
VTKTOPORECONLOGIC_EXPORT int split_inconsistent_edges(TetMesh& mesh);

/// Validates, refines, runs TetGen ("pYzQ" + "q" + "a" + "S") and splits inconsistent edges.
/// @param[in] boundary  the cell boundary
/// @param[in] options  density, quality, isolation
/// @param[out] mesh  boundary vertices first (in the refined boundary's order), seeds and loops
/// @param[out] report  what was done
/// @param[out] error  on failure, names the cell and the fault
/// @return false on invalid input or TetGen failure (exception, crash, timeout, changed boundary)
VTKTOPORECONLOGIC_EXPORT bool tetrahedralize_cell(const CellBoundary& boundary,
  const CellMeshOptions& options, TetMesh& mesh, CellMeshReport& report, std::string& error);

/// A test and benchmark fixture: the box [lo, hi] with each face triangulated by an n x n grid
/// (n >= 2), seeds 1 inside the given discs (center, radius on a face plane, loop id per disc),
/// curve vertices = label-1 vertices next to a label-0 vertex. Discs must not touch box edges.
struct BoxDisc
{
  int face = 0; // 0: x = lo, 1: x = hi, 2: y = lo, 3: y = hi, 4: z = lo, 5: z = hi
  double u = 0.0, v = 0.0, radius = 0.0; // center in the face's two other coordinates
};
VTKTOPORECONLOGIC_EXPORT CellBoundary box_cell_boundary(const std::array<double, 3>& lo,
  const std::array<double, 3>& hi, int n, const std::vector<BoxDisc>& discs);

} // namespace tcr

#endif
