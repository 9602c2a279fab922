// vtkSlicerTopoReconReconstructionLogic::Apply on a real MRML scene (the kit's Slicer 5.2
// MRMLCore, MRMLLogic and Markups MRML): closed-curve markups nodes and a scalar volume node in,
// the output model node written only on success (with a display node), the results on the
// parameter node, progress and cancel, and the volume's IJK-to-RAS (direction cosines) honoured.
#include "vtkMRMLTopoReconParametersNode.h"
#include "vtkSlicerTopoReconReconstructionLogic.h"

#include "io/cross_section_io.h"
#include "core/file_utilities.h"
#include "core/image_sampling.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"
#include "fixtures/synthetic_volume.h"

#include <vtkMRMLApplicationLogic.h>
#include <vtkMRMLMarkupsClosedCurveNode.h>
#include <vtkMRMLMarkupsDisplayNode.h>
#include <vtkMRMLMarkupsJsonStorageNode.h>
#include <vtkMRMLModelDisplayNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
namespace fs = std::filesystem;

std::set<std::array<double, 3>> point_set(vtkPolyData* p)
{
  std::set<std::array<double, 3>> s;
  for (vtkIdType i = 0; p && i < p->GetNumberOfPoints(); ++i)
  {
    double q[3];
    p->GetPoint(i, q);
    s.insert({ q[0], q[1], q[2] });
  }
  return s;
}

// The largest distance from a vertex of one surface to the other surface, both ways: two runs
// that differ by rounding make slightly different refinement choices (a vertex more or less),
// so the surfaces are compared by where they are, not vertex by vertex.
double surface_distance(vtkPolyData* a, vtkPolyData* b)
{
  auto one_way = [](vtkPolyData* from, vtkPolyData* to) {
    vtkNew<vtkImplicitPolyDataDistance> distance;
    distance->SetInput(to);
    double worst = 0.0;
    for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
    {
      double p[3];
      from->GetPoint(i, p);
      worst = std::max(worst, std::abs(distance->EvaluateFunction(p)));
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

struct ProgressLog
{
  std::vector<double> values;
  vtkSlicerTopoReconReconstructionLogic* cancelOnFirst = nullptr;
  vtkNew<vtkCallbackCommand> callback;
  explicit ProgressLog(vtkObject* logic)
  {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* log = static_cast<ProgressLog*>(self);
      log->values.push_back(data ? *static_cast<double*>(data) : -1.0);
      if (log->cancelOnFirst)
      {
        log->cancelOnFirst->RequestCancel();
      }
    });
    logic->AddObserver(vtkCommand::ProgressEvent, callback);
  }
};

// The scene a user has after drawing a torus's sections on three orthogonal slices and loading
// its scan: six closed curves, a volume, a model from an earlier run, and the parameter node.
class TopoReconReconstructionLogic : public ::testing::Test
{
protected:
  void SetUp() override
  {
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsClosedCurveNode>::New());
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsDisplayNode>::New());
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsJsonStorageNode>::New());
    application->SetMRMLScene(scene);
    logic->SetMRMLScene(scene); // registers the parameter node class

    torus = tcr::make_shape("torus");
    tcr::SliceOptions slicing;
    slicing.relativeResolution = 0.03;
    std::string error;
    set = tcr::generate_cross_sections(torus, "orthogonal:1", slicing, &error);
    ASSERT_TRUE(error.empty()) << error;
    parameters = vtkMRMLTopoReconParametersNode::SafeDownCast(
      scene->AddNewNodeByClass("vtkMRMLTopoReconParametersNode", "TopoRecon"));
    ASSERT_NE(parameters, nullptr);
    for (std::size_t c = 0; c < set.curves.size(); ++c)
    {
      auto* curve = vtkMRMLMarkupsClosedCurveNode::SafeDownCast(
        scene->AddNewNodeByClass("vtkMRMLMarkupsClosedCurveNode", "Section" + std::to_string(c + 1)));
      for (const Eigen::Vector3d& p : set.curves[c].points)
      {
        curve->AddControlPoint(vtkVector3d(p.x(), p.y(), p.z()));
      }
      curves.push_back(curve);
      parameters->AddInputCurveNodeID(curve->GetID());
    }
    model = vtkMRMLModelNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLModelNode", "Torus"));
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    earlier->SetPoints(points);
    model->SetAndObservePolyData(earlier);
    parameters->SetOutputModelNodeID(model->GetID());
    parameters->SetGenus(1);
  }

  // The torus's density as a volume node, its voxels stored with the given IJK axes: identity,
  // or cyclically permuted (IJK = (y, z, x)) with the direction cosines saying so, which places
  // every voxel at the same RAS point.
  vtkMRMLScalarVolumeNode* add_volume(bool permuted)
  {
    std::string error;
    vtkSmartPointer<vtkImageData> image = tcr::shape_volume(torus, 3.0, 0.1, 7, &error);
    EXPECT_TRUE(image) << error;
    int d[3];
    image->GetDimensions(d);
    vtkNew<vtkImageData> voxels;
    vtkNew<vtkMatrix4x4> ijkToRas;
    const double s = image->GetSpacing()[0];
    if (!permuted)
    {
      voxels->SetDimensions(d);
      voxels->AllocateScalars(VTK_FLOAT, 1);
      voxels->GetPointData()->GetScalars()->DeepCopy(image->GetPointData()->GetScalars());
      for (int a = 0; a < 3; ++a)
      {
        ijkToRas->SetElement(a, a, s);
      }
    }
    else
    {
      voxels->SetDimensions(d[1], d[2], d[0]);
      voxels->AllocateScalars(VTK_FLOAT, 1);
      for (int k = 0; k < d[0]; ++k)
        for (int j = 0; j < d[2]; ++j)
          for (int i = 0; i < d[1]; ++i)
          {
            voxels->SetScalarComponentFromDouble(i, j, k, 0,
              image->GetScalarComponentAsDouble(k, i, j, 0));
          }
      // Column a of the direction is the RAS axis IJK axis a runs along.
      ijkToRas->SetElement(0, 0, 0.0);
      ijkToRas->SetElement(1, 1, 0.0);
      ijkToRas->SetElement(2, 2, 0.0);
      ijkToRas->SetElement(1, 0, s); // i along y
      ijkToRas->SetElement(2, 1, s); // j along z
      ijkToRas->SetElement(0, 2, s); // k along x
    }
    for (int a = 0; a < 3; ++a)
    {
      ijkToRas->SetElement(a, 3, image->GetOrigin()[a]);
    }
    auto* volume = vtkMRMLScalarVolumeNode::SafeDownCast(
      scene->AddNewNodeByClass("vtkMRMLScalarVolumeNode", permuted ? "CT permuted" : "CT"));
    volume->SetAndObserveImageData(voxels);
    volume->SetIJKToRASMatrix(ijkToRas);
    return volume;
  }

  vtkNew<vtkMRMLScene> scene;
  vtkNew<vtkMRMLApplicationLogic> application;
  vtkNew<vtkSlicerTopoReconReconstructionLogic> logic;
  tcr::ImplicitShape torus;
  tcr::CrossSectionSet set;
  vtkMRMLTopoReconParametersNode* parameters = nullptr;
  std::vector<vtkMRMLMarkupsClosedCurveNode*> curves;
  vtkMRMLModelNode* model = nullptr;
  vtkNew<vtkPolyData> earlier;
};
} // namespace

