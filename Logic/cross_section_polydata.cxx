/*
 * CrossSectionSet <-> vtkPolyData, and .vtp/.vtk files (see cross_section_polydata.h for the
 * layout). VTK reports problems through vtkErrorMacro on the reader or writer; an observer on
 * ErrorEvent/WarningEvent (and on the XML parser) turns them into our error string, because
 * library code must not print, and an observed error is not shown in the output window.
 */
#include "cross_section_polydata.h"

#include "file_utilities.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace tcr
{

namespace
{

// Relative to the bounding-box diagonal: ends of a polyline closer than this are one point.
constexpr double kClosingTolerance = 1e-6;

// Collects the text of VTK error (and warning) events of the objects it observes.
class MessageCatcher
{
public:
  MessageCatcher()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(&MessageCatcher::Callback);
  }
  void observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  vtkCommand* command() { return this->Command; }
  std::string Errors;
  std::string Warnings;

private:
  static void Callback(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto* self = static_cast<MessageCatcher*>(client);
    std::string text = data ? static_cast<const char*>(data) : "";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    std::string& target = event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings;
    target += (target.empty() ? "" : "; ") + text;
  }
  vtkNew<vtkCallbackCommand> Command;
};

void set_error(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
}

// Integer value of a cell's tuple in a data array of any type; false when not an integer.
bool integer_value(vtkDataArray* array, vtkIdType id, int& value)
{
  const double x = array->GetComponent(id, 0);
  if (!std::isfinite(x) || x != std::floor(x) || std::abs(x) > 2e9)
  {
    return false;
  }
  value = static_cast<int>(x);
  return true;
}

struct CellCurve
{
  vtkIdType cell = 0;
  std::vector<Eigen::Vector3d> points;
};

// The closed curves of the lines and polygons, in cell order, with their cell ids.
bool collect_curves(vtkPolyData* polydata, const std::string& source,
  std::vector<CellCurve>& curves, std::string* error, std::vector<std::string>* warnings)
{
  double bounds[6];
  polydata->GetBounds(bounds);
  const double diagonal = polydata->GetNumberOfPoints() > 0
    ? std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
        (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
        (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]))
    : 0.0;
  const double tolerance = kClosingTolerance * diagonal;
  const vtkIdType verts = polydata->GetNumberOfVerts();
  const vtkIdType lines = polydata->GetNumberOfLines();
  const vtkIdType strips = polydata->GetNumberOfStrips();
  if (warnings && verts > 0)
  {
    warnings->push_back(source + ": " + std::to_string(verts) + " vertex cell(s) ignored");
  }
  if (warnings && strips > 0)
  {
    warnings->push_back(source + ": " + std::to_string(strips) + " triangle strip(s) ignored");
  }
  vtkPoints* points = polydata->GetPoints();
  vtkNew<vtkIdList> ids;
  auto point = [points](vtkIdType id) {
    double x[3];
    points->GetPoint(id, x);
    return Eigen::Vector3d(x[0], x[1], x[2]);
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkCellArray* cells = pass == 0 ? polydata->GetLines() : polydata->GetPolys();
    const vtkIdType first = pass == 0 ? verts : verts + lines;
    if (!cells)
    {
      continue;
    }
    for (vtkIdType k = 0; k < cells->GetNumberOfCells(); ++k)
    {
      cells->GetCellAtId(k, ids);
      const vtkIdType cell = first + k;
      const std::string name = source + ", cell " + std::to_string(cell);
      CellCurve curve;
      curve.cell = cell;
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        const vtkIdType id = ids->GetId(i);
        if (id < 0 || id >= polydata->GetNumberOfPoints())
        {
          set_error(error, name + ": point id " + std::to_string(id) + " out of range");
          return false;
        }
        curve.points.push_back(point(id));
      }
      const vtkIdType n = ids->GetNumberOfIds();
      const bool repeated = n > 1 &&
        (ids->GetId(0) == ids->GetId(n - 1) ||
          (curve.points.front() - curve.points.back()).norm() <= tolerance);
      if (repeated)
      {
        curve.points.pop_back();
      }
      else if (pass == 0)
      {
        std::ostringstream s;
        s << name << ": an open polyline of " << n << " points: its ends are "
          << (n > 0 ? (curve.points.front() - curve.points.back()).norm() : 0.0)
          << " apart (closing tolerance " << tolerance << "); cross-sections must be closed "
          << "curves: repeat the first point at the end or use a polygon cell";
        set_error(error, s.str());
        return false;
      }
      if (curve.points.size() < 3)
      {
        set_error(error, name + ": " + std::to_string(curve.points.size()) +
          " distinct points; a closed curve needs at least 3");
        return false;
      }
      for (std::size_t i = 0; i < curve.points.size(); ++i)
      {
        if (!curve.points[i].allFinite())
        {
          set_error(error, name + ", point " + std::to_string(i) + ": not finite");
          return false;
        }
      }
      curves.push_back(std::move(curve));
    }
  }
  return true;
}

