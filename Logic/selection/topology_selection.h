// Topology selection (paper Sec. 5): choose one candidate tile per cell so that the glued
// surface is one closed component of a prescribed genus, with the largest total score.
//
// Bottom-up dynamic programming over a growing known volume V (Sec. 5.2). A state is the
// topology of the surface inside V: which component each loop of V's boundary bounds, and the
// genus (the total by default, which is exact: see topology_selection.cxx; or each
// component's, as in the paper). Each state keeps its best score and a
// back-pointer (parent state, candidate), so the optimum is read back without recomputation.
// Cells join V in a greedy order (the neighbour of V that leaves the fewest loops on V's
// boundary); states with a closed component before the surface is complete, or with total genus
// above the target, are pruned (both are permanent, so the search stays exact). An optional
// beam keeps only the k best states per step.
#ifndef tcr_topology_selection_h
#define tcr_topology_selection_h

#include "core/selection_problem.h"
#include "vtkTopoReconLogicModule.h"

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace tcr
{

enum class SelectionMode
{
  ExactGenus,  // one component of genus `genus` (the paper's target)
  AllGenusUpTo // the best one-component selection of each genus 0..`genus`
};

enum class SelectionStatus
{
  Success,
  Unreachable,          // no selection gives the target; the report lists reachable genera
  InvalidInput,         // the problem breaks the contract of selection_problem.h
  MemoryBudgetExceeded, // the states would not fit in SelectionOptions::memoryBudgetBytes
  TooLarge,             // more than 255 loops on a known volume's boundary
  Cancelled             // the progress callback returned false
};

struct SelectionOptions
{
  SelectionMode mode = SelectionMode::ExactGenus;
  int genus = 0;     // the target (ExactGenus) or the largest genus reported (AllGenusUpTo)
  int beamWidth = 0; // 0: exact search; k > 0: keep the k best states after each step
  // Bound on the memory of the search (states of the two live steps + all back-pointers).
  std::size_t memoryBudgetBytes = std::size_t(1) << 30;
  // On failure, search again up to a few genera above the target to name the reachable ones.
  bool listReachableGenera = true;
  // Keep the genus of every component in the state, as the paper does, instead of the total
  // genus alone. Same optimum (see topology_selection.cxx), more states; for tests.
  bool perComponentGenus = false;
  // Called from the calling thread after each step with the fraction done; return false to
  // cancel.
  std::function<bool(double)> progress;
};

struct GenusOutcome
{
  int genus = 0;
  bool reachable = false;
  double score = -std::numeric_limits<double>::infinity();
  std::vector<int> chosen; // #cells, as SelectionResult::chosen
};

struct SelectionReport
{
  std::vector<int> cellOrder;       // cells in the order they joined the known volume
  std::vector<int> boundaryLoops;   // per step: loops on the known volume's boundary after it
  std::vector<std::size_t> states;  // per step: states kept
  std::vector<std::size_t> statesBeforeBeam; // per step: states before the beam cut
  std::size_t unions = 0;           // (state, candidate) pairs evaluated
  std::size_t structuralUnions = 0; // unions computed (once per partition and candidate)
  std::size_t prunedClosed = 0;     // unions dropped for a premature closed component
  std::size_t prunedGenus = 0;      // unions dropped for genus above the bound
  std::size_t peakStates = 0;
  std::size_t estimatedBytes = 0;   // peak memory estimate of the search
  bool beamUsed = false;
  bool beamCut = false; // the beam dropped states: the result may not be optimal
  int searchedGenus = 0; // genus bound of the main search
  int genusUpperBound = 0; // from selection_genus_upper_bound
  double orderSeconds = 0.0;  // greedy order and per-step compilation
  double searchSeconds = 0.0; // the dynamic programme (main search)
  // Genera with a one-component selection among 0..reachableSearchedUpTo (filled when the
  // target is unreachable, and in AllGenusUpTo mode).
  std::vector<int> reachableGenera;
  int reachableSearchedUpTo = -1;
};

struct SelectionResult
{
  SelectionStatus status = SelectionStatus::InvalidInput;
  std::string message;
  double score = -std::numeric_limits<double>::infinity();
  int genus = -1;
  // #cells: the chosen candidate of each cell; -1 for a loop-less cell's implicit empty tile.
  // In AllGenusUpTo mode, the selection of the best-scoring genus.
  std::vector<int> chosen;
  // Genus 0..searched bound, best of each: the main search's (up to the target), or, when the
  // target is unreachable, the wider search's that named the reachable genera.
  std::vector<GenusOutcome> perGenus;
  SelectionReport report;
};

/// Runs the topology selection.
/// @param[in] problem  cells, arcs, loops and scored candidates (selection_problem.h)
/// @param[in] options  target, beam, memory budget, progress/cancel callback
/// @param[out] result  status and message, optimal score and tiles, per-genus bests, report
VTKTOPORECONLOGIC_EXPORT void select_topology(const SelectionProblem& problem,
  const SelectionOptions& options, SelectionResult& result);

/// The greedy order alone: first the cell with the fewest loops, then repeatedly the neighbour
/// of the known volume whose addition leaves the fewest loops on its boundary (ties: fewer
/// boundary arcs, then the lower index). Cells not adjacent to the volume are taken only when
/// no neighbour remains.
/// @param[out] order  #cells
/// @param[out] boundaryLoops  #cells: loops on the boundary after each step
/// @return false (with message) for an invalid problem
VTKTOPORECONLOGIC_EXPORT bool greedy_cell_order(const SelectionProblem& problem,
  std::vector<int>& order, std::vector<int>& boundaryLoops, std::string& message);

/// A readable multi-line report: status, score, order, states per step, timings, genera.
VTKTOPORECONLOGIC_EXPORT std::string format_selection_report(const SelectionResult& result);

/// "Success", "Unreachable", ...
VTKTOPORECONLOGIC_EXPORT const char* to_string(SelectionStatus status);

} // namespace tcr

#endif
