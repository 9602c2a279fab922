// Intensity volume files: round trips through every format keep the voxels where they are in
// world RAS space; a hand-written LPS (and RAS) NRRD lands its voxels at positions computed by
// hand; damaged, 2D, 4D, vector, NaN and missing files are refused with the file's name; a
// failed write leaves nothing behind.
#include "core/image_sampling.h"
#include "io/volume_io.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

namespace fs = std::filesystem;

namespace
{

// An oblique orthonormal direction (a rotation by 25 degrees about (1, 2, 3)).
void oblique_direction(vtkMatrix3x3* m)
{
  double axis[3] = { 1, 2, 3 };
  vtkMath::Normalize(axis);
  const double angle = vtkMath::RadiansFromDegrees(25.0);
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  const double r[3][3] = { { t * x * x + c, t * x * y - s * z, t * x * z + s * y },
    { t * x * y + s * z, t * y * y + c, t * y * z - s * x },
    { t * x * z - s * y, t * y * z + s * x, t * z * z + c } };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m->SetElement(i, j, r[i][j]);
    }
  }
}

// 5 x 4 x 3 voxels, anisotropic spacing, non-zero origin, oblique axes; each voxel's value is
// unique so that a transposed or flipped axis shows.
vtkSmartPointer<vtkImageData> test_image(int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 3);
  image->SetSpacing(0.7, 1.1, 2.3);
  image->SetOrigin(12.5, -30.25, 7.0);
  vtkNew<vtkMatrix3x3> direction;
  oblique_direction(direction);
  image->SetDirectionMatrix(direction);
  image->AllocateScalars(type, 1);
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        const double v = i + 10 * j + 100 * k - 150 + (type == VTK_FLOAT ? 0.25 : 0.0);
        image->SetScalarComponentFromDouble(i, j, k, 0, v);
      }
    }
  }
  image->GetPointData()->GetScalars()->SetName("Intensity");
  return image;
}

std::array<double, 3> world(vtkImageData* image, int i, int j, int k)
{
  std::array<double, 3> p;
  image->TransformIndexToPhysicalPoint(i, j, k, p.data());
  return p;
}

// Every voxel of `b` at the same world position and with the same value as the voxel of `a`
// that is `shift` indices further along; the tolerance covers NIfTI's float32 header fields.
void expect_same_voxels(vtkImageData* a, vtkImageData* b, double tolerance,
  const std::array<int, 3>& shift = { 0, 0, 0 })
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  for (int d = 0; d < 3; ++d)
  {
    ASSERT_EQ(da[d], db[d]) << "dimension " << d;
  }
  double sa[3], sb[3];
  a->GetSpacing(sa);
  b->GetSpacing(sb);
  for (int d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(sa[d], sb[d], tolerance) << "spacing " << d;
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(a->GetDirectionMatrix()->GetElement(r, c),
        b->GetDirectionMatrix()->GetElement(r, c), tolerance)
        << "direction (" << r << ", " << c << ")";
    }
  }
  int ea[6];
  a->GetExtent(ea);
  int eb[6];
  b->GetExtent(eb);
  EXPECT_EQ(eb[0], 0);
  EXPECT_EQ(eb[2], 0);
  EXPECT_EQ(eb[4], 0);
  for (int k = 0; k < db[2]; ++k)
  {
    for (int j = 0; j < db[1]; ++j)
    {
      for (int i = 0; i < db[0]; ++i)
      {
        const int ia = i + shift[0], ja = j + shift[1], ka = k + shift[2];
        const auto pa = world(a, ia, ja, ka);
        const auto pb = world(b, i, j, k);
        for (int d = 0; d < 3; ++d)
        {
          ASSERT_NEAR(pa[d], pb[d], tolerance * 100)
            << "voxel (" << i << ", " << j << ", " << k << ") coordinate " << d;
        }
        ASSERT_EQ(a->GetScalarComponentAsDouble(ia, ja, ka, 0),
          b->GetScalarComponentAsDouble(i, j, k, 0))
          << "voxel (" << i << ", " << j << ", " << k << ")";
      }
    }
  }
}

