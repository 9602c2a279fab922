// The topological union of paper Sec. 5.2 (Eq. 7-10): the topology of the surface in a known
// volume V, merged with one tile of a new cell C, gives the topology of the surface in V u C.
//
// A topology is stored against the loops on the boundary of the known volume: which component
// each loop bounds, and the genus of each component. Those loops depend only on which cells the
// volume holds, so they are traced once per step (`trace_boundary_loops`), and everything about
// the union that does not depend on the tiles is compiled once per step (`compile_union_step`).
// The union proper (`topological_union`, or `unite_coded` on the selector's byte-coded states)
// is then a few passes over small arrays.
#ifndef tcr_topological_union_h
#define tcr_topological_union_h

#include "core/selection_problem.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tcr
{

/// Loops on the boundary of a union of cells (arcs held by exactly one of its cells).
struct BoundaryLoops
{
  std::vector<std::vector<int>> loops; // arcs of each loop, in the order the loop visits them
  std::vector<int> loopOfArc;          // #arcs: the loop holding the arc, -1 if not on the boundary
};

/// Traces the loops on the boundary of the volume made of the cells flagged in `inVolume`.
/// At a vertex the walk is handed from arc to arc by the cells' own loops (the incidence's
/// partner table) through every interior arc of the volume around that vertex, until it meets
/// the next boundary arc; nothing is guessed from the geometry. Loops are numbered in the order
/// of their lowest-indexed arc, so the result is deterministic.
/// @param[in] problem  a valid selection problem
/// @param[in] incidence  from validate_selection_problem
/// @param[in] inVolume  #cells: non-zero for the cells of the volume
/// @param[out] boundary  the loops and the arc-to-loop map
/// @return false if the walk does not close (only on input that failed validation)
VTKTOPORECONLOGIC_EXPORT bool trace_boundary_loops(const SelectionProblem& problem,
  const ArcIncidence& incidence, const std::vector<char>& inVolume, BoundaryLoops& boundary);

/// Everything about the union V u C that does not depend on the chosen tiles.
struct UnionStep
{
  int cell = -1;            // C
  int volumeLoopCount = 0;  // loops on the boundary of V
  int cellLoopCount = 0;    // loops of C
  // Pairs (loop of V, loop of C) sharing at least one arc, without repeats: the components
  // holding them are boundary-connected and merge.
  std::vector<std::array<int, 2>> glue;
  // #volume loops: maximal runs of consecutive shared arcs along each loop of V that are not
  // the whole loop. The shared graph L (Eq. 10), seen on V's side, is these paths plus whole
  // loops, so e(L) - v(L) of a component is minus the sum of its loops' runs.
  std::vector<int> openRuns;
  // The loops on the boundary of V u C, and where each comes from: sources[sourceBegin[j] ..
  // sourceBegin[j+1]) lists, for new loop j, the V loops (code >= 0) and C loops (code -1 - l)
  // that hold its arcs. All must end in one component; that is checked at every union.
  BoundaryLoops newBoundary;
  std::vector<int> sourceBegin;
  std::vector<int> sources;
  int sharedArcCount = 0;
};

/// Compiles the step that adds `cell` to the volume flagged in `inVolume`.
/// @param[in] volumeBoundary  trace_boundary_loops of `inVolume`
/// @param[out] step  the compiled step; step.newBoundary holds the loops of V u C
/// @param[out] message  the fault, when false is returned (cell already in the volume, or a
///   loop of V u C that cannot be traced)
VTKTOPORECONLOGIC_EXPORT bool compile_union_step(const SelectionProblem& problem,
  const ArcIncidence& incidence, const std::vector<char>& inVolume,
  const BoundaryLoops& volumeBoundary, int cell, UnionStep& step, std::string& message);

/// The topology of a surface inside a known volume.
struct SurfaceTopology
{
  std::vector<int> component;   // #boundary loops of the volume: component of each loop
  std::vector<int> genus;       // #components with boundary: their genus
  std::vector<int> closedGenus; // components without boundary (closed surfaces): their genus
};

/// T = T1 v T2 (Eq. 7-10). Components of the volume's topology and groups of the tile merge
/// when they share an arc; the merged boundary is the symmetric difference (the loops of
/// V u C that they own); chi = sum of the parts' chi (2 - 2g - #loops) + e(L) - v(L); and
/// g = (2 - #loops - chi) / 2. New components are numbered in order of their first loop.
/// @param[in] step  compiled for the volume and the cell
/// @param[in] volume  topology of the surface in V (component.size() == step.volumeLoopCount)
/// @param[in] tile  one candidate of step.cell
/// @param[out] result  topology of the surface in V u C (closed components of `volume` kept)
/// @param[out] message  why the union is impossible, when false is returned: a loop of V u C
///   spanning two components, or an Euler characteristic that gives no non-negative integer
///   genus (both mean the arcs' order contradicts the geometry)
VTKTOPORECONLOGIC_EXPORT bool topological_union(const UnionStep& step,
  const SurfaceTopology& volume, const TileCandidate& tile, SurfaceTopology& result,
  std::string& message);

/// A tile in the form the selector's inner loop uses.
struct CompiledTile
{
  std::vector<std::uint8_t> groupOfLoop; // #cell loops
  std::vector<std::uint8_t> groupGenus;  // #groups
  std::vector<int> groupLoops;           // #groups: loops per group
  int groupCount = 0;
  int genusSum = 0;
};

/// Compiles a (valid) candidate of a cell with `loopCount` loops.
VTKTOPORECONLOGIC_EXPORT void compile_tile(
  const TileCandidate& tile, int loopCount, CompiledTile& compiled);

/// A volume topology in the selector's byte code, with the per-component sums every union of
/// it needs (prepared once per state, reused for all candidates of the cell).
struct CodedState
{
  const std::uint8_t* labels = nullptr; // #volume loops: component of each, < blockCount
  const std::uint8_t* genus = nullptr;  // #components
  int blockCount = 0;
  std::vector<int> blockLoops; // #components: loops of V bounding each component
  std::vector<int> blockRuns;  // #components: open runs of shared arcs on those loops
};

/// Fills `state` for labels/genus (which must outlive it) against a compiled step.
VTKTOPORECONLOGIC_EXPORT void prepare_coded_state(const UnionStep& step,
  const std::uint8_t* labels, const std::uint8_t* genus, CodedState& state);

/// Reused working memory of unite_coded (no allocation per union once grown).
struct UnionScratch
{
  struct Node
  {
    int parent, parts, genus, loops, runs, newLoops, newLabel;
  };
  std::vector<Node> nodes;
  std::vector<int> closedGenus; // genus of each closed component of the last union
  // #volume components: where each went in the last union, the new component (>= 0) or the
  // closed component -2 - index. The genus of a union is the genus found with all parts of
  // genus 0 plus the genera of its parts (Eq. 8-9 are linear in them), so the selector
  // evaluates the union once per partition and adds each state's genera through this map.
  std::vector<int> blockTarget;
};

struct UnionOutcome
{
  int blockCount = 0;     // components keeping boundary loops (entries written to outGenus)
  int openGenus = 0;      // their total genus
  int closedCount = 0;    // components left without boundary
  int closedGenus = 0;    // their total genus
  bool consistent = true; // false: see topological_union's message
};

/// The union on byte-coded topologies. Writes step.newBoundary.loops.size() labels to
/// outLabels (canonical: components numbered by their first loop) and outcome.blockCount genus
/// values to outGenus (room for newBoundary.loops.size() values is enough).
VTKTOPORECONLOGIC_EXPORT void unite_coded(const UnionStep& step, const CodedState& state,
  const CompiledTile& tile, UnionScratch& scratch, std::uint8_t* outLabels,
  std::uint8_t* outGenus, UnionOutcome& outcome);

} // namespace tcr

#endif
