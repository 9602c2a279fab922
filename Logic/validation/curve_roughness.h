// How much a set's curves zigzag about their own smooth course, so that validation can say when
// the opt-in curve smoothing (curve_smoothing.h) would help, and by how much to smooth.
//
// Why: the surface interpolates every curve vertex, so hand jitter or a segmentation's
// staircase is a zigzag the surface must follow; the fairing cannot take it out, and the
// surface creases along every curve (a torus on 8 oblique planes with 0.2-0.6 mm of jitter:
// across curve edges 37-60 degrees against 2 on clean curves, hundreds of folds). Users who do
// not know that see a crumpled surface and no reason.
//
// The measure: each curve against itself smoothed by the compensated Gaussian of width twice
// its mean edge length (smooth_closed_curve), as the root mean square of the vertex moves over
// the mean edge length. A smooth curve's sampling error is far below its spacing (0.002-0.02
// on the generator's curves, 0.04 on the paper's chicks); jitter of a fifth of the spacing or
// more reads 0.3 and above. Only curves of at least `minimumVertices` count: shorter ones are
// sketches whose corners are their shape. (The Gaussian is cut to a twentieth of a curve's
// length, so curves of fewer than 40 vertices are measured with a narrower window and read
// somewhat smoother than they are.) With smoothing asked for, validation measures the curves
// after it.
// Kernel header: no VTK.
#ifndef tcr_curve_roughness_h
#define tcr_curve_roughness_h

#include "core/cross_section_set.h"
#include "vtkTopoReconLogicModule.h"

namespace tcr
{

struct CurveRoughness
{
  int curvesMeasured = 0;   // curves with at least minimumVertices
  double medianRatio = 0.0; // median over them of rms move / mean edge length
  double largestRatio = 0.0;
  int roughestCurve = -1;   // index in the set
  double medianSpacing = 0.0; // median mean edge length of the measured curves (world units)
};

/// The zigzag of the curves of `set` about their smooth course (see above).
VTKTOPORECONLOGIC_EXPORT CurveRoughness measure_curve_roughness(
  const CrossSectionSet& set, int minimumVertices = 16);

} // namespace tcr

#endif
