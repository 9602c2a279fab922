// A shape prior for the random walk when no scan is given: one smooth implicit function
// interpolating all the curves at once (a variational implicit surface, Turk and O'Brien 2002:
// the triharmonic radial basis function r^3 with a linear polynomial), turned into a soft
// inside/outside "intensity" for Eq. 2.
//
// Why: the random walk of one cell sees only that cell's faces, so a tube that crosses a large
// cell obliquely (its loops on the two faces far apart sideways) gets a field far below 0.5 and
// is cut pinched. The implicit sees every plane's curves, so its zero set follows the tube
// through the cell, and the walk's weights, falling across it, keep the field high inside. It
// only weights the walk: the cells' boundary data (the curves) still decide every seed, and the
// exploration still enumerates the topologies; a wrong prior costs accuracy, not correctness.
//
// Constraints per curve sample p with in-plane outward normal n (the curves' orientation):
// F(p) = 0, F(p + d n) = d, F(p - d n) = -d, with d at most 0.4 of the distance to the nearest
// other part of a curve on that plane (thin walls keep their two sides apart) and of the
// curve's mean width (small islands keep their inside). Refits then scale the offset values by
// cos of the angle at which the previous fit crosses the plane (the slope along n of a surface
// that leaves an oblique plane at an angle its curve cannot show). Samples are spaced evenly by arc
// length, at least a few per curve; a sample closer than a fraction of the spacing to a kept
// one of a crossing plane (their curves meet on the common line) is dropped.
#ifndef tcr_curve_implicit_h
#define tcr_curve_implicit_h

#include "core/cross_section_set.h"
#include "core/image_sampling.h"
#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace tcr
{

struct CurveImplicitOptions
{
  int maximumSamples = 300;      // curve samples in all (each gives three constraints)
  int minimumSamplesPerCurve = 6;
  double offset = 0.01;          // d, relative to the curves' bounding-box diagonal
  int gridCells = 48;            // along the longest side of the sampled box
  double margin = 0.1;           // the box: the curves' bounds grown by this fraction of the diagonal
  double edgeWidth = 0.01;       // the intensity's logistic width, relative to the diagonal
  // Refits asking each sample's offset points for the slope along its in-plane normal that
  // the previous fit's crossing angle gives (0: a slope of 1, the in-plane reading), up to
  // maximumTilt degrees off the plane.
  int tiltPasses = 2;
  double maximumTilt = 60.0;
};

/// F as centres, weights and the linear part, in coordinates scaled to the unit diagonal.
struct VTKTOPORECONLOGIC_EXPORT CurveImplicit
{
  std::vector<Eigen::Vector3d> centres; // scaled
  std::vector<double> weights;
  Eigen::Vector4d linear = Eigen::Vector4d::Zero(); // c0 + c . x
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // scaled = (world - shift) / scale
  double scale = 1.0;
  int curveSamples = 0;

  /// F at a world point, in world units (about a signed distance near the curves, negative
  /// inside).
  double value(const Eigen::Vector3d& world) const;
};

/// Fits F to the curves of `set` (one material). Fails with a message when the set has no
/// curve or the system is singular.
VTKTOPORECONLOGIC_EXPORT bool fit_curve_implicit(const CrossSectionSet& set,
  const CurveImplicitOptions& options, CurveImplicit& implicit, std::string* error = nullptr);

/// F on a regular grid over the curves' box (in parallel), as a volume whose values are F in
/// world units (not normalised).
VTKTOPORECONLOGIC_EXPORT NormalisedVolume sample_curve_implicit(const CurveImplicit& implicit,
  const Bounds& bounds, const CurveImplicitOptions& options);

/// The prior as an intensity sampler: 1 / (1 + exp(F / w)) with F interpolated from the grid
/// (1 deep inside, 0 outside, 0.5 on F = 0), w = options.edgeWidth of the diagonal. Empty when the fit fails (error says why). `curveSamples`, if given, gets the samples used.
VTKTOPORECONLOGIC_EXPORT std::function<double(const std::array<double, 3>&)> curve_shape_prior(
  const CrossSectionSet& set, const CurveImplicitOptions& options, std::string* error = nullptr,
  int* curveSamples = nullptr);

} // namespace tcr

#endif
