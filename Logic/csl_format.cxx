/*
 * Reader and writer of the .csl format (see csl_format.h for the layout and the orientation
 * rule). Reading mirrors the .contour reader: counts are bounded by the bytes left in the file
 * before anything is allocated, every number is checked, and errors carry "file:line:".
 */
#include "csl_format.h"

#include "file_utilities.h"
#include "plane_equation.h"
#include "text_tokens.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace tcr
{

namespace
{

constexpr double kPlaneFitTolerance = 1e-4; // as in contour_format.cxx

// Orients the curves of one plane by nesting depth: even depth counter-clockwise (material
// inside), odd depth clockwise (a hole). Reversal keeps the first point.
void orient_by_nesting(const Plane& plane, std::vector<Curve*>& curves)
{
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  polygons.reserve(curves.size());
  for (const Curve* c : curves)
  {
    polygons.push_back(project_to_plane(plane, c->points));
  }
  for (std::size_t i = 0; i < curves.size(); ++i)
  {
    int depth = 0;
    for (std::size_t j = 0; j < curves.size(); ++j)
    {
      // Curves do not cross (validation checks that), so one vertex decides containment.
      if (j != i && point_in_polygon(polygons[i][0], polygons[j]))
      {
        ++depth;
      }
    }
    const bool wantCounterClockwise = depth % 2 == 0;
    const bool isCounterClockwise = signed_area(polygons[i]) > 0;
    if (wantCounterClockwise != isCounterClockwise)
    {
      std::reverse(curves[i]->points.begin() + 1, curves[i]->points.end());
    }
  }
}

void parse(TextTokens& tokens, CrossSectionSet& set, std::vector<std::string>& warnings)
{
  if (tokens.at_end())
  {
    tokens.fail("the file is empty");
  }
  tokens.expect_word("CSLC");
  const int maxCount = std::numeric_limits<int>::max() / 2;
  const long long planes = tokens.read_integer("the plane count", 0, maxCount);
  tokens.read_integer("the label count", 0, maxCount);
  // A plane takes at least seven numbers (index, counts, a b c d).
  tokens.require_tokens(static_cast<std::uint64_t>(planes) * 7,
    std::to_string(planes) + " planes");
  int material = 0, materialLine = 0;
  for (int p = 0; p < planes; ++p)
  {
    const std::string name = "plane " + std::to_string(p);
    tokens.read_integer("the index of " + name, std::numeric_limits<int>::min(),
      std::numeric_limits<int>::max());
    const int planeLine = tokens.line();
    const long long nv = tokens.read_integer("the vertex count of " + name, 0, maxCount);
    const long long nc = tokens.read_integer("the component count of " + name, 0, maxCount);
    Eigen::Vector3d abc;
    for (int k = 0; k < 3; ++k)
    {
      abc[k] = tokens.read_double(std::string("coefficient ") + "abc"[k] + " of " + name);
    }
    const double d = tokens.read_double("coefficient d of " + name);
    if (abc.norm() == 0.0)
    {
      tokens.fail(name + ": the normal (a, b, c) is zero");
    }
    tokens.require_tokens(static_cast<std::uint64_t>(3 * nv + 2 * nc),
      name + " (" + std::to_string(nv) + " vertices, " + std::to_string(nc) + " components)");
    std::vector<Eigen::Vector3d> vertices(static_cast<std::size_t>(nv));
    for (long long v = 0; v < nv; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        vertices[v][k] = tokens.read_double(
          std::string(1, "xyz"[k]) + " of vertex " + std::to_string(v) + " of " + name);
      }
    }
    const int planeIndex = static_cast<int>(set.planes.size());
    const std::size_t firstCurve = set.curves.size();
    std::vector<int> owner(static_cast<std::size_t>(nv), -1);
    std::vector<Eigen::Vector3d> used;
    for (long long c = 0; c < nc; ++c)
    {
      const std::string what = name + ", component " + std::to_string(c);
      const long long m = tokens.read_integer("the vertex count of " + what, 0, maxCount);
      const int line = tokens.line();
      const int label = static_cast<int>(
        tokens.read_integer("the label of " + what, 0, std::numeric_limits<int>::max()));
      if (label != 0)
      {
        if (material == 0)
        {
          material = label;
          materialLine = line;
        }
        else if (label != material)
        {
          tokens.fail(what + ": label " + std::to_string(label) + ", but line " +
            std::to_string(materialLine) + " has label " + std::to_string(material) +
            "; multi-material input is not supported (the reconstruction is binary)");
        }
      }
      tokens.require_tokens(static_cast<std::uint64_t>(m), what);
      std::vector<int> cycle;
      cycle.reserve(static_cast<std::size_t>(m));
      for (long long k = 0; k < m; ++k)
      {
        const int index = static_cast<int>(tokens.read_integer(
          "vertex " + std::to_string(k) + " of " + what, 0, maxCount));
        if (index >= nv)
        {
          tokens.fail(what + ": vertex index " + std::to_string(index) +
            " out of range; the plane has " + std::to_string(nv) + " vertices (0-based)");
        }
        cycle.push_back(index);
      }
      // Some writers close the cycle by repeating its first index.
      if (cycle.size() > 1 && cycle.front() == cycle.back())
      {
        cycle.pop_back();
      }
      if (cycle.size() < 3)
      {
        tokens.fail(what + ": " + std::to_string(cycle.size()) +
          " distinct vertices; a closed curve needs at least 3");
      }
      Curve curve;
      curve.plane = planeIndex;
      for (int index : cycle)
      {
        if (owner[index] >= 0)
        {
          tokens.fail(what + ": vertex " + std::to_string(index) + " is used twice (" +
            (owner[index] == c ? std::string("in this component")
                               : "also by component " + std::to_string(owner[index])) +
            "); curves must be simple and must not touch");
        }
        owner[index] = static_cast<int>(c);
        curve.points.push_back(vertices[index]);
        used.push_back(vertices[index]);
      }
      set.curves.push_back(std::move(curve));
    }
    Plane plane;
    std::string detail;
    const PlaneEquationFit fit =
      plane_from_equation(abc, d, used, kPlaneFitTolerance, plane, &detail);
    if (fit == PlaneEquationFit::Mismatch)
    {
      throw ParseError(tokens.source() + ":" + std::to_string(planeLine) + ": " + name +
        ": the plane equation does not match its vertices: " + detail);
    }
    if (fit == PlaneEquationFit::Refitted)
    {
      warnings.push_back(tokens.source() + ":" + std::to_string(planeLine) + ": " + name + ": " +
        detail + "; using the plane fitted to the vertices instead");
    }
    set.planes.push_back(plane);
    std::vector<Curve*> onPlane;
    for (std::size_t c = firstCurve; c < set.curves.size(); ++c)
    {
      onPlane.push_back(&set.curves[c]);
    }
    orient_by_nesting(plane, onPlane);
  }
  for (Curve& c : set.curves)
  {
    c.label = material == 0 ? 1 : material;
  }
  std::string_view extra;
  if (tokens.next(extra))
  {
    tokens.fail("unexpected data after the last of the " + std::to_string(planes) +
      " planes (is the plane count or a vertex or component count wrong?)");
  }
}

} // namespace

