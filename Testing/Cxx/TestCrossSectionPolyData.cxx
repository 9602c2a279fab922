// Tests of the vtkPolyData conversion, .vtp/.vtk files, the format-dispatching entry points
// and the VTK reader/writer classes.
#include "io/contour_format.h"
#include "io/cross_section_io.h"
#include "io/cross_section_polydata.h"
#include "test_support.h"
#include "vtkCrossSectionReader.h"
#include "vtkCrossSectionWriter.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace
{

// Two planes with curves (a ring on z = 0, a triangle on x = 1) and one empty plane (z = 3).
tcr::CrossSectionSet sample_set(int triangleLabel = 1)
{
  tcr::CrossSectionSet set;
  set.labelsExplicit = true;
  set.planes.resize(3);
  set.planes[0].origin = Eigen::Vector3d(0, 0, 0);
  set.planes[1].origin = Eigen::Vector3d(1, 0, 0);
  set.planes[1].normal = Eigen::Vector3d::UnitX();
  set.planes[2].origin = Eigen::Vector3d(0.25, 0.5, 3);
  tcr::Curve outer, hole, triangle;
  outer.points = { { 0, 0, 0 }, { 4, 0, 0 }, { 4, 4, 0 }, { 0, 4, 0 } };
  hole.points = { { 1, 1, 0 }, { 1, 3, 0 }, { 3.1, 3, 0 }, { 3, 1, 0 } };
  triangle.plane = 1;
  triangle.label = triangleLabel;
  triangle.points = { { 1, 0, 0 }, { 1, 2, 0 }, { 1, 0, 2.5 } };
  set.curves = { outer, hole, triangle };
  return set;
}

void expect_same(const tcr::CrossSectionSet& a, const tcr::CrossSectionSet& b)
{
  ASSERT_EQ(a.planes.size(), b.planes.size());
  ASSERT_EQ(a.curves.size(), b.curves.size());
  EXPECT_EQ(a.labelsExplicit, b.labelsExplicit);
  for (std::size_t p = 0; p < a.planes.size(); ++p)
  {
    EXPECT_EQ(a.planes[p].origin, b.planes[p].origin) << "plane " << p;
    EXPECT_EQ(a.planes[p].normal, b.planes[p].normal) << "plane " << p;
  }
  for (std::size_t c = 0; c < a.curves.size(); ++c)
  {
    EXPECT_EQ(a.curves[c].plane, b.curves[c].plane) << "curve " << c;
    EXPECT_EQ(a.curves[c].label, b.curves[c].label) << "curve " << c;
    EXPECT_EQ(a.curves[c].points, b.curves[c].points) << "curve " << c;
  }
}

// Polydata as another program would draw it: no arrays; one polyline closed by repeating its
// first id, one closed by a duplicate point at the same place, one polygon cell. Two of them on
// z = 2, one on z = 7.
vtkSmartPointer<vtkPolyData> foreign_polydata(bool openLast = false)
{
  vtkNew<vtkPoints> points;
  const double square[4][2] = { { 0, 0 }, { 5, 0 }, { 5, 5 }, { 0, 5 } };
  for (double z : { 2.0, 7.0, 2.0 })
  {
    for (const auto& p : square)
    {
      points->InsertNextPoint(p[0] + (z == 2.0 && points->GetNumberOfPoints() >= 8 ? 10 : 0),
        p[1], z);
    }
  }
  points->InsertNextPoint(0, 0, 7); // duplicate of point 4
  vtkNew<vtkCellArray> lines;
  const vtkIdType first[5] = { 0, 1, 2, 3, 0 };
  lines->InsertNextCell(5, first);
  const vtkIdType second[5] = { 4, 5, 6, 7, openLast ? 6 : 12 };
  lines->InsertNextCell(5, second);
  vtkNew<vtkCellArray> polys;
  const vtkIdType third[4] = { 8, 9, 10, 11 };
  polys->InsertNextCell(4, third);
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetLines(lines);
  polydata->SetPolys(polys);
  return polydata;
}

struct ErrorCounter
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> command;
  ErrorCounter()
  {
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<ErrorCounter*>(self)->errors;
    });
  }
};

} // namespace

