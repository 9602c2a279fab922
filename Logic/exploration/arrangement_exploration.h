// Topology exploration of a whole arrangement (paper Sec. 4): shared face triangulations, the
// closed boundary of every cell, and per cell (in parallel) its TetGen mesh, random-walk
// indicator, contour tree and scored candidate tiles, gathered into the selection's input.
//
// The stage joins three kernels that are tested alone (face_triangulation, cell_boundary,
// tile_candidates) and adds nothing but bookkeeping: loop ids of a cell boundary are indices
// into CurveArrangement::cells[c].loops, which is also the loop order of to_selection_problem,
// so a candidate's groups carry over unchanged.
#ifndef tcr_arrangement_exploration_h
#define tcr_arrangement_exploration_h

#include "arrangement/cross_section_arrangement.h"
#include "exploration/face_triangulation.h"
#include "core/selection_problem.h"
#include "exploration/tile_candidates.h"
#include "vtkTopoReconLogicModule.h"

#include <functional>
#include <string>
#include <vector>

namespace tcr
{

struct ArrangementExplorationOptions
{
  TriangulationOptions triangulation;
  ExplorationOptions exploration;
  // Polled by the worker threads before each cell, so that a cancel does not wait for a batch
  // of cells to end: must be thread safe (read an atomic flag). Empty: only `progress` cancels.
  std::function<bool()> cancelRequested;
};

struct ArrangementExploration
{
  ArrangementTriangulation triangulation;
  std::vector<CellBoundary> boundaries;         // #cells
  std::vector<std::vector<int>> boundaryPoints; // #cells: global point id of each boundary point
  std::vector<CellExploration> cells;           // #cells
  SelectionProblem problem;                     // loops and candidates of every cell
  std::vector<std::string> warnings;            // per-cell warnings, prefixed with the cell
  double triangulationSeconds = 0.0;
  double boundarySeconds = 0.0;
  double explorationSeconds = 0.0;
};

/// Explores every cell of `arrangement`.
/// @param[in] intensity  normalised intensity sampler (image_sampling.h), or empty for uniform
///   random-walk weights
/// @param[in] progress  called with the fraction done from the calling thread between batches
///   of cells; returning false cancels (the result is then incomplete and false is returned
///   with error "cancelled")
/// @param[out] error  the first failing cell and why
VTKTOPORECONLOGIC_EXPORT bool explore_arrangement(const Arrangement& arrangement,
  const ArrangementExplorationOptions& options, const IntensitySampler& intensity,
  ArrangementExploration& result, std::string& error,
  const std::function<bool(double)>& progress = std::function<bool(double)>());

/// {"cells": [{"id", "loops", "tets", "candidates": [{"groups": [[..]], "genus": [..],
///  "score"}], "capped"}], "seconds": {...}} for `toporecon inspect --cells`.
VTKTOPORECONLOGIC_EXPORT std::string exploration_summary_json(const ArrangementExploration& e);

} // namespace tcr

#endif
