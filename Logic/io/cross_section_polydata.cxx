/*
 * CrossSectionSet <-> vtkPolyData, and .vtp/.vtk files (see cross_section_polydata.h for the
 * layout). VTK reports problems through vtkErrorMacro on the reader or writer; an observer on
 * ErrorEvent/WarningEvent (and on the XML parser) turns them into our error string, because
 * library code must not print, and an observed error is not shown in the output window.
 */
#include "io/cross_section_polydata.h"

#include "core/file_utilities.h"
#include "io/legacy_vtk_format.h"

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
#include <vtkPolyDataWriter.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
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

  /// Adds a message of VTK's (an event's text or a log line) to the errors or the warnings.
  void add(bool isError, const std::string& raw)
  {
    const std::string text = vtk_message_text(raw);
    std::string& target = isError ? this->Errors : this->Warnings;
    if (!text.empty() && target.find(text) == std::string::npos)
    {
      target += (target.empty() ? "" : "; ") + text;
    }
  }

  /// What a user can read of VTK's message: "ERROR: In ./IO/XML/vtkX.cxx, line 502\n
  /// vtkXMLPolyDataReader (0x5653...): Cannot read ..." becomes "Cannot read ...", and the
  /// pipeline's "Algorithm ... returned failure for request: <a dump>" becomes "the reader failed".
  static std::string vtk_message_text(std::string text)
  {
    if (text.find("returned failure for request") != std::string::npos)
    {
      return "the reader failed";
    }
    if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0)
    {
      const std::size_t eol = text.find('\n');
      text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
    }
    const std::size_t address = text.find(" (0x");
    const std::size_t colon = address == std::string::npos ? address : text.find("): ", address);
    if (colon != std::string::npos && text.find(' ') == address)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '.'))
    {
      text.pop_back();
    }
    return text;
  }

private:
  static void Callback(vtkObject*, unsigned long event, void* client, void* data)
  {
    static_cast<MessageCatcher*>(client)->add(
      event == vtkCommand::ErrorEvent, data ? static_cast<const char*>(data) : "");
  }
  vtkNew<vtkCallbackCommand> Command;
};

// Base64 appended data: each array's header is one base64 unit at its offset, its blocks the
// next. Decoding from the offset gives the header's words first; `bytes` of them at most.
std::string decoded_base64_from(const std::string& file, std::size_t at, std::size_t bytes)
{
  static const std::string alphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned value = 0;
  int bits = 0;
  for (std::size_t i = at; i < file.size() && out.size() < bytes; ++i)
  {
    const std::size_t digit = alphabet.find(file[i]);
    if (digit == std::string::npos)
    {
      break; // '=' padding ends the header's unit
    }
    value = (value << 6) | static_cast<unsigned>(digit);
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out.push_back(static_cast<char>((value >> bits) & 0xff));
    }
  }
  return out;
}

// How the file's appended arrays are headed (the root's header_type, byte_order and
// compressor) and the checks of one array's header.
struct AppendedHeaders
{
  std::size_t word = 4; // bytes per header word
  bool swap = false;    // big-endian words
  bool compressed = false;
  double ratio = 20000.0; // the compressor's largest inflation

  bool read_word(const std::string& bytes, std::size_t at, std::uint64_t& value) const
  {
    if (at > bytes.size() || bytes.size() - at < word)
    {
      return false;
    }
    value = 0;
    for (std::size_t k = 0; k < word; ++k)
    {
      const std::size_t byte = swap ? word - 1 - k : k;
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + byte])) << (8 * k);
    }
    return true;
  }
  bool inflation_plausible(std::uint64_t blocks, std::uint64_t blockSize, std::uint64_t lastSize,
    std::uint64_t compressedTotal) const
  {
    const double uncompressed = static_cast<double>(blocks - 1) * static_cast<double>(blockSize) +
      static_cast<double>(lastSize > 0 ? lastSize : blockSize);
    return uncompressed <= ratio * static_cast<double>(compressedTotal) + 4096.0;
  }
  // `kind` names the array in messages: "appended", "inline binary".
  std::string base64_array_fault(
    const std::string& file, std::size_t at, const std::string& kind = "appended") const;
  std::string raw_array_fault(const std::string& bytes, std::size_t at) const;
};