TEST(CrossSectionPolyData, LayoutHasOneClosedPolylinePerCurveAndThePlaneArrays)
{
  const tcr::CrossSectionSet set = sample_set(2);
  vtkSmartPointer<vtkPolyData> polydata = tcr::to_polydata(set);
  ASSERT_EQ(polydata->GetNumberOfLines(), 3);
  EXPECT_EQ(polydata->GetNumberOfPoints(), 11);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < 3; ++c)
  {
    polydata->GetLines()->GetCellAtId(c, ids);
    EXPECT_EQ(ids->GetNumberOfIds(), static_cast<vtkIdType>(set.curves[c].points.size() + 1));
    EXPECT_EQ(ids->GetId(0), ids->GetId(ids->GetNumberOfIds() - 1));
  }
  vtkDataArray* planeIds = polydata->GetCellData()->GetArray(tcr::kPlaneIdArray);
  vtkDataArray* labels = polydata->GetCellData()->GetArray(tcr::kLabelArray);
  ASSERT_NE(planeIds, nullptr);
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(planeIds->GetComponent(2, 0), 1);
  EXPECT_EQ(labels->GetComponent(2, 0), 2);
  vtkDataArray* origins = polydata->GetFieldData()->GetArray(tcr::kPlaneOriginArray);
  vtkDataArray* normals = polydata->GetFieldData()->GetArray(tcr::kPlaneNormalArray);
  ASSERT_NE(origins, nullptr);
  ASSERT_NE(normals, nullptr);
  EXPECT_EQ(origins->GetNumberOfTuples(), 3) << "the empty plane must be kept";
  EXPECT_EQ(normals->GetNumberOfComponents(), 3);
  EXPECT_EQ(origins->GetComponent(2, 2), 3.0);
}

TEST(CrossSectionPolyData, RoundTripInMemory)
{
  tcr::CrossSectionSet set = sample_set(2);
  for (bool labelsExplicit : { true, false })
  {
    set.labelsExplicit = labelsExplicit;
    tcr::CrossSectionSet again;
    std::string error;
    ASSERT_TRUE(tcr::from_polydata(tcr::to_polydata(set), again, &error)) << error;
    expect_same(set, again);
  }
}

TEST(CrossSectionPolyData, RoundTripThroughVtpAndVtkFiles)
{
  const tcr::CrossSectionSet set = sample_set(2);
  for (const char* name : { "s.vtp", "s.vtk", "S.VTP" })
  {
    SCOPED_TRACE(name);
    const std::string path = tcr_test::temporary_folder() + "/" + name;
    std::string error;
    ASSERT_TRUE(tcr::write_cross_sections(set, path, &error)) << error;
    tcr::CrossSectionSet again;
    std::vector<std::string> warnings;
    ASSERT_TRUE(tcr::read_cross_sections({ path }, again, &error, &warnings)) << error;
    EXPECT_TRUE(warnings.empty());
    expect_same(set, again);
    EXPECT_EQ(again.curves_on_plane(2), 0);
  }
}

TEST(CrossSectionPolyData, ForeignPolyDataIsGroupedByPlane)
{
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::from_polydata(foreign_polydata(), set, &error, nullptr, "drawn")) << error;
  EXPECT_FALSE(set.labelsExplicit);
  ASSERT_EQ(set.curves.size(), 3u);
  ASSERT_EQ(set.planes.size(), 2u);
  EXPECT_EQ(set.curves[0].plane, 0);
  EXPECT_EQ(set.curves[1].plane, 1);
  EXPECT_EQ(set.curves[2].plane, 0) << "the polygon on z = 2 joins the first polyline's plane";
  EXPECT_EQ(set.curves[1].points.size(), 4u) << "a coincident closing point is dropped";
  EXPECT_NEAR(set.planes[1].origin.z(), 7.0, 1e-12);

  // The same through a .vtp file and the entry point.
  const std::string path = tcr_test::temporary_folder() + "/drawn.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(foreign_polydata());
  ASSERT_EQ(writer->Write(), 1);
  tcr::CrossSectionSet fromFile;
  ASSERT_TRUE(tcr::read_cross_sections({ path }, fromFile, &error)) << error;
  EXPECT_EQ(fromFile.planes.size(), 2u);
  EXPECT_EQ(fromFile.curves.size(), 3u);
  EXPECT_FALSE(fromFile.labelsExplicit);
}

