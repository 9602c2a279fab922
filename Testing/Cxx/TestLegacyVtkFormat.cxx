// Tests of our legacy .vtk reader (io/legacy_vtk_format.h): on every file VTK's own writer makes
// it must read what VTK's reader reads, and on hostile files it must give an error with the
// line, never a crash or a huge allocation.
#include "io/legacy_vtk_format.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <vtkBitArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationStringVectorKey.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkShortArray.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedLongLongArray.h>
#include <vtkUnsignedShortArray.h>

#include <limits>
#include <random>
#include <string>


namespace
{
// A string-vector information key of our own: VTK's writer writes its values one a line, an
// empty one as an empty line, which the METADATA block must not take for its end.
vtkInformationStringVectorKey* notes_key()
{
  static auto* key = new vtkInformationStringVectorKey("NOTES", "TopoReconLegacyVtkTest");
  return key;
}

template <typename Array>
vtkSmartPointer<Array> filled(const char* name, int components, vtkIdType tuples, double scale)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    a->SetVariantValue(i, vtkVariant(std::fmod(scale * static_cast<double>(i * 7 + 3), 120.0)));
  }
  return a;
}

// A polydata with every cell kind, every attribute kind VTK's writer names, field arrays of
// many value types, strings with characters the writer encodes, and component names (which
// the writer puts in METADATA blocks).
vtkSmartPointer<vtkPolyData> everything(bool floatPoints)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(floatPoints ? VTK_FLOAT : VTK_DOUBLE);
  for (int i = 0; i < 12; ++i)
  {
    points->InsertNextPoint(0.1 * i, std::sin(i) * 3.25, -1.0 / (i + 1));
  }
  pd->SetPoints(points);
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  verts->InsertNextCell({ 0 });
  verts->InsertNextCell({ 1, 2 });
  lines->InsertNextCell({ 0, 1, 2, 3, 0 });
  lines->InsertNextCell({ 4, 5, 6 });
  polys->InsertNextCell({ 7, 8, 9 });
  polys->InsertNextCell({ 8, 9, 10, 11 });
  strips->InsertNextCell({ 0, 4, 8, 1, 5 });
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  const vtkIdType np = pd->GetNumberOfPoints(), nc = pd->GetNumberOfCells();

  auto scalars = filled<vtkFloatArray>("temperature %and spaces", 2, np, 0.37);
  pd->GetPointData()->SetScalars(scalars);
  auto velocity = filled<vtkDoubleArray>("velocity", 3, np, 1.5);
  velocity->GetInformation()->Append(notes_key(), "first");
  velocity->GetInformation()->Append(notes_key(), "");
  velocity->GetInformation()->Append(notes_key(), "third");
  pd->GetPointData()->SetVectors(velocity);
  pd->GetPointData()->SetNormals(filled<vtkFloatArray>("normals", 3, np, 0.01));
  pd->GetPointData()->SetTCoords(filled<vtkFloatArray>("uv", 2, np, 0.125));
  pd->GetPointData()->SetTensors(filled<vtkDoubleArray>("stress", 9, np, 2.0));
  pd->GetPointData()->SetGlobalIds(filled<vtkIdTypeArray>("ids", 1, np, 1.0));
  auto named = filled<vtkShortArray>("named", 3, np, 1.0);
  named->SetComponentName(0, "first one");
  named->SetComponentName(1, "second");
  named->SetComponentName(2, "third");
  pd->GetPointData()->AddArray(named);
  pd->GetPointData()->AddArray(filled<vtkCharArray>("chars", 1, np, 1.0));
  pd->GetPointData()->AddArray(filled<vtkUnsignedShortArray>("ushorts", 2, np, 3.0));

  auto colours = filled<vtkUnsignedCharArray>("colours", 4, nc, 9.0);
  pd->GetCellData()->SetScalars(colours);
  pd->GetCellData()->AddArray(filled<vtkIntArray>("PlaneId", 1, nc, 1.0));
  pd->GetCellData()->AddArray(filled<vtkLongLongArray>("big", 1, nc, 1.0e3));
  pd->GetCellData()->AddArray(filled<vtkUnsignedLongLongArray>("ubig", 2, nc, 1.0e2));
  pd->GetCellData()->AddArray(filled<vtkUnsignedIntArray>("uints", 1, nc, 11.0));
  // The types' limits, and a NaN outside the points (VTK reads it in a binary file).
  auto extremes = vtkSmartPointer<vtkUnsignedLongLongArray>::New();
  extremes->SetName("extremes");
  auto lowest = vtkSmartPointer<vtkLongLongArray>::New();
  lowest->SetName("lowest");
  auto floats = vtkSmartPointer<vtkFloatArray>::New();
  floats->SetName("floats");
  for (vtkIdType i = 0; i < nc; ++i)
  {
    extremes->InsertNextValue(std::numeric_limits<unsigned long long>::max() - static_cast<unsigned long long>(i));
    lowest->InsertNextValue(std::numeric_limits<long long>::lowest() + i);
    floats->InsertNextValue(i == 0 ? std::numeric_limits<float>::max() : (i == 1 ? -0.0f : 1e-30f * i));
  }
  pd->GetCellData()->AddArray(extremes);
  pd->GetCellData()->AddArray(lowest);
  pd->GetCellData()->AddArray(floats);
  vtkNew<vtkBitArray> bits;
  bits->SetName("flags");
  for (vtkIdType i = 0; i < nc; ++i)
  {
    bits->InsertNextValue(i % 3 == 0);
  }
  pd->GetCellData()->AddArray(bits);
  vtkNew<vtkStringArray> words;
  words->SetName("words");
  for (vtkIdType i = 0; i < nc; ++i)
  {
    words->InsertNextValue(i % 2 ? "with space" : std::string(70 + i, 'x') + "%\n");
  }
  pd->GetCellData()->AddArray(words);

  vtkNew<vtkFieldData> field;
  field->AddArray(filled<vtkDoubleArray>("PlaneOrigin", 3, 2, 0.5));
  vtkNew<vtkStringArray> note;
  note->SetName("note");
  note->InsertNextValue("SPACE=RAS");
  field->AddArray(note);
  pd->SetFieldData(field);
  return pd;
}