TEST_F(TopoReconReconstructionLogic, ApplyWritesTheCommandLinesSurfaceIntoTheModel)
{
  ProgressLog progress(logic);
  ASSERT_TRUE(logic->Apply(parameters)) << parameters->GetLastMessage();
  EXPECT_EQ(parameters->GetLastStatus(), "success");
  EXPECT_EQ(parameters->GetAchievedGenus(), 1);
  EXPECT_NE(parameters->GetLastReport().find("\"genusScores\""), std::string::npos);
  vtkPolyData* surface = model->GetPolyData();
  ASSERT_NE(surface, nullptr);
  EXPECT_GT(surface->GetNumberOfPolys(), 1000);
  EXPECT_NE(model->GetDisplayNode(), nullptr) << "the model is shown";
  ASSERT_GE(progress.values.size(), 5u);
  EXPECT_EQ(progress.values.back(), 1.0);

  // The command line on the same curves saved by Slicer: the same points.
  const fs::path folder = fs::temp_directory_path() / ("toporecon-logic-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::string command = TOPORECON_CLI " reconstruct";
  for (std::size_t c = 0; c < curves.size(); ++c)
  {
    vtkNew<vtkMRMLMarkupsJsonStorageNode> storage;
    scene->AddNode(storage);
    const fs::path file = folder / ("c" + std::to_string(c) + ".mrk.json");
    storage->SetFileName(file.string().c_str());
    ASSERT_TRUE(storage->WriteData(curves[c]));
    command += " '" + file.string() + "'";
  }
  const fs::path out = folder / "torus.vtk";
  ASSERT_EQ(std::system((command + " --genus 1 --quiet -o '" + out.string() + "'").c_str()), 0);
  vtkNew<vtkPolyDataReader> reader;
  reader->SetFileName(out.string().c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), surface->GetNumberOfPolys());
  EXPECT_TRUE(point_set(reader->GetOutput()) == point_set(surface))
    << "Apply and toporecon reconstruct differ on the same curves";
  std::error_code ignored;
  fs::remove_all(folder, ignored);
}

