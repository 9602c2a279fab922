// The whole arrangement of a cross-section set: the box with a margin, its cells cut by the
// planes (plane_arrangement.h) and the curves' arcs, face regions and loops
// (curve_arrangement.h); with the conversion to the topology selection's input and a JSON
// summary for `toporecon inspect --arrangement`.
#ifndef tcr_cross_section_arrangement_h
#define tcr_cross_section_arrangement_h

#include "arrangement/curve_arrangement.h"
#include "arrangement/plane_arrangement.h"
#include "core/selection_problem.h"

#include <string>

namespace tcr
{

struct ArrangementOptions
{
  double margin = 0.05;     // box margin on every side, relative to the curves' diagonal
  double tolerance = 1e-9;  // ON tolerance, relative to the box diagonal
};

struct Arrangement
{
  PlaneArrangement cells;
  CurveArrangement curves;
};

/// Builds the arrangement of a validated set (validate_cross_sections with repair, ok()).
/// @param[out] error  the first problem, empty on success
/// @return true on success
VTKTOPORECONLOGIC_EXPORT bool build_arrangement(const CrossSectionSet& set,
  const ArrangementOptions& options, Arrangement& arrangement, std::string& error);

/// The combinatorial part as the selection's input: vertices, arcs, per cell its loops (with
/// orientation) and neighbours; candidates are left empty for the exploration to fill.
VTKTOPORECONLOGIC_EXPORT void to_selection_problem(
  const Arrangement& arrangement, SelectionProblem& problem);

/// Consistency of the loops: every loop closed, every arc in exactly two loops of the two cells
/// of its face with opposite orientations, every curve's arcs covering it once.
/// @return "" when consistent, else the first fault
VTKTOPORECONLOGIC_EXPORT std::string check_arrangement(
  const CrossSectionSet& set, const Arrangement& arrangement);

/// {"cells": N, "faces": F, "arcs": A, "vertices": V, "boxVolume": x,
///  "cell": [{"id", "volume", "faces", "loops", "arcsPerLoop": [..]}, ...]}
VTKTOPORECONLOGIC_EXPORT std::string arrangement_summary_json(const Arrangement& arrangement);

} // namespace tcr

#endif