std::string written(vtkPolyData* pd, bool binary, int version)
{
  vtkNew<vtkPolyDataWriter> w;
  w->SetInputData(pd);
  w->WriteToOutputStringOn();
  w->SetFileVersion(version);
  if (binary)
  {
    w->SetFileTypeToBinary();
  }
  w->Write();
  return w->GetOutputStdString();
}

vtkSmartPointer<vtkPolyData> read_by_vtk(const std::string& bytes)
{
  vtkNew<vtkPolyDataReader> r;
  r->ReadFromInputStringOn();
  r->SetInputString(bytes);
  r->ReadAllScalarsOn();
  r->ReadAllVectorsOn();
  r->ReadAllNormalsOn();
  r->ReadAllTensorsOn();
  r->ReadAllColorScalarsOn();
  r->ReadAllTCoordsOn();
  r->ReadAllFieldsOn();
  r->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(r->GetOutput());
  return out;
}

void expect_same_arrays(vtkFieldData* ours, vtkFieldData* theirs, const std::string& where)
{
  ASSERT_EQ(ours->GetNumberOfArrays(), theirs->GetNumberOfArrays()) << where;
  for (int a = 0; a < theirs->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* t = theirs->GetAbstractArray(a);
    vtkAbstractArray* o = ours->GetAbstractArray(t->GetName());
    ASSERT_NE(o, nullptr) << where << ": no array '" << t->GetName() << "'";
    const std::string what = where + " '" + t->GetName() + "'";
    EXPECT_EQ(o->GetNumberOfComponents(), t->GetNumberOfComponents()) << what;
    ASSERT_EQ(o->GetNumberOfValues(), t->GetNumberOfValues()) << what;
    EXPECT_EQ(o->GetDataType(), t->GetDataType()) << what;
    for (int k = 0; k < t->GetNumberOfComponents(); ++k)
    {
      const char* a = o->GetComponentName(k);
      const char* b = t->GetComponentName(k);
      EXPECT_EQ(std::string(a ? a : "(none)"), std::string(b ? b : "(none)")) << what << " component " << k;
    }
    for (vtkIdType i = 0; i < t->GetNumberOfValues(); ++i)
    {
      EXPECT_EQ(o->GetVariantValue(i).ToString(), t->GetVariantValue(i).ToString()) << what << " value " << i;
    }
  }
}

