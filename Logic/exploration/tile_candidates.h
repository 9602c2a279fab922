// The topology exploration of one cell (paper Sec. 4.2-4.3): from the contour topologies of the
// indicator function to scored candidate tiles in the format of selection_problem.h.
//
// Contour topologies whose genus is above `maxGenus` are dropped (the paper keeps genus 0);
// topologies with the same loops and genus on different arcs are one topology, represented by
// the arc whose representative level is closest to 0.5 (it scores best, Sec. 4.3). Tiling sets
// are the exact covers of the cell's loops by the kept topologies (exact_cover.h). Each tiling
// set labels every mesh vertex inside or outside; its score is Eq. 5.
//
// Labelling by the contour tree: the representative contour of a chosen arc is a point on that
// arc; cutting the tree at the chosen points leaves components, each holding boundary regions
// (leaves) of one label, which is the label of every vertex that maps into the component. A
// vertex on a cut arc maps above or below the cut by its (value, index) key against the
// symbolic level. This needs no geometry; the tests check it against a flood fill of the mesh
// that stops at the extracted contours.
#ifndef tcr_tile_candidates_h
#define tcr_tile_candidates_h

#include "exploration/cell_mesh.h"
#include "exploration/contour_topology.h"
#include "exploration/random_walk.h"
#include "core/selection_problem.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace tcr
{

struct ExplorationOptions
{
  CellMeshOptions mesh;
  RandomWalkOptions randomWalk;
  int maxGenus = 0;                  // keep contour topologies of genus <= maxGenus; -1: all
  std::size_t maxTilingSets = 10000; // exact-cover cap per cell
  double probabilityFloor = 1e-12;   // f is clamped to [floor, 1 - floor] inside the logarithms
};

/// One contour of a tiling set, with what surfacing needs to extract it.
struct TilingContour
{
  int topology = -1;       // index into CellContourTree::topologies
  int arc = -1;            // arc of the cell's contour tree
  std::vector<int> loops;  // sorted
  int genus = 0;
  SymbolicLevel level;     // extract with extract_level_set at this level, component by loops
};

struct CellCandidate
{
  TileCandidate tile;                 // groups (one per contour), genus, score (Eq. 5)
  std::vector<TilingContour> contours; // same order as tile.groups
};

/// Labels every contracted node of the cell's contour tree inside (1) or outside (0) for the
/// tiling set made of the representative contours of `topologies` (indices into
/// tree.topologies, at most one per arc).
/// @return false when the cut leaves a tree component with boundary regions of both labels
///   (the arcs do not form a tiling set)
VTKTOPORECONLOGIC_EXPORT bool tiling_node_labels(
  const CellContourTree& tree, const std::vector<int>& topologies, std::vector<int>& nodeLabel);

/// Eq. 5: sum over mesh vertices of w(v) log f(v) (inside) or w(v) log(1 - f(v)) (outside).
VTKTOPORECONLOGIC_EXPORT double tiling_score(const std::vector<double>& f,
  const std::vector<double>& weights, const std::vector<int>& vertexLabel, double floor);

/// Contour topologies -> tiling sets -> scores, for one meshed cell with its indicator.
/// @param[in] mesh  the cell mesh
/// @param[in] f  #V indicator
/// @param[in] tree  cell_contour_tree(mesh, f)
/// @param[in] options  genus rule, cap, log floor
/// @param[out] candidates  sorted by decreasing score (ties: groups in lexicographic order)
/// @param[out] capped  the exact-cover cap cut the enumeration
/// @param[out] warnings  topologies dropped for an unmeasurable genus, invalid tiling sets, cap
VTKTOPORECONLOGIC_EXPORT void tiling_candidates(const TetMesh& mesh, const std::vector<double>& f,
  const CellContourTree& tree, const ExplorationOptions& options,
  std::vector<CellCandidate>& candidates, bool& capped, std::vector<std::string>& warnings);

/// Everything the exploration of one cell produces.
struct CellExploration
{
  bool ok = false;
  std::string error;                 // names the cell
  std::vector<std::string> warnings;
  TetMesh mesh;
  TetTopology topology;              // of mesh (edges, faces, incidences)
  CellMeshReport meshReport;
  std::vector<double> probability;   // #mesh vertices
  RandomWalkReport randomWalkReport;
  CellContourTree contourTree;
  std::vector<CellCandidate> candidates;
  bool capped = false;
  double meshSeconds = 0.0, solveSeconds = 0.0, treeSeconds = 0.0, coverSeconds = 0.0;
};

/// Intensity at a world point, normalised to [0, 1]; empty for uniform random-walk weights.
using IntensitySampler = std::function<double(const std::array<double, 3>&)>;

/// Mesh, random walk, contour tree and candidates of one cell.
VTKTOPORECONLOGIC_EXPORT void explore_cell(const CellBoundary& boundary,
  const ExplorationOptions& options, const IntensitySampler& intensity, CellExploration& result);

/// explore_cell over many cells in parallel (vtkSMPTools); results[i] belongs to cells[i] and
/// does not depend on the number of threads. The sampler must be thread-safe.
VTKTOPORECONLOGIC_EXPORT void explore_cells(const std::vector<CellBoundary>& cells,
  const ExplorationOptions& options, const IntensitySampler& intensity,
  std::vector<CellExploration>& results);

} // namespace tcr

#endif
