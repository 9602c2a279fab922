// write_surface_file (surface_polydata.h) in every output format: the file appears under its
// own name (no writer may add an extension of its own), reads back with VTK's reader for the
// format, and carries the "SPACE=RAS" mark 3D Slicer reads (without it Slicer takes a model file
// for LPS and mirrors it; the Slicer-side test reads these files with Slicer's own storage node).
#include "surface_file_test_support.h"
#include "surfacing/surface_polydata.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;

std::string text_of(const fs::path& p)
{
  std::ifstream f(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

vtkSmartPointer<vtkPolyData> read_back(const fs::path& p, std::string& space)
{
  const std::string ext = p.extension().string();
  vtkSmartPointer<vtkPolyData> out;
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(p.string().c_str());
    r->Update();
    out = r->GetOutput();
    auto* a = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("SPACE"));
    space = a && a->GetNumberOfValues() == 1 ? "SPACE=" + a->GetValue(0) : "";
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataReader> r;
    r->SetFileName(p.string().c_str());
    r->Update();
    out = r->GetOutput();
    space = r->GetHeader() ? r->GetHeader() : "";
  }
  else if (ext == ".stl")
  {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(p.string().c_str());
    r->Update();
    out = r->GetOutput();
    space = r->GetHeader() ? r->GetHeader() : "";
  }
  else if (ext == ".ply")
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(p.string().c_str());
    r->Update();
    out = r->GetOutput();
    for (vtkIdType c = 0; c < r->GetComments()->GetNumberOfValues(); ++c)
    {
      space += r->GetComments()->GetValue(c) + "\n"; // Slicer reads every comment
    }
  }
  else
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(p.string().c_str());
    r->Update();
    out = r->GetOutput();
    const std::string text = text_of(p);
    space = text.substr(0, text.find('\n'));
  }
  return out;
}
} // namespace

TEST(SurfaceFiles, EveryFormatIsWrittenUnderItsNameWithItsCoordinateSystem)
{
  const fs::path folder = fs::temp_directory_path() / ("toporecon-surface-files-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const tcr::GluedSurface t = tcr_test::off_centre_tetrahedron();
  for (const char* extension : { ".vtp", ".vtk", ".stl", ".ply", ".obj" })
  {
    const fs::path path = folder / (std::string("surface") + extension);
    std::string error;
    ASSERT_TRUE(tcr::write_surface_file(tcr::surface_to_polydata(t), path.string(), &error))
      << extension << ": " << error;
    std::string space;
    vtkSmartPointer<vtkPolyData> read = read_back(path, space);
    EXPECT_NE(space.find("SPACE=RAS"), std::string::npos) << extension << ": '" << space << "'";
    ASSERT_TRUE(read) << extension;
    EXPECT_EQ(read->GetNumberOfPolys(), 4) << extension;
    for (const Eigen::Vector3d& p : t.surface.points)
    {
      EXPECT_LT(tcr_test::distance_to_nearest_point(read, p), 1e-5) << extension << ": vertex " << p.transpose();
    }
  }
  // Nothing but the five outputs: no temporary left, no name with a second extension.
  int files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
  {
    ++files;
    EXPECT_EQ(e.path().stem().string(), "surface") << e.path();
  }
  EXPECT_EQ(files, 5);
  fs::remove_all(folder);
}