TEST_F(TopoReconReconstructionLogic, TheCurveSmoothingOfTheParametersReachesTheReconstruction)
{
  parameters->SetCurveSmoothing(1.0);
  ASSERT_TRUE(logic->Apply(parameters)) << parameters->GetLastMessage();
  const std::string report = parameters->GetLastReport();
  EXPECT_NE(report.find("\"width\": 1.0"), std::string::npos) << report.substr(0, 600);
  EXPECT_EQ(report.find("\"curvesSmoothed\": 0"), std::string::npos) << "the curves were smoothed";
  EXPECT_EQ(parameters->GetAchievedGenus(), 1);
}

TEST_F(TopoReconReconstructionLogic, AFailureLeavesTheModelAsItWasAndSaysWhy)
{
  parameters->SetGenus(3);
  EXPECT_FALSE(logic->Apply(parameters));
  EXPECT_EQ(parameters->GetLastStatus(), "unreachable");
  EXPECT_NE(parameters->GetLastMessage().find("reachable"), std::string::npos)
    << parameters->GetLastMessage();
  EXPECT_EQ(parameters->GetAchievedGenus(), -1);
  EXPECT_NE(parameters->GetLastReport().find("\"genusScores\""), std::string::npos)
    << "the report names the genera the curves can reach, with their scores";
  EXPECT_EQ(model->GetPolyData(), earlier.GetPointer());
  EXPECT_EQ(model->GetPolyData()->GetNumberOfPoints(), 1);
}

TEST_F(TopoReconReconstructionLogic, CancelStopsTheRunAndKeepsTheModel)
{
  ProgressLog progress(logic);
  progress.cancelOnFirst = logic;
  EXPECT_FALSE(logic->Apply(parameters));
  EXPECT_EQ(parameters->GetLastStatus(), "cancelled");
  EXPECT_EQ(model->GetPolyData(), earlier.GetPointer());
}

TEST_F(TopoReconReconstructionLogic, MissingOrBadInputsAreNamed)
{
  // An output model under a transform: the world-space surface would be moved twice.
  auto* transform = scene->AddNewNodeByClass("vtkMRMLLinearTransformNode", "Shift");
  model->SetAndObserveTransformNodeID(transform->GetID());
  EXPECT_FALSE(logic->Apply(parameters));
  EXPECT_NE(parameters->GetLastMessage().find("under a transform"), std::string::npos)
    << parameters->GetLastMessage();
  model->SetAndObserveTransformNodeID(nullptr);

  curves[2]->RemoveNthControlPoint(0);
  while (curves[2]->GetNumberOfControlPoints() > 3)
  {
    curves[2]->RemoveNthControlPoint(0);
  }
  EXPECT_FALSE(logic->Apply(parameters));
  EXPECT_EQ(parameters->GetLastStatus(), "invalid-input");
  EXPECT_NE(parameters->GetLastMessage().find("Section3"), std::string::npos)
    << parameters->GetLastMessage();
  parameters->RemoveAllInputCurveNodes();
  EXPECT_FALSE(logic->Apply(parameters));
  EXPECT_NE(parameters->GetLastMessage().find("no closed curves"), std::string::npos);
  parameters->SetOutputModelNodeID(nullptr);
  EXPECT_FALSE(logic->Apply(parameters));
  EXPECT_NE(parameters->GetLastMessage().find("output model"), std::string::npos);
  EXPECT_EQ(model->GetPolyData(), earlier.GetPointer());
}

TEST_F(TopoReconReconstructionLogic, TheVolumesDirectionCosinesPlaceItsVoxels)
{
  // The same scan stored along other IJK axes, the IJK-to-RAS matrix saying so: the random walk
  // sees the same intensities at the same points, so the surface is the same.
  vtkMRMLScalarVolumeNode* straightNode = add_volume(false);
  vtkMRMLScalarVolumeNode* permutedNode = add_volume(true);
  std::string error;
  tcr::NormalisedVolume a, b;
  ASSERT_TRUE(tcr::normalised_volume(
    vtkSlicerTopoReconReconstructionLogic::VolumeInWorld(straightNode, error), a, &error)) << error;
  ASSERT_TRUE(tcr::normalised_volume(
    vtkSlicerTopoReconReconstructionLogic::VolumeInWorld(permutedNode, error), b, &error)) << error;
  double largest = 0.0;
  for (int n = 0; n < 2000; ++n)
  {
    const Eigen::Vector3d size = torus.bounds.max - torus.bounds.min;
    const std::array<double, 3> p = { torus.bounds.min.x() + (n % 13) * 0.077 * size.x(),
      torus.bounds.min.y() + (n % 17) * 0.059 * size.y(),
      torus.bounds.min.z() + (n % 19) * 0.053 * size.z() };
    largest = std::max(largest, std::abs(a.sample(p) - b.sample(p)));
  }
  EXPECT_LT(largest, 1e-12) << "the two volumes must hold the same intensities at the same points";
  parameters->SetAndObserveInputVolumeNodeID(straightNode->GetID());
  ASSERT_TRUE(logic->Apply(parameters)) << parameters->GetLastMessage();
  vtkNew<vtkPolyData> straight;
  straight->DeepCopy(model->GetPolyData());
  parameters->SetAndObserveInputVolumeNodeID(permutedNode->GetID());
  ASSERT_TRUE(logic->Apply(parameters)) << parameters->GetLastMessage();
  const double diagonal = torus.bounds.diagonal();
  const double permuted = surface_distance(model->GetPolyData(), straight);
  // And the volume does guide the walk: without it the surface is elsewhere.
  parameters->SetAndObserveInputVolumeNodeID(nullptr);
  ASSERT_TRUE(logic->Apply(parameters)) << parameters->GetLastMessage();
  const double unguided = surface_distance(model->GetPolyData(), straight);
  std::cout << "[figures] distance to the straight volume's surface: permuted "
            << permuted / diagonal << ", without the volume " << unguided / diagonal
            << " of the diagonal\n";
  EXPECT_LT(permuted, 0.002 * diagonal) << "a permuted volume with its direction cosines must give the same surface";
  EXPECT_GT(unguided, 5.0 * permuted);
}