// The header alone is checked (sizes against the text that is left, 3 bytes per 4
// characters); VTK decodes the blocks within what it has.
std::string AppendedHeaders::base64_array_fault(
  const std::string& file, std::size_t at, const std::string& kind) const
{
  const std::size_t left = (file.size() - at) / 4 * 3;
  std::uint64_t count = 0;
  if (!read_word(decoded_base64_from(file, at, word), 0, count))
  {
    return "an " + kind + " array's header is corrupt";
  }
  // The whole header (3 + count words) of a compressed array, however many blocks it has;
  // count is bounded by the file first.
  const std::string bytes = decoded_base64_from(file, at,
    compressed && count <= left / word ? static_cast<std::size_t>(3 + count) * word : 3 * word);
  if (!compressed)
  {
    if (count > left)
    {
      return "an " + kind + " array runs past the end of the file";
    }
    return std::string();
  }
  std::uint64_t blockSize = 0, lastSize = 0;
  if (!read_word(bytes, word, blockSize) || !read_word(bytes, 2 * word, lastSize) ||
    count > left / word || (count > 0 && (blockSize == 0 || lastSize > blockSize)) ||
    (count == 0 && lastSize != 0))
  {
    return "an " + kind + " array's compression header is corrupt";
  }
  std::uint64_t compressedTotal = 0;
  for (std::uint64_t b = 0; b < count; ++b)
  {
    std::uint64_t size = 0;
    if (!read_word(bytes, (3 + b) * word, size) || size > left)
    {
      return "an " + kind + " array's compression header is corrupt";
    }
    compressedTotal += size;
  }
  if (compressedTotal > left)
  {
    return "an " + kind + " array's compressed blocks run past the end of the file";
  }
  if (count > 0 && !inflation_plausible(count, blockSize, lastSize, compressedTotal))
  {
    return "an " + kind + " array claims more data than its compressed blocks can hold";
  }
  return std::string();
}

// Raw appended data: the header words at the array's offset, its blocks after them.
std::string AppendedHeaders::raw_array_fault(const std::string& bytes, std::size_t at) const
{
  std::uint64_t total = 0, blocks = 0;
  if (!compressed)
  {
    if (!read_word(bytes, at, total) || total > bytes.size() - at - word)
    {
      return "an appended array runs past the end of the file";
    }
    return std::string();
  }
  std::uint64_t blockSize = 0, lastSize = 0;
  if (!read_word(bytes, at, blocks) || !read_word(bytes, at + word, blockSize) ||
    !read_word(bytes, at + 2 * word, lastSize) || blocks > (bytes.size() - at) / word ||
    (blocks > 0 && (blockSize == 0 || lastSize > blockSize)) || (blocks == 0 && lastSize != 0))
  {
    return "an appended array's compression header is corrupt";
  }
  std::uint64_t compressedTotal = 0;
  for (std::uint64_t b = 0; b < blocks; ++b)
  {
    std::uint64_t size = 0;
    if (!read_word(bytes, at + (3 + b) * word, size) || size > bytes.size())
    {
      return "an appended array's compression header is corrupt";
    }
    compressedTotal += size;
  }
  const std::uint64_t header = (3 + blocks) * word;
  if (header > bytes.size() - at || compressedTotal > bytes.size() - at - header)
  {
    return "an appended array's compressed blocks run past the end of the file";
  }
  if (blocks > 0 && !inflation_plausible(blocks, blockSize, lastSize, compressedTotal))
  {
    return "an appended array claims more data than its compressed blocks can hold";
  }
  return std::string();
}

// How many bytes a byte of the file can become: 1 uncompressed, else the compressor's ratio
// limit (zlib: 1032 to 1; the others, LZ4 and LZMA, bounded generously).
double inflation_limit(const char* compressor)
{
  if (!compressor || !*compressor)
  {
    return 1.0;
  }
  return std::string(compressor).find("ZLib") != std::string::npos ? 1100.0 : 20000.0;
}

// VTK 9.1 allocates what a piece or an array declares before it reads any data (found by
// libFuzzer: a 229-byte file declaring 10^9 points made it allocate 12 GB). No file holds more
// values than 8 a byte (Bit arrays) times its compressor's ratio limit.
double value_capacity(double fileBytes, double inflation)
{
  return 8.0 * fileBytes * inflation + 4096.0;
}