vtkDataArray* plane_array(vtkPolyData* polydata, const char* name, vtkIdType tuples)
{
  vtkFieldData* field = polydata->GetFieldData();
  vtkDataArray* array = field ? field->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfComponents() != 3 || array->GetNumberOfTuples() != tuples)
  {
    return nullptr;
  }
  return array;
}

} // namespace

vtkSmartPointer<vtkPolyData> to_polydata(const CrossSectionSet& set)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(static_cast<vtkIdType>(set.vertex_count()));
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> planeIds;
  planeIds->SetName(kPlaneIdArray);
  vtkNew<vtkIntArray> labels;
  labels->SetName(kLabelArray);
  std::vector<vtkIdType> cell;
  for (const Curve& curve : set.curves)
  {
    cell.clear();
    for (const Eigen::Vector3d& x : curve.points)
    {
      cell.push_back(points->InsertNextPoint(x.x(), x.y(), x.z()));
    }
    if (!cell.empty())
    {
      cell.push_back(cell.front());
    }
    lines->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    planeIds->InsertNextValue(curve.plane);
    labels->InsertNextValue(curve.label);
  }
  vtkNew<vtkDoubleArray> origins;
  origins->SetName(kPlaneOriginArray);
  origins->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName(kPlaneNormalArray);
  normals->SetNumberOfComponents(3);
  for (const Plane& plane : set.planes)
  {
    origins->InsertNextTuple3(plane.origin.x(), plane.origin.y(), plane.origin.z());
    normals->InsertNextTuple3(plane.normal.x(), plane.normal.y(), plane.normal.z());
  }
  vtkNew<vtkIntArray> labelsExplicit;
  labelsExplicit->SetName(kLabelsExplicitArray);
  labelsExplicit->InsertNextValue(set.labelsExplicit ? 1 : 0);

  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetLines(lines);
  polydata->GetCellData()->AddArray(planeIds);
  polydata->GetCellData()->AddArray(labels);
  polydata->GetFieldData()->AddArray(origins);
  polydata->GetFieldData()->AddArray(normals);
  polydata->GetFieldData()->AddArray(labelsExplicit);
  return polydata;
}

bool has_cross_section_arrays(vtkPolyData* polydata)
{
  return polydata && polydata->GetCellData()->GetArray(kPlaneIdArray) != nullptr;
}

bool polydata_curves(vtkPolyData* polydata, const std::string& source,
  std::vector<LooseCurve>& curves, std::string* error, std::vector<std::string>* warnings)
{
  if (!polydata)
  {
    set_error(error, source + ": no polydata");
    return false;
  }
  std::vector<CellCurve> cells;
  if (!collect_curves(polydata, source, cells, error, warnings))
  {
    return false;
  }
  for (CellCurve& c : cells)
  {
    LooseCurve curve;
    curve.name = source + ", cell " + std::to_string(c.cell);
    curve.points = std::move(c.points);
    curves.push_back(std::move(curve));
  }
  return true;
}

bool from_polydata(vtkPolyData* polydata, CrossSectionSet& set, std::string* error,
  std::vector<std::string>* warnings, const std::string& source,
  const PlaneGroupingOptions& options)
{
  if (!polydata)
  {
    set_error(error, source + ": no polydata");
    return false;
  }
  CrossSectionSet result;
  result.source = source;
  if (!has_cross_section_arrays(polydata))
  {
    std::vector<LooseCurve> curves;
    if (!polydata_curves(polydata, source, curves, error, warnings) ||
      !group_curves_by_plane(curves, result, error, options))
    {
      return false;
    }
    result.labelsExplicit = false;
    set = std::move(result);
    return true;
  }

  std::vector<CellCurve> cells;
  if (!collect_curves(polydata, source, cells, error, warnings))
  {
    return false;
  }
  vtkDataArray* planeIds = polydata->GetCellData()->GetArray(kPlaneIdArray);
  vtkDataArray* labels = polydata->GetCellData()->GetArray(kLabelArray);
  int planeCount = 0;
  for (const CellCurve& c : cells)
  {
    const std::string name = source + ", cell " + std::to_string(c.cell);
    Curve curve;
    if (!integer_value(planeIds, c.cell, curve.plane) || curve.plane < 0)
    {
      set_error(error, name + ": " + kPlaneIdArray + " " +
        std::to_string(planeIds->GetComponent(c.cell, 0)) + " is not a plane index");
      return false;
    }
    if (labels && (!integer_value(labels, c.cell, curve.label) || curve.label <= 0))
    {
      set_error(error, name + ": " + kLabelArray + " " +
        std::to_string(labels->GetComponent(c.cell, 0)) + " is not a positive material label");
      return false;
    }
    planeCount = std::max(planeCount, curve.plane + 1);
    curve.points = c.points;
    result.curves.push_back(std::move(curve));
  }

  vtkFieldData* field = polydata->GetFieldData();
  vtkDataArray* anyOrigins = field ? field->GetArray(kPlaneOriginArray) : nullptr;
  const vtkIdType stated = anyOrigins ? anyOrigins->GetNumberOfTuples() : 0;
  vtkDataArray* origins = plane_array(polydata, kPlaneOriginArray, stated);
  vtkDataArray* normals = plane_array(polydata, kPlaneNormalArray, stated);
  if (origins && normals)
  {
    if (stated < planeCount)
    {
      set_error(error, source + ": a curve is on plane " + std::to_string(planeCount - 1) +
        " but " + kPlaneOriginArray + " holds only " + std::to_string(stated) + " planes");
      return false;
    }
    for (vtkIdType p = 0; p < stated; ++p)
    {
      Plane plane;
      double o[3], n[3];
      origins->GetTuple(p, o);
      normals->GetTuple(p, n);
      plane.origin = Eigen::Vector3d(o[0], o[1], o[2]);
      plane.normal = Eigen::Vector3d(n[0], n[1], n[2]);
      if (!plane.origin.allFinite() || !plane.normal.allFinite() || plane.normal.norm() == 0.0)
      {
        set_error(error, source + ": plane " + std::to_string(p) +
          ": non-finite origin or zero normal in the field data");
        return false;
      }
      plane.normal.normalize();
      result.planes.push_back(plane);
    }
  }
  else
  {
    // Plane ids without plane arrays (edited elsewhere): fit each plane to its curves.
    std::vector<std::vector<Eigen::Vector3d>> points(planeCount);
    for (const Curve& c : result.curves)
    {
      points[c.plane].insert(points[c.plane].end(), c.points.begin(), c.points.end());
    }
    for (int p = 0; p < planeCount; ++p)
    {
      if (points[p].empty())
      {
        set_error(error, source + ": plane " + std::to_string(p) + " has no curves and the " +
          "field data has no " + kPlaneOriginArray + "/" + kPlaneNormalArray + " to define it");
        return false;
      }
      result.planes.push_back(fit_plane(points[p]));
    }
    if (warnings)
    {
      warnings->push_back(source + ": no " + std::string(kPlaneOriginArray) + "/" +
        kPlaneNormalArray + " field data; planes fitted to their curves");
    }
  }
  vtkDataArray* labelsExplicit = field ? field->GetArray(kLabelsExplicitArray) : nullptr;
  result.labelsExplicit = labelsExplicit && labelsExplicit->GetNumberOfTuples() > 0
    ? labelsExplicit->GetComponent(0, 0) != 0.0
    : labels != nullptr;
  set = std::move(result);
  return true;
}