std::set<std::string> folder_listing(const std::string& folder)
{
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
  {
    names.insert(entry.path().filename().string());
  }
  return names;
}

// A NRRD header followed by raw little-endian int16 data (written byte by byte, so the test
// does not depend on the host's byte order).
std::string nrrd_with_shorts(const std::string& header, const std::vector<int>& values,
  std::size_t dropBytes = 0)
{
  std::string data;
  for (const int v : values)
  {
    const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
    data += static_cast<char>(u & 0xff);
    data += static_cast<char>(u >> 8);
  }
  data.resize(data.size() - dropBytes);
  return header + "\n" + data;
}

// The hand-made volume: 4 x 3 x 2 voxels, value (i + 4 j + 12 k) * 3 - 7.
int hand_value(int i, int j, int k)
{
  return (i + 4 * j + 12 * k) * 3 - 7;
}

std::vector<int> hand_values()
{
  std::vector<int> values;
  for (int k = 0; k < 2; ++k)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        values.push_back(hand_value(i, j, k));
      }
    }
  }
  return values;
}

// LPS: axis i runs posterior (1.5 mm), axis j runs right (2 mm: -L), axis k superior (2.5 mm),
// origin (10, 20, -30) LPS.
const char* const kLpsHeader = "NRRD0004\n"
                               "type: short\n"
                               "dimension: 3\n"
                               "space: left-posterior-superior\n"
                               "sizes: 4 3 2\n"
                               "space directions: (0,1.5,0) (-2,0,0) (0,0,2.5)\n"
                               "kinds: domain domain domain\n"
                               "endian: little\n"
                               "encoding: raw\n"
                               "space origin: (10,20,-30)\n";

// By hand: p_LPS(i, j, k) = (10 - 2 j, 20 + 1.5 i, -30 + 2.5 k), and RAS negates x and y.
std::array<double, 3> hand_ras(int i, int j, int k)
{
  return { -(10.0 - 2.0 * j), -(20.0 + 1.5 * i), -30.0 + 2.5 * k };
}

void expect_hand_volume(vtkImageData* image)
{
  ASSERT_NE(image, nullptr);
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 4);
  ASSERT_EQ(dims[1], 3);
  ASSERT_EQ(dims[2], 2);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetDataType(), VTK_SHORT);
  tcr::NormalisedVolume volume;
  std::string error;
  ASSERT_TRUE(tcr::normalised_volume(image, volume, &error)) << error;
  const double lo = hand_value(0, 0, 0), hi = hand_value(3, 2, 1);
  for (int k = 0; k < 2; ++k)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        const auto expected = hand_ras(i, j, k);
        const auto p = world(image, i, j, k);
        for (int d = 0; d < 3; ++d)
        {
          EXPECT_NEAR(p[d], expected[d], 1e-9)
            << "voxel (" << i << ", " << j << ", " << k << ") RAS coordinate " << d;
        }
        EXPECT_EQ(image->GetScalarComponentAsDouble(i, j, k, 0), hand_value(i, j, k));
        // The sampler the random walk uses finds the same voxel at that RAS point.
        EXPECT_NEAR(volume.sample(expected), (hand_value(i, j, k) - lo) / (hi - lo), 1e-6)
          << "voxel (" << i << ", " << j << ", " << k << ")";
      }
    }
  }
}

class VolumeIO : public ::testing::Test
{
protected:
  void TearDown() override
  {
    std::error_code ec;
    fs::remove_all(folder, ec);
  }
  std::string folder = tcr_test::temporary_folder();
  std::string path(const std::string& name) const { return folder + "/" + name; }
};

} // namespace