std::string beyond_the_file(const std::string& what, long long declared, double fileBytes)
{
  return what + " (" + std::to_string(declared) + ") is more than a file of " +
    std::to_string(static_cast<long long>(fileBytes)) + " bytes can hold";
}

// A Piece's declared point and cell counts against the file: "" or the fault.
std::string piece_size_fault(vtkXMLDataElement* piece, double fileBytes, double inflation)
{
  static const char* const counts[] = { "NumberOfPoints", "NumberOfVerts", "NumberOfLines",
    "NumberOfStrips", "NumberOfPolys" };
  for (const char* count : counts)
  {
    vtkIdType n = 0;
    if (!piece->GetAttribute(count))
    {
      continue;
    }
    if (!piece->GetScalarAttribute(count, n) || n < 0)
    {
      return std::string("a piece with a bad ") + count;
    }
    // A point is 3 values; a cell at least its offset.
    if ((std::string(count) == "NumberOfPoints" ? 3.0 : 1.0) * static_cast<double>(n) >
      value_capacity(fileBytes, inflation))
    {
      return beyond_the_file(std::string("a piece whose ") + count, n, fileBytes);
    }
  }
  return std::string();
}

// Every element under `root`, itself included, depth first (the order of the checks below;
// walked once per file).
std::vector<vtkXMLDataElement*> all_elements(vtkXMLDataElement* root)
{
  std::vector<vtkXMLDataElement*> all, stack = { root };
  while (!stack.empty())
  {
    vtkXMLDataElement* e = stack.back();
    stack.pop_back();
    all.push_back(e);
    for (int i = 0; i < e->GetNumberOfNestedElements(); ++i)
    {
      stack.push_back(e->GetNestedElement(i));
    }
  }
  return all;
}

// How the root says its binary arrays are headed.
AppendedHeaders headers_of(vtkXMLDataElement* root)
{
  AppendedHeaders headers;
  const char* headerType = root->GetAttribute("header_type");
  headers.word = headerType && std::string(headerType) == "UInt64" ? 8 : 4;
  const char* order = root->GetAttribute("byte_order");
  headers.swap = order && std::string(order) == "BigEndian";
  const char* compressor = root->GetAttribute("compressor");
  headers.compressed = compressor && *compressor;
  // VTK allocates the uncompressed size the header states before it inflates (a fuzzed header
  // made it take 2.3 GB): no compressor inflates beyond its ratio limit (zlib: 1032 to 1).
  headers.ratio = inflation_limit(headers.compressed ? compressor : nullptr);
  return headers;
}

// Where an element's data starts in the file, as VTK finds it: after its start tag and any white
// space (the parser keeps no inline array's text, only the element's position); npos when the
// start tag does not end.
std::size_t data_start(const std::string& file, vtkXMLDataElement* e)
{
  const auto tag = static_cast<std::size_t>(std::max<vtkTypeInt64>(0, e->GetXMLByteIndex()));
  const std::size_t close = file.find('>', std::min(tag, file.size()));
  return close == std::string::npos ? close
                                    : std::min(file.find_first_not_of(" \t\r\n", close + 1), file.size());
}

// Inline binary arrays (format="binary"): base64 after the element's start tag, header first,
// as in base64 appended data.
std::string inline_binary_fault(const std::string& file,
  const std::vector<vtkXMLDataElement*>& elements, const AppendedHeaders& headers)
{
  for (vtkXMLDataElement* e : elements)
  {
    const char* format = e->GetAttribute("format");
    if (!format || std::string(format) != "binary" || e->GetAttribute("offset"))
    {
      continue;
    }
    const std::string fault =
      headers.base64_array_fault(file, std::min(data_start(file, e), file.size()), "inline binary");
    if (!fault.empty())
    {
      return fault;
    }
  }
  return std::string();
}