void expect_same_polydata(vtkPolyData* ours, vtkPolyData* theirs, const std::string& where)
{
  ASSERT_NE(ours, nullptr) << where;
  ASSERT_EQ(ours->GetNumberOfPoints(), theirs->GetNumberOfPoints()) << where;
  EXPECT_EQ(ours->GetPoints()->GetDataType(), theirs->GetPoints()->GetDataType()) << where;
  for (vtkIdType i = 0; i < theirs->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    ours->GetPoint(i, a);
    theirs->GetPoint(i, b);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(a[k], b[k]) << where << " point " << i;
    }
  }
  vtkCellArray* o[4] = { ours->GetVerts(), ours->GetLines(), ours->GetPolys(), ours->GetStrips() };
  vtkCellArray* t[4] = { theirs->GetVerts(), theirs->GetLines(), theirs->GetPolys(), theirs->GetStrips() };
  for (int k = 0; k < 4; ++k)
  {
    ASSERT_EQ(o[k]->GetNumberOfCells(), t[k]->GetNumberOfCells()) << where << " cell kind " << k;
    ASSERT_EQ(o[k]->GetNumberOfConnectivityIds(), t[k]->GetNumberOfConnectivityIds()) << where;
    for (vtkIdType c = 0; c < t[k]->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> a, b;
      o[k]->GetCellAtId(c, a);
      t[k]->GetCellAtId(c, b);
      ASSERT_EQ(a->GetNumberOfIds(), b->GetNumberOfIds()) << where;
      for (vtkIdType j = 0; j < a->GetNumberOfIds(); ++j)
      {
        EXPECT_EQ(a->GetId(j), b->GetId(j)) << where << " cell kind " << k << " cell " << c;
      }
    }
  }
  expect_same_arrays(ours->GetPointData(), theirs->GetPointData(), where + " point data");
  expect_same_arrays(ours->GetCellData(), theirs->GetCellData(), where + " cell data");
  // The same active attributes (what a renderer or filter takes: normals, scalars, ...).
  for (vtkDataSetAttributes* o : { static_cast<vtkDataSetAttributes*>(ours->GetPointData()),
         static_cast<vtkDataSetAttributes*>(ours->GetCellData()) })
  {
    vtkDataSetAttributes* t = o == ours->GetPointData()
      ? static_cast<vtkDataSetAttributes*>(theirs->GetPointData())
      : static_cast<vtkDataSetAttributes*>(theirs->GetCellData());
    for (int kind = 0; kind < vtkDataSetAttributes::NUM_ATTRIBUTES; ++kind)
    {
      vtkAbstractArray* a = o->GetAbstractAttribute(kind);
      vtkAbstractArray* b = t->GetAbstractAttribute(kind);
      EXPECT_EQ(std::string(a && a->GetName() ? a->GetName() : "(none)"),
        std::string(b && b->GetName() ? b->GetName() : "(none)"))
        << where << ": attribute " << vtkDataSetAttributes::GetAttributeTypeAsString(kind);
    }
  }
  expect_same_arrays(ours->GetFieldData(), theirs->GetFieldData(), where + " field data");
}

std::string parse_error(const std::string& text)
{
  std::string error;
  EXPECT_EQ(tcr::parse_legacy_vtk_polydata(text, "f.vtk", &error), nullptr) << text;
  EXPECT_EQ(error.rfind("f.vtk:", 0), 0u) << error;
  return error;
}

