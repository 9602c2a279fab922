/*
 * Reader and writer of the .csl format (see csl_format.h for the layout and the orientation
 * rule). Reading mirrors the .contour reader: counts are bounded by the bytes left in the file
 * before anything is allocated, every number is checked, and errors carry "file:line:".
 */
#include "io/csl_format.h"

#include "core/file_utilities.h"
#include "core/plane_equation.h"
#include "core/text_tokens.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <sstream>

namespace tcr
{

namespace
{

// Whether `polygon` lies inside `other`, judged at one of its vertices that is not also a
// vertex of `other`: components may share vertices (touching curves), and a shared vertex lies
// on both boundaries, where the even-odd test says nothing. Curves do not cross (validation
// checks that), so one such vertex decides.
bool inside(const std::vector<Eigen::Vector2d>& polygon, const std::vector<Eigen::Vector2d>& other)
{
  for (const Eigen::Vector2d& x : polygon)
  {
    if (std::find(other.begin(), other.end(), x) == other.end())
    {
      return point_in_polygon(x, other);
    }
  }
  return false; // the same vertices: not inside
}

// Orients the curves of one plane by their nesting depth among the curves of their own label:
// even depth counter-clockwise (material inside), odd depth clockwise (a hole). Reversal keeps
// the first point.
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
      if (j != i && curves[j]->label == curves[i]->label && inside(polygons[i], polygons[j]))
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

// One component line: "<vertex count>[h<parent>] <label> <indices...>".
struct Component
{
  std::vector<int> cycle;
  int label = 0;   // as stated; a hole's is its parent's once resolved
  int parent = -1; // for a hole, the 0-based component of the same plane it lies in
  int line = 0;
  std::size_t curve = 0; // index into set.curves
};

// Reads "<count>" or "<count>h<parent>" (the hole syntax).
void read_component_size(TextTokens& tokens, const std::string& what, long long maxCount,
  long long& count, int& parent)
{
  std::string_view token;
  if (!tokens.next(token))
  {
    tokens.fail("expected the vertex count of " + what + ", found the end of the file");
  }
  const std::size_t h = token.find_first_of("hH");
  const std::string_view countText = token.substr(0, h);
  auto parse_integer = [](std::string_view text, long long& value) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
  };
  long long parentValue = -1;
  if (!parse_integer(countText, count) || count < 0 || count > maxCount ||
    (h != std::string_view::npos &&
      (!parse_integer(token.substr(h + 1), parentValue) || parentValue < 0 ||
        parentValue > maxCount)))
  {
    tokens.fail("expected the vertex count of " + what +
      " (an integer, or <count>h<component> for a hole), found '" + std::string(token) + "'");
  }
  parent = static_cast<int>(parentValue);
}

std::string point_text(const Eigen::Vector3d& x)
{
  std::ostringstream text;
  text << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return text.str();
}

// Checks the holes of one plane against their parents and gives every component its label:
// a hole takes its parent's; an unmarked component with label 0 belongs to the innermost
// labelled component around it (a hole written without the mark) or, around nothing, waits for
// the file's material (-1 here).
void resolve_plane_labels(const TextTokens& tokens, const std::string& name,
  const Plane& plane, std::vector<Component>& components, CrossSectionSet& set)
{
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  for (const Component& c : components)
  {
    polygons.push_back(project_to_plane(plane, set.curves[c.curve].points));
  }
  const int n = static_cast<int>(components.size());
  auto fail_at = [&](const Component& c, const std::string& message) {
    throw ParseError(tokens.source() + ":" + std::to_string(c.line) + ": " + message);
  };
  for (int k = 0; k < n; ++k)
  {
    const Component& c = components[k];
    const std::string what = name + ", component " + std::to_string(k);
    if (c.parent < 0)
    {
      continue;
    }
    if (c.parent >= n || c.parent == k)
    {
      fail_at(c, what + ": marked as a hole of component " + std::to_string(c.parent) +
        (c.parent == k ? ", itself"
                       : ", but the plane has components 0 to " + std::to_string(n - 1)));
    }
    const Component& parent = components[c.parent];
    if (parent.parent >= 0)
    {
      fail_at(c, what + ": marked as a hole of component " + std::to_string(c.parent) +
        ", which is itself a hole");
    }
    if (!inside(polygons[k], polygons[c.parent]))
    {
      fail_at(c, what + ": marked as a hole of component " + std::to_string(c.parent) +
        ", but it lies outside that component (its first vertex is at " +
        point_text(set.curves[c.curve].points[0]) + ")");
    }
    if (c.label != 0 && parent.label != 0 && c.label != parent.label)
    {
      fail_at(c, what + ": a hole with label " + std::to_string(c.label) + " in component " +
        std::to_string(c.parent) + " of label " + std::to_string(parent.label) +
        "; a hole belongs to the material around it (label 0 or " +
        std::to_string(parent.label) + ")");
    }
  }
  std::vector<int> label(n);
  for (int k = 0; k < n; ++k)
  {
    const Component& c = components[k];
    // The parent's label; a parent with label 0 is resolved like any unmarked component.
    const Component& owner = c.parent >= 0 ? components[c.parent] : c;
    const int self = c.parent >= 0 ? c.parent : k;
    label[k] = owner.label;
    if (owner.label != 0)
    {
      continue;
    }
    int inner = -1;
    double innerArea = 0.0;
    for (int m = 0; m < n; ++m)
    {
      const double area = std::abs(signed_area(polygons[m]));
      if (m != self && components[m].label != 0 && components[m].parent < 0 &&
        inside(polygons[self], polygons[m]) && (inner < 0 || area < innerArea))
      {
        inner = m;
        innerArea = area;
      }
    }
    label[k] = inner >= 0 ? components[inner].label : -1;
  }
  for (int k = 0; k < n; ++k)
  {
    set.curves[components[k].curve].label = label[k];
  }
}

// What the planes of one file share while they are read: the distinct non-zero labels in order
// of appearance, and the curves of label 0 around nothing (curve, line), resolved at the end.
struct CslLabels
{
  std::vector<int> materials;
  std::vector<std::pair<std::size_t, int>> unlabelled;
};

// One component (curve) of a plane: its size, label and vertex cycle, appended to set.curves.
// `owner` (per plane vertex, the last component using it) refuses a vertex used twice.
Component read_component(TextTokens& tokens, const std::string& what, int maxCount,
  long long nv, long long c, const std::vector<Eigen::Vector3d>& vertices,
  std::vector<int>& owner, std::vector<Eigen::Vector3d>& used, CslLabels& labels,
  CrossSectionSet& set)
{
  Component component;
  long long m = 0;
  read_component_size(tokens, what, maxCount, m, component.parent);
  component.line = tokens.line();
  component.label = static_cast<int>(
    tokens.read_integer("the label of " + what, 0, std::numeric_limits<int>::max()));
  if (component.label != 0 &&
    std::find(labels.materials.begin(), labels.materials.end(), component.label) ==
      labels.materials.end())
  {
    labels.materials.push_back(component.label);
  }
  tokens.require_tokens(static_cast<std::uint64_t>(m), what);
  std::vector<int>& cycle = component.cycle;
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
  curve.plane = static_cast<int>(set.planes.size());
  for (int index : cycle)
  {
    if (owner[index] == c)
    {
      tokens.fail(what + ": vertex " + std::to_string(index) +
        " is used twice in this component; a curve must be simple");
    }
    // A vertex shared with another component is two curves touching (two lobes of a
    // segmentation): each gets its own copy, and validation separates them (with a
    // warning) or refuses them.
    owner[index] = static_cast<int>(c);
    curve.points.push_back(vertices[index]);
    used.push_back(vertices[index]);
  }
  component.curve = set.curves.size();
  set.curves.push_back(std::move(curve));
  return component;
}

// The plane of the equation a x + b y + c z = d, checked against the vertices its components
// use; a slightly different equation is refitted to them (with a warning), a wrong one refused.
Plane plane_of_equation(const TextTokens& tokens, const std::string& name, int planeLine,
  const Eigen::Vector3d& abc, double d, const std::vector<Eigen::Vector3d>& used,
  const std::vector<Component>& components, const std::vector<int>& owner,
  CrossSectionSet& set, std::vector<std::string>& warnings)
{
  Plane plane;
  std::string detail;
  const PlaneEquationFit fit =
    plane_from_equation(abc, d, used, PlaneEquationTolerances(), plane, &detail);
  if (fit == PlaneEquationFit::Mismatch)
  {
    throw ParseError(tokens.source() + ":" + std::to_string(planeLine) + ": " + name +
      ": the plane equation does not match its vertices: " + detail);
  }
  if (fit == PlaneEquationFit::Refitted)
  {
    double moved = 0.0;
    for (const Component& c : components)
    {
      moved = std::max(moved, project_onto_plane(plane, set.curves[c.curve].points));
    }
    std::ostringstream text;
    text << moved;
    warnings.push_back(tokens.source() + ":" + std::to_string(planeLine) + ": " + name + ": " +
      detail + "; using the plane fitted to the vertices instead, onto which its " +
      std::to_string(std::count_if(owner.begin(), owner.end(), [](int o) { return o >= 0; })) +
      " vertices were projected (moved by up to " + text.str() +
      ")");
  }
  return plane;
}

// Plane p of the file: its equation, vertices and components, appended to `set`.
void read_plane(TextTokens& tokens, int p, int maxCount, CrossSectionSet& set,
  CslLabels& labels, std::vector<std::string>& warnings)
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
  std::vector<int> owner(static_cast<std::size_t>(nv), -1);
  std::vector<Eigen::Vector3d> used;
  std::vector<Component> components;
  for (long long c = 0; c < nc; ++c)
  {
    const std::string what = name + ", component " + std::to_string(c);
    components.push_back(
      read_component(tokens, what, maxCount, nv, c, vertices, owner, used, labels, set));
  }
  const Plane plane =
    plane_of_equation(tokens, name, planeLine, abc, d, used, components, owner, set, warnings);
  set.planes.push_back(plane);
  resolve_plane_labels(tokens, name, plane, components, set);
  for (const Component& c : components)
  {
    if (set.curves[c.curve].label < 0)
    {
      labels.unlabelled.emplace_back(c.curve, c.line);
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
  CslLabels labels;
  for (int p = 0; p < planes; ++p)
  {
    read_plane(tokens, p, maxCount, set, labels, warnings);
  }
  std::string_view extra;
  if (tokens.next(extra))
  {
    tokens.fail("unexpected data after the last of the " + std::to_string(planes) +
      " planes (is the plane count or a vertex or component count wrong?)");
  }
  // Label 0 around nothing: the file's one material (1 when every label is 0).
  if (!labels.unlabelled.empty() && labels.materials.size() > 1)
  {
    throw ParseError(tokens.source() + ":" + std::to_string(labels.unlabelled.front().second) +
      ": the component has label 0 and lies inside no labelled component, and the file has " +
      std::to_string(labels.materials.size()) + " materials: which one it bounds is unknown");
  }
  for (const auto& [curve, line] : labels.unlabelled)
  {
    set.curves[curve].label = labels.materials.empty() ? 1 : labels.materials.front();
  }
  // Inside and outside by nesting, per label (see the header).
  std::vector<std::vector<Curve*>> onPlane(set.planes.size());
  for (Curve& c : set.curves)
  {
    onPlane[c.plane].push_back(&c);
  }
  for (std::size_t p = 0; p < set.planes.size(); ++p)
  {
    orient_by_nesting(set.planes[p], onPlane[p]);
  }
}

// For each curve of one plane (ids into set.curves), the position in `ids` of the curve it is
// a hole of, or -1: a clockwise curve is a hole of the smallest counter-clockwise curve of its
// label around it.
std::vector<int> hole_parents(const CrossSectionSet& set, const std::vector<int>& ids)
{
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  std::vector<double> areas;
  for (int c : ids)
  {
    polygons.push_back(project_to_plane(set.planes[set.curves[c].plane], set.curves[c].points));
    areas.push_back(signed_area(polygons.back()));
  }
  std::vector<int> parents(ids.size(), -1);
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    if (areas[k] >= 0)
    {
      continue;
    }
    for (std::size_t m = 0; m < ids.size(); ++m)
    {
      if (m != k && areas[m] > 0 && set.curves[ids[m]].label == set.curves[ids[k]].label &&
        inside(polygons[k], polygons[m]) &&
        (parents[k] < 0 || areas[m] < areas[parents[k]]))
      {
        parents[k] = static_cast<int>(m);
      }
    }
  }
  return parents;
}

} // namespace