// The binary arrays' block headers, which VTK 9.1 trusts when it reads them (a corrupt
// compressed-block header crashed it in vtkXMLDataParser::ReadBlock, found by the fuzz replay;
// so did a header of no blocks and a partial last one, found by libFuzzer): every appended
// array's header and blocks must lie inside the file and add up to the array's size, and so
// must every inline binary (base64) array's within its element.
std::string binary_data_fault(
  const std::string& path, vtkXMLDataElement* root, const std::vector<vtkXMLDataElement*>& elements)
{
  std::string file;
  if (!read_file_to_string(path, file, nullptr))
  {
    return "cannot read the file";
  }
  const AppendedHeaders headers = headers_of(root);
  vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
  const std::string inlineFault = inline_binary_fault(file, elements, headers);
  if (!appended || !inlineFault.empty())
  {
    return inlineFault;
  }
  const char* encoding = appended->GetAttribute("encoding");
  const bool base64 = encoding && std::string(encoding) == "base64";
  if (encoding && !base64 && std::string(encoding) != "raw")
  {
    return "appended data of unknown encoding";
  }
  // Where VTK 9.1 starts the appended data (vtkXMLDataParser::FindAppendedDataPosition): after
  // the element's start tag and any white space, past a '_' if that is what comes first, else
  // at that character. (Found by libFuzzer: bytes before the '_' made VTK read every header
  // from them while this check found the '_' and read the real ones; VTK then took 3.2 * 10^9
  // blocks, 12.6 GB in a Release build.)
  const std::size_t first = data_start(file, appended);
  if (first == std::string::npos)
  {
    return "appended data without its start tag";
  }
  const std::size_t start = first < file.size() && file[first] == '_' ? first + 1 : first;
  for (vtkXMLDataElement* e : elements)
  {
    // VTK 9.1 reads an array from the appended data whenever it has an offset, whatever its
    // format says (found by libFuzzer: an array whose format="appended" became
    // formata="ppended" was passed over here, and VTK took its data as a header of 3.9 * 10^9
    // blocks: 15.6 GB for a 4 kB file).
    const char* format = e->GetAttribute("format");
    if ((!format || std::string(format) != "appended") && !e->GetAttribute("offset"))
    {
      continue;
    }
    vtkIdType offset = -1;
    if (!e->GetScalarAttribute("offset", offset) || offset < 0 ||
      static_cast<std::size_t>(offset) > file.size() - start)
    {
      return "an appended array's offset is outside the file";
    }
    const std::size_t at = start + static_cast<std::size_t>(offset);
    const std::string fault =
      base64 ? headers.base64_array_fault(file, at) : headers.raw_array_fault(file, at);
    if (!fault.empty())
    {
      return fault;
    }
  }
  return std::string();
}

