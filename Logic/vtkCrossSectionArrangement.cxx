// vtkCrossSectionArrangement: the VTK face of tcr::build_arrangement.
//
// RequestData converts the input polydata to a CrossSectionSet, validates it (repair on), builds
// the arrangement with the kernels (plane_arrangement, curve_arrangement) and converts the
// result into a viewing polydata. The C++ structure is kept for the later stages; everything
// algorithmic lives in the kernels so that the CLI and the tests call them without VTK.
#include "vtkCrossSectionArrangement.h"

#include "arrangement/cross_section_arrangement.h"
#include "io/cross_section_polydata.h"
#include "validation/validate_cross_sections.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace
{

vtkSmartPointer<vtkIntArray> int_array(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}

// The viewing polydata of an arrangement (see the class documentation for the layout).
void fill_output(const tcr::CrossSectionSet& set, const tcr::Arrangement& a, vtkPolyData* out)
{
  const tcr::PlaneArrangement& pa = a.cells;
  const tcr::CurveArrangement& ca = a.curves;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Eigen::Vector3d& p : pa.vertices)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys, lines;
  auto cell0 = int_array(vtkCrossSectionArrangement::CellId0ArrayName);
  auto cell1 = int_array(vtkCrossSectionArrangement::CellId1ArrayName);
  auto plane = int_array(vtkCrossSectionArrangement::PlaneIdArrayName);
  auto face = int_array(vtkCrossSectionArrangement::FaceIdArrayName);
  auto arc = int_array(vtkCrossSectionArrangement::ArcIdArrayName);
  auto curve = int_array(vtkCrossSectionArrangement::CurveIdArrayName);
  auto label = int_array(vtkCrossSectionArrangement::LabelArrayName);
  // vtkPolyData orders cells verts, lines, polys, strips: lines (arcs) first.
  for (std::size_t i = 0; i < ca.arcs.size(); ++i)
  {
    const tcr::Arc& r = ca.arcs[i];
    const vtkIdType first = points->GetNumberOfPoints();
    for (const Eigen::Vector3d& p : r.points)
    {
      points->InsertNextPoint(p.data());
    }
    const vtkIdType n = static_cast<vtkIdType>(r.points.size());
    lines->InsertNextCell(n + (r.closed() ? 1 : 0));
    for (vtkIdType k = 0; k < n; ++k)
    {
      lines->InsertCellPoint(first + k);
    }
    if (r.closed())
    {
      lines->InsertCellPoint(first);
    }
    cell0->InsertNextValue(pa.faces[r.face].cells[0]);
    cell1->InsertNextValue(pa.faces[r.face].cells[1]);
    plane->InsertNextValue(r.plane);
    face->InsertNextValue(r.face);
    arc->InsertNextValue(static_cast<int>(i));
    curve->InsertNextValue(r.curve);
    label->InsertNextValue(set.curves[r.curve].label);
  }
  for (std::size_t f = 0; f < pa.faces.size(); ++f)
  {
    const tcr::ArrangementFace& af = pa.faces[f];
    polys->InsertNextCell(static_cast<vtkIdType>(af.vertices.size()));
    for (int v : af.vertices)
    {
      polys->InsertCellPoint(v);
    }
    cell0->InsertNextValue(af.cells[0]);
    cell1->InsertNextValue(af.cells[1]);
    plane->InsertNextValue(af.plane);
    face->InsertNextValue(static_cast<int>(f));
    arc->InsertNextValue(-1);
    curve->InsertNextValue(-1);
    int inside = 0;
    const auto& regions = ca.faces[f].regions;
    for (const tcr::FaceRegion& r : regions)
    {
      inside += r.inside ? 1 : 0;
    }
    label->InsertNextValue(inside == 0 ? 0 : (inside == static_cast<int>(regions.size()) ? 1 : -1));
  }
  out->SetPoints(points);
  out->SetLines(lines);
  out->SetPolys(polys);
  for (vtkIntArray* array : { cell0.Get(), cell1.Get(), plane.Get(), face.Get(), arc.Get(),
         curve.Get(), label.Get() })
  {
    out->GetCellData()->AddArray(array);
  }
  vtkNew<vtkDoubleArray> volume;
  volume->SetName(vtkCrossSectionArrangement::CellVolumeArrayName);
  for (const tcr::ArrangementCell& c : pa.cells)
  {
    volume->InsertNextValue(c.volume);
  }
  out->GetFieldData()->AddArray(volume);
}

} // namespace

vtkStandardNewMacro(vtkCrossSectionArrangement);

vtkCrossSectionArrangement::vtkCrossSectionArrangement() = default;
vtkCrossSectionArrangement::~vtkCrossSectionArrangement() = default;

const tcr::Arrangement* vtkCrossSectionArrangement::GetArrangement() const
{
  return this->Result.get();
}

int vtkCrossSectionArrangement::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCrossSectionArrangement::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Result.reset();
  this->LastError.clear();
  if (!input || !output)
  {
    this->LastError = "missing input or output polydata";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }

  tcr::CrossSectionSet set;
  std::string error;
  if (!tcr::from_polydata(input, set, &error))
  {
    this->LastError = "cannot read the curves: " + error;
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  tcr::ValidationOptions vo;
  vo.crossingTolerance = this->CrossingTolerance;
  const tcr::ValidationReport report = tcr::validate_cross_sections(set, vo);
  if (!report.ok())
  {
    this->LastError = report.first_error();
    vtkErrorMacro(<< "invalid curves (" << report.errors() << " errors): " << this->LastError);
    return 0;
  }
  if (report.warnings() > 0)
  {
    vtkWarningMacro(<< report.warnings() << " repairs of the input, "
                    << report.crossingPointsInserted << " crossing points inserted");
  }

  auto result = std::make_unique<tcr::Arrangement>();
  tcr::ArrangementOptions options;
  options.margin = this->Margin;
  options.tolerance = this->Tolerance;
  try
  {
    if (!tcr::build_arrangement(set, options, *result, error))
    {
      this->LastError = error;
      vtkErrorMacro(<< "arrangement failed: " << error);
      return 0;
    }
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< "arrangement failed: " << e.what());
    return 0;
  }
  fill_output(set, *result, output);
  vtkDebugMacro(<< result->cells.cells.size() << " cells, " << result->cells.faces.size()
                << " faces, " << result->curves.arcs.size() << " arcs");
  this->Result = std::move(result);
  return 1;
}

void vtkCrossSectionArrangement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "CrossingTolerance: " << this->CrossingTolerance << "\n";
  os << indent << "Arrangement: "
     << (this->Result ? std::to_string(this->Result->cells.cells.size()) + " cells" : "none")
     << "\n";
}
