// The normalised volume the random walk samples: world positions, extents, normalisation.
#include "core/image_sampling.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <cmath>

namespace
{
// Value = voxel index i along x (so the sample at a world point reads back its index).
vtkSmartPointer<vtkImageData> ramp(int x0, int x1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(x0, x1, 0, 2, 0, 2);
  image->SetSpacing(2.0, 1.0, 1.0);
  image->SetOrigin(10.0, 0.0, 0.0);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int k = 0; k <= 2; ++k)
  {
    for (int j = 0; j <= 2; ++j)
    {
      for (int i = x0; i <= x1; ++i)
      {
        *static_cast<float*>(image->GetScalarPointer(i, j, k)) = static_cast<float>(i);
      }
    }
  }
  return image;
}
}

TEST(ImageSampling, WorldPositionsFollowOriginSpacingAndExtent)
{
  // The same ramp stored from index 0 and from index 5: a world point must read the same index.
  for (const int x0 : { 0, 5 })
  {
    tcr::NormalisedVolume v;
    std::string error;
    ASSERT_TRUE(tcr::normalised_volume(ramp(x0, x0 + 10), v, &error)) << error;
    const double lo = x0, hi = x0 + 10;
    for (const double i : { x0 + 0.0, x0 + 2.5, x0 + 7.0 })
    {
      const double world = 10.0 + 2.0 * i; // origin + spacing * index
      EXPECT_NEAR(v.sample({ world, 1.0, 1.0 }), (i - lo) / (hi - lo), 1e-6) << "extent " << x0;
    }
    // Outside the volume: the nearest voxel.
    EXPECT_NEAR(v.sample({ -100.0, 1.0, 1.0 }), 0.0, 1e-12);
    EXPECT_NEAR(v.sample({ 1000.0, 1.0, 1.0 }), 1.0, 1e-12);
  }
}

TEST(ImageSampling, DirectionMatrixIsHonoured)
{
  vtkSmartPointer<vtkImageData> image = ramp(0, 10);
  vtkNew<vtkMatrix3x3> d; // index x runs along world -y
  d->Zero();
  d->SetElement(1, 0, -1.0);
  d->SetElement(0, 1, 1.0);
  d->SetElement(2, 2, 1.0);
  image->SetDirectionMatrix(d);
  tcr::NormalisedVolume v;
  ASSERT_TRUE(tcr::normalised_volume(image, v));
  // Index (4, 1, 1) is at origin + D (8, 1, 1) = (10 + 1, -8, 1).
  EXPECT_NEAR(v.sample({ 11.0, -8.0, 1.0 }), 0.4, 1e-6);
}

TEST(ImageSampling, BadVolumesAreRefused)
{
  vtkNew<vtkImageData> empty;
  std::string error;
  tcr::NormalisedVolume v;
  EXPECT_FALSE(tcr::normalised_volume(empty, v, &error));
  EXPECT_NE(error.find("no point scalars"), std::string::npos) << error;
  vtkSmartPointer<vtkImageData> nan = ramp(0, 3);
  *static_cast<float*>(nan->GetScalarPointer(1, 1, 1)) = std::nanf("");
  EXPECT_FALSE(tcr::normalised_volume(nan, v, &error));
  EXPECT_NE(error.find("NaN"), std::string::npos) << error;
}
