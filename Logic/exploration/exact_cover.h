// Exact cover by Knuth's Algorithm X with dancing links (Knuth 2000, "Dancing links").
//
// Generic: items are 0..primaryCount-1 (must each be covered exactly once) followed by
// primaryCount..primaryCount+secondaryCount-1 (covered at most once); each row (option) is a set
// of items. Used by the topology exploration (paper Sec. 4.2) to enumerate tiling sets: items are
// the cell's loops, rows are contour topologies.
#ifndef tcr_exact_cover_h
#define tcr_exact_cover_h

#include "vtkTopoReconLogicModule.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace tcr
{

struct ExactCoverOptions
{
  int secondaryCount = 0;              // items primaryCount.. covered at most once
  std::size_t maxSolutions = 100000;   // stop after this many solutions (0: no cap)
};

struct ExactCoverReport
{
  std::size_t solutions = 0;  // solutions delivered
  bool capped = false;        // the cap stopped the search: more solutions may exist
  bool cancelled = false;     // the callback returned false
  std::size_t updates = 0;    // link updates (Knuth's measure of work)
  std::string message;        // empty, or why the input was refused
};

/// Enumerates all exact covers. Deterministic: at each level the primary item with fewest
/// remaining rows is chosen (ties: lowest index) and its rows are tried in increasing row index.
/// Empty rows cover nothing and are never chosen. Each solution is given as increasing row
/// indices.
/// @param[in] primaryCount  number of primary items (>= 0); primaryCount == 0 gives one empty
///   solution
/// @param[in] rows  #rows lists of item indices in [0, primaryCount + secondaryCount), no repeats
/// @param[in] options  secondary items and the cap
/// @param[in] onSolution  called per solution; return false to stop
/// @param[out] report  counts, the cap flag, and a message if the input was refused
/// @return false when the input was refused (item out of range or repeated in a row)
VTKTOPORECONLOGIC_EXPORT bool exact_cover(int primaryCount,
  const std::vector<std::vector<int>>& rows, const ExactCoverOptions& options,
  const std::function<bool(const std::vector<int>&)>& onSolution, ExactCoverReport& report);

/// \overload collecting the solutions
VTKTOPORECONLOGIC_EXPORT bool exact_cover(int primaryCount,
  const std::vector<std::vector<int>>& rows, const ExactCoverOptions& options,
  std::vector<std::vector<int>>& solutions, ExactCoverReport& report);

} // namespace tcr

#endif
