#include "surfacing/surface_polydata.h"

#include "core/file_utilities.h"

#include <vtkCellArray.h>
#include <vtkCompositeDataSet.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkFieldData.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLMultiBlockDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdlib.h>

namespace tcr
{

vtkSmartPointer<vtkPolyData> surface_to_polydata(const GluedSurface& s)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(s.surface.points.size()));
  for (std::size_t i = 0; i < s.surface.points.size(); ++i)
  {
    const Eigen::Vector3d& p = s.surface.points[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(s.surface.triangles.size()),
    3 * static_cast<vtkIdType>(s.surface.triangles.size()));
  for (const std::array<int, 3>& t : s.surface.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  auto int_array = [](const char* name, const std::vector<int>& values, vtkIdType n) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      a->SetValue(i, static_cast<std::size_t>(i) < values.size() ? values[i] : -1);
    }
    return a;
  };
  const vtkIdType nt = static_cast<vtkIdType>(s.surface.triangles.size());
  out->GetCellData()->AddArray(int_array(kSurfaceCellIdArray, s.triangleCell, nt));
  out->GetCellData()->AddArray(int_array(kSurfaceContourIdArray, s.triangleContour, nt));
  vtkNew<vtkUnsignedCharArray> curve;
  curve->SetName(kSurfaceCurveVertexArray);
  curve->SetNumberOfTuples(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    curve->SetValue(i, static_cast<std::size_t>(i) < s.curveVertex.size() && s.curveVertex[i] ? 1 : 0);
  }
  out->GetPointData()->AddArray(curve);
  return out;
}

bool polydata_to_surface(vtkPolyData* polydata, TriangleSurface& surface, std::string* error)
{
  if (!polydata)
  {
    if (error)
    {
      *error = "no surface";
    }
    return false;
  }
  TriangleSurface s;
  s.points.resize(static_cast<std::size_t>(polydata->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < polydata->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polydata->GetPoint(i, p);
    s.points[i] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = polydata->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    if (ids->GetNumberOfIds() != 3)
    {
      if (error)
      {
        *error = "the surface has a polygon with " + std::to_string(ids->GetNumberOfIds()) +
          " points; only triangles are supported";
      }
      return false;
    }
    s.triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
      static_cast<int>(ids->GetId(2)) });
  }
  surface = std::move(s);
  return true;
}

bool can_write_surface(const std::string& path)
{
  const std::string ext = file_format_extension(path);
  return ext == ".vtp" || ext == ".vtk" || ext == ".stl" || ext == ".ply" || ext == ".obj";
}

bool write_surface_file(vtkPolyData* polydata, const std::string& path, std::string* error)
{
  const std::string ext = file_format_extension(path);
  if (!can_write_surface(path))
  {
    if (error)
    {
      *error = path + ": cannot write this format; use .vtp, .vtk, .stl, .ply or .obj";
    }
    return false;
  }
  // Our coordinates are RAS; every format gets the mark 3D Slicer reads (vtkMRMLModelStorageNode:
  // "SPACE" in the field data of XML files, "SPACE=RAS" in the header or comments of the
  // others). Without it Slicer takes a model file to be LPS and shows it mirrored.
  const char* const space = "SPACE=RAS";
  return write_file_atomically(
    path,
    [&](const std::string& temporary, std::string* message) {
      int ok = 0;
      if (ext == ".vtp")
      {
        vtkNew<vtkPolyData> marked;
        marked->ShallowCopy(polydata);
        vtkNew<vtkFieldData> fields;
        fields->DeepCopy(polydata->GetFieldData());
        vtkNew<vtkStringArray> system;
        system->SetName("SPACE");
        system->InsertNextValue("RAS");
        fields->AddArray(system);
        marked->SetFieldData(fields);
        vtkNew<vtkXMLPolyDataWriter> w;
        w->SetInputData(marked);
        w->SetFileName(temporary.c_str());
        w->SetDataModeToAppended();
        w->SetCompressorTypeToZLib();
        ok = w->Write();
      }
      else if (ext == ".vtk")
      {
        vtkNew<vtkPolyDataWriter> w;
        w->SetInputData(polydata);
        w->SetFileName(temporary.c_str());
        w->SetHeader(space);
        w->SetFileTypeToBinary();
        ok = w->Write();
      }
      else if (ext == ".stl")
      {
        vtkNew<vtkSTLWriter> w;
        w->SetInputData(polydata);
        w->SetFileName(temporary.c_str());
        w->SetHeader(space);
        w->SetFileTypeToBinary();
        ok = w->Write();
      }
      else if (ext == ".ply")
      {
        vtkNew<vtkPLYWriter> w;
        w->SetInputData(polydata);
        w->SetFileName(temporary.c_str());
        w->AddComment(space);
        w->SetFileTypeToBinary();
        ok = w->Write();
      }
      else
      {
        vtkNew<vtkOBJWriter> w;
        w->SetInputData(polydata);
        w->SetFileName(temporary.c_str());
        ok = w->Write();
        if (ok == 1)
        {
          // VTK's OBJ writer takes no comment: the mark goes in front of its first line.
          std::ifstream in(temporary, std::ios::binary);
          const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
          in.close();
          std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
          out << "# " << space << "\n" << body;
          out.close();
          ok = out ? 1 : 0;
        }
      }
      std::error_code ec;
      if (ok != 1 || !std::filesystem::exists(temporary, ec) ||
        std::filesystem::file_size(temporary, ec) == 0)
      {
        *message = path + ": the VTK writer failed (disk full or no permission?)";
        return false;
      }
      return true;
    },
    error);
}