const std::string kHeader = "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET POLYDATA\n";
} // namespace

TEST(LegacyVtkFormat, ReadsWhatVtksReaderReadsInEveryVersionAndEncoding)
{
  for (bool floatPoints : { false, true })
  {
    const vtkSmartPointer<vtkPolyData> pd = everything(floatPoints);
    for (bool binary : { false, true })
    {
      for (int version : { 42, 51 })
      {
        const std::string where = std::string(binary ? "binary" : "ASCII") + " version " +
          std::to_string(version) + (floatPoints ? ", float points" : ", double points");
        const std::string bytes = written(pd, binary, version);
        // The writer put the information key there, its empty value an empty line.
        EXPECT_NE(bytes.find("NAME NOTES LOCATION TopoReconLegacyVtkTest\nDATA 3\nfirst\n\nthird\n"),
          std::string::npos) << where;
        std::string error;
        const vtkSmartPointer<vtkPolyData> ours = tcr::parse_legacy_vtk_polydata(bytes, "f.vtk", &error);
        ASSERT_NE(ours, nullptr) << where << ": " << error;
        // Nothing was dropped on either side: every array the polydata had is there.
        EXPECT_EQ(ours->GetPointData()->GetNumberOfArrays(), pd->GetPointData()->GetNumberOfArrays()) << where;
        EXPECT_EQ(ours->GetCellData()->GetNumberOfArrays(), pd->GetCellData()->GetNumberOfArrays()) << where;
        EXPECT_EQ(ours->GetFieldData()->GetNumberOfArrays(), pd->GetFieldData()->GetNumberOfArrays()) << where;
        expect_same_polydata(ours, read_by_vtk(bytes), where);
        EXPECT_NE(ours->GetPointData()->GetNormals(), nullptr) << where;
        EXPECT_EQ(std::string(ours->GetPointData()->GetArray("named")->GetComponentName(0)), "first one");
      }
    }
  }
}

TEST(LegacyVtkFormat, KeywordsInAnyCaseAndHandWrittenFiles)
{
  // Lower case, cells before points, point data after cell data, a standalone lookup table, a
  // METADATA block with information keys, Windows line ends.
  // Also: '+' signs, a signed_char field (a char array for VTK) and a version without a minor
  // number (0.0 for VTK: the old cell layout).
  const std::string text = "# vtk DataFile Version 5\r\nhand written\r\nascii\r\ndataset polydata\r\n"
                           "field f 1\r\nsc 1 3 signed_char\r\n1 -2 +3\r\n"
                           "lines 1 5\r\n+4 0 1 2 +0\r\npoints 3 float\r\n0 0 0 1 0 0 0 1 0\r\n"
                           "cell_data 1\r\nscalars s int 1\r\nlookup_table table\r\n7\r\n"
                           "lookup_table table 2\r\n0 0 0 1 1 1 1 1\r\n"
                           "point_data 3\r\nfield f 1\r\na 1 3 double\r\n1.5 -2 +3e2\r\n"
                           "METADATA\r\nINFORMATION 1\r\nNAME L2_NORM_RANGE LOCATION vtkDataArray\r\n"
                           "DATA 2 1 3\r\n\r\n";
  std::string error;
  const vtkSmartPointer<vtkPolyData> pd = tcr::parse_legacy_vtk_polydata(text, "f.vtk", &error);
  ASSERT_NE(pd, nullptr) << error;
  EXPECT_EQ(pd->GetNumberOfPoints(), 3);
  EXPECT_EQ(pd->GetNumberOfLines(), 1);
  ASSERT_NE(pd->GetCellData()->GetArray("s"), nullptr);
  EXPECT_EQ(pd->GetCellData()->GetArray("s")->GetComponent(0, 0), 7.0);
  ASSERT_NE(pd->GetPointData()->GetArray("a"), nullptr);
  EXPECT_EQ(pd->GetPointData()->GetArray("a")->GetComponent(2, 0), 300.0);
  expect_same_polydata(pd, read_by_vtk(text), "hand-written file");
}

