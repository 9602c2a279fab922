/*
 * shape_volume: a CT-like scan of a synthetic shape (see synthetic_volume.h, Docs/Volumes.md).
 *
 * The edge profile 1 / (1 + exp(f / w)) is a logistic step: 1/2 exactly on the surface (so the
 * normalised volume's 0.5 level, which the random walk's tiles aim for, is the true surface),
 * within 1% of the plateaus once |f| > 4.6 w, and smooth, so trilinear sampling sees no
 * staircase. w = spacing mimics a scanner whose blur is about one voxel.
 *
 * Noise. std::normal_distribution's algorithm is unspecified, so its numbers differ between
 * libstdc++, libc++ and MSVC; std::mt19937_64's output sequence is fixed by the standard. We map
 * its 64-bit outputs ourselves: the top 53 bits to a double in [0, 1) (exact), and 12 of those
 * summed minus 6 to g (Irwin-Hall, mean 0, variance 1, |g| <= 6). Sums of doubles in a fixed
 * order are exact IEEE operations, so g is the same on every platform. The tails are lighter
 * than a Gaussian's, which suits a test fixture: no rare voxel 8 sigma off.
 */
#include "synthetic_volume.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cmath>
#include <random>

namespace tcr
{

namespace
{

constexpr long long kMaxVoxels = 1LL << 27; // 512 MB of floats: beyond any test's need

bool fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

// Uniform in [0, 1) from the top 53 bits: every value a multiple of 2^-53, exactly.
double unit_uniform(std::mt19937_64& engine)
{
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

// Approximately standard normal (Irwin-Hall with 12 terms).
double approximate_normal(std::mt19937_64& engine)
{
  double sum = 0.0;
  for (int i = 0; i < 12; ++i)
  {
    sum += unit_uniform(engine);
  }
  return sum - 6.0;
}

} // namespace

vtkSmartPointer<vtkImageData> shape_volume(const ImplicitShape& shape, double spacing,
  double noise, unsigned seed, std::string* error)
{
  if (!shape.f || !shape.bounds.valid)
  {
    fail(error, "shape '" + shape.name + "' has no implicit function or no bounds");
    return nullptr;
  }
  if (!(spacing > 0) || !std::isfinite(spacing))
  {
    fail(error, "the volume spacing must be a positive number of millimetres");
    return nullptr;
  }
  if (!(noise >= 0) || !std::isfinite(noise))
  {
    fail(error, "the noise amplitude must be zero or positive");
    return nullptr;
  }
  int dims[3];
  long long count = 1;
  for (int a = 0; a < 3; ++a)
  {
    const double extent = shape.bounds.max[a] - shape.bounds.min[a];
    const double n = std::floor(extent / spacing) + 1;
    if (!(extent >= 0) || n > static_cast<double>(kMaxVoxels))
    {
      fail(error, "a spacing of " + std::to_string(spacing) + " mm gives too many voxels");
      return nullptr;
    }
    dims[a] = static_cast<int>(n);
    count *= dims[a];
  }
  if (count > kMaxVoxels)
  {
    fail(error, "a spacing of " + std::to_string(spacing) + " mm over the bounds of '" +
        shape.name + "' gives " + std::to_string(count) + " voxels; the limit is " +
        std::to_string(kMaxVoxels));
    return nullptr;
  }

  vtkNew<vtkFloatArray> density;
  density->SetName("Density");
  density->SetNumberOfValues(static_cast<vtkIdType>(count));
  float* out = density->GetPointer(0);
  std::mt19937_64 engine(seed);
  const double width = spacing;
  const double contrast = kShapeVolumeInside - kShapeVolumeOutside;
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const Eigen::Vector3d p = shape.bounds.min + spacing * Eigen::Vector3d(i, j, k);
        const double f = shape.f(p);
        // exp overflows to inf far outside, which gives exactly the outside value: intended.
        double v = kShapeVolumeOutside + contrast / (1.0 + std::exp(f / width));
        if (noise > 0)
        {
          v += contrast * noise * approximate_normal(engine);
        }
        out[id] = static_cast<float>(v);
      }
    }
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(shape.bounds.min.data());
  image->GetPointData()->SetScalars(density);
  return image;
}

} // namespace tcr