bool write_surface_blocks(
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& blocks,
  const std::string& path, std::string* error)
{
  namespace fs = std::filesystem;
  auto fail = [&](const std::string& message) {
    if (error)
    {
      *error = path + ": " + message;
    }
    return false;
  };
  if (file_format_extension(path) != ".vtm")
  {
    return fail("a multi-block file must end in .vtm");
  }
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string stem = target.stem().string();
  std::string pattern = (folder / ("." + stem + ".vtm.XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
  {
    return fail(std::string("cannot create a temporary folder (") + std::strerror(errno) + ")");
  }
  const fs::path temporary(pattern);
  std::error_code ec;
  vtkNew<vtkMultiBlockDataSet> data;
  data->SetNumberOfBlocks(static_cast<unsigned int>(blocks.size()));
  for (unsigned int b = 0; b < blocks.size(); ++b)
  {
    data->SetBlock(b, blocks[b].second);
    data->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), blocks[b].first.c_str());
  }
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName((temporary / (stem + ".vtm")).string().c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (!writer->Write())
  {
    fs::remove_all(temporary, ec);
    return fail("write error (disk full?)");
  }
  // The blocks' folder first, the .vtm that names them last. A folder already standing there is
  // replaced only when it is an earlier output's (nothing in it but "<stem>_N.vtp" files); it
  // is moved aside, not deleted, until the new .vtm is in place.
  const fs::path pieces = folder / stem;
  const fs::path aside = temporary / "previous";
  bool hadPieces = false;
  if (fs::exists(pieces, ec))
  {
    bool earlierOutput = fs::is_directory(pieces, ec);
    for (fs::directory_iterator it(pieces, ec), end; earlierOutput && !ec && it != end;
         it.increment(ec))
    {
      const std::string name = it->path().filename().string();
      earlierOutput = it->is_regular_file(ec) && name.rfind(stem + "_", 0) == 0 &&
        file_format_extension(name) == ".vtp";
    }
    if (!earlierOutput || ec)
    {
      fs::remove_all(temporary, ec);
      return fail("'" + pieces.string() + "' exists and is not an earlier output's folder of "
        "blocks; choose another output name");
    }
    fs::rename(pieces, aside, ec);
    hadPieces = !ec;
  }
  if (!ec)
  {
    fs::rename(temporary / stem, pieces, ec);
    if (!ec)
    {
      fs::rename(temporary / (stem + ".vtm"), target, ec);
      if (ec)
      {
        std::error_code ignored;
        fs::rename(pieces, temporary / stem, ignored); // cleaned up with the temporary folder
      }
    }
  }
  if (ec)
  {
    const std::string reason = ec.message();
    std::error_code ignored;
    if (hadPieces)
    {
      fs::rename(aside, pieces, ignored); // the earlier output stands as it was
    }
    fs::remove_all(temporary, ignored);
    return fail("cannot move the written files into place (" + reason + ")");
  }
  fs::remove_all(temporary, ec);
  return true;
}

/// The folder of blocks beside a .vtm written by write_surface_blocks.
std::string surface_blocks_folder(const std::string& path)
{
  const std::filesystem::path target(path);
  return (target.parent_path() / target.stem()).string();
}

std::string label_surface_path(const std::string& path, int label)
{
  const std::string ext = file_format_extension(path);
  return path.substr(0, path.size() - ext.size()) + "-label" + std::to_string(label) + ext;
}

} // namespace tcr
