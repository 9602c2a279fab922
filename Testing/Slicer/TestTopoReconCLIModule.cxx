// The CLI module on the files Slicer itself writes for it, with Slicer's own MRML libraries (the
// kit's Slicer 5.2 MRMLCore and Markups MRML): closed-curve markups nodes saved by
// vtkMRMLMarkupsJsonStorageNode (LPS), the scalar volume saved by
// vtkMRMLVolumeArchetypeStorageNode (NRRD, LPS), and the output model read back by
// vtkMRMLModelStorageNode as Slicer loads a CLI's output. The surface must be the command
// line's, byte for byte, and sit on the curves in the scene (no LPS/RAS mirror).
#include "io/cross_section_io.h"
#include "core/cross_section_set.h"
#include "core/file_utilities.h"
#include "fixtures/slice_shape.h"
#include "surface_file_test_support.h"
#include "surfacing/surface_polydata.h"
#include "fixtures/synthetic_shapes.h"
#include "fixtures/synthetic_volume.h"
#include "io/volume_io.h"

#include <itkFactoryRegistration.h>
#include <vtkMRMLApplicationLogic.h>
#include <vtkMRMLMarkupsClosedCurveNode.h>
#include <vtkMRMLMarkupsDisplayNode.h>
#include <vtkMRMLMarkupsJsonStorageNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLModelStorageNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLVolumeArchetypeStorageNode.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
namespace fs = std::filesystem;

struct Outcome
{
  int code = -1;
  std::string out, err;
};

// Runs a command line, capturing stdout and stderr through files in `folder`.
Outcome run_command(const std::string& command, const fs::path& folder)
{
  const fs::path out = folder / "stdout.txt", err = folder / "stderr.txt";
  const int status =
    std::system((command + " >" + out.string() + " 2>" + err.string()).c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  tcr::read_file_to_string(out.string(), r.out, nullptr);
  tcr::read_file_to_string(err.string(), r.err, nullptr);
  return r;
}

std::string quoted(const fs::path& p)
{
  return "'" + p.string() + "'";
}

std::string bytes(const fs::path& p)
{
  std::string text;
  EXPECT_TRUE(tcr::read_file_to_string(p.string(), text, nullptr)) << p;
  return text;
}

// Loads a model file into a new model node of `scene` as Slicer loads a CLI's output model (its
// storage node honours the file's SPACE mark); null when the storage node cannot read it.
vtkMRMLModelNode* load_model(vtkMRMLScene* scene, const fs::path& path)
{
  vtkNew<vtkMRMLModelNode> model;
  scene->AddNode(model);
  vtkNew<vtkMRMLModelStorageNode> storage;
  scene->AddNode(storage);
  storage->SetFileName(path.string().c_str());
  model->SetAndObserveStorageNodeID(storage->GetID());
  return storage->ReadData(model) ? model.GetPointer() : nullptr;
}

// A scene as a Slicer user has it after drawing the torus's sections and loading its scan,
// saved the way Slicer saves a CLI's inputs.
class TopoReconCLIModule : public ::testing::Test
{
protected:
  void SetUp() override
  {
    folder = fs::temp_directory_path() / ("toporecon-slicer-cli-" + std::to_string(::getpid()));
    fs::remove_all(folder);
    fs::create_directories(folder);
    itk::itkFactoryRegistration(); // Slicer's application does this at startup (ITK file IO)
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsClosedCurveNode>::New());
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsDisplayNode>::New());
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsJsonStorageNode>::New());
    application->SetMRMLScene(scene); // the selection node markups read their units from

    const tcr::ImplicitShape torus = tcr::make_shape("torus");
    tcr::SliceOptions slicing;
    slicing.relativeResolution = 0.03;
    std::string error;
    set = tcr::generate_cross_sections(torus, "orthogonal:1", slicing, &error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(set.curves.size(), 6u);
    for (std::size_t c = 0; c < set.curves.size(); ++c)
    {
      auto* curve = vtkMRMLMarkupsClosedCurveNode::SafeDownCast(
        scene->AddNewNodeByClass("vtkMRMLMarkupsClosedCurveNode", "Section" + std::to_string(c)));
      ASSERT_NE(curve, nullptr);
      for (const Eigen::Vector3d& p : set.curves[c].points)
      {
        curve->AddControlPoint(vtkVector3d(p.x(), p.y(), p.z()));
      }
      vtkNew<vtkMRMLMarkupsJsonStorageNode> storage;
      scene->AddNode(storage);
      curves.push_back(folder / ("Section" + std::to_string(c) + ".mrk.json"));
      storage->SetFileName(curves.back().string().c_str());
      ASSERT_TRUE(storage->WriteData(curve)) << curves.back();
    }
    ASSERT_NE(bytes(curves[0]).find("\"LPS\""), std::string::npos) << "Slicer saves markups in LPS";

    // The scan: the torus's density on a 3 mm grid, as a scalar volume node (Slicer's image data
    // has origin 0 and spacing 1; the geometry is the node's IJK-to-RAS), saved as NRRD.
    image = tcr::shape_volume(torus, 3.0, 0.1, 7, &error);
    ASSERT_TRUE(image) << error;
    vtkNew<vtkImageData> voxels;
    voxels->ShallowCopy(image);
    voxels->SetOrigin(0, 0, 0);
    voxels->SetSpacing(1, 1, 1);
    vtkNew<vtkMRMLScalarVolumeNode> volumeNode;
    scene->AddNode(volumeNode);
    volumeNode->SetAndObserveImageData(voxels);
    volumeNode->SetOrigin(image->GetOrigin());
    volumeNode->SetSpacing(image->GetSpacing());
    vtkNew<vtkMRMLVolumeArchetypeStorageNode> volumeStorage;
    scene->AddNode(volumeStorage);
    volume = folder / "scan.nrrd";
    volumeStorage->SetFileName(volume.string().c_str());
    ASSERT_TRUE(volumeStorage->WriteData(volumeNode));
  }

  void TearDown() override
  {
    std::error_code ignored;
    fs::remove_all(folder, ignored);
  }

  std::string cli(const std::string& arguments) const
  {
    std::string command = TOPORECON_SLICER_CLI;
    for (const fs::path& c : curves)
    {
      command += " --curves " + quoted(c);
    }
    return command + " " + arguments;
  }

  fs::path folder;
  vtkNew<vtkMRMLScene> scene;
  vtkNew<vtkMRMLApplicationLogic> application;
  tcr::CrossSectionSet set;
  std::vector<fs::path> curves;
  vtkSmartPointer<vtkImageData> image;
  fs::path volume;
};
} // namespace