bool read_csl_stream(std::istream& in, const std::string& source, CrossSectionSet& set,
  std::string* error, std::vector<std::string>* warnings)
{
  std::string text;
  if (!read_stream_to_string(in, source, text, error))
  {
    return false;
  }
  CrossSectionSet result;
  result.source = source;
  result.labelsExplicit = false;
  const bool parsed = run_parser(source,
    [&](std::vector<std::string>& found) {
      TextTokens tokens(std::move(text), source);
      parse(tokens, result, found);
    },
    error, warnings);
  if (!parsed)
  {
    return false;
  }
  set = std::move(result);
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
  return write_stream_atomically(path,
    [&](std::ostream& out, std::string* message) {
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
              *message = "curve " + std::to_string(c) + ": non-finite coordinates";
              return false;
            }
            out << format_double(x.x()) << " " << format_double(x.y()) << " "
                << format_double(x.z()) << "\n";
          }
        }
        out << "\n";
        const std::vector<int> parents = hole_parents(set, curvesOf[p]);
        std::size_t base = 0;
        for (std::size_t k = 0; k < curvesOf[p].size(); ++k)
        {
          const Curve& curve = set.curves[curvesOf[p][k]];
          out << curve.points.size();
          if (parents[k] >= 0)
          {
            out << "h" << parents[k];
          }
          out << " " << curve.label;
          for (std::size_t k = 0; k < curve.points.size(); ++k)
          {
            out << " " << base + k;
          }
          out << "\n";
          base += curve.points.size();
        }
      }
      return true;
    },
    error);
}

} // namespace tcr