vtkSmartPointer<vtkPolyData> read_polydata_file(const std::string& path, std::string* error)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    set_error(error, path + ": " +
        (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
    return nullptr;
  }
  const std::string extension = file_format_extension(path);
  MessageCatcher catcher;
  vtkSmartPointer<vtkPolyData> output;
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    catcher.observe(reader);
    catcher.observe(reader->GetExecutive()); // "returned failure for request"
    reader->SetParserErrorObserver(catcher.command());
    reader->SetFileName(path.c_str());
    reader->Update();
    output = reader->GetOutput();
    if (reader->GetErrorCode() != 0 && catcher.Errors.empty())
    {
      catcher.Errors = "cannot read the file";
    }
  }
  else if (extension == ".vtk")
  {
    vtkNew<vtkPolyDataReader> reader;
    catcher.observe(reader);
    catcher.observe(reader->GetExecutive());
    reader->SetFileName(path.c_str());
    if (!reader->IsFilePolyData())
    {
      set_error(error, path + ": not a legacy VTK polydata file" +
          (catcher.Errors.empty() ? std::string() : " (" + catcher.Errors + ")"));
      return nullptr;
    }
    reader->Update();
    output = reader->GetOutput();
  }
  else
  {
    set_error(error, path + ": not a .vtp or .vtk file");
    return nullptr;
  }
  if (!catcher.Errors.empty() || !output)
  {
    set_error(error, path + ": " + (catcher.Errors.empty() ? "no output" : catcher.Errors));
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(output);
  return copy;
}

bool write_polydata_file(vtkPolyData* polydata, const std::string& path, std::string* error)
{
  if (!polydata)
  {
    set_error(error, path + ": no polydata to write");
    return false;
  }
  const std::string extension = file_format_extension(path);
  if (extension != ".vtp" && extension != ".vtk")
  {
    set_error(error, path + ": not a .vtp or .vtk file name");
    return false;
  }
  return write_file_atomically(path,
    [&](const std::string& temporary, std::string* message) {
      MessageCatcher catcher;
      int ok = 0;
      if (extension == ".vtp")
      {
        vtkNew<vtkXMLPolyDataWriter> writer;
        catcher.observe(writer);
        catcher.observe(writer->GetExecutive());
        writer->SetFileName(temporary.c_str());
        writer->SetInputData(polydata);
        ok = writer->Write();
      }
      else
      {
        vtkNew<vtkPolyDataWriter> writer;
        catcher.observe(writer);
        catcher.observe(writer->GetExecutive());
        writer->SetFileName(temporary.c_str());
        writer->SetFileTypeToBinary(); // ASCII legacy files round doubles
        writer->SetInputData(polydata);
        ok = writer->Write();
      }
      if (!ok || !catcher.Errors.empty())
      {
        *message = path + ": " + (catcher.Errors.empty() ? "write failed" : catcher.Errors);
        return false;
      }
      return true;
    },
    error);
}

} // namespace tcr
