// The fuzz targets, see fuzz_targets.h.
#include "fuzz_targets.h"

#include "arrangement/cross_section_arrangement.h"
#include "io/cross_section_io.h"
#include "core/file_utilities.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"
#include "validation/validate_cross_sections.h"

#include <fstream>
#include <random>

namespace tcr_fuzz
{
namespace
{
struct TargetInfo
{
  Target target;
  const char* name;
  const char* extension;
};

const TargetInfo Targets[] = { { Target::Contour, "contour", ".contour" },
  { Target::Csl, "csl", ".csl" }, { Target::Markups, "markups", ".mrk.json" },
  { Target::Vtp, "vtp", ".vtp" }, { Target::Vtk, "vtk", ".vtk" },
  { Target::Arrangement, "arrangement", ".contour" } };

const TargetInfo& info(Target target)
{
  for (const TargetInfo& t : Targets)
  {
    if (t.target == target)
    {
      return t;
    }
  }
  return Targets[0];
}

std::string write_input(Target target, const std::uint8_t* data, std::size_t size,
  const std::string& scratchFolder)
{
  const std::string path = scratchFolder + "/input" + extension(target);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Validation and the arrangement on sets small enough for a fuzzer's pace.
void validate_and_arrange(tcr::CrossSectionSet& set)
{
  if (set.planes.size() > 8 || set.vertex_count() > 2000)
  {
    return;
  }
  const tcr::ValidationReport report = tcr::validate_cross_sections(set);
  if (!report.ok())
  {
    return;
  }
  tcr::Arrangement arrangement;
  std::string error;
  tcr::build_arrangement(set, tcr::ArrangementOptions(), arrangement, error);
}

double uniform(std::mt19937_64& engine)
{
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

std::size_t below(std::mt19937_64& engine, std::size_t n)
{
  return n == 0 ? 0 : std::min(n - 1, static_cast<std::size_t>(uniform(engine) * n));
}
} // namespace

std::vector<Target> all_targets()
{
  std::vector<Target> all;
  for (const TargetInfo& t : Targets)
  {
    all.push_back(t.target);
  }
  return all;
}

const char* name(Target target)
{
  return info(target).name;
}

const char* extension(Target target)
{
  return info(target).extension;
}

void run(Target target, const std::uint8_t* data, std::size_t size, const std::string& scratchFolder)
{
  const std::string path = write_input(target, data, size, scratchFolder);
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  if (!tcr::read_cross_sections({ path }, set, &error, &warnings))
  {
    return;
  }
  if (target == Target::Arrangement)
  {
    validate_and_arrange(set);
  }
  else
  {
    tcr::ValidationOptions check;
    check.repair = false;
    if (set.vertex_count() <= 20000)
    {
      tcr::validate_cross_sections(set, check);
    }
  }
}

std::vector<std::string> seeds(Target target, const std::string& scratchFolder)
{
  std::vector<std::string> out;
  // Small valid sets, written by our own writers.
  struct Generated
  {
    const char* shape;
    const char* planes;
    double resolution;
  };
  for (const Generated& g : { Generated{ "sphere", "parallel:2:z", 0.08 },
         Generated{ "torus", "parallel:2:z+oblique:1:4", 0.05 },
         Generated{ "double-torus", "parallel:2:z", 0.05 } })
  {
    std::string error;
    tcr::SliceOptions options;
    options.relativeResolution = g.resolution;
    const tcr::CrossSectionSet set =
      tcr::generate_cross_sections(tcr::make_shape(g.shape), g.planes, options, &error);
    const std::string path = scratchFolder + "/seed" + extension(target);
    std::string bytes;
    if (error.empty() && tcr::write_cross_sections(set, path, &error) &&
      tcr::read_file_to_string(path, bytes, &error))
    {
      out.push_back(bytes);
    }
  }
  // Hostile inputs: counts that declare billions, deep nesting, numbers that are not numbers.
  switch (target)
  {
    case Target::Contour:
    case Target::Arrangement:
      out.push_back("1\n0 0 1 0\n2000000000 2000000000\n0 0 0\n1 0 0\n");
      out.push_back("4000000000\n0 0 1 0\n3 3\n");
      out.push_back("1\nnan 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 1 0 0\n1 2 0 0\n2 0 0 0\n");
      out.push_back("1\n0 0 1 1e308\n3 3\n1e308 -1e308 0\n1 0 0\n0 1 0\n0 1 0 0\n1 2 0 0\n2 0 0 0\n");
      break;
    case Target::Csl:
      out.push_back("CSLC\n1 2\n1 2000000000 1 0 0 1 0\n0 0 0\n");
      out.push_back("CSLC\n2000000000 2000000000\n");
      out.push_back("CSLC\n1 2\n1 3 1 0 0 1 0\n3 h 0\n0 0 0\n1 0 0\n0 1 0\n");
      break;
    case Target::Markups:
      out.push_back(std::string(100000, '[') + std::string(100000, ']'));
      out.push_back("{\"markups\":[{\"type\":\"ClosedCurve\",\"coordinateSystem\":\"LPS\","
                    "\"controlPoints\":[{\"position\":[1e400,0,0]},{\"position\":[0,1,0]},"
                    "{\"position\":[0,0,\"x\"]}]}]}");
      break;
    case Target::Vtk:
      out.push_back("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1000000000 "
                    "float\n0 0 0\nLINES 1 1000000000\n3 0 0 0\n");
      break;
    case Target::Vtp:
      out.push_back("<VTKFile type=\"PolyData\" version=\"1.0\"><PolyData><Piece "
                    "NumberOfPoints=\"1000000000\" NumberOfLines=\"1\"><Points><DataArray "
                    "type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0</DataArray>"
                    "</Points></Piece></PolyData></VTKFile>");
      break;
  }
  return out;
}

std::string mutate(const std::string& input, std::uint64_t seed)
{
  static const char* const tokens[] = { " ", "\n", "-", "0", "1", "-1", "1e308", "-1e308", "nan",
    "inf", "4294967297", "2147483648", "999999999999", ".", "e", "h", "{", "}", "[", "]", "\"",
    ",", ":", "<", ">", "/", "=", "CSLC", "POINTS", "LINES", "POLYGONS", "\"controlPoints\"",
    "\"position\"", "NumberOfPoints=\"", "\0" };
  std::mt19937_64 engine(seed);
  std::string s = input;
  const int edits = 1 + static_cast<int>(below(engine, 4));
  for (int e = 0; e < edits; ++e)
  {
    const std::size_t at = below(engine, s.size() + 1);
    switch (below(engine, 6))
    {
      case 0: // one byte
        if (!s.empty())
        {
          s[below(engine, s.size())] = static_cast<char>(engine() & 0xff);
        }
        break;
      case 1: // a token
      {
        const std::string token = tokens[below(engine, sizeof(tokens) / sizeof(tokens[0]))];
        s.insert(at, token.empty() ? std::string(1, '\0') : token);
        break;
      }
      case 2: // a deletion
        s.erase(at, below(engine, 64) + 1);
        break;
      case 3: // truncation
        s.resize(at);
        break;
      case 4: // a duplicated range
        if (at < s.size())
        {
          s.insert(at, s.substr(at, below(engine, 256) + 1));
        }
        break;
      default: // a digit changed, where numbers are
        for (std::size_t k = 0, i = at; k < s.size(); ++k, ++i)
        {
          const std::size_t j = i % s.size();
          if (s[j] >= '0' && s[j] <= '9')
          {
            s[j] = static_cast<char>('0' + below(engine, 10));
            break;
          }
        }
        break;
    }
  }
  return s;
}
} // namespace tcr_fuzz
