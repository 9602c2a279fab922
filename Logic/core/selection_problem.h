// The data contract of topology selection (paper Sec. 5): the combinatorial output of the
// arrangement (cells, arcs, loops) and of the exploration (scored candidate tiles per cell).
//
// This header is what the arrangement and the exploration must produce; nothing in it depends
// on geometry or on VTK, so hand-made inputs and tests can build it directly.
//
// Terms (see Docs/TopologySelection.md for pictures in words):
// - *Vertex*: a point where a section curve meets the line on which its plane crosses another
//   plane. Four arcs meet there (two from each plane). Vertices are numbered 0..vertexCount-1.
// - *Arc*: a piece of a section curve lying on one face of the arrangement. Every arc is shared
//   by exactly two cells (the two cells on either side of its face). An arc is *open*, with two
//   distinct endpoint vertices, or *closed*: a whole curve inside one face (vertex0 = vertex1 =
//   -1).
// - *Loop*: a closed cycle of arcs on the boundary of one cell, listed in the order the cycle
//   visits them, so that consecutive arcs (and the last and the first) share an endpoint
//   vertex. A loop made of a closed arc has exactly that one arc. Within one cell a vertex is
//   visited by at most one loop, once: the cell's loop turns there from one face onto the next.
//   This order is what tells the selector which arc follows which at a vertex where four arcs
//   meet; it must come from the geometry, not be guessed.
// - *Candidate tile*: one way to fill a cell with surface, given as a partition of *all* the
//   cell's loops into groups. Each group is one connected contour bounded by exactly those
//   loops, with a genus (usually 0). `score` is its log-likelihood (paper Eq. 5; higher is
//   better, typically negative). Scores of different cells are added.
//
// Orientation is optional: when `SelectionLoop::reversed` is given, arc i is run from vertex1 to
// vertex0 if reversed[i] is true. Convention: seen from outside the cell, a loop runs with the
// inside region of the cell boundary on its left; an arc shared by two cells is then run in
// opposite directions by them, which the validation checks. The selector itself needs only the
// cyclic order.
#ifndef tcr_selection_problem_h
#define tcr_selection_problem_h

#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

struct SelectionArc
{
  int vertex0 = -1; // -1, -1: a closed arc (a whole curve on one face)
  int vertex1 = -1;
  bool closed() const { return vertex0 < 0; }
};

struct SelectionLoop
{
  std::vector<int> arcs;     // indices into SelectionProblem::arcs, in cyclic order
  std::vector<bool> reversed; // empty (orientation not given) or one flag per arc
};

struct TileCandidate
{
  std::vector<std::vector<int>> groups; // partition of the cell's loop indices (all of them)
  std::vector<int> genus;               // one per group; empty means all 0
  double score = 0.0;                   // log-likelihood, higher is better
};

struct SelectionCell
{
  std::vector<SelectionLoop> loops;
  // A cell without loops may leave `candidates` empty: it then takes the empty tile (reported
  // as candidate -1, score 0). A cell with loops needs at least one candidate.
  std::vector<TileCandidate> candidates;
  // Cells sharing a face with this one (symmetric; may be empty). Cells sharing an arc are
  // always treated as neighbours, so this matters only for faces without curves.
  std::vector<int> neighbours;
};

struct SelectionProblem
{
  int vertexCount = 0;
  std::vector<SelectionArc> arcs;
  std::vector<SelectionCell> cells;
};

/// Where each arc sits, derived once from a valid problem.
struct VTKTOPORECONLOGIC_EXPORT ArcIncidence
{
  // #arcs: the two cells holding the arc (cells[a][0] < cells[a][1]) and the arc's loop in each.
  std::vector<std::array<int, 2>> cells;
  std::vector<std::array<int, 2>> loops;
  // #arcs x 2 slots x 2 ends: the arc that follows arc a at its endpoint `end` (0: vertex0,
  // 1: vertex1) in the loop of cell cells[a][slot]; -1 for closed arcs.
  std::vector<std::array<std::array<int, 2>, 2>> partner;

  /// The slot (0 or 1) of `cell` among the arc's two cells; -1 if the arc is not in it.
  int slot(int arc, int cell) const
  {
    return cells[arc][0] == cell ? 0 : (cells[arc][1] == cell ? 1 : -1);
  }
};

/// Checks every rule of the contract above (indices in range, each arc in exactly two cells,
/// loops closed and visiting each vertex at most once per cell, orientations opposite in the
/// two cells, candidates partitioning all loops, finite scores, non-negative genus).
/// @param[in] problem  the selection input
/// @param[out] incidence  filled when the problem is valid
/// @param[out] message  empty when valid, else the first fault, naming the cell/loop/arc
/// @return true when valid
VTKTOPORECONLOGIC_EXPORT bool validate_selection_problem(
  const SelectionProblem& problem, ArcIncidence& incidence, std::string& message);

/// \overload without the incidence
VTKTOPORECONLOGIC_EXPORT bool validate_selection_problem(
  const SelectionProblem& problem, std::string& message);

/// The topology of the closed surface obtained by gluing one chosen tile per cell along the
/// arcs (used to check a selection and as the oracle of the tests). Independent of the dynamic
/// programme: components are groups joined through shared arcs, and each component's Euler
/// characteristic is sum(2 - 2 g - #loops) over its groups + #vertices - #open arcs.
/// @param[in] problem  a valid problem
/// @param[in] chosen  #cells: candidate index per cell (-1 for a loop-less cell's empty tile)
/// @param[out] componentGenus  genus of each component of the glued surface (empty surface: {})
/// @param[out] message  why the evaluation failed, if it did
/// @return false when `chosen` is out of range or the gluing gives no orientable closed surface
VTKTOPORECONLOGIC_EXPORT bool evaluate_tiling(const SelectionProblem& problem,
  const std::vector<int>& chosen, std::vector<int>& componentGenus, std::string& message);

/// An upper bound on the genus of any one-component selection: (2 - chi_min) / 2 where chi_min
/// adds each cell's smallest tile Euler characteristic, the vertices and minus the open arcs.
VTKTOPORECONLOGIC_EXPORT int selection_genus_upper_bound(const SelectionProblem& problem);

} // namespace tcr

#endif
