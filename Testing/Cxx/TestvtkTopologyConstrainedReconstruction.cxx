// The pipeline filter in a VTK pipeline: reader -> reconstruction, with progress, errors, abort
// and the optional volume.
#include "vtkCrossSectionReader.h"
#include "vtkTopologyConstrainedReconstruction.h"

#include "io/cross_section_polydata.h"
#include "fixtures/slice_shape.h"
#include "surfacing/surface_polydata.h"
#include "fixtures/synthetic_shapes.h"
#include "fixtures/synthetic_volume.h"

#include "pipeline_test_inputs.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <iostream>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> sliced_polydata(const std::string& shape, const std::string& spec)
{
  return tcr::to_polydata(tcr_test::generated_sections(shape, spec));
}

struct Events
{
  int errors = 0;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onError, onProgress;
  explicit Events(vtkAlgorithm* a)
  {
    onError->SetClientData(this);
    onError->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<Events*>(self)->errors;
    });
    onProgress->SetClientData(this);
    onProgress->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      static_cast<Events*>(self)->progress.push_back(*static_cast<double*>(data));
    });
    a->AddObserver(vtkCommand::ErrorEvent, onError);
    a->AddObserver(vtkCommand::ProgressEvent, onProgress);
  }
};

}

TEST(vtkTopologyConstrainedReconstruction, ReaderToSurfaceOfTheRequestedGenus)
{
  vtkNew<vtkCrossSectionReader> reader;
  reader->SetFileName(TOPORECON_RESOURCES_DIR "/Examples/torus-orthogonal.contour");
  vtkNew<vtkTopologyConstrainedReconstruction> filter;
  Events events(filter);
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetTargetGenus(1);
  filter->Update();
  ASSERT_EQ(events.errors, 0) << filter->GetLastError();
  vtkPolyData* out = filter->GetOutput();
  EXPECT_GT(out->GetNumberOfPolys(), 1000);
  EXPECT_EQ(filter->GetAchievedGenus(), 1);
  EXPECT_NE(out->GetCellData()->GetArray(tcr::kSurfaceCellIdArray), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray(tcr::kSurfaceCurveVertexArray), nullptr);
  tcr::TriangleSurface surface;
  ASSERT_TRUE(tcr::polydata_to_surface(out, surface));
  const tcr::SurfaceReport check = tcr::check_surface(surface);
  EXPECT_TRUE(check.valid(1)) << check.problem(1);
  ASSERT_FALSE(events.progress.empty());
  EXPECT_DOUBLE_EQ(events.progress.back(), 1.0);
  EXPECT_NE(std::string(filter->GetReport()).find("\"status\": \"success\""), std::string::npos);
}

TEST(vtkTopologyConstrainedReconstruction, UnreachableGenusIsAnErrorWithEmptyOutput)
{
  vtkNew<vtkTopologyConstrainedReconstruction> filter;
  Events events(filter);
  filter->SetInputData(sliced_polydata("torus", "orthogonal"));
  filter->SetTargetGenus(0);
  filter->Update();
  EXPECT_EQ(events.errors, 1);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetAchievedGenus(), -1);
  EXPECT_NE(std::string(filter->GetLastError()).find("reachable"), std::string::npos)
    << filter->GetLastError();
}

