// The CT-like volume of a synthetic shape: bright inside, dark outside, 1/2 on the surface;
// deterministic per seed; noise of the asked amplitude; and seen by the random walk's sampler
// (image_sampling.h) as ~1 deep inside and ~0 far outside.
#include "core/image_sampling.h"
#include "fixtures/synthetic_shapes.h"
#include "fixtures/synthetic_volume.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <cmath>

using Eigen::Vector3d;

namespace
{

tcr::ImplicitShape torus()
{
  std::string error;
  tcr::ImplicitShape s = tcr::make_shape("torus", &error);
  EXPECT_TRUE(static_cast<bool>(s.f)) << error;
  return s;
}

vtkSmartPointer<vtkImageData> volume(const tcr::ImplicitShape& shape, double spacing,
  double noise, unsigned seed)
{
  std::string error;
  auto image = tcr::shape_volume(shape, spacing, noise, seed, &error);
  EXPECT_NE(image, nullptr) << error;
  return image;
}

// The value of the voxel nearest to a world point.
double value_at(vtkImageData* image, const Vector3d& p)
{
  double x[3] = { p.x(), p.y(), p.z() };
  const vtkIdType id = image->FindPoint(x);
  EXPECT_GE(id, 0) << "point outside the volume";
  return image->GetPointData()->GetScalars()->GetComponent(id, 0);
}

Vector3d voxel_position(vtkImageData* image, vtkIdType id)
{
  double x[3];
  image->GetPoint(id, x);
  return Vector3d(x[0], x[1], x[2]);
}

} // namespace

TEST(SyntheticVolume, GeometryFollowsTheShapeBounds)
{
  const auto shape = torus();
  auto image = volume(shape, 1.5, 0.0, 1);
  ASSERT_NE(image, nullptr);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_DOUBLE_EQ(origin[a], shape.bounds.min[a]);
    EXPECT_DOUBLE_EQ(spacing[a], 1.5);
    const double extent = shape.bounds.max[a] - shape.bounds.min[a];
    EXPECT_EQ(dims[a], static_cast<int>(std::floor(extent / 1.5)) + 1);
    // The grid stays inside the bounds and misses less than one voxel of them.
    EXPECT_LE((dims[a] - 1) * 1.5, extent + 1e-9);
    EXPECT_GT(dims[a] * 1.5, extent);
  }
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetNumberOfComponents(), 1);
  EXPECT_STREQ(image->GetPointData()->GetScalars()->GetName(), "Density");
}

TEST(SyntheticVolume, InsideBrighterThanOutsideAtKnownPointsOfTheTorus)
{
  // Ring radius 30, tube radius 12 (synthetic_shapes.cxx): (30, 0, 0) is the tube's core,
  // (0, 0, 0) the middle of the hole (18 mm outside), (-30, 0, 0) the core on the other side.
  const auto shape = torus();
  auto image = volume(shape, 1.0, 0.0, 7);
  ASSERT_NE(image, nullptr);
  EXPECT_GT(value_at(image, { 30, 0, 0 }), 990.0);
  EXPECT_GT(value_at(image, { -30, 0, 0 }), 990.0);
  EXPECT_GT(value_at(image, { 0, 30, 0 }), 990.0);
  EXPECT_LT(value_at(image, { 0, 0, 0 }), 1.0);
  EXPECT_LT(value_at(image, { 30, 0, 17 }), 10.0); // 5 mm above the tube (bounds reach 18.3)
  // Without noise every voxel inside is above 1/2 of the contrast and every voxel outside is
  // below: the 0.5 level of the normalised volume is the surface.
  vtkDataArray* values = image->GetPointData()->GetScalars();
  int inside = 0;
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    const double f = shape.f(voxel_position(image, id));
    const double v = values->GetComponent(id, 0);
    if (f < 0)
    {
      ++inside;
      ASSERT_GT(v, 500.0) << "voxel " << id << " with f = " << f;
    }
    else if (f > 0)
    {
      ASSERT_LT(v, 500.0) << "voxel " << id << " with f = " << f;
    }
  }
  // The tube's volume is 2 pi^2 R r^2 = 85 270 mm^3, i.e. as many 1 mm voxels.
  EXPECT_NEAR(inside, 2 * M_PI * M_PI * 30 * 12 * 12, 0.02 * 85270);
}

TEST(SyntheticVolume, DeterministicForASeed)
{
  const auto shape = torus();
  auto a = volume(shape, 2.0, 0.1, 42);
  auto b = volume(shape, 2.0, 0.1, 42);
  auto c = volume(shape, 2.0, 0.1, 43);
  ASSERT_TRUE(a && b && c);
  vtkDataArray* va = a->GetPointData()->GetScalars();
  vtkDataArray* vb = b->GetPointData()->GetScalars();
  vtkDataArray* vc = c->GetPointData()->GetScalars();
  ASSERT_EQ(va->GetNumberOfTuples(), vc->GetNumberOfTuples());
  vtkIdType differ = 0;
  for (vtkIdType id = 0; id < va->GetNumberOfTuples(); ++id)
  {
    ASSERT_EQ(va->GetComponent(id, 0), vb->GetComponent(id, 0)) << "voxel " << id;
    differ += va->GetComponent(id, 0) != vc->GetComponent(id, 0);
  }
  EXPECT_GT(differ, va->GetNumberOfTuples() * 9 / 10) << "another seed, other noise";
}

