// vtkRandomWalkIndicator on a tetrahedral lattice of the unit cube, built in code.
#include "vtkRandomWalkIndicator.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>

namespace
{
constexpr int N = 6; // lattice cells per side

int vid(int i, int j, int k)
{
  return i + (N + 1) * (j + (N + 1) * k);
}

// The unit cube split into N^3 voxels of six tetrahedra each (Kuhn: around the main diagonal),
// which is symmetric under the inversion through the centre. Seeds: 1 on x = 0, 0 on x = 1.
vtkSmartPointer<vtkUnstructuredGrid> lattice()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkIntArray> seed;
  seed->SetName(vtkRandomWalkIndicator::SeedLabelArrayName);
  for (int k = 0; k <= N; ++k)
  {
    for (int j = 0; j <= N; ++j)
    {
      for (int i = 0; i <= N; ++i)
      {
        points->InsertNextPoint(double(i) / N, double(j) / N, double(k) / N);
        seed->InsertNextValue(i == 0 ? 1 : (i == N ? 0 : -1));
      }
    }
  }
  grid->SetPoints(points);
  grid->GetPointData()->AddArray(seed);
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < N; ++k)
  {
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i)
      {
        for (const auto& p : perms)
        {
          int c[3] = { i, j, k };
          vtkIdType tet[4];
          tet[0] = vid(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[p[s]];
            tet[s + 1] = vid(c[0], c[1], c[2]);
          }
          grid->InsertNextCell(VTK_TETRA, 4, tet);
        }
      }
    }
  }
  return grid;
}

struct ErrorCounter
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> callback;
  explicit ErrorCounter(vtkObject* o)
  {
    callback->SetClientData(this);
    callback->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { ++static_cast<ErrorCounter*>(self)->errors; });
    o->AddObserver(vtkCommand::ErrorEvent, callback);
  }
};

double mean_left(vtkUnstructuredGrid* out)
{
  vtkDataArray* f = out->GetPointData()->GetArray(vtkRandomWalkIndicator::ProbabilityArrayName);
  double sum = 0;
  int n = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    if (p[0] > 0 && p[0] < 0.5)
    {
      sum += f->GetComponent(i, 0);
      ++n;
    }
  }
  return sum / n;
}
}

TEST(vtkRandomWalkIndicator, UniformWeightsGiveASymmetricHarmonicIndicator)
{
  vtkNew<vtkRandomWalkIndicator> filter;
  ErrorCounter errors(filter);
  filter->SetInputData(lattice());
  filter->Update();
  ASSERT_EQ(errors.errors, 0);
  vtkUnstructuredGrid* out = filter->GetOutput();
  vtkDataArray* f = out->GetPointData()->GetArray(vtkRandomWalkIndicator::ProbabilityArrayName);
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->GetNumberOfTuples(), out->GetNumberOfPoints());
  for (int k = 0; k <= N; ++k)
  {
    for (int j = 0; j <= N; ++j)
    {
      for (int i = 0; i <= N; ++i)
      {
        const double v = f->GetComponent(vid(i, j, k), 0);
        if (i == 0 || i == N)
        {
          EXPECT_EQ(v, i == 0 ? 1.0 : 0.0) << "a seed lost its label";
          continue;
        }
        EXPECT_GT(v, 0.0);
        EXPECT_LT(v, 1.0);
        // The lattice is symmetric under inversion through the centre, which swaps the seeds.
        EXPECT_NEAR(v + f->GetComponent(vid(N - i, N - j, N - k), 0), 1.0, 1e-9);
        // The walker is likelier to reach x = 0 the closer it starts to it.
        if (i + 1 < N)
        {
          EXPECT_GT(v, f->GetComponent(vid(i + 1, j, k), 0));
        }
      }
    }
  }
}

TEST(vtkRandomWalkIndicator, AnIntensityEdgeHoldsTheWalkerBackMoreAsBetaGrows)
{
  // A volume that is dark for x < 0.5 and bright beyond: the edge separates the seeds.
  vtkNew<vtkImageData> image;
  image->SetDimensions(21, 5, 5);
  image->SetSpacing(0.05, 0.25, 0.25);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  for (int k = 0; k < 5; ++k)
  {
    for (int j = 0; j < 5; ++j)
    {
      for (int i = 0; i < 21; ++i)
      {
        *static_cast<unsigned short*>(image->GetScalarPointer(i, j, k)) = i <= 10 ? 100 : 900;
      }
    }
  }
  double previous = -1.0;
  for (double beta : { 0.0, 10.0, 100.0 })
  {
    vtkNew<vtkRandomWalkIndicator> filter;
    ErrorCounter errors(filter);
    filter->SetInputData(lattice());
    filter->SetIntensityData(image);
    filter->SetBeta(beta);
    filter->Update();
    ASSERT_EQ(errors.errors, 0);
    ASSERT_NE(filter->GetOutput()->GetPointData()->GetArray("Intensity"), nullptr);
    const double left = mean_left(filter->GetOutput());
    EXPECT_GT(left, previous) << "beta " << beta;
    previous = left;
  }
  EXPECT_GT(previous, 0.95);
}

TEST(vtkRandomWalkIndicator, BadInputIsAnError)
{
  {
    vtkSmartPointer<vtkUnstructuredGrid> grid = lattice();
    grid->GetPointData()->RemoveArray(vtkRandomWalkIndicator::SeedLabelArrayName);
    vtkNew<vtkRandomWalkIndicator> filter;
    ErrorCounter errors(filter);
    filter->SetInputData(grid);
    filter->Update();
    EXPECT_EQ(errors.errors, 1);
  }
  {
    vtkSmartPointer<vtkUnstructuredGrid> grid = lattice();
    vtkIdType tri[3] = { 0, 1, 2 };
    grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
    vtkNew<vtkRandomWalkIndicator> filter;
    ErrorCounter errors(filter);
    filter->SetInputData(grid);
    filter->Update();
    EXPECT_EQ(errors.errors, 1);
  }
  {
    // A vertex that no edge joins to a seed has no probability.
    vtkSmartPointer<vtkUnstructuredGrid> grid = lattice();
    grid->GetPoints()->InsertNextPoint(5, 5, 5);
    vtkIntArray::SafeDownCast(grid->GetPointData()->GetArray("SeedLabel"))->InsertNextValue(-1);
    vtkNew<vtkRandomWalkIndicator> filter;
    ErrorCounter errors(filter);
    filter->SetInputData(grid);
    filter->Update();
    EXPECT_EQ(errors.errors, 1);
  }
}
