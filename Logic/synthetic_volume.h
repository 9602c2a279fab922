// A CT-like intensity volume of a synthetic shape (synthetic_shapes.h): the test fixture for the
// image-guided random walk (paper Eq. 2), whose answer is known because the shape is.
//
// Density at a voxel centre p (formula and reasons in Docs/Volumes.md):
//   v(p) = 1000 / (1 + exp(f(p) / w)) + 1000 * noise * g
// with f the shape's function (negative inside, ~ signed distance in mm), w = spacing the width
// of the edge (a scanner's blur is about a voxel), and g a deterministic, approximately standard
// normal number per voxel (Irwin-Hall: sum of 12 uniforms minus 6) from std::mt19937_64 seeded
// with `seed`, drawn in voxel order (x fastest). The mapping from the generator's bits to g is
// our own integer and double arithmetic, so a seed gives the same noise with every standard
// library (std::normal_distribution does not).
#ifndef tcr_synthetic_volume_h
#define tcr_synthetic_volume_h

#include "synthetic_shapes.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace tcr
{

/// The density of a voxel deep inside the shape, and far outside it, before noise.
constexpr double kShapeVolumeInside = 1000.0;
constexpr double kShapeVolumeOutside = 0.0;

/// Samples the density above on a grid of `spacing` mm over shape.bounds: origin at
/// bounds.min, identity direction (RAS world), floor(extent / spacing) + 1 voxels per axis,
/// float point scalars named "Density". `noise` is the standard deviation relative to the
/// inside-outside contrast (0.1: sigma = 100). Returns nullptr with a message in `error` for a
/// shape without function or bounds, a spacing that is not positive, a negative or non-finite
/// noise, or a grid of more than 2^27 voxels.
VTKTOPORECONLOGIC_EXPORT vtkSmartPointer<vtkImageData> shape_volume(const ImplicitShape& shape,
  double spacing, double noise, unsigned seed, std::string* error = nullptr);

} // namespace tcr

#endif