TEST(SyntheticVolume, NoiseHasTheAskedAmplitude)
{
  const auto shape = torus();
  const double noise = 0.1; // sigma = 100 on a contrast of 1000
  auto clean = volume(shape, 2.0, 0.0, 5);
  auto noisy = volume(shape, 2.0, noise, 5);
  ASSERT_TRUE(clean && noisy);
  vtkDataArray* c = clean->GetPointData()->GetScalars();
  vtkDataArray* n = noisy->GetPointData()->GetScalars();
  const vtkIdType count = c->GetNumberOfTuples();
  double sum = 0, sum2 = 0, maxAbs = 0;
  vtkIdType beyond2Sigma = 0;
  for (vtkIdType id = 0; id < count; ++id)
  {
    const double r = n->GetComponent(id, 0) - c->GetComponent(id, 0);
    sum += r;
    sum2 += r * r;
    maxAbs = std::max(maxAbs, std::abs(r));
    beyond2Sigma += std::abs(r) > 200.0;
  }
  const double mean = sum / count;
  const double sigma = std::sqrt(sum2 / count - mean * mean);
  // ~100 000 voxels: the standard error of the mean is 0.3, of sigma about 0.2%.
  EXPECT_NEAR(mean, 0.0, 2.0);
  EXPECT_NEAR(sigma, 100.0, 2.0);
  EXPECT_LE(maxAbs, 600.0 + 1e-3); // Irwin-Hall: |g| <= 6
  // Gaussian-like tails: 4.6% beyond 2 sigma for a normal distribution, 4.3% for Irwin-Hall(12).
  EXPECT_NEAR(static_cast<double>(beyond2Sigma) / count, 0.045, 0.006);
}

TEST(SyntheticVolume, NormalisedSamplingIsOneInsideAndZeroOutside)
{
  const auto shape = torus();
  for (const double noise : { 0.0, 0.05 })
  {
    SCOPED_TRACE(noise);
    auto image = volume(shape, 1.5, noise, 3);
    ASSERT_NE(image, nullptr);
    tcr::NormalisedVolume normalised;
    std::string error;
    ASSERT_TRUE(tcr::normalised_volume(image, normalised, &error)) << error;
    // The normalisation stretches [min, max] to [0, 1]; noise widens [min, max], so inside and
    // outside move towards the middle by about 3.5 sigma / (contrast + 7 sigma).
    const double margin = noise == 0.0 ? 0.01 : 0.25;
    for (const auto& p : { std::array<double, 3>{ 30, 0, 0 }, std::array<double, 3>{ -30, 0, 0 },
           std::array<double, 3>{ 0, -30, 0 }, std::array<double, 3>{ 21.2, 21.2, 0 } })
    {
      EXPECT_GT(normalised.sample(p), 1.0 - margin) << p[0] << ", " << p[1] << ", " << p[2];
    }
    for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, std::array<double, 3>{ 45, 45, 15 },
           std::array<double, 3>{ -45, 45, -15 }, std::array<double, 3>{ 0, 0, 17 } })
    {
      EXPECT_LT(normalised.sample(p), margin) << p[0] << ", " << p[1] << ", " << p[2];
    }
    // On the surface (42, 0, 0) the clean volume is at one half.
    if (noise == 0.0)
    {
      EXPECT_NEAR(normalised.sample({ 42, 0, 0 }), 0.5, 0.05);
    }
  }
}

TEST(SyntheticVolume, BadArgumentsAreErrors)
{
  const auto shape = torus();
  std::string error;
  EXPECT_EQ(tcr::shape_volume(shape, 0.0, 0.0, 1, &error), nullptr);
  EXPECT_NE(error.find("spacing"), std::string::npos) << error;
  EXPECT_EQ(tcr::shape_volume(shape, std::nan(""), 0.0, 1, &error), nullptr);
  EXPECT_EQ(tcr::shape_volume(shape, 1.0, -0.1, 1, &error), nullptr);
  EXPECT_NE(error.find("noise"), std::string::npos) << error;
  EXPECT_EQ(tcr::shape_volume(shape, 0.01, 0.0, 1, &error), nullptr);
  EXPECT_NE(error.find("voxels"), std::string::npos) << error;
  tcr::ImplicitShape none;
  none.name = "none";
  EXPECT_EQ(tcr::shape_volume(none, 1.0, 0.0, 1, &error), nullptr);
  EXPECT_NE(error.find("none"), std::string::npos) << error;
}