TEST(LegacyVtkFormat, NonFiniteValuesOutsideThePointsAreReadAsVtkReadsThem)
{
  // A binary file may hold NaN and infinity in any array; only the points must be finite.
  vtkSmartPointer<vtkPolyData> pd = everything(false);
  auto odd = vtkSmartPointer<vtkDoubleArray>::New();
  odd->SetName("odd");
  for (vtkIdType i = 0; i < pd->GetNumberOfCells(); ++i)
  {
    odd->InsertNextValue(i % 2 ? std::numeric_limits<double>::quiet_NaN() : -std::numeric_limits<double>::infinity());
  }
  pd->GetCellData()->AddArray(odd);
  const std::string bytes = written(pd, true, 51);
  std::string error;
  const vtkSmartPointer<vtkPolyData> ours = tcr::parse_legacy_vtk_polydata(bytes, "f.vtk", &error);
  ASSERT_NE(ours, nullptr) << error;
  expect_same_polydata(ours, read_by_vtk(bytes), "NaN outside the points");
  // In the points it is an error.
  pd->GetPoints()->SetPoint(3, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_NE(parse_error(written(pd, true, 51)).find("coordinate 1 of point 3 is not a finite number"),
    std::string::npos);
}

TEST(LegacyVtkFormat, LongStringArraysAreReadPastInBoundedMemory)
{
  // 200,000 empty strings (a byte each in a binary file): kept, they would take some 12 MB for
  // 0.2 MB of file; read past, the arrays after them still are read.
  std::string text = "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET POLYDATA\nFIELD f 2\n"
                     "s 1 200000 string\n";
  text += std::string(200000, static_cast<char>(0xC0)) + "\n";
  text += "n 1 1 int\n" + std::string("\0\0\0\x07", 4) + "\n";
  const double before = tcr_test::peak_resident_megabytes();
  std::string error;
  const vtkSmartPointer<vtkPolyData> pd = tcr::parse_legacy_vtk_polydata(text, "f.vtk", &error);
  ASSERT_NE(pd, nullptr) << error;
  EXPECT_EQ(pd->GetFieldData()->GetAbstractArray("s"), nullptr);
  ASSERT_NE(pd->GetFieldData()->GetArray("n"), nullptr);
  EXPECT_EQ(pd->GetFieldData()->GetArray("n")->GetComponent(0, 0), 7.0);
  EXPECT_LT(tcr_test::peak_resident_megabytes() - before, 8.0);
}

TEST(LegacyVtkFormat, CountsBeyondTheFileAreRefusedBeforeAllocating)
{
  // Each declares far more than its bytes can hold; none may allocate for it (the process's
  // peak resident size may not grow by more than 32 MB; the declared sizes are gigabytes).
  const double before = tcr_test::peak_resident_megabytes();
  for (const std::string& text : {
         kHeader + "POINTS 1000000000 double\n0 0 0\n",
         kHeader + "POINTS 3 double\n0 0 0 1 0 0 0 1 0\nLINES 1 2000000000\n4 0 1 2 0\n",
         kHeader + "FIELD f 1\na 1000000 1000000 double\n1\n",
         kHeader + "FIELD f 1\ns 1 1099511627776 string\nx\n",
         std::string("# vtk DataFile Version 5.1\nt\nBINARY\nDATASET POLYDATA\nPOINTS 500000000 float\nxyz\n"),
       })
  {
    const std::string error = parse_error(text);
    EXPECT_TRUE(error.find("bytes") != std::string::npos) << error;
  }
  EXPECT_LT(tcr_test::peak_resident_megabytes() - before, 32.0);
}

TEST(LegacyVtkFormat, CorruptStructureIsAnErrorNamingTheLine)
{
  const std::string points = "POINTS 3 double\n0 0 0 1 0 0 0 1 0\n";
  const std::pair<std::string, std::string> cases[] = {
    { "no header\n", "not a legacy VTK file" },
    { "# vtk DataFile Version 4.2\ntitle\nTEXT\n", "expected ASCII or BINARY" },
    { "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n", "not of polydata" },
    { kHeader + points + "LINES 1 5\n4 0 1 7 0\n", "LINES name point 7, but the file has 3 points" },
    { kHeader + points + "LINES 2 5\n4 0 1 2 0\n", "cell 1 is missing" },
    { kHeader + points + "LINES 1 6\n4 0 1 2 0 0\n", "declares 6 values, but its 1 cells take 5" },
    { kHeader + points + "LINES 1 4\n9 0 1 2\n", "runs past them" },
    { "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n" + points +
        "LINES 2 4\nOFFSETS vtktypeint64\n0 9\nCONNECTIVITY vtktypeint64\n0 1 2 0\n",
      "LINES OFFSETS are corrupt" },
    { "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n" + points +
        "LINES 2 4\nOFFSETS double\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 0\n",
      "must be integers" },
    { kHeader + points + "LINES 1 5\n4 0 1 2 0\nCELL_DATA 2\n", "CELL_DATA 2, but the file has 1 cells" },
    { kHeader + points + "POINT_DATA 3\nFIELD f 1\na 1 2 int\n1 2\n", "has 2 tuples, but POINT_DATA declares 3" },
    { kHeader + points + "POINT_DATA 3\nSCALARS s float\nwhat 1 2 3\n", "expected a number of components or LOOKUP_TABLE" },
    { kHeader + points + "POINT_DATA 3\nWOBBLE s float\n", "unknown keyword 'wobble' in POINT_DATA" },
    { kHeader + "SPHERES 3\n", "unknown keyword 'SPHERES'" },
    { kHeader + "POINTS 1 quaternion\n1 2 3 4\n", "unknown value type 'quaternion'" },
    { kHeader + "POINTS 1 double\n0 nan 0\n", "not a finite number" },
    { kHeader + "POINTS 1 float\n1e39 0 0\n", "out of the range of its type" },
    { kHeader + "FIELD f 1\nu 1 1 vtktypeuint64\n18446744073709551616\n", "too large" },
    { kHeader + "POINTS 2 double\n0 0 0 1 0\n", "needs at least 6 more numbers" },
    { kHeader + "POINTS 2 double\n0 0 0 1 0 0\nLINES 1\n", "unexpected end of file while reading LINES" },
    { kHeader + "POINTS 1 string\na\nb\nc\n", "points must be numbers" },
  };
  for (const auto& [text, expected] : cases)
  {
    const std::string error = parse_error(text);
    EXPECT_NE(error.find(expected), std::string::npos) << "expected '" << expected << "' in: " << error;
  }
  // The line is the one the fault is on (here the count that the values do not fill).
  EXPECT_EQ(parse_error(kHeader + points + "LINES 1 5\n4 0 1 2\n").rfind("f.vtk:7:", 0), 0u);
}

// Every prefix of a binary file and a thousand random byte changes: an error or a polydata,
// never a crash, an exception or an allocation beyond the file.
TEST(LegacyVtkFormat, TruncatedAndCorruptedBinaryFilesNeverCrash)
{
  for (int version : { 42, 51 })
  {
    const std::string bytes = written(everything(false), true, version);
    for (std::size_t n = 0; n < bytes.size(); ++n)
    {
      std::string error;
      const auto pd = tcr::parse_legacy_vtk_polydata(bytes.substr(0, n), "f.vtk", &error);
      EXPECT_TRUE(pd || !error.empty()) << "prefix " << n;
    }
    std::mt19937_64 random(static_cast<unsigned>(version));
    for (int m = 0; m < 1000; ++m)
    {
      std::string changed = bytes;
      for (int k = 0; k < 4; ++k)
      {
        changed[random() % changed.size()] = static_cast<char>(random());
      }
      std::string error;
      const auto pd = tcr::parse_legacy_vtk_polydata(changed, "f.vtk", &error);
      EXPECT_TRUE(pd || !error.empty()) << "change " << m;
    }
  }
}