TEST_F(TopoReconCLIModule, GivesTheCommandLinesSurfaceOnTheFilesSlicerWrites)
{
  const fs::path model = folder / "model.vtk", report = folder / "report.json";
  const Outcome r = run_command(cli("--inputVolume " + quoted(volume) + " --genus 1 --outputModel " +
                      quoted(model) + " --outputReport " + quoted(report)),
    folder);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("<filter-start>"), std::string::npos) << r.out;
  int progressLines = 0;
  for (std::size_t at = r.out.find("<filter-progress>"); at != std::string::npos;
       at = r.out.find("<filter-progress>", at + 1))
  {
    ++progressLines;
  }
  EXPECT_GE(progressLines, 5) << "Slicer's progress bar moves: " << r.out;
  EXPECT_NE(r.out.find("<filter-progress>1.00</filter-progress>"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("<filter-end>"), std::string::npos);
  std::string json;
  ASSERT_TRUE(tcr::read_file_to_string(report.string(), json, nullptr));
  EXPECT_NE(json.find("\"status\": \"success\""), std::string::npos) << json.substr(0, 300);

  // The command line on the same files: the same bytes.
  std::string command = TOPORECON_CLI " reconstruct";
  for (const fs::path& c : curves)
  {
    command += " " + quoted(c);
  }
  const fs::path reference = folder / "reference.vtk";
  ASSERT_EQ(run_command(command + " --volume " + quoted(volume) + " --genus 1 --quiet -o " +
                          quoted(reference), folder).code, 0);
  const std::string written = bytes(model);
  EXPECT_TRUE(written == bytes(reference)) << "the CLI module and toporecon reconstruct differ";
  EXPECT_NE(written.find("SPACE=RAS"), std::string::npos) << "Slicer must be told the file is RAS";

  // Loaded as Slicer loads a CLI's output model: every curve control point of the scene is a
  // vertex of the model (a mirrored model would miss them all).
  vtkMRMLModelNode* modelNode = load_model(scene, model);
  ASSERT_NE(modelNode, nullptr);
  vtkPolyData* surface = modelNode->GetPolyData();
  ASSERT_NE(surface, nullptr);
  std::set<std::array<double, 3>> vertices;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    vertices.insert({ p[0], p[1], p[2] });
  }
  int onModel = 0, points = 0;
  for (int n = 0; n < scene->GetNumberOfNodesByClass("vtkMRMLMarkupsClosedCurveNode"); ++n)
  {
    auto* curve = vtkMRMLMarkupsClosedCurveNode::SafeDownCast(
      scene->GetNthNodeByClass(n, "vtkMRMLMarkupsClosedCurveNode"));
    for (int k = 0; k < curve->GetNumberOfControlPoints(); ++k, ++points)
    {
      double p[3];
      curve->GetNthControlPointPositionWorld(k, p);
      // Within 1e-3 mm: the file's points are the surface's doubles, the tolerance only guards
      // the lookup.
      auto it = vertices.lower_bound({ p[0] - 1e-3, -1e300, -1e300 });
      bool found = false;
      for (; it != vertices.end() && (*it)[0] <= p[0] + 1e-3 && !found; ++it)
      {
        found = std::abs((*it)[1] - p[1]) < 1e-3 && std::abs((*it)[2] - p[2]) < 1e-3;
      }
      onModel += found ? 1 : 0;
    }
  }
  EXPECT_GT(points, 100);
  EXPECT_EQ(onModel, points) << "the model must pass through the curves drawn in the scene";
}

