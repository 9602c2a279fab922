// Validation and repair of a cross-section set, before anything is built on it.
//
// What it checks, in this order (a later check runs only on what passed the earlier ones):
//  1. numbers: NaN/inf coordinates or normals, zero normals, plane and label indices in range;
//  2. curves: fewer than 3 distinct points; duplicate consecutive points (repaired, warning);
//  3. planarity: every point within `planeTolerance` of its plane (projected onto it, so that
//     every face built later is exactly planar); beyond it an error naming the vertex;
//  4. planes: coincident planes (same plane within tolerance) holding curves is an error;
//  5. simplicity: a curve crossing itself in a small loop (at most smallLoopFraction of its
//     length) has the loop cut off at the crossing, and two curves that touch (a shared vertex,
//     a vertex on the other's segment) are moved apart by touchSeparation of the local edge
//     length (both repairs, warnings with the position); other self-intersections and curves
//     crossing or touching each other on a plane are errors;
//  6. orientation: nesting depth on each plane, among the curves of one label, decides which
//     side is inside. Where the source
//     stated labels, a curve whose stated inside disagrees with its nesting is an inconsistent
//     label (error); where it did not, a reversed curve is turned around (warning);
//  6b. smoothing (opt-in, curveSmoothing > 0): each curve smoothed in its plane where that
//     keeps the plane's curves simple and apart (curve_smoothing.h; a warning with the moves);
//     without it, curves that zigzag (curve_roughness.h) get a warning suggesting a width;
//  7. crossings: for every pair of non-parallel planes and every label, the inside intervals of
//     both planes' curves on their common line must agree within `crossingTolerance`. Matching crossing
//     points are snapped to their midpoint on the line and inserted into both curves, so that
//     later stages find them as exact shared vertices; a disagreement is an error naming both
//     planes and the distance.
// Tolerances are relative to the diagonal of the curves' bounding box, so that millimetre
// scans and unit-cube examples behave alike.
#ifndef tcr_validate_cross_sections_h
#define tcr_validate_cross_sections_h

#include "core/cross_section_set.h"

#include <string>
#include <vector>

namespace tcr
{

enum class Severity
{
  Warning,
  Error
};

struct VTKTOPORECONLOGIC_EXPORT Finding
{
  Severity severity = Severity::Error;
  std::string code;    // stable machine-readable key, e.g. "off-plane", "crossing-mismatch"
  std::string message; // one sentence a user can act on, with the numbers
  int plane = -1;      // -1 where it does not apply
  int curve = -1;
  int vertex = -1;
  int otherPlane = -1; // the second plane of a crossing or coincidence finding
  int otherCurve = -1;
};

struct ValidationOptions
{
  double planeTolerance = 1e-3;    // max distance of a point from its plane
  double crossingTolerance = 2e-2; // max disagreement of two planes' curves on their line
  // A curve's poke across the line where its plane meets another (its vertices no farther
  // than this from the other plane, its two crossings at most 5 times this apart along the
  // line) is noise when moving it back makes the two planes' curves agree: drawn or segmented
  // curves wiggle across a line they nearly touch, or graze it at a small angle.
  double sliverTolerance = 1e-2;
  double duplicateTolerance = 1e-9; // consecutive points closer than this are one point
  double parallelTolerance = 1e-9; // |n1 x n2| below this: the planes are parallel
  double smallLoopFraction = 0.05; // a self-crossing loop this short (of the curve) is cut off
  double touchSeparation = 0.1;    // touching vertices move this fraction of the local edge
  // Opt-in: the Gaussian width (sigma, in the curves' own units, e.g. mm; not relative) by
  // which each curve is smoothed in its plane before the crossing lines are checked
  // (curve_smoothing.h); 0 keeps the curves as given.
  double curveSmoothing = 0.0;
  // Without curveSmoothing: curves that zigzag about their smooth course by more than this
  // (median over the set, of their vertex spacing; curve_roughness.h) get a warning that says
  // by how much to smooth them. 0: never.
  double roughCurvesRatio = 0.2;
  bool repair = true;              // apply the safe repairs (warnings) to the set
};

struct VTKTOPORECONLOGIC_EXPORT ValidationReport
{
  std::vector<Finding> findings;
  double diagonal = 0.0;       // bounding-box diagonal the tolerances were scaled by
  int crossingPointsInserted = 0;
  int verticesMoved = 0;    // curve vertices snapped onto a crossing line by the repair
  double largestMove = 0.0; // the longest of those moves (absolute)
  int verticesRemoved = 0;  // curve vertices next to a crossing line removed by the repair
  int curvesSmoothed = 0;   // curves smoothed by options.curveSmoothing
  double largestSmoothingMove = 0.0; // the longest vertex move of that smoothing (absolute; with
                                     // the shifts along crossing lines added: a bound)
  double curveRoughness = 0.0;       // median zigzag over vertex spacing (curve_roughness.h)
  double suggestedSmoothing = 0.0;   // the width the rough-curves warning suggests; 0: none

  bool ok() const { return errors() == 0; }
  int errors() const;
  int warnings() const;
  /// The first error's message, or "" when there is none.
  std::string first_error() const;
};

/// Checks `set` and, when options.repair is set, applies the safe repairs in place (projection
/// onto planes, removal of duplicate points, orientation from nesting, crossing points inserted
/// into both curves). The set is usable downstream only when the report is ok().
VTKTOPORECONLOGIC_EXPORT ValidationReport validate_cross_sections(
  CrossSectionSet& set, const ValidationOptions& options = ValidationOptions());

} // namespace tcr

#endif
