// The crossing-line pass of validation (validate_cross_sections.h): where two planes cross,
// their curves must cut the same inside intervals out of the common line. Matching crossings
// are snapped into both curves as one point; pokes across the line, slivers and vertices
// touching it are repaired first. Internal to validation/.
#ifndef tcr_crossing_check_h
#define tcr_crossing_check_h

#include "core/cross_section_set.h"
#include "validation/finding_reporter.h"
#include "validation/validate_cross_sections.h"

#include <vector>

namespace tcr
{
namespace validation
{

/// How far from the other plane a poke's vertices (and those a reroute removes) may be: the
/// sliver tolerance, at least the plane tolerance.
double sliver_depth(const ValidationOptions& opt, double diag);

/// Checks (and with opt.repair, repairs) every crossing line of `set`, whose curves are simple,
/// nested and oriented; `byPlane` lists each plane's curves, `diag` is the set's diagonal.
/// False when a line's curves disagree (reported as errors).
bool check_crossings(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  const ValidationOptions& opt, double diag, Reporter& r);

} // namespace validation
} // namespace tcr

#endif