TEST(CrossSectionPolyData, OpenPolylineIsAnErrorNamingTheCellAndTheGap)
{
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::from_polydata(foreign_polydata(true), set, &error, nullptr, "drawn"));
  EXPECT_NE(error.find("drawn, cell 1: an open polyline of 5 points"), std::string::npos)
    << error;
  EXPECT_NE(error.find("ends are 7.07"), std::string::npos) << error; // |(5,5)-(0,0)|
}

TEST(CrossSectionPolyData, PlaneIdsWithoutPlaneArraysAreFitted)
{
  vtkSmartPointer<vtkPolyData> polydata = tcr::to_polydata(sample_set());
  polydata->GetFieldData()->RemoveArray(tcr::kPlaneNormalArray);
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(tcr::from_polydata(polydata, set, &error, &warnings)) << error;
  // The trailing empty plane cannot be known without the field data.
  EXPECT_EQ(set.planes.size(), 2u);
  EXPECT_NEAR(std::abs(set.planes[1].normal.x()), 1.0, 1e-12);
  EXPECT_NEAR(set.planes[1].origin.x(), 1.0, 1e-12);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("planes fitted to their curves"), std::string::npos);

  // An empty plane before a used one cannot be rebuilt at all.
  tcr::CrossSectionSet gap = sample_set();
  gap.curves[2].plane = 2;
  polydata = tcr::to_polydata(gap);
  polydata->GetFieldData()->RemoveArray(tcr::kPlaneOriginArray);
  EXPECT_FALSE(tcr::from_polydata(polydata, set, &error));
  EXPECT_NE(error.find("plane 1 has no curves"), std::string::npos) << error;
}

TEST(CrossSectionPolyData, EntryPointErrors)
{
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_cross_sections({}, set, &error));
  EXPECT_NE(error.find("no input files"), std::string::npos);
  EXPECT_FALSE(tcr::read_cross_sections({ "a.stl" }, set, &error));
  EXPECT_NE(error.find("a.stl: unknown file type '.stl'"), std::string::npos) << error;
  EXPECT_FALSE(tcr::read_cross_sections({ "/nonexistent/a.vtp" }, set, &error));
  EXPECT_NE(error.find("/nonexistent/a.vtp: no such file"), std::string::npos) << error;
  const std::string folder = tcr_test::temporary_folder();
  const std::string garbage = tcr_test::write_text(folder + "/garbage.vtp", "not xml at all");
  EXPECT_FALSE(tcr::read_cross_sections({ garbage }, set, &error));
  EXPECT_NE(error.find(garbage), std::string::npos) << error;
  const std::string legacy = tcr_test::write_text(folder + "/garbage.vtk", "nothing");
  EXPECT_FALSE(tcr::read_cross_sections({ legacy }, set, &error));
  EXPECT_NE(error.find(legacy), std::string::npos) << error;
  EXPECT_FALSE(tcr::write_cross_sections(sample_set(), folder + "/x.obj", &error));
  EXPECT_NE(error.find("unknown file type '.obj'"), std::string::npos) << error;
}

