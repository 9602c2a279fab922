// The VTK filter: circles of a sphere on crossing planes in, faces and arcs with named arrays out.
#include "arrangement/cross_section_arrangement.h"
#include "io/cross_section_polydata.h"
#include "validation/validate_cross_sections.h"
#include "vtkCrossSectionArrangement.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace
{

void add_circle(tcr::CrossSectionSet& set, const Eigen::Vector3d& normal, double radius,
  double offset, int n)
{
  tcr::Plane p;
  p.normal = normal.normalized();
  p.origin = offset * p.normal;
  set.planes.push_back(p);
  Eigen::Vector3d u, v;
  tcr::plane_basis(p.normal, u, v);
  tcr::Curve c;
  c.plane = static_cast<int>(set.planes.size()) - 1;
  for (int i = 0; i < n; ++i)
  {
    const double t = 0.2 + 2 * M_PI * i / n;
    c.points.push_back(p.origin + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  set.curves.push_back(c);
}

struct ErrorCounter
{
  int errors = 0;
  static void callback(vtkObject*, unsigned long, void* self, void*)
  {
    static_cast<ErrorCounter*>(self)->errors++;
  }
};

vtkIntArray* int_array(vtkPolyData* pd, const char* name)
{
  return vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray(name));
}

} // namespace

TEST(vtkCrossSectionArrangement, ThreeOrthogonalCircles)
{
  tcr::CrossSectionSet set;
  set.labelsExplicit = true;
  add_circle(set, Eigen::Vector3d::UnitX(), 1.0, 0.0, 40);
  add_circle(set, Eigen::Vector3d::UnitY(), 1.0, 0.0, 40);
  add_circle(set, Eigen::Vector3d::UnitZ(), 1.0, 0.0, 40);
  vtkNew<vtkCrossSectionArrangement> filter;
  ErrorCounter counter;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&ErrorCounter::callback);
  cb->SetClientData(&counter);
  filter->AddObserver(vtkCommand::ErrorEvent, cb);
  filter->SetInputData(tcr::to_polydata(set));
  filter->Update();
  ASSERT_EQ(counter.errors, 0) << filter->GetLastError();
  const tcr::Arrangement* a = filter->GetArrangement();
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->cells.cells.size(), 8u);
  EXPECT_EQ(a->curves.arcs.size(), 12u);

  vtkPolyData* out = filter->GetOutput();
  const vtkIdType faces = static_cast<vtkIdType>(a->cells.faces.size());
  EXPECT_EQ(out->GetNumberOfPolys(), faces);
  EXPECT_EQ(out->GetNumberOfLines(), 12);
  for (const char* name : { vtkCrossSectionArrangement::CellId0ArrayName,
         vtkCrossSectionArrangement::CellId1ArrayName,
         vtkCrossSectionArrangement::PlaneIdArrayName, vtkCrossSectionArrangement::FaceIdArrayName,
         vtkCrossSectionArrangement::ArcIdArrayName, vtkCrossSectionArrangement::CurveIdArrayName,
         vtkCrossSectionArrangement::LabelArrayName })
  {
    vtkIntArray* arr = int_array(out, name);
    ASSERT_NE(arr, nullptr) << name;
    EXPECT_EQ(arr->GetNumberOfTuples(), out->GetNumberOfCells()) << name;
  }
  vtkIntArray* arc = int_array(out, vtkCrossSectionArrangement::ArcIdArrayName);
  vtkIntArray* plane = int_array(out, vtkCrossSectionArrangement::PlaneIdArrayName);
  vtkIntArray* c0 = int_array(out, vtkCrossSectionArrangement::CellId0ArrayName);
  vtkIntArray* c1 = int_array(out, vtkCrossSectionArrangement::CellId1ArrayName);
  vtkIntArray* label = int_array(out, vtkCrossSectionArrangement::LabelArrayName);
  std::map<int, int> boxSides, mixedFaces;
  for (vtkIdType i = 0; i < out->GetNumberOfCells(); ++i)
  {
    if (arc->GetValue(i) >= 0)
    {
      EXPECT_EQ(out->GetCellType(i), VTK_POLY_LINE);
      EXPECT_GE(c0->GetValue(i), 0);
      EXPECT_GE(c1->GetValue(i), 0);
      EXPECT_EQ(label->GetValue(i), 1);
      continue;
    }
    const int type = out->GetCellType(i); // vtkPolyData reports 3 and 4 corners specially
    EXPECT_TRUE(type == VTK_POLYGON || type == VTK_QUAD || type == VTK_TRIANGLE) << type;
    if (plane->GetValue(i) < 0)
    {
      boxSides[plane->GetValue(i)]++;
      EXPECT_EQ(c1->GetValue(i), -1);
      EXPECT_EQ(label->GetValue(i), 0) << "the box is outside";
    }
    else
    {
      EXPECT_NE(c0->GetValue(i), c1->GetValue(i));
      mixedFaces[label->GetValue(i)]++;
    }
  }
  EXPECT_EQ(boxSides.size(), 6u);
  for (const auto& s : boxSides)
  {
    EXPECT_EQ(s.second, 4) << "box side " << s.first << " is cut into quarters";
  }
  EXPECT_EQ(mixedFaces[-1], 12) << "every quarter face is cut by its arc";
  vtkDoubleArray* volume = vtkDoubleArray::SafeDownCast(
    out->GetFieldData()->GetArray(vtkCrossSectionArrangement::CellVolumeArrayName));
  ASSERT_NE(volume, nullptr);
  ASSERT_EQ(volume->GetNumberOfTuples(), 8);
  double sum = 0.0;
  for (vtkIdType i = 0; i < 8; ++i)
  {
    sum += volume->GetValue(i);
  }
  EXPECT_NEAR(sum, a->cells.box_volume(), 1e-9 * sum);
  // The filter validated a copy (inserting the crossing points); do the same to compare.
  ASSERT_TRUE(tcr::validate_cross_sections(set).ok());
  EXPECT_EQ(tcr::check_arrangement(set, *a), "");
}

