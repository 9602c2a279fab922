// Legacy .vtk polydata reader; see legacy_vtk_format.h.
#include "io/legacy_vtk_format.h"

#include "core/text_tokens.h"

#include <vtkBitArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformationKey.h>
#include <vtkInformationKeyLookup.h>
#include <vtkInformationStringVectorKey.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkType.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

namespace tcr
{

namespace
{
std::string lower(std::string_view word)
{
  std::string s(word);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A value type as the format names it. `bytes` is its size in a binary file (vtkIdType is
// written as 4 bytes, long as 8 on the platforms VTK writes them from); 0 for bit and string
// arrays, which have their own layouts.
struct ValueType
{
  const char* name;
  int vtkType;
  int bytes;
};

constexpr std::size_t kMaxKeptStrings = 1 << 16;

// The attribute keywords of POINT_DATA and CELL_DATA: their component count (0: the header
// gives it) and the attribute the first of each kind becomes.
struct AttributeKind
{
  const char* keyword;
  int components;
  int attribute;
};

constexpr AttributeKind kAttributeKinds[] = { { "scalars", 0, vtkDataSetAttributes::SCALARS },
  { "color_scalars", 0, vtkDataSetAttributes::SCALARS },
  { "texture_coordinates", 0, vtkDataSetAttributes::TCOORDS },
  { "vectors", 3, vtkDataSetAttributes::VECTORS }, { "normals", 3, vtkDataSetAttributes::NORMALS },
  { "tensors", 9, vtkDataSetAttributes::TENSORS }, { "tensors6", 6, vtkDataSetAttributes::TENSORS },
  { "global_ids", 1, vtkDataSetAttributes::GLOBALIDS },
  { "pedigree_ids", 1, vtkDataSetAttributes::PEDIGREEIDS },
  { "edge_flags", 1, vtkDataSetAttributes::EDGEFLAG } };

constexpr ValueType kValueTypes[] = { { "bit", VTK_BIT, 0 }, { "char", VTK_CHAR, 1 },
  { "signed_char", VTK_CHAR, 1 }, { "unsigned_char", VTK_UNSIGNED_CHAR, 1 },
  { "short", VTK_SHORT, 2 }, { "unsigned_short", VTK_UNSIGNED_SHORT, 2 }, { "int", VTK_INT, 4 },
  { "unsigned_int", VTK_UNSIGNED_INT, 4 }, { "long", VTK_LONG, 8 },
  { "unsigned_long", VTK_UNSIGNED_LONG, 8 }, { "vtktypeint64", VTK_TYPE_INT64, 8 },
  { "vtktypeuint64", VTK_TYPE_UINT64, 8 }, { "vtkidtype", VTK_ID_TYPE, 4 },
  { "float", VTK_FLOAT, 4 }, { "double", VTK_DOUBLE, 8 }, { "string", VTK_STRING, 0 },
  { "utf8_string", VTK_STRING, 0 }, { "variant", VTK_VARIANT, 0 } };

// "%20" and the like in names (the writer encodes spaces and other unsafe characters).
std::string decoded_name(std::string_view name)
{
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i)
  {
    if (name[i] == '%' && i + 2 < name.size() && std::isxdigit(static_cast<unsigned char>(name[i + 1])) &&
      std::isxdigit(static_cast<unsigned char>(name[i + 2])))
    {
      out += static_cast<char>(std::stoi(std::string(name.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    }
    else
    {
      out += name[i];
    }
  }
  return out;
}

// Big-endian bytes to a value of T (the format's binary sections are big-endian).
template <typename Stored, typename T>
void decode_big_endian(std::string_view bytes, T* out, std::size_t count)
{
  using Bits = std::conditional_t<sizeof(Stored) == 1, std::uint8_t,
    std::conditional_t<sizeof(Stored) == 2, std::uint16_t,
      std::conditional_t<sizeof(Stored) == 4, std::uint32_t, std::uint64_t>>>;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::size_t i = 0; i < count; ++i, p += sizeof(Stored))
  {
    Bits bits = 0;
    for (std::size_t b = 0; b < sizeof(Stored); ++b)
    {
      bits = static_cast<Bits>((bits << 8) | static_cast<Bits>(p[b]));
    }
    Stored value;
    std::memcpy(&value, &bits, sizeof(Stored));
    out[i] = static_cast<T>(value);
  }
}

// A cell array's value as an id; -1 (refused by every check) for one out of vtkIdType's range.
vtkIdType id_at(vtkDataArray* array, vtkIdType i)
{
  const double v = array->GetComponent(i, 0);
  return v >= -9.0e18 && v <= 9.0e18 ? static_cast<vtkIdType>(v) : -1;
}

class LegacyParser
{
public:
  LegacyParser(std::string bytes, const std::string& source)
    : Tokens(std::move(bytes), source)
  {
  }

  vtkSmartPointer<vtkPolyData> parse();

private:
  void header();
  void geometry();
  vtkSmartPointer<vtkCellArray> cells(const std::string& keyword);
  vtkSmartPointer<vtkCellArray> cells_before_version_5(const std::string& keyword);
  void attributes(std::string section, vtkIdType count);
  void attribute(const std::string& keyword, vtkDataSetAttributes* target, vtkIdType count,
    const std::string& section);
  void field(vtkFieldData* target, vtkIdType requiredTuples, const std::string& section);
  void check_cells() const;

  vtkSmartPointer<vtkAbstractArray> array(
    std::string_view typeName, vtkIdType tuples, vtkIdType components, const std::string& what);
  void numbers(vtkDataArray* array, const ValueType& type, std::size_t values, const std::string& what);
  template <typename T>
  void ascii_numbers(T* out, std::size_t values, const std::string& what);
  void strings(vtkStringArray* array, std::size_t values, const std::string& what);
  std::string_view binary_block(std::uint64_t bytes, const std::string& what);
  void metadata(vtkAbstractArray* array, vtkIdType components);
  void information(int keys);
  vtkIdType count(const std::string& what);
  std::string word(const std::string& what);

  TextTokens Tokens;
  bool Binary = false;
  int MajorVersion = 0;
  vtkSmartPointer<vtkPolyData> Output = vtkSmartPointer<vtkPolyData>::New();
};

vtkSmartPointer<vtkPolyData> LegacyParser::parse()
{
  this->header();
  const std::string dataset = lower(this->word("DATASET"));
  if (dataset != "dataset")
  {
    this->Tokens.fail("expected DATASET POLYDATA, found '" + dataset.substr(0, 40) + "'");
  }
  const std::string type = lower(this->word("the dataset type"));
  if (type != "polydata")
  {
    this->Tokens.fail("a legacy VTK file of " + type.substr(0, 40) +
      ", not of polydata (curves are read from POLYDATA files only)");
  }
  this->geometry();
  this->check_cells();
  return this->Output;
}

void LegacyParser::header()
{
  std::string_view line;
  const std::string_view prefix = "# vtk DataFile Version";
  if (!this->Tokens.read_line(line) || line.substr(0, prefix.size()) != prefix)
  {
    this->Tokens.fail("not a legacy VTK file (its first line is not '# vtk DataFile Version x.y')");
  }
  std::string_view version = line.substr(prefix.size());
  while (!version.empty() && (version.front() == ' ' || version.front() == '\t'))
  {
    version.remove_prefix(1);
  }
  // As VTK reads it ("%d.%d"): without a minor number the version is 0.0 (the old cell layout).
  this->MajorVersion = 0;
  std::size_t digits = 0;
  int major = 0;
  while (digits < version.size() && std::isdigit(static_cast<unsigned char>(version[digits])) && major < 1000)
  {
    major = 10 * major + (version[digits++] - '0');
  }
  if (digits > 0 && digits + 1 < version.size() && version[digits] == '.' &&
    std::isdigit(static_cast<unsigned char>(version[digits + 1])))
  {
    this->MajorVersion = major;
  }
  if (!this->Tokens.read_line(line))
  {
    this->Tokens.fail("the file ends before its title line");
  }
  const std::string format = lower(this->word("ASCII or BINARY"));
  if (format != "ascii" && format != "binary")
  {
    this->Tokens.fail("expected ASCII or BINARY, found '" + format.substr(0, 40) + "'");
  }
  this->Binary = format == "binary";
}

// The dataset's sections up to its point or cell data, in any order as VTK allows.
void LegacyParser::geometry()
{
  std::string_view token;
  while (this->Tokens.next(token))
  {
    const std::string keyword = lower(token);
    if (keyword == "field")
    {
      vtkNew<vtkFieldData> fields;
      this->field(fields, -1, "FIELD");
      this->Output->SetFieldData(fields);
    }
    else if (keyword == "points")
    {
      const vtkIdType n = this->count("the number of points");
      const std::string type = this->word("the type of POINTS");
      const vtkSmartPointer<vtkAbstractArray> read = this->array(type, n, 3, "POINTS");
      vtkDataArray* data = vtkDataArray::SafeDownCast(read);
      if (!data || data->GetDataType() == VTK_BIT)
      {
        this->Tokens.fail("POINTS of type " + lower(type).substr(0, 40) + ": points must be numbers");
      }
      for (vtkIdType i = 0; i < data->GetNumberOfValues(); ++i)
      {
        if (!std::isfinite(data->GetComponent(i / 3, static_cast<int>(i % 3))))
        {
          this->Tokens.fail("POINTS: coordinate " + std::to_string(i % 3) + " of point " +
            std::to_string(i / 3) + " is not a finite number");
        }
      }
      vtkNew<vtkPoints> points;
      points->SetData(data);
      this->Output->SetPoints(points);
    }
    else if (keyword == "vertices")
    {
      this->Output->SetVerts(this->cells("VERTICES"));
    }
    else if (keyword == "lines")
    {
      this->Output->SetLines(this->cells("LINES"));
    }
    else if (keyword == "polygons")
    {
      this->Output->SetPolys(this->cells("POLYGONS"));
    }
    else if (keyword == "triangle_strips")
    {
      this->Output->SetStrips(this->cells("TRIANGLE_STRIPS"));
    }
    else if (keyword == "point_data" || keyword == "cell_data")
    {
      this->attributes(keyword, this->count("the number of " + keyword + " values"));
      return;
    }
    else
    {
      this->Tokens.fail("unknown keyword '" + std::string(token.substr(0, 40)) + "' in the polydata");
    }
  }
}

vtkSmartPointer<vtkCellArray> LegacyParser::cells(const std::string& keyword)
{
  if (this->MajorVersion < 5)
  {
    return this->cells_before_version_5(keyword);
  }
  const vtkIdType offsetCount = this->count(keyword + "'s number of offsets");
  const vtkIdType connectivityCount = this->count(keyword + "'s number of point ids");
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  if (offsetCount < 1)
  {
    return cells; // VTK writes "LINES 0 0" and nothing more for no cells
  }
  vtkNew<vtkIdTypeArray> ids[2];
  const char* names[2] = { "OFFSETS", "CONNECTIVITY" };
  const vtkIdType sizes[2] = { offsetCount, connectivityCount };
  for (int k = 0; k < 2; ++k)
  {
    const std::string what = keyword + " " + names[k];
    if (lower(this->word(what)) != lower(names[k]))
    {
      this->Tokens.fail("expected " + std::string(names[k]) + " in " + keyword);
    }
    const vtkSmartPointer<vtkAbstractArray> read =
      this->array(this->word("the type of " + what), sizes[k], 1, what);
    vtkDataArray* data = vtkDataArray::SafeDownCast(read);
    if (!data || data->GetDataType() == VTK_BIT || data->GetDataType() == VTK_FLOAT ||
      data->GetDataType() == VTK_DOUBLE)
    {
      this->Tokens.fail(what + " must be integers");
    }
    ids[k]->SetNumberOfValues(sizes[k]);
    for (vtkIdType i = 0; i < sizes[k]; ++i)
    {
      ids[k]->SetValue(i, id_at(data, i));
    }
  }
  for (vtkIdType i = 0; i < offsetCount; ++i)
  {
    const vtkIdType o = ids[0]->GetValue(i);
    if ((i == 0 && o != 0) || (i > 0 && o < ids[0]->GetValue(i - 1)) || o > connectivityCount ||
      (i + 1 == offsetCount && o != connectivityCount))
    {
      this->Tokens.fail(keyword + " OFFSETS are corrupt: offset " + std::to_string(i) + " is " +
        std::to_string(o) + " (offsets must rise from 0 to the " + std::to_string(connectivityCount) +
        " point ids)");
    }
  }
  cells->SetData(ids[0], ids[1]);
  return cells;
}

// Before version 5: "LINES cells size", then size integers, each cell its count and its ids.
vtkSmartPointer<vtkCellArray> LegacyParser::cells_before_version_5(const std::string& keyword)
{
  const vtkIdType cellCount = this->count(keyword + "'s number of cells");
  const vtkIdType size = this->count(keyword + "'s number of values");
  const vtkSmartPointer<vtkAbstractArray> read = this->array("int", size, 1, keyword);
  vtkDataArray* data = vtkDataArray::SafeDownCast(read);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->InsertNextValue(0);
  connectivity->Allocate(size);
  vtkIdType at = 0;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    const vtkIdType n = at < size ? id_at(data, at) : -1;
    if (n < 0 || n > size - at - 1)
    {
      this->Tokens.fail(keyword + " declares " + std::to_string(cellCount) + " cells in " +
        std::to_string(size) + " values, but cell " + std::to_string(c) +
        (n < 0 ? " is missing or has a negative size" : " runs past them"));
    }
    for (vtkIdType k = 1; k <= n; ++k)
    {
      connectivity->InsertNextValue(id_at(data, at + k));
    }
    at += n + 1;
    offsets->InsertNextValue(connectivity->GetNumberOfValues());
  }
  if (at != size)
  {
    this->Tokens.fail(keyword + " declares " + std::to_string(size) + " values, but its " +
      std::to_string(cellCount) + " cells take " + std::to_string(at));
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

void LegacyParser::check_cells() const
{
  const vtkIdType points = this->Output->GetNumberOfPoints();
  const std::pair<const char*, vtkCellArray*> sections[] = { { "VERTICES", this->Output->GetVerts() },
    { "LINES", this->Output->GetLines() }, { "POLYGONS", this->Output->GetPolys() },
    { "TRIANGLE_STRIPS", this->Output->GetStrips() } };
  for (const auto& [name, cells] : sections)
  {
    vtkDataArray* ids = cells ? cells->GetConnectivityArray() : nullptr;
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
    {
      const vtkIdType id = id_at(ids, i);
      if (id < 0 || id >= points)
      {
        this->Tokens.fail(std::string(name) + " name point " + std::to_string(id) + ", but the file has " +
          std::to_string(points) + " points");
      }
    }
  }
}

// POINT_DATA and CELL_DATA: attributes until the end of the file; either section may follow the
// other.
void LegacyParser::attributes(std::string section, vtkIdType count)
{
  vtkDataSetAttributes* target = nullptr;
  std::string name;
  const auto enter = [&]
  {
    const bool points = section == "point_data";
    const vtkIdType expected = points ? this->Output->GetNumberOfPoints() : this->Output->GetNumberOfCells();
    name = points ? "POINT_DATA" : "CELL_DATA";
    if (count != expected)
    {
      this->Tokens.fail(name + " " + std::to_string(count) + ", but the file has " +
        std::to_string(expected) + (points ? " points" : " cells"));
    }
    target = points ? static_cast<vtkDataSetAttributes*>(this->Output->GetPointData())
                    : static_cast<vtkDataSetAttributes*>(this->Output->GetCellData());
  };
  enter();
  std::string_view token;
  while (this->Tokens.next(token))
  {
    const std::string keyword = lower(token);
    if (keyword == "point_data" || keyword == "cell_data")
    {
      section = keyword;
      count = this->count("the number of " + keyword + " values");
      enter();
    }
    else
    {
      this->attribute(keyword, target, count, name);
    }
  }
}

void LegacyParser::attribute(
  const std::string& keyword, vtkDataSetAttributes* target, vtkIdType count, const std::string& section)
{
  if (keyword == "field")
  {
    vtkNew<vtkFieldData> fields;
    this->field(fields, count, section);
    for (int i = 0; i < fields->GetNumberOfArrays(); ++i)
    {
      target->AddArray(fields->GetAbstractArray(i));
    }
    return;
  }
  if (keyword == "lookup_table")
  {
    // A table for the scalars' colours: read past (4 values a colour).
    this->word("the LOOKUP_TABLE's name");
    const vtkIdType colours = this->count("the LOOKUP_TABLE's size");
    this->array(this->Binary ? "unsigned_char" : "float", colours, 4, section + " LOOKUP_TABLE");
    return;
  }
  const AttributeKind* kind = nullptr;
  for (const AttributeKind& k : kAttributeKinds)
  {
    kind = keyword == k.keyword ? &k : kind;
  }
  if (!kind)
  {
    this->Tokens.fail("unknown keyword '" + keyword.substr(0, 40) + "' in " + section);
  }
  const std::string name = decoded_name(this->word(section + " " + keyword + "'s name"));
  const std::string what = section + " " + lower(keyword) + " '" + name.substr(0, 40) + "'";
  vtkIdType components = kind->components;
  std::string type;
  if (keyword == "scalars")
  {
    type = this->word(what + "'s type");
    std::string next = this->word(what + "'s LOOKUP_TABLE");
    components = 1;
    if (lower(next) != "lookup_table")
    {
      // At most 7 digits: more components than that no file can hold.
      const auto parsed = std::from_chars(next.data(), next.data() + next.size(), components);
      if (parsed.ec != std::errc() || parsed.ptr != next.data() + next.size() || next.size() > 7 ||
        components < 1)
      {
        this->Tokens.fail(what + ": expected a number of components or LOOKUP_TABLE, found '" +
          next.substr(0, 40) + "'");
      }
      next = this->word(what + "'s LOOKUP_TABLE");
    }
    if (lower(next) != "lookup_table")
    {
      this->Tokens.fail(what + ": expected LOOKUP_TABLE, found '" + next.substr(0, 40) + "'");
    }
    this->word(what + "'s lookup table name");
  }
  else if (keyword == "color_scalars")
  {
    components = this->count(what + "'s number of components");
    type = this->Binary ? "unsigned_char" : "float";
  }
  else if (keyword == "texture_coordinates")
  {
    components = this->count(what + "'s dimension");
    if (components < 1 || components > 3)
    {
      this->Tokens.fail(what + ": texture coordinates have 1 to 3 components, not " + std::to_string(components));
    }
    type = this->word(what + "'s type");
  }
  else
  {
    type = this->word(what + "'s type");
  }
  auto data = this->array(type, count, components, what);
  if (data && keyword == "color_scalars" && !this->Binary)
  {
    // Colours are written as bytes in binary files and as fractions of 255 in ASCII ones: both
    // read as bytes, as VTK reads them.
    auto* fractions = vtkDataArray::SafeDownCast(data);
    vtkNew<vtkUnsignedCharArray> bytes;
    bytes->SetNumberOfComponents(fractions->GetNumberOfComponents());
    bytes->SetNumberOfTuples(fractions->GetNumberOfTuples());
    for (vtkIdType i = 0; i < fractions->GetNumberOfValues(); ++i)
    {
      const double v = std::clamp(fractions->GetComponent(i / bytes->GetNumberOfComponents(),
                                    static_cast<int>(i % bytes->GetNumberOfComponents())), 0.0, 1.0);
      bytes->SetValue(i, static_cast<unsigned char>(255.0 * v + 0.5));
    }
    data = bytes;
  }
  if (!data)
  {
    return;
  }
  data->SetName(name.c_str());
  // The first of each kind is the section's active attribute, as VTK's reader makes it (a
  // renderer shades with the active normals); the others, and one VTK would not accept as that
  // attribute, are kept as plain arrays.
  if (target->GetAbstractAttribute(kind->attribute) || target->SetAttribute(data, kind->attribute) < 0)
  {
    target->AddArray(data);
  }
}

// "FIELD name arrays", then per array "name components tuples type" and its values.
void LegacyParser::field(vtkFieldData* target, vtkIdType requiredTuples, const std::string& section)
{
  this->word("the FIELD's name");
  const vtkIdType arrays = this->count("the FIELD's number of arrays");
  for (vtkIdType a = 0; a < arrays; ++a)
  {
    const std::string encoded = this->word("the name of FIELD array " + std::to_string(a));
    if (encoded == "NULL_ARRAY")
    {
      continue;
    }
    const std::string name = decoded_name(encoded);
    const std::string what = section + " FIELD array '" + name.substr(0, 40) + "'";
    const vtkIdType components = this->count(what + "'s number of components");
    const vtkIdType tuples = this->count(what + "'s number of tuples");
    if (components < 1)
    {
      this->Tokens.fail(what + " has no components");
    }
    if (requiredTuples >= 0 && tuples != requiredTuples)
    {
      this->Tokens.fail(what + " has " + std::to_string(tuples) + " tuples, but " + section +
        " declares " + std::to_string(requiredTuples));
    }
    auto data = this->array(this->word(what + "'s type"), tuples, components, what);
    if (data)
    {
      data->SetName(name.c_str());
      target->AddArray(data);
    }
  }
}

vtkIdType LegacyParser::count(const std::string& what)
{
  // Any count larger than the file's size is refused later against the bytes left; this bound
  // only keeps the arithmetic in range.
  return static_cast<vtkIdType>(this->Tokens.read_integer(what, 0, std::int64_t(1) << 40));
}

std::string LegacyParser::word(const std::string& what)
{
  return std::string(this->Tokens.read_token(what));
}

// One array's values, `tuples` x `components` of `typeName`; null for a variant array (read
// past). Every count is checked against the bytes left before anything is allocated.
vtkSmartPointer<vtkAbstractArray> LegacyParser::array(
  std::string_view typeName, vtkIdType tuples, vtkIdType components, const std::string& what)
{
  const std::string name = lower(typeName);
  const ValueType* type = nullptr;
  for (const ValueType& t : kValueTypes)
  {
    type = name == t.name ? &t : type;
  }
  if (!type)
  {
    this->Tokens.fail(what + ": unknown value type '" + name.substr(0, 40) + "'");
  }
  // A value takes at least a byte (a bit array's: an eighth).
  const std::uint64_t left = this->Tokens.remaining_bytes() * (type->vtkType == VTK_BIT ? 8 : 1);
  if (components < 1 || (tuples > 0 && static_cast<std::uint64_t>(components) > left / static_cast<std::uint64_t>(tuples) + 1))
  {
    this->Tokens.fail(what + " declares " + std::to_string(tuples) + " x " + std::to_string(components) +
      " values, more than the " + std::to_string(left) + " bytes left in the file can hold");
  }
  if (components > VTK_INT_MAX)
  {
    this->Tokens.fail(what + " has too many components (" + std::to_string(components) + ")");
  }
  const auto values = static_cast<std::size_t>(tuples) * static_cast<std::size_t>(components);
  vtkSmartPointer<vtkAbstractArray> out;
  if (type->vtkType == VTK_VARIANT)
  {
    this->Tokens.require_tokens(2 * static_cast<std::uint64_t>(values), what);
    std::string_view skipped;
    for (std::size_t i = 0; i < 2 * values; ++i)
    {
      this->Tokens.next(skipped);
    }
  }
  else if (type->vtkType == VTK_STRING)
  {
    // A string costs a byte of the file and some 60 of memory: long string arrays (nothing here
    // reads them) are read past, so that memory stays within a small multiple of the file.
    auto s = values <= kMaxKeptStrings ? vtkSmartPointer<vtkStringArray>::New() : nullptr;
    if (s)
    {
      s->SetNumberOfComponents(static_cast<int>(components));
    }
    this->strings(s, values, what);
    out = s;
  }
  else
  {
    auto data = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(type->vtkType));
    data->SetNumberOfComponents(static_cast<int>(components));
    this->numbers(data, *type, values, what);
    out = data;
  }
  this->metadata(out, components);
  return out;
}

template <typename T>
void LegacyParser::ascii_numbers(T* out, std::size_t values, const std::string& what)
{
  const std::string value = "a value of " + what;
  for (std::size_t i = 0; i < values; ++i)
  {
    if constexpr (std::is_floating_point_v<T>)
    {
      const double v = this->Tokens.read_double(value);
      if (std::abs(v) > static_cast<double>(std::numeric_limits<T>::max()))
      {
        this->Tokens.fail(value + " is out of the range of its type: " + std::to_string(v));
      }
      out[i] = static_cast<T>(v);
    }
    else if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(long long))
    {
      out[i] = static_cast<T>(this->Tokens.read_unsigned(value, std::numeric_limits<T>::max()));
    }
    else
    {
      constexpr long long low = static_cast<long long>(std::numeric_limits<T>::lowest());
      constexpr long long high = sizeof(T) >= sizeof(long long)
        ? std::numeric_limits<long long>::max() : static_cast<long long>(std::numeric_limits<T>::max());
      static_assert(std::is_signed_v<T> || sizeof(T) < sizeof(long long), "unsigned 64-bit read above");
      out[i] = static_cast<T>(this->Tokens.read_integer(value, low, high));
    }
  }
}

void LegacyParser::numbers(vtkDataArray* array, const ValueType& type, std::size_t values, const std::string& what)
{
  if (type.vtkType == VTK_BIT)
  {
    auto* bits = static_cast<vtkBitArray*>(array);
    if (this->Binary)
    {
      const std::string_view bytes = this->binary_block((values + 7) / 8, what);
      bits->SetNumberOfValues(static_cast<vtkIdType>(values));
      std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(bits->GetPointer(0)));
      return;
    }
    this->Tokens.require_tokens(values, what);
    bits->SetNumberOfValues(static_cast<vtkIdType>(values));
    for (std::size_t i = 0; i < values; ++i)
    {
      bits->SetValue(static_cast<vtkIdType>(i), this->Tokens.read_integer("a value of " + what,
        std::numeric_limits<long long>::lowest(), std::numeric_limits<long long>::max()) != 0);
    }
    return;
  }
  std::string_view bytes;
  if (this->Binary)
  {
    bytes = this->binary_block(static_cast<std::uint64_t>(values) * type.bytes, what);
  }
  else
  {
    this->Tokens.require_tokens(values, what);
  }
  array->SetNumberOfTuples(static_cast<vtkIdType>(values / std::max(1, array->GetNumberOfComponents())));
  switch (array->GetDataType())
  {
    vtkTemplateMacro({
      auto* out = static_cast<VTK_TT*>(array->GetVoidPointer(0));
      if (!this->Binary)
      {
        this->ascii_numbers(out, values, what);
      }
      else if (type.vtkType == VTK_ID_TYPE)
      {
        decode_big_endian<std::int32_t>(bytes, out, values);
      }
      else
      {
        decode_big_endian<VTK_TT>(bytes, out, values);
      }
    });
    default:
      this->Tokens.fail(what + ": unsupported value type");
  }
}

// A binary section: it starts after the line that declares it (VTK reads that line's end first).
std::string_view LegacyParser::binary_block(std::uint64_t bytes, const std::string& what)
{
  this->Tokens.skip_line();
  return this->Tokens.take_bytes(bytes, what);
}

// String arrays (`array` null: read past): in binary files each value has a big-endian length
// (1, 2, 4 or 8 bytes, told by its first two bits) and its bytes; in ASCII files each value is a
// line, %-encoded.
void LegacyParser::strings(vtkStringArray* array, std::size_t values, const std::string& what)
{
  if (values > this->Tokens.remaining_bytes())
  {
    this->Tokens.fail(what + " declares " + std::to_string(values) + " strings, more than the " +
      std::to_string(this->Tokens.remaining_bytes()) + " bytes left in the file can hold");
  }
  this->Tokens.skip_line();
  for (std::size_t i = 0; i < values; ++i)
  {
    if (!this->Binary)
    {
      std::string_view line;
      if (!this->Tokens.read_line(line))
      {
        this->Tokens.fail("the file ends inside " + what);
      }
      if (array)
      {
        array->InsertNextValue(decoded_name(line));
      }
      continue;
    }
    const auto first = static_cast<unsigned char>(this->Tokens.take_bytes(1, what)[0]);
    const int header = first >> 6;
    const int lengthBytes = header == 3 ? 1 : header == 2 ? 2 : header == 1 ? 4 : 8;
    std::uint64_t length = header == 0 ? first : first & 0x3F;
    const std::string_view more = this->Tokens.take_bytes(lengthBytes - 1, what);
    for (char c : more)
    {
      length = (length << 8) | static_cast<unsigned char>(c);
    }
    const std::string_view bytes = this->Tokens.take_bytes(length, what);
    if (array)
    {
      array->InsertNextValue(std::string(bytes));
    }
  }
}

// An array may be followed by "METADATA": its component names (kept) and information keys (read
// past), up to an empty line, as VTK reads them.
void LegacyParser::metadata(vtkAbstractArray* array, vtkIdType components)
{
  std::string_view token;
  if (!this->Tokens.peek(token) || lower(token.substr(0, 8)) != "metadata")
  {
    return;
  }
  this->Tokens.next(token);
  this->Tokens.skip_line();
  std::string_view line;
  while (this->Tokens.read_line(line) && !line.empty())
  {
    const std::string key = lower(line);
    if (key.rfind("component_names", 0) == 0)
    {
      for (vtkIdType i = 0; i < components && this->Tokens.read_line(line); ++i)
      {
        if (array)
        {
          array->SetComponentName(i, decoded_name(line).c_str());
        }
      }
    }
    else if (key.rfind("information", 0) == 0)
    {
      const std::string count = key.substr(11);
      const int keys = std::atoi(count.c_str());
      this->information(std::max(0, keys));
    }
  }
}

// An INFORMATION block's keys: "NAME n LOCATION l", then a DATA line, or for a string-vector key
// "DATA count" and that many lines (which may be empty). Which it is takes VTK's registry of
// keys, as for VTK's reader; a key it does not know has no DATA read for it (VTK's way too).
void LegacyParser::information(int keys)
{
  std::string_view line;
  for (int k = 0; k < keys; ++k)
  {
    do
    {
      if (!this->Tokens.read_line(line))
      {
        return;
      }
    } while (line.empty());
    if (line.substr(0, 5) != "NAME ")
    {
      continue;
    }
    char name[256] = { 0 }, location[256] = { 0 };
    const std::string text(line.substr(0, 500));
    if (std::sscanf(text.c_str(), "NAME %255s LOCATION %255s", name, location) != 2)
    {
      continue;
    }
    vtkInformationKey* found = vtkInformationKeyLookup::Find(name, location);
    if (!found)
    {
      continue;
    }
    if (!vtkInformationStringVectorKey::SafeDownCast(found))
    {
      this->Tokens.skip_line();
      continue;
    }
    // "DATA count" (VTK reads the two words, then the rest of the line); a malformed one is
    // skipped as VTK skips it, with a warning of its own.
    std::string_view data, count;
    if (!this->Tokens.next(data) || data.substr(0, 4) != "DATA" || !this->Tokens.next(count))
    {
      continue;
    }
    long long lines = 0;
    const auto parsed = std::from_chars(count.data(), count.data() + count.size(), lines);
    this->Tokens.skip_line();
    for (long long i = 0; parsed.ec == std::errc() && i < lines && this->Tokens.read_line(line); ++i)
    {
    }
  }
}
} // namespace

vtkSmartPointer<vtkPolyData> parse_legacy_vtk_polydata(
  std::string bytes, const std::string& source, std::string* error)
{
  vtkSmartPointer<vtkPolyData> output;
  LegacyParser parser(std::move(bytes), source);
  if (!run_parser(source, [&](std::vector<std::string>&) { output = parser.parse(); }, error, nullptr))
  {
    return nullptr;
  }
  return output;
}

} // namespace tcr