bool read_csl_stream(std::istream& in, const std::string& source, CrossSectionSet& set,
  std::string* error, std::vector<std::string>* warnings)
{
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CrossSectionSet result;
  result.source = source;
  result.labelsExplicit = false;
  std::vector<std::string> found;
  try
  {
    TextTokens tokens(std::move(text), source);
    parse(tokens, result, found);
  }
  catch (const ParseError& e)
  {
    if (error)
    {
      *error = e.what();
    }
    return false;
  }
  catch (const std::bad_alloc&)
  {
    if (error)
    {
      *error = source + ": out of memory";
    }
    return false;
  }
  set = std::move(result);
  if (warnings)
  {
    warnings->insert(warnings->end(), found.begin(), found.end());
  }
  return true;
}

bool read_csl(const std::string& path, CrossSectionSet& set, std::string* error,
  std::vector<std::string>* warnings)
{
  std::string text;
  if (!read_file_to_string(path, text, error))
  {
    return false;
  }
  std::istringstream in(std::move(text));
  return read_csl_stream(in, path, set, error, warnings);
}

bool write_csl(const CrossSectionSet& set, const std::string& path, std::string* error)
{
  const int planes = static_cast<int>(set.planes.size());
  std::vector<std::vector<int>> curvesOf(planes);
  int maxLabel = 1;
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    const Curve& curve = set.curves[c];
    if (curve.plane < 0 || curve.plane >= planes || curve.points.size() < 3)
    {
      if (error)
      {
        *error = path + ": curve " + std::to_string(c) +
          " has a plane index out of range or fewer than 3 points";
      }
      return false;
    }
    maxLabel = std::max(maxLabel, curve.label);
    curvesOf[curve.plane].push_back(static_cast<int>(c));
  }
  return write_file_atomically(path,
    [&](const std::string& temporary, std::string* message) {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out)
      {
        *message = path + ": cannot create the file (" + std::strerror(errno) + ")";
        return false;
      }
      out << "CSLC\n" << planes << " " << maxLabel + 1 << "\n";
      for (int p = 0; p < planes; ++p)
      {
        const Eigen::Vector3d n = set.planes[p].normal.normalized();
        const double d = -n.dot(set.planes[p].origin);
        std::size_t nv = 0;
        for (int c : curvesOf[p])
        {
          nv += set.curves[c].points.size();
        }
        out << "\n" << p + 1 << " " << nv << " " << curvesOf[p].size() << " "
            << format_double(n.x()) << " " << format_double(n.y()) << " "
            << format_double(n.z()) << " " << format_double(d) << "\n\n";
        for (int c : curvesOf[p])
        {
          for (const Eigen::Vector3d& x : set.curves[c].points)
          {
            if (!x.allFinite())
            {
              *message = path + ": curve " + std::to_string(c) + ": non-finite coordinates";
              return false;
            }
            out << format_double(x.x()) << " " << format_double(x.y()) << " "
                << format_double(x.z()) << "\n";
          }
        }
        out << "\n";
        std::size_t base = 0;
        for (int c : curvesOf[p])
        {
          const Curve& curve = set.curves[c];
          out << curve.points.size() << " " << curve.label;
          for (std::size_t k = 0; k < curve.points.size(); ++k)
          {
            out << " " << base + k;
          }
          out << "\n";
          base += curve.points.size();
        }
      }
      out.close();
      if (!out)
      {
        *message = path + ": write error (disk full?)";
        return false;
      }
      return true;
    },
    error);
}

} // namespace tcr