TEST_F(VolumeIO, RoundTripsKeepGeometryValuesAndType)
{
  for (const std::string name :
    { "short.nrrd", "short.nhdr", "short.nii", "short.nii.gz", "short.mha", "short.mhd",
      "short.vti", "float.nrrd", "float.nii.gz", "float.mha", "float.vti" })
  {
    SCOPED_TRACE(name);
    const int type = name.rfind("float", 0) == 0 ? VTK_FLOAT : VTK_SHORT;
    auto image = test_image(type);
    std::string error;
    ASSERT_TRUE(tcr::write_intensity_volume(image, path(name), &error)) << error;
    auto back = tcr::read_intensity_volume(path(name), &error);
    ASSERT_NE(back, nullptr) << error;
    EXPECT_EQ(back->GetPointData()->GetScalars()->GetDataType(), type);
    // NIfTI stores its geometry in float32 fields.
    const bool nifti = name.find(".nii") != std::string::npos;
    expect_same_voxels(image, back, nifti ? 2e-5 : 1e-9);
  }
  // No temporary folder or file is left beside the results; the detached headers brought their
  // data files (compressed NRRD: .raw.gz; compressed MetaImage: .zraw).
  const auto names = folder_listing(folder);
  for (const auto& n : names)
  {
    EXPECT_EQ(n.find("tmp"), std::string::npos) << n;
  }
  EXPECT_EQ(names.count("short.raw.gz"), 1u);
  EXPECT_EQ(names.count("short.zraw"), 1u);
}

TEST_F(VolumeIO, ExtentNotStartingAtZeroKeepsWorldPositions)
{
  auto image = test_image(VTK_SHORT);
  // Same voxels, indexed from (2, 1, 3): VTK's origin is then outside the data.
  auto shifted = vtkSmartPointer<vtkImageData>::New();
  shifted->DeepCopy(image);
  shifted->SetExtent(2, 6, 1, 4, 3, 5);
  for (const std::string name : { "shifted.nrrd", "shifted.vti" })
  {
    SCOPED_TRACE(name);
    std::string error;
    ASSERT_TRUE(tcr::write_intensity_volume(shifted, path(name), &error)) << error;
    auto back = tcr::read_intensity_volume(path(name), &error);
    ASSERT_NE(back, nullptr) << error;
    expect_same_voxels(shifted, back, 1e-9, { 2, 1, 3 });
  }
}

TEST_F(VolumeIO, HandWrittenLpsNrrdLandsOnHandComputedRasPositions)
{
  tcr_test::write_text(path("lps.nrrd"), nrrd_with_shorts(kLpsHeader, hand_values()));
  std::string error;
  auto image = tcr::read_intensity_volume(path("lps.nrrd"), &error);
  ASSERT_NE(image, nullptr) << error;
  expect_hand_volume(image);

  // The same voxels described in RAS space: ITK converts to LPS, we convert back; same answer.
  const std::string ras = "NRRD0004\n"
                          "type: short\n"
                          "dimension: 3\n"
                          "space: right-anterior-superior\n"
                          "sizes: 4 3 2\n"
                          "space directions: (0,-1.5,0) (2,0,0) (0,0,2.5)\n"
                          "kinds: domain domain domain\n"
                          "endian: little\n"
                          "encoding: raw\n"
                          "space origin: (-10,-20,-30)\n";
  tcr_test::write_text(path("ras.nrrd"), nrrd_with_shorts(ras, hand_values()));
  auto fromRas = tcr::read_intensity_volume(path("ras.nrrd"), &error);
  ASSERT_NE(fromRas, nullptr) << error;
  expect_hand_volume(fromRas);

  // Through every writer and back, the voxels stay on the hand-computed positions.
  for (const std::string name : { "hand.nrrd", "hand.nii.gz", "hand.mha", "hand.vti" })
  {
    SCOPED_TRACE(name);
    ASSERT_TRUE(tcr::write_intensity_volume(image, path(name), &error)) << error;
    auto back = tcr::read_intensity_volume(path(name), &error);
    ASSERT_NE(back, nullptr) << error;
    expect_same_voxels(image, back, name.find(".nii") != std::string::npos ? 2e-5 : 1e-9);
  }
}