// A file that declares a billion points: refused before anything is allocated (our legacy
// reader checks each count against the bytes left; the .vtp structure check, the piece's
// counts), in words a user can read: no source file and line, no object address, no pipeline
// dump.
// The .vtp check reads every compressed array's whole header, however many blocks it has:
// VTK's writer with 16-byte blocks makes a 20,000-point curve 30,000 blocks (a base64 header of
// 120 kB, beyond the 32 kB the check used to decode: the file was refused as corrupt).
TEST(CrossSectionPolyData, AVtpOfManyCompressedBlocksIsRead)
{
  tcr::CrossSectionSet set;
  tcr::Plane plane;
  plane.origin = Eigen::Vector3d(0, 0, 0);
  plane.normal = Eigen::Vector3d(0, 0, 1);
  set.planes.push_back(plane);
  tcr::Curve curve;
  curve.plane = 0;
  for (int i = 0; i < 20000; ++i)
  {
    const double a = 2.0 * 3.14159265358979323846 * i / 20000.0;
    curve.points.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  set.curves.push_back(curve);
  const std::string path = tcr_test::temporary_folder() + "/many-blocks.vtp";
  for (bool base64 : { true, false })
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(tcr::to_polydata(set));
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->SetEncodeAppendedData(base64);
    writer->SetCompressorTypeToZLib();
    writer->SetBlockSize(16);
    ASSERT_EQ(writer->Write(), 1);
    tcr::CrossSectionSet read;
    std::string error;
    EXPECT_TRUE(tcr::read_cross_sections({ path }, read, &error)) << (base64 ? "base64: " : "raw: ") << error;
    EXPECT_EQ(read.vertex_count(), 20000u);
  }
}

TEST(CrossSectionPolyData, ABillionDeclaredPointsGiveAReadableError)
{
  const std::string folder = tcr_test::temporary_folder();
  const std::string vtk = tcr_test::write_text(folder + "/billion.vtk",
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1000000000 double\n"
    "0 0 0 1 0 0 0 1 0\nLINES 1 5\n4 0 1 2 0\n");
  const std::string vtp = tcr_test::write_text(folder + "/billion.vtp",
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
    "byte_order=\"LittleEndian\" header_type=\"UInt64\"><PolyData><Piece "
    "NumberOfPoints=\"1000000000\" NumberOfLines=\"1\"><Points><DataArray type=\"Float64\" "
    "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points><Lines>"
    "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 0</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray></Lines>"
    "</Piece></PolyData></VTKFile>\n");
  for (const std::string& path : { vtk, vtp })
  {
    tcr::CrossSectionSet set;
    std::string error;
    EXPECT_FALSE(tcr::read_cross_sections({ path }, set, &error)) << path;
    EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error; // "path: " or "path:line: "
    for (const char* noise : { "ERROR: In", "(0x", "vtkInformation", ".cxx" })
    {
      EXPECT_EQ(error.find(noise), std::string::npos) << noise << " in: " << error;
    }
  }
}

