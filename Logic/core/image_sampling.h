// Intensity volumes for the random walk (paper Eq. 2): a vtkImageData in world coordinates,
// copied once into a normalised float grid so that sampling is plain arithmetic, thread-safe
// and free of VTK calls inside the parallel per-cell loops.
//
// Normalisation: intensities are mapped linearly from the image's scalar range [min, max] to
// [0, 1], so one beta means the same for every cell and every scan of the same kind. Sampling
// is trilinear in the image's index space (origin, spacing and direction matrix honoured);
// points outside the image take the value of the nearest voxel (clamped), which keeps the
// weights defined on the margin of the arrangement's bounding box.
#ifndef tcr_image_sampling_h
#define tcr_image_sampling_h

#include "vtkTopoReconLogicModule.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkImageData;

namespace tcr
{

/// A scalar volume in world coordinates with values normalised to [0, 1].
struct VTKTOPORECONLOGIC_EXPORT NormalisedVolume
{
  std::array<int, 3> dimensions{ 0, 0, 0 };
  std::array<double, 3> origin{ 0, 0, 0 };
  std::array<double, 3> spacing{ 1, 1, 1 };
  std::array<double, 9> direction{ 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // row-major, index -> world
  std::array<double, 2> range{ 0, 0 }; // the original scalar range
  std::vector<float> values;           // x fastest

  /// Trilinear sample at a world point, clamped to the volume.
  double sample(const std::array<double, 3>& world) const;
};

/// Copies component 0 of the image's active point scalars. Fails (with a message) when the
/// image has no scalars, a zero extent, non-finite values or a non-orthonormal direction.
VTKTOPORECONLOGIC_EXPORT bool normalised_volume(
  vtkImageData* image, NormalisedVolume& volume, std::string* error = nullptr);

/// A sampler sharing ownership of the volume, for the exploration's IntensitySampler.
VTKTOPORECONLOGIC_EXPORT std::function<double(const std::array<double, 3>&)> volume_sampler(
  std::shared_ptr<const NormalisedVolume> volume);

} // namespace tcr

#endif