TEST_F(TopoReconCLIModule, AnUnreachableGenusFailsWithTheReachableOnesAndWritesNoModel)
{
  const fs::path model = folder / "model.vtk";
  const Outcome r = run_command(cli("--genus 3 --outputModel " + quoted(model)), folder);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("genus"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(model));
}

TEST_F(TopoReconCLIModule, ATruncatedCurveFileIsRefusedByName)
{
  std::string text = bytes(curves[2]);
  {
    std::FILE* f = std::fopen(curves[2].string().c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(text.data(), 1, text.size() / 2, f);
    std::fclose(f);
  }
  const fs::path model = folder / "model.vtk";
  const Outcome r = run_command(cli("--genus 1 --outputModel " + quoted(model)), folder);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(curves[2].filename().string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(model));
}

TEST_F(TopoReconCLIModule, OutOfRangeValuesAreRefused)
{
  // GenerateCLP does not enforce the XML's constraints; the module does.
  const fs::path model = folder / "model.vtk";
  for (const std::string bad : { "--genus -1", "--meshDensity 0", "--beta -5", "--priorBeta -1", "--smoothing -2", "--curveSmoothing -1" })
  {
    const Outcome r = run_command(cli(bad + " --outputModel " + quoted(model)), folder);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find("required"), std::string::npos) << bad << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(model));
}

TEST_F(TopoReconCLIModule, SlicersLPSFilesReadAsTheSceneIsInRAS)
{
  // The curves: every control point where the scene has it (world RAS), not mirrored.
  tcr::CrossSectionSet read;
  std::string error;
  std::vector<std::string> paths;
  for (const fs::path& c : curves)
  {
    paths.push_back(c.string());
  }
  ASSERT_TRUE(tcr::read_cross_sections(paths, read, &error)) << error;
  ASSERT_EQ(read.curves.size(), set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    ASSERT_EQ(read.curves[c].points.size(), set.curves[c].points.size()) << "curve " << c;
    for (std::size_t k = 0; k < set.curves[c].points.size(); ++k)
    {
      EXPECT_LT((read.curves[c].points[k] - set.curves[c].points[k]).norm(), 1e-9)
        << "curve " << c << " point " << k;
    }
  }
  // The scan: the same voxels at the same RAS positions as the image the volume node showed.
  vtkSmartPointer<vtkImageData> scan = tcr::read_intensity_volume(volume.string(), &error);
  ASSERT_TRUE(scan) << error;
  int dims[3], expected[3];
  scan->GetDimensions(dims);
  image->GetDimensions(expected);
  ASSERT_EQ(std::vector<int>(dims, dims + 3), std::vector<int>(expected, expected + 3));
  for (const vtkIdType id : { vtkIdType(0), vtkIdType(expected[0] * 3 + 5),
         vtkIdType(image->GetNumberOfPoints() - 1) })
  {
    double p[3], q[3];
    image->GetPoint(id, p);
    int ijk[3] = { static_cast<int>(id % expected[0]),
      static_cast<int>((id / expected[0]) % expected[1]),
      static_cast<int>(id / (expected[0] * expected[1])) };
    scan->TransformIndexToPhysicalPoint(ijk, q);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(p[a], q[a], 1e-6) << "voxel " << id << " axis " << a;
    }
    EXPECT_EQ(scan->GetPointData()->GetScalars()->GetTuple1(id),
      image->GetPointData()->GetScalars()->GetTuple1(id)) << "voxel " << id;
  }
}

TEST(TopoReconSurfaceFiles, SlicerLoadsEveryOutputFormatWhereItIs)
{
  // A file Slicer took for LPS would come back with x and y negated.
  const tcr::GluedSurface tetrahedron = tcr_test::off_centre_tetrahedron();
  const fs::path folder =
    fs::temp_directory_path() / ("toporecon-slicer-formats-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  vtkNew<vtkMRMLScene> scene;
  for (const char* extension : { ".vtk", ".vtp", ".stl", ".ply", ".obj" })
  {
    const fs::path path = folder / (std::string("tetrahedron") + extension);
    std::string error;
    ASSERT_TRUE(tcr::write_surface_file(tcr::surface_to_polydata(tetrahedron), path.string(), &error))
      << error;
    vtkMRMLModelNode* model = load_model(scene, path);
    ASSERT_NE(model, nullptr) << extension;
    vtkPolyData* read = model->GetPolyData();
    ASSERT_NE(read, nullptr) << extension;
    for (const Eigen::Vector3d& p : tetrahedron.surface.points)
    {
      EXPECT_LT(tcr_test::distance_to_nearest_point(read, p), 1e-5)
        << extension << ": vertex " << p.transpose() << " moved";
    }
  }
  std::error_code ignored;
  fs::remove_all(folder, ignored);
}
