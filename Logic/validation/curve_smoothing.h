// Opt-in smoothing of drawn or segmented curves in their planes, before the crossing lines are
// checked (validate_cross_sections.h, pass 6b).
//
// Why: the surface interpolates every curve vertex, so a curve that zigzags (hand jitter, the
// staircase of a segmentation) is a zigzag the surface must pass through; the fairing cannot
// smooth across it, and the surface creases and bulges along every curve. Smoothing the curve
// itself, by a width the user chooses, is the one way to a smooth surface from noisy curves; the
// surface still interpolates the smoothed curves exactly.
//
// The smoothing is a Gaussian along the arc length, compensated for shrinkage: q = 2 G(p) -
// G(G(p)), which leaves a circle of radius R within (sigma / R)^4 / 4 of its size where G alone
// shrinks it by sigma^2 / (2 R^2). Each vertex stays a vertex (an affine combination of its
// curve's points, so on its plane). A curve whose smoothed form would cross itself or another
// curve of its plane, change which curves it lies in or holds, or turn over, is smoothed by G
// alone, and if that fails too, kept as it was.
#ifndef tcr_curve_smoothing_h
#define tcr_curve_smoothing_h

#include "core/cross_section_set.h"
#include "validation/finding_reporter.h"
#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>

#include <vector>

namespace tcr
{

/// The closed curve through `points` smoothed along its arc length by a Gaussian of width
/// `sigma` (cut to a twentieth of the curve's length), compensated for shrinkage unless
/// `compensated` is false. The same number of points, in the same order; `points` as they are
/// when sigma <= 0.
VTKTOPORECONLOGIC_EXPORT std::vector<Eigen::Vector3d> smooth_closed_curve(
  const std::vector<Eigen::Vector3d>& points, double sigma, bool compensated = true);

namespace validation
{

/// Smooths every curve of `set` by `sigma` (world units) where that keeps the plane's curves
/// simple, apart (eps) and their orientation; reports the curves smoothed, those kept, and how
/// far the vertices moved (ValidationReport::curvesSmoothed, largestSmoothingMove).
void smooth_curves(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  double sigma, double eps, Reporter& r);

} // namespace validation
} // namespace tcr

#endif