TEST_F(VolumeIO, WrittenNrrdSaysLpsWithConvertedGeometry)
{
  // Our RAS image of the hand volume must be written as the hand-written LPS header says.
  tcr_test::write_text(path("lps.nrrd"), nrrd_with_shorts(kLpsHeader, hand_values()));
  std::string error;
  auto image = tcr::read_intensity_volume(path("lps.nrrd"), &error);
  ASSERT_NE(image, nullptr) << error;
  ASSERT_TRUE(tcr::write_intensity_volume(image, path("out.nhdr"), &error)) << error;
  std::ifstream in(path("out.nhdr"));
  std::string header((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(header.find("space: left-posterior-superior"), std::string::npos) << header;
  EXPECT_NE(header.find("space origin: (10,20,-30)"), std::string::npos) << header;
  EXPECT_NE(header.find("space directions: (0,1.5,0) (-2,0,0) (0,0,2.5)"), std::string::npos)
    << header;
}

TEST_F(VolumeIO, TruncatedNrrdIsAnErrorNamingTheFile)
{
  const std::string file = path("truncated.nrrd");
  tcr_test::write_text(file, nrrd_with_shorts(kLpsHeader, hand_values(), 5));
  std::string error;
  EXPECT_EQ(tcr::read_intensity_volume(file, &error), nullptr);
  EXPECT_NE(error.find(file), std::string::npos) << error;
  EXPECT_NE(error.find("image data"), std::string::npos) << error;
}

TEST_F(VolumeIO, TwoDimensionalImagesAreErrors)
{
  const std::string file = path("flat.nrrd");
  tcr_test::write_text(file,
    nrrd_with_shorts("NRRD0004\ntype: short\ndimension: 2\nsizes: 4 3\nendian: little\n"
                     "encoding: raw\n",
      std::vector<int>(12, 5)));
  std::string error;
  EXPECT_EQ(tcr::read_intensity_volume(file, &error), nullptr);
  EXPECT_NE(error.find(file), std::string::npos) << error;
  EXPECT_NE(error.find("2D"), std::string::npos) << error;

  // A .vti with one slice has no third axis either.
  auto flat = vtkSmartPointer<vtkImageData>::New();
  flat->SetDimensions(4, 3, 1);
  flat->AllocateScalars(VTK_SHORT, 1);
  const std::string vti = path("flat.vti");
  ASSERT_TRUE(tcr::write_intensity_volume(flat, vti, &error)) << error;
  EXPECT_EQ(tcr::read_intensity_volume(vti, &error), nullptr);
  EXPECT_NE(error.find(vti), std::string::npos) << error;
  EXPECT_NE(error.find("2D"), std::string::npos) << error;
}

TEST_F(VolumeIO, FourDimensionalAndVectorImagesAreErrors)
{
  std::string error;
  const std::string frames = path("frames.nrrd");
  tcr_test::write_text(frames,
    nrrd_with_shorts("NRRD0004\ntype: short\ndimension: 4\nsizes: 2 2 2 3\n"
                     "kinds: domain domain domain domain\nendian: little\nencoding: raw\n",
      std::vector<int>(24, 1)));
  EXPECT_EQ(tcr::read_intensity_volume(frames, &error), nullptr);
  EXPECT_NE(error.find(frames), std::string::npos) << error;
  EXPECT_NE(error.find("4D"), std::string::npos) << error;

  // One frame along the fourth axis is one 3D volume.
  const std::string oneFrame = path("one-frame.nrrd");
  tcr_test::write_text(oneFrame,
    nrrd_with_shorts("NRRD0004\ntype: short\ndimension: 4\nsizes: 2 2 2 1\n"
                     "kinds: domain domain domain domain\nendian: little\nencoding: raw\n",
      { 0, 1, 2, 3, 4, 5, 6, 7 }));
  auto volume = tcr::read_intensity_volume(oneFrame, &error);
  ASSERT_NE(volume, nullptr) << error;
  int dims[3];
  volume->GetDimensions(dims);
  EXPECT_EQ(dims[0] * 100 + dims[1] * 10 + dims[2], 222);
  EXPECT_EQ(volume->GetScalarComponentAsDouble(1, 1, 1, 0), 7.0);

  const std::string vectors = path("vectors.nrrd");
  tcr_test::write_text(vectors,
    nrrd_with_shorts("NRRD0004\ntype: short\ndimension: 4\nsizes: 3 2 2 2\n"
                     "kinds: vector domain domain domain\nendian: little\nencoding: raw\n",
      std::vector<int>(24, 1)));
  EXPECT_EQ(tcr::read_intensity_volume(vectors, &error), nullptr);
  EXPECT_NE(error.find(vectors), std::string::npos) << error;
  EXPECT_NE(error.find("3 components"), std::string::npos) << error;

  // Vector images are refused on writing as well.
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  rgb->SetDimensions(2, 2, 2);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_FALSE(tcr::write_intensity_volume(rgb, path("rgb.nrrd"), &error));
  EXPECT_NE(error.find("3 components"), std::string::npos) << error;
}

TEST_F(VolumeIO, NanIsAnError)
{
  auto image = test_image(VTK_FLOAT);
  image->SetScalarComponentFromDouble(1, 2, 1, 0, std::numeric_limits<double>::quiet_NaN());
  for (const std::string name : { "nan.nrrd", "nan.vti" })
  {
    std::string error;
    ASSERT_TRUE(tcr::write_intensity_volume(image, path(name), &error)) << error;
    EXPECT_EQ(tcr::read_intensity_volume(path(name), &error), nullptr) << name;
    EXPECT_NE(error.find(path(name)), std::string::npos) << error;
    EXPECT_NE(error.find("NaN"), std::string::npos) << error;
  }
}

TEST_F(VolumeIO, MissingDamagedAndUnsupportedFilesAreErrors)
{
  std::string error;
  for (const std::string name : { "missing.nrrd", "missing.nii.gz", "missing.mha", "missing.vti" })
  {
    EXPECT_EQ(tcr::read_intensity_volume(path(name), &error), nullptr);
    EXPECT_NE(error.find(path(name)), std::string::npos) << error;
    EXPECT_NE(error.find("no such file"), std::string::npos) << error;
  }
  for (const std::string name : { "garbage.nrrd", "garbage.nii", "garbage.mha", "garbage.vti" })
  {
    tcr_test::write_text(path(name), "this is not an image\n");
    EXPECT_EQ(tcr::read_intensity_volume(path(name), &error), nullptr) << name;
    EXPECT_NE(error.find(path(name)), std::string::npos) << error;
  }
  tcr_test::write_text(path("picture.png"), "x");
  EXPECT_EQ(tcr::read_intensity_volume(path("picture.png"), &error), nullptr);
  EXPECT_NE(error.find("unsupported"), std::string::npos) << error;
  EXPECT_NE(error.find(".nii.gz"), std::string::npos) << error;
  EXPECT_FALSE(tcr::write_intensity_volume(test_image(VTK_SHORT), path("out.png"), &error));
  EXPECT_NE(error.find("unsupported"), std::string::npos) << error;
}

TEST_F(VolumeIO, FailedWriteLeavesNoFile)
{
  std::string error;
  auto image = test_image(VTK_SHORT);
  // No such folder.
  EXPECT_FALSE(tcr::write_intensity_volume(image, path("no/such/folder/x.nrrd"), &error));
  EXPECT_NE(error.find("x.nrrd"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path("no")));

  // The write itself succeeds but the result cannot be moved into place (a folder is in the
  // way): the staged files are removed, nothing else appears.
  for (const std::string name : { "blocked.nrrd", "blocked.nhdr", "blocked.nii.gz", "blocked.vti" })
  {
    SCOPED_TRACE(name);
    fs::create_directory(path(name));
    const auto before = folder_listing(folder);
    EXPECT_FALSE(tcr::write_intensity_volume(image, path(name), &error));
    EXPECT_NE(error.find(name), std::string::npos) << error;
    EXPECT_EQ(folder_listing(folder), before);
    EXPECT_TRUE(fs::is_empty(path(name)));
  }

  // A refused image leaves an existing file exactly as it was.
  ASSERT_TRUE(tcr::write_intensity_volume(image, path("kept.nrrd"), &error)) << error;
  const auto size = fs::file_size(path("kept.nrrd"));
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  rgb->SetDimensions(2, 2, 2);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  EXPECT_FALSE(tcr::write_intensity_volume(rgb, path("kept.nrrd"), &error));
  EXPECT_EQ(fs::file_size(path("kept.nrrd")), size);
  auto back = tcr::read_intensity_volume(path("kept.nrrd"), &error);
  ASSERT_NE(back, nullptr) << error;
  expect_same_voxels(image, back, 1e-9);
}