TEST(vtkTopologyConstrainedReconstruction, AbortLeavesTheOutputEmptyWithoutError)
{
  vtkNew<vtkTopologyConstrainedReconstruction> filter;
  Events events(filter);
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(filter.GetPointer());
  abort->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
    if (*static_cast<double*>(data) > 0.2)
    {
      static_cast<vtkAlgorithm*>(self)->AbortExecuteOn();
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->SetInputData(sliced_polydata("sphere", "parallel:3:z"));
  filter->Update();
  EXPECT_EQ(events.errors, 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(vtkTopologyConstrainedReconstruction, IntensityVolumeRecoversTheTorusFromSparseSlices)
{
  // Three parallel slices across a torus: with the paper's uniform weights the best genus-1
  // surface strings the four sections together around the outside; with the density volume it
  // follows the tube, so the hole in the middle is empty (paper Fig. 9). The shape prior (no
  // volume, the default) gets part of the way from the curves alone.
  std::string error;
  const tcr::ImplicitShape torus = tcr::make_shape("torus", &error);
  vtkSmartPointer<vtkImageData> volume = tcr::shape_volume(torus, 1.5, 0.1, 7, &error);
  ASSERT_TRUE(volume) << error;
  auto mean_distance = [&](vtkPolyData* surface) {
    // Mean distance of the surface's vertices from the true torus (f is a signed distance).
    double sum = 0.0;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      double p[3];
      surface->GetPoint(i, p);
      sum += std::abs(torus.f(Eigen::Vector3d(p[0], p[1], p[2])));
    }
    return sum / surface->GetNumberOfPoints();
  };
  double distance[3] = { 0, 0, 0 }; // uniform weights, the shape prior, the volume
  for (int arm = 0; arm < 3; ++arm)
  {
    vtkNew<vtkTopologyConstrainedReconstruction> filter;
    Events events(filter);
    filter->SetInputData(sliced_polydata("torus", "parallel:3:x"));
    if (arm == 0)
    {
      filter->SetShapePriorBeta(0.0);
    }
    if (arm == 2)
    {
      filter->SetIntensityData(volume);
    }
    filter->SetTargetGenus(1);
    filter->Update();
    ASSERT_EQ(events.errors, 0) << filter->GetLastError();
    distance[arm] = mean_distance(filter->GetOutput());
  }
  const std::string figures = "mean distance from the torus (mm): uniform " +
    std::to_string(distance[0]) + ", shape prior " + std::to_string(distance[1]) + ", volume " +
    std::to_string(distance[2]);
  EXPECT_LT(distance[2], 0.65 * distance[0]) << figures;
  EXPECT_LT(distance[1], 0.85 * distance[0]) << figures;
  std::cout << "[figures] " << figures << "\n";
}

TEST(vtkTopologyConstrainedReconstruction, LabelSelectsOneMaterialOfSeveral)
{
  std::string error;
  const tcr::CrossSectionSet organs = tcr::generate_labelled_cross_sections(
    { tcr::make_shape("sphere"), tcr::make_shape("torus") }, 15.0, "parallel:5:z+oblique:2:5",
    tcr::SliceOptions(), &error);
  ASSERT_TRUE(error.empty()) << error;
  vtkNew<vtkTopologyConstrainedReconstruction> filter;
  Events events(filter);
  filter->SetInputData(tcr::to_polydata(organs));
  filter->SetMeshDensity(0.08);
  filter->SetTargetGenus(1);
  // Label 0 on a two-label input: an error naming the labels.
  filter->Update();
  EXPECT_EQ(events.errors, 1);
  EXPECT_NE(std::string(filter->GetLastError()).find("labels 1 and 2"), std::string::npos)
    << filter->GetLastError();
  filter->SetLabel(3);
  filter->Update();
  EXPECT_EQ(events.errors, 2);
  EXPECT_NE(std::string(filter->GetLastError()).find("no curve has label 3"), std::string::npos)
    << filter->GetLastError();
  // Label 2, the torus.
  filter->SetLabel(2);
  filter->Update();
  EXPECT_EQ(events.errors, 2) << filter->GetLastError();
  EXPECT_EQ(filter->GetAchievedGenus(), 1);
  tcr::TriangleSurface surface;
  ASSERT_TRUE(tcr::polydata_to_surface(filter->GetOutput(), surface));
  for (const Eigen::Vector3d& x : surface.points)
  {
    ASSERT_GT(x.x(), 0.0) << "only the torus, which stands right of the sphere";
  }
}

namespace
{
// The number after "tiles" in the report's blendedLevels object, -1 when absent.
int blended_tiles(const std::string& report)
{
  const std::size_t section = report.find("\"blendedLevels\"");
  const std::size_t key = section == std::string::npos ? section : report.find("\"tiles\":", section);
  return key == std::string::npos ? -1 : std::stoi(report.substr(key + 8));
}
} // namespace

// LevelInset reaches the surfacing: the torus on 8 oblique planes has a tube short of 0.5 in
// a large cell (nearly pinched at the paper's level); 0 gives the paper's levels.
TEST(vtkTopologyConstrainedReconstruction, LevelInsetZeroGivesThePapersLevels)
{
  const vtkSmartPointer<vtkPolyData> curves = sliced_polydata("torus", "oblique:8:1");
  int tiles[2] = { -1, -1 };
  for (const double inset : { 0.25, 0.0 })
  {
    vtkNew<vtkTopologyConstrainedReconstruction> filter;
    Events events(filter);
    filter->SetInputData(curves);
    filter->SetTargetGenus(1);
    EXPECT_DOUBLE_EQ(filter->GetLevelInset(), 0.25) << "the default";
    filter->SetLevelInset(inset);
    filter->SetShapePriorBeta(0.0); // the paper's uniform walk, whose tube there is short of 0.5
    filter->Update();
    ASSERT_EQ(events.errors, 0) << filter->GetLastError();
    EXPECT_EQ(filter->GetAchievedGenus(), 1);
    tiles[inset > 0.0 ? 0 : 1] = blended_tiles(filter->GetReport());
  }
  EXPECT_GE(tiles[0], 1);
  EXPECT_EQ(tiles[1], 0);
}
