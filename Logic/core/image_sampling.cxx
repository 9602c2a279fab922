#include "core/image_sampling.h"

#include <vtkArrayDispatch.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>

namespace tcr
{

namespace
{
// Copies component 0 of any scalar type into floats, keeping the range (vtkArrayDispatch: the
// scan's type varies, unsigned char to double).
struct CopyScalars
{
  template <typename ArrayT>
  void operator()(ArrayT* array, std::vector<float>& out, double range[2], bool& finite) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    out.resize(static_cast<std::size_t>(tuples.size()));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    finite = true;
    std::size_t i = 0;
    for (const auto tuple : tuples)
    {
      const double v = static_cast<double>(tuple[0]);
      finite = finite && std::isfinite(v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      out[i++] = static_cast<float>(v);
    }
    range[0] = lo;
    range[1] = hi;
  }
};
}

double NormalisedVolume::sample(const std::array<double, 3>& world) const
{
  // Continuous index: D^T (p - origin) / spacing (D orthonormal).
  double c[3];
  const double d[3] = { world[0] - origin[0], world[1] - origin[1], world[2] - origin[2] };
  for (int k = 0; k < 3; ++k)
  {
    const double along = direction[k] * d[0] + direction[3 + k] * d[1] + direction[6 + k] * d[2];
    c[k] = std::clamp(along / spacing[k], 0.0, static_cast<double>(dimensions[k] - 1));
  }
  int i0[3];
  double t[3];
  for (int k = 0; k < 3; ++k)
  {
    i0[k] = std::min(static_cast<int>(std::floor(c[k])), std::max(dimensions[k] - 2, 0));
    t[k] = dimensions[k] > 1 ? c[k] - i0[k] : 0.0;
  }
  const std::size_t nx = dimensions[0], nxy = nx * dimensions[1];
  auto at = [&](int dx, int dy, int dz) {
    const int x = std::min(i0[0] + dx, dimensions[0] - 1);
    const int y = std::min(i0[1] + dy, dimensions[1] - 1);
    const int z = std::min(i0[2] + dz, dimensions[2] - 1);
    return static_cast<double>(values[x + y * nx + z * nxy]);
  };
  double v = 0.0;
  for (int dz = 0; dz < 2; ++dz)
  {
    for (int dy = 0; dy < 2; ++dy)
    {
      for (int dx = 0; dx < 2; ++dx)
      {
        const double w = (dx ? t[0] : 1 - t[0]) * (dy ? t[1] : 1 - t[1]) * (dz ? t[2] : 1 - t[2]);
        if (w != 0.0)
        {
          v += w * at(dx, dy, dz);
        }
      }
    }
  }
  return v;
}

bool normalised_volume(vtkImageData* image, NormalisedVolume& volume, std::string* error)
{
  auto fail = [&](const std::string& message) {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  if (!image)
  {
    return fail("no intensity volume");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    return fail("the intensity volume has no point scalars");
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 ||
    static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2] != scalars->GetNumberOfTuples())
  {
    return fail("the intensity volume's extent does not match its scalars");
  }
  NormalisedVolume v;
  double spacing[3];
  image->GetSpacing(spacing);
  image->GetOrigin(v.origin.data());
  for (int k = 0; k < 3; ++k)
  {
    v.dimensions[k] = dims[k];
    v.spacing[k] = spacing[k];
    if (!(std::abs(spacing[k]) > 0) || !std::isfinite(spacing[k]))
    {
      return fail("the intensity volume has a zero or non-finite spacing");
    }
  }
  vtkMatrix3x3* m = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      v.direction[3 * r + c] = m->GetElement(r, c);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      double dot = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        dot += v.direction[3 * r + a] * v.direction[3 * r + b];
      }
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-6)
      {
        return fail("the intensity volume's direction matrix is not orthonormal");
      }
    }
  }
  // The origin is the world position of structured index (0, 0, 0); stored voxel 0 sits at the
  // extent's minimum index, so move the origin there (cropped or resliced images).
  int extent[6];
  image->GetExtent(extent);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      v.origin[r] += v.direction[3 * r + c] * extent[2 * c] * v.spacing[c];
    }
  }
  bool finite = true;
  double range[2] = { 0, 0 };
  CopyScalars worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, v.values, range, finite))
  {
    worker(scalars, v.values, range, finite); // unusual array types via the generic API
  }
  if (!finite)
  {
    return fail("the intensity volume holds NaN or infinite values");
  }
  v.range = { range[0], range[1] };
  const double span = range[1] - range[0];
  for (float& x : v.values)
  {
    x = span > 0 ? static_cast<float>((x - range[0]) / span) : 0.0f;
  }
  volume = std::move(v);
  return true;
}

std::function<double(const std::array<double, 3>&)> volume_sampler(
  std::shared_ptr<const NormalisedVolume> volume)
{
  return [volume](const std::array<double, 3>& p) { return volume->sample(p); };
}

}