TEST(vtkCrossSectionArrangement, MarginAndInvalidInput)
{
  tcr::CrossSectionSet set;
  set.labelsExplicit = true;
  add_circle(set, Eigen::Vector3d::UnitZ(), 1.0, 0.0, 30);
  vtkNew<vtkCrossSectionArrangement> filter;
  filter->SetMargin(0.5);
  EXPECT_DOUBLE_EQ(filter->GetMargin(), 0.5);
  filter->SetMargin(100.0);
  EXPECT_DOUBLE_EQ(filter->GetMargin(), 10.0); // clamped
  filter->SetMargin(0.1);
  filter->SetInputData(tcr::to_polydata(set));
  filter->Update();
  ASSERT_NE(filter->GetArrangement(), nullptr);
  const tcr::PlaneArrangement& pa = filter->GetArrangement()->cells;
  // The curves span [-1, 1]^2 x {0}: diagonal 2 sqrt(2), margin 0.1 of it.
  EXPECT_NEAR(pa.boxMax.x(), 1.0 + 0.2 * std::sqrt(2.0), 1e-2);
  EXPECT_EQ(pa.cells.size(), 2u);

  // Curves on crossing planes that disagree on their common line: an error, no arrangement.
  tcr::CrossSectionSet bad;
  bad.labelsExplicit = true;
  add_circle(bad, Eigen::Vector3d::UnitZ(), 1.0, 0.0, 30);
  add_circle(bad, Eigen::Vector3d::UnitX(), 0.4, 0.0, 30);
  vtkNew<vtkCrossSectionArrangement> f2;
  ErrorCounter counter;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&ErrorCounter::callback);
  cb->SetClientData(&counter);
  f2->AddObserver(vtkCommand::ErrorEvent, cb);
  f2->SetInputData(tcr::to_polydata(bad));
  f2->Update();
  EXPECT_GT(counter.errors, 0);
  EXPECT_EQ(f2->GetArrangement(), nullptr);
  EXPECT_FALSE(f2->GetLastError().empty());
}