TEST(CrossSectionPolyData, FailedWritesLeaveNoFile)
{
  const std::string folder = tcr_test::temporary_folder();
  std::string error;
  tcr::CrossSectionSet bad = sample_set();
  bad.curves[2].label = 0; // the .contour writer refuses it
  EXPECT_FALSE(tcr::write_cross_sections(bad, folder + "/bad.contour", &error));
  EXPECT_FALSE(tcr::write_cross_sections(sample_set(), folder + "/missing/x.vtp", &error));
  EXPECT_NE(error.find("missing/x.vtp"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(CrossSectionPolyData, MixedFilesMerge)
{
  const std::string folder = tcr_test::temporary_folder();
  std::string error;
  const std::string contour = folder + "/a.contour";
  ASSERT_TRUE(tcr::write_cross_sections(sample_set(), contour, &error)) << error;
  // A markup square on z = 3 (the empty plane of the contour file) and one on z = 10.
  const std::string markups = tcr_test::write_text(folder + "/b.mrk.json",
    "{\"markups\": [{\"type\": \"ClosedCurve\", \"coordinateSystem\": \"RAS\", \"controlPoints\": "
    "[{\"position\": [0, 0, 3]}, {\"position\": [1, 0, 3]}, {\"position\": [1, 1, 3]}, "
    "{\"position\": [0, 1, 3]}]}, "
    "{\"type\": \"ClosedCurve\", \"coordinateSystem\": \"RAS\", \"controlPoints\": "
    "[{\"position\": [0, 0, 10]}, {\"position\": [1, 0, 10]}, {\"position\": [1, 1, 10]}, "
    "{\"position\": [0, 1, 10]}]}]}");
  tcr::CrossSectionSet set;
  ASSERT_TRUE(tcr::read_cross_sections({ contour, markups }, set, &error)) << error;
  EXPECT_EQ(set.planes.size(), 4u);
  ASSERT_EQ(set.curves.size(), 5u);
  EXPECT_EQ(set.curves[3].plane, 2) << "a loose curve on an existing plane joins it";
  EXPECT_EQ(set.curves[4].plane, 3);
  EXPECT_FALSE(set.labelsExplicit);
}

TEST(CrossSectionPolyData, VtkReaderAndWriterClasses)
{
  const std::string folder = tcr_test::temporary_folder();
  std::string error;
  const std::string a = folder + "/a.contour";
  ASSERT_TRUE(tcr::write_cross_sections(sample_set(), a, &error)) << error;
  const std::string b = folder + "/b.vtp";
  ASSERT_TRUE(tcr::write_cross_sections(sample_set(), b, &error)) << error;

  vtkNew<vtkCrossSectionReader> reader;
  EXPECT_TRUE(vtkCrossSectionReader::CanReadFile("x.mrk.json"));
  EXPECT_FALSE(vtkCrossSectionReader::CanReadFile("x.stl"));
  reader->SetFileName(a.c_str());
  reader->AddFileName(b.c_str());
  EXPECT_EQ(reader->GetNumberOfFileNames(), 2);
  reader->Update();
  EXPECT_STREQ(reader->GetLastError(), "");
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(output->GetNumberOfLines(), 6);
  EXPECT_EQ(output->GetFieldData()->GetArray(tcr::kPlaneOriginArray)->GetNumberOfTuples(), 6);

  vtkNew<vtkCrossSectionWriter> writer;
  const std::string c = folder + "/c.contour";
  writer->SetFileName(c.c_str());
  writer->SetInputConnection(reader->GetOutputPort());
  ASSERT_EQ(writer->Write(), 1) << writer->GetLastError();
  tcr::CrossSectionSet twice, once;
  ASSERT_TRUE(tcr::read_cross_sections({ c }, twice, &error)) << error;
  ASSERT_TRUE(tcr::read_cross_sections({ a, b }, once, &error)) << error;
  ASSERT_EQ(twice.curves.size(), once.curves.size());
  for (std::size_t k = 0; k < once.curves.size(); ++k)
  {
    EXPECT_EQ(twice.curves[k].points, once.curves[k].points);
    EXPECT_EQ(twice.curves[k].label, once.curves[k].label);
  }

  // Failures: reported as VTK errors (observed here, so nothing is printed) and kept.
  ErrorCounter readerErrors;
  reader->AddObserver(vtkCommand::ErrorEvent, readerErrors.command);
  ErrorCounter executiveErrors; // the pipeline's "returned failure" message
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors.command);
  reader->SetFileName((folder + "/missing.contour").c_str());
  reader->Update();
  EXPECT_GE(readerErrors.errors, 1);
  EXPECT_NE(std::string(reader->GetLastError()).find("missing.contour: cannot open"),
    std::string::npos)
    << reader->GetLastError();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);

  ErrorCounter writerErrors;
  vtkNew<vtkCrossSectionWriter> failing;
  failing->AddObserver(vtkCommand::ErrorEvent, writerErrors.command);
  failing->SetInputData(tcr::to_polydata(sample_set()));
  failing->SetFileName((folder + "/no/such/folder.vtp").c_str());
  EXPECT_EQ(failing->Write(), 0);
  EXPECT_GE(writerErrors.errors, 1);
  EXPECT_NE(std::string(failing->GetLastError()).find("folder.vtp"), std::string::npos);
}

TEST(CrossSectionPolyData, ShippedExampleThroughTheReader)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, "hip.contour");
  vtkNew<vtkCrossSectionReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_STREQ(reader->GetLastError(), "");
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 612);
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::from_polydata(reader->GetOutput(), set, &error)) << error;
  EXPECT_EQ(set.planes.size(), 10u);
  EXPECT_TRUE(set.labelsExplicit);
}