// VTK 9.1's XML reader dereferences a null array when a DataArray names a type it does not
// know (found by the fuzz replay: "Float44" in FieldData crashed the process) or none, and
// trusts the element structure. The file is parsed once more here, and what the reader would
// trip over is an error instead: the root must be a PolyData VTKFile, every data array a known
// type with a positive component count and a non-negative tuple count, no larger than the file.
std::string vtp_structure_fault(const std::string& path, MessageCatcher& catcher)
{
  vtkNew<vtkXMLDataParser> parser;
  catcher.observe(parser);
  parser->SetFileName(path.c_str());
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return "not well-formed XML" + (catcher.Errors.empty() ? std::string() : " (" + catcher.Errors + ")");
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* name = root->GetName();
  const char* type = root->GetAttribute("type");
  if (!name || std::string(name) != "VTKFile" || !type || std::string(type) != "PolyData")
  {
    return "not a VTK XML PolyData file (the root element is not <VTKFile type=\"PolyData\">)";
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const double fileBytes = ec ? 0.0 : static_cast<double>(size);
  const double inflation = inflation_limit(root->GetAttribute("compressor"));
  static const char* const known[] = { "Int8", "Int16", "Int32", "Int64", "UInt8", "UInt16",
    "UInt32", "UInt64", "Float32", "Float64", "String", "Bit", "Char", "UChar", "Short",
    "UShort", "Int", "UInt", "Long", "ULong", "Float", "Double", "IdType" };
  const std::vector<vtkXMLDataElement*> elements = all_elements(root);
  for (vtkXMLDataElement* e : elements)
  {
    const std::string element = e->GetName() ? e->GetName() : "";
    vtkXMLDataElement* parent = e->GetParent();
    const std::string parentName = parent && parent->GetName() ? parent->GetName() : "";
    // VTK 9.1 takes every element inside these for an array, whatever its name (found by
    // libFuzzer: a FieldData element misspelt "DataArryta", so without a type, crashed it in
    // ReadXMLInformation as "Float44" did).
    bool isArray = element == "DataArray" || element == "Array";
    for (const char* holder :
      { "FieldData", "PointData", "CellData", "Points", "Verts", "Lines", "Strips", "Polys" })
    {
      isArray = isArray || parentName == holder;
    }
    // A field-data array without NumberOfTuples made VTK 9.1 allocate gigabytes (found by
    // libFuzzer: 2.3 GB for a 5 kB file).
    if (isArray && parentName == "FieldData" && !e->GetAttribute("NumberOfTuples"))
    {
      return "a field-data array without NumberOfTuples";
    }
    if (isArray)
    {
      const char* arrayType = e->GetAttribute("type");
      if (!arrayType)
      {
        return "a data array without a type (<" + element + "> in <" + parentName + ">)";
      }
      if (std::none_of(std::begin(known), std::end(known),
            [arrayType](const char* name) { return std::string(arrayType) == name; }))
      {
        return std::string("a data array of unknown type '") + arrayType + "'";
      }
      int components = 1;
      vtkIdType tuples = 0;
      if ((e->GetAttribute("NumberOfComponents") &&
            (!e->GetScalarAttribute("NumberOfComponents", components) || components < 1)) ||
        (e->GetAttribute("NumberOfTuples") &&
          (!e->GetScalarAttribute("NumberOfTuples", tuples) || tuples < 0)))
      {
        return "a data array with a bad component or tuple count";
      }
      if (static_cast<double>(tuples) * components > value_capacity(fileBytes, inflation))
      {
        return beyond_the_file("a data array whose NumberOfTuples", tuples, fileBytes);
      }
    }
    else if (element == "CellData")
    {
      // VTK 9.1 crashes on two cell-data arrays of one name (vtkXMLPolyDataReader::
      // ReadArrayForCells, found by libFuzzer; two point-data arrays of one name it reads).
      std::vector<std::string> names;
      for (int i = 0; i < e->GetNumberOfNestedElements(); ++i)
      {
        const char* arrayName = e->GetNestedElement(i)->GetAttribute("Name");
        names.emplace_back(arrayName ? arrayName : "");
      }
      std::sort(names.begin(), names.end());
      const auto twice = std::adjacent_find(names.begin(), names.end());
      if (twice != names.end())
      {
        return "two cell-data arrays named '" + twice->substr(0, 40) + "'";
      }
    }
    else if (element == "Piece")
    {
      const std::string fault = piece_size_fault(e, fileBytes, inflation);
      if (!fault.empty())
      {
        return fault;
      }
    }
  }
  return binary_data_fault(path, root, elements);
}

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
    // A corrupt file can hold offsets that run past the connectivity, which VTK's readers pass
    // on unchecked (found by the fuzz replay).
    if (!cells->IsValid())
    {
      set_error(error, source + ": its " + (pass == 0 ? "lines" : "polygons") +
          " are corrupt (cell offsets that do not match the connectivity)");
      return false;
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
    // Plane ids without plane arrays (edited elsewhere): fit each plane to its curves. More
    // planes than curves means a plane without curves: found without allocating for an id
    // as large as a corrupt file makes it.
    if (static_cast<std::size_t>(planeCount) > result.curves.size())
    {
      std::vector<int> used;
      for (const Curve& c : result.curves)
      {
        used.push_back(c.plane);
      }
      std::sort(used.begin(), used.end());
      int missing = 0;
      for (int id : used)
      {
        missing += id == missing ? 1 : 0;
      }
      set_error(error, source + ": plane " + std::to_string(missing) + " has no curves and the " +
        "field data has no " + kPlaneOriginArray + "/" + kPlaneNormalArray + " to define it");
      return false;
    }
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
    const std::string fault = vtp_structure_fault(path, catcher);
    if (!fault.empty())
    {
      set_error(error, path + ": " + fault);
      return nullptr;
    }
    catcher.Errors.clear();
    catcher.Warnings.clear();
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
    // Our own reader (legacy_vtk_format.h): VTK 9.1's crashes on some corrupt binary files and
    // allocates whatever a file declares.
    std::string bytes;
    if (!read_file_to_string(path, bytes, error))
    {
      return nullptr;
    }
    return parse_legacy_vtk_polydata(std::move(bytes), path, error);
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
