// Local repair of a fairing step (paper Sec. 6 requires that fairing never makes the surface
// intersect itself). A step moves the vertices from `before` to `after`; where the moved surface
// has a defect the step did not find there (a pair of intersecting triangles, or a triangle
// squashed to nothing), only the vertices near it go back: first part of the way (the
// move is halved, then halved again), then all the way to `before`, and the neighbourhood grows
// by a ring whenever the defect is still there. The rest of the surface keeps its step.
//
// It always ends: once every vertex of a defect's triangles has gone back, those triangles are
// as they were before the step, and so was the defect; each round either removes the defects or
// sends back at least one more vertex.
// Kernel header: no VTK, no CGAL (the exact intersection test is surface_checks' CGAL one).
#ifndef tcr_intersection_repair_h
#define tcr_intersection_repair_h

#include "surfacing/surface_checks.h"
#include "vtkTopoReconLogicModule.h"

#include <vector>

namespace tcr
{

struct IntersectionRepairOptions
{
  int dampingRounds = 2; // rounds that halve the move before a neighbourhood goes back fully
  int ring = 1;          // rings of neighbours added around a defect's vertices
  // A triangle whose area falls below this fraction of its area before the step (and below
  // the mean area times the same fraction) counts as squashed.
  double minAreaFraction = 1e-6;
};

struct IntersectionRepairReport
{
  int defects = 0;          // defects the step made (pairs and squashed triangles)
  int rounds = 0;           // check rounds after the first
  int verticesDamped = 0;   // vertices whose move was shortened or undone
  int verticesReverted = 0; // of those, the ones sent all the way back
  bool checked = true;      // false when the intersection test could not run
  int pairsAfter = 0;       // intersecting pairs of the repaired `after` (those before had)
  std::vector<std::pair<int, int>> pairs; // and the pairs themselves (smaller, larger), sorted
};

/// Repairs the defects that moving `triangles` from `before` to `after` made, changing only
/// `after` near them.
/// @param[in] triangles  the surface's triangles (the same for both positions)
/// @param[in] before  #V positions before the step; their defects are allowed to stay
/// @param[in,out] after  #V positions after the step, repaired
/// @param[in] options  damping rounds, ring size, thresholds
/// @param[out] report  what was found and how many vertices were sent back
/// @param[in] beforePairs  the intersecting pairs of `before` (sorted), when the caller knows
///   them: a step that moved few vertices is then tested where it moved only (the unfolding's
///   local rounds), not over the whole surface. The result is the same.
VTKTOPORECONLOGIC_EXPORT void repair_step_defects(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<Eigen::Vector3d>& before,
  std::vector<Eigen::Vector3d>& after,
  const IntersectionRepairOptions& options,
  IntersectionRepairReport& report,
  const std::vector<std::pair<int, int>>* beforePairs = nullptr);

} // namespace tcr

#endif