TEST(TopoReconReconstructionLogicFigures, ThePapersVertebraeAsMarkupsGiveTheCommandLinesSurface)
{
  // The target: Apply on the vertebrae's curves as closed-curve nodes gives the command
  // line's surface in about its time. Times are printed for Docs/Slicer.md, never asserted.
  const fs::path contour = fs::path(TOPORECON_PAPER_DATA_DIR) / "vertebrae.contour";
  if (!fs::exists(contour))
  {
    GTEST_SKIP() << contour << " is absent";
  }
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_cross_sections({ contour.string() }, set, &error)) << error;
  vtkNew<vtkMRMLScene> scene;
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsClosedCurveNode>::New());
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsDisplayNode>::New());
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsJsonStorageNode>::New());
  vtkNew<vtkMRMLApplicationLogic> application;
  application->SetMRMLScene(scene);
  vtkNew<vtkSlicerTopoReconReconstructionLogic> logic;
  logic->SetMRMLScene(scene);
  auto* parameters = vtkMRMLTopoReconParametersNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLTopoReconParametersNode"));
  const fs::path folder = fs::temp_directory_path() / ("toporecon-vertebrae-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::string command = TOPORECON_CLI " reconstruct";
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    auto* curve = vtkMRMLMarkupsClosedCurveNode::SafeDownCast(
      scene->AddNewNodeByClass("vtkMRMLMarkupsClosedCurveNode"));
    for (const Eigen::Vector3d& p : set.curves[c].points)
    {
      curve->AddControlPoint(vtkVector3d(p.x(), p.y(), p.z()));
    }
    parameters->AddInputCurveNodeID(curve->GetID());
    vtkNew<vtkMRMLMarkupsJsonStorageNode> storage;
    scene->AddNode(storage);
    const fs::path file = folder / ("c" + std::to_string(c) + ".mrk.json");
    storage->SetFileName(file.string().c_str());
    ASSERT_TRUE(storage->WriteData(curve));
    command += " '" + file.string() + "'";
  }
  auto* model = scene->AddNewNodeByClass("vtkMRMLModelNode", "Vertebrae");
  parameters->SetOutputModelNodeID(model->GetID());
  parameters->SetGenus(3);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  ASSERT_TRUE(logic->Apply(parameters)) << parameters->GetLastMessage();
  const double applySeconds = std::chrono::duration<double>(Clock::now() - start).count();
  const fs::path out = folder / "vertebrae.vtk";
  const Clock::time_point cliStart = Clock::now();
  ASSERT_EQ(std::system((command + " --genus 3 --quiet -o '" + out.string() + "'").c_str()), 0);
  const double cliSeconds = std::chrono::duration<double>(Clock::now() - cliStart).count();
  vtkNew<vtkPolyDataReader> reader;
  reader->SetFileName(out.string().c_str());
  reader->Update();
  vtkPolyData* surface = vtkMRMLModelNode::SafeDownCast(model)->GetPolyData();
  EXPECT_EQ(parameters->GetAchievedGenus(), 3);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), surface->GetNumberOfPolys());
  EXPECT_TRUE(point_set(reader->GetOutput()) == point_set(surface));
  std::cout << "[figures] vertebrae, " << set.curves.size() << " curves as closed-curve nodes: Apply "
            << applySeconds << " s, toporecon reconstruct on the same curves saved by Slicer "
            << cliSeconds << " s (process start and file reading included), "
            << surface->GetNumberOfPolys() << " triangles\n";
  std::error_code ignored;
  fs::remove_all(folder, ignored);
}
