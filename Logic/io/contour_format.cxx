/*
 * Reader and writer of the .contour format (see contour_format.h for the layout).
 *
 * Reading, per plane:
 *  1. the plane equation, the counts (bounded by the bytes left in the file, so that a count of
 *     10^12 is an error and not a 10^12-element allocation), the vertices and the edges;
 *  2. edge checks: indices in range, distinct ends, the two labels different, at most one of
 *     them non-zero (an edge between two materials is refused: each material needs its own
 *     curves, since the reconstruction runs once per label);
 *  3. vertex degrees: every used vertex must have exactly two edges (one closed curve through
 *     it); an unused vertex is dropped with a warning;
 *  4. the sign of d that fits the vertices (or a refit, see the header);
 *  5. cycles: walk each closed curve from its lowest vertex; the edge labels must keep the
 *     same material on one side along the whole cycle; the cycle is turned so that the material
 *     is on its left.
 * Errors are thrown as ParseError with "file:line:" and caught in read_contour_stream.
 */
#include "io/contour_format.h"

#include "core/file_utilities.h"
#include "core/plane_equation.h"
#include "core/text_tokens.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

namespace tcr
{

namespace
{

struct Edge
{
  int i = 0;
  int j = 0;
  int left = 0;  // l1
  int right = 0; // l2
  int line = 0;
};

struct RawPlane
{
  Eigen::Vector3d abc = Eigen::Vector3d::Zero();
  double d = 0.0;
  int line = 0;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> vertexLines;
  std::vector<Edge> edges;
};

std::string plane_name(int p)
{
  return "plane " + std::to_string(p);
}

void read_plane(TextTokens& tokens, int p, RawPlane& raw)
{
  const std::string name = plane_name(p);
  for (int k = 0; k < 3; ++k)
  {
    raw.abc[k] = tokens.read_double(std::string("coefficient ") + "abc"[k] + " of " + name);
    if (k == 0)
    {
      raw.line = tokens.line();
    }
  }
  raw.d = tokens.read_double("coefficient d of " + name);
  if (raw.abc.norm() == 0.0)
  {
    tokens.fail(name + ": the normal (a, b, c) is zero");
  }
  const long long maxCount = std::numeric_limits<int>::max() / 2;
  const long long nv = tokens.read_integer("the vertex count of " + name, 0, maxCount);
  const long long ne = tokens.read_integer("the edge count of " + name, 0, maxCount);
  tokens.require_tokens(static_cast<std::uint64_t>(3 * nv + 4 * ne),
    name + " (" + std::to_string(nv) + " vertices, " + std::to_string(ne) + " edges)");
  raw.vertices.resize(static_cast<std::size_t>(nv));
  raw.vertexLines.resize(static_cast<std::size_t>(nv));
  for (long long v = 0; v < nv; ++v)
  {
    const std::string what = "vertex " + std::to_string(v) + " of " + name;
    for (int k = 0; k < 3; ++k)
    {
      raw.vertices[v][k] = tokens.read_double(std::string(1, "xyz"[k]) + " of " + what);
    }
    raw.vertexLines[v] = tokens.line();
  }
  raw.edges.resize(static_cast<std::size_t>(ne));
  for (long long e = 0; e < ne; ++e)
  {
    const std::string what = "edge " + std::to_string(e) + " of " + name;
    Edge& edge = raw.edges[e];
    const long long maxLabel = std::numeric_limits<int>::max();
    edge.i = static_cast<int>(tokens.read_integer("the first vertex of " + what, 0, maxCount));
    edge.line = tokens.line();
    edge.j = static_cast<int>(tokens.read_integer("the second vertex of " + what, 0, maxCount));
    edge.left = static_cast<int>(tokens.read_integer("the left label of " + what, 0, maxLabel));
    edge.right = static_cast<int>(tokens.read_integer("the right label of " + what, 0, maxLabel));
  }
}

// Throws with the edge's line.
[[noreturn]] void fail_at(const TextTokens& tokens, int line, const std::string& message)
{
  throw ParseError(tokens.source() + ":" + std::to_string(line) + ": " + message);
}

// Each vertex's first two edges and its number of edges, of one plane.
struct VertexEdges
{
  std::vector<std::array<int, 2>> incident;
  std::vector<int> degree;
};

// Refuses an edge out of range, a loop, or labels that do not separate one material from the
// outside; counts the edges at each vertex.
VertexEdges check_edges(const TextTokens& tokens, const std::string& name, const RawPlane& raw)
{
  const int nv = static_cast<int>(raw.vertices.size());
  VertexEdges edges{ std::vector<std::array<int, 2>>(nv, { { -1, -1 } }),
    std::vector<int>(nv, 0) };
  std::vector<std::array<int, 2>>& incident = edges.incident;
  std::vector<int>& degree = edges.degree;
  for (std::size_t e = 0; e < raw.edges.size(); ++e)
  {
    const Edge& edge = raw.edges[e];
    const std::string what = name + ", edge " + std::to_string(e) + " (" +
      std::to_string(edge.i) + " " + std::to_string(edge.j) + ")";
    if (edge.i >= nv || edge.j >= nv)
    {
      fail_at(tokens, edge.line, what + ": vertex index " + std::to_string(std::max(edge.i,
        edge.j)) + " out of range; the plane has " + std::to_string(nv) + " vertices (0-based)");
    }
    if (edge.i == edge.j)
    {
      fail_at(tokens, edge.line, what + ": the edge joins a vertex to itself");
    }
    if (edge.left == edge.right)
    {
      fail_at(tokens, edge.line, what + ": both sides have label " + std::to_string(edge.left) +
        "; an edge must separate a material from the outside (label 0)");
    }
    if (edge.left != 0 && edge.right != 0)
    {
      fail_at(tokens, edge.line, what + ": labels " + std::to_string(edge.left) + " and " +
        std::to_string(edge.right) + " on its two sides; a boundary shared by two materials is "
        "not supported (each label is reconstructed on its own): give each material its own "
        "curve, with label 0 (outside) on the other side");
    }
    for (int end : { edge.i, edge.j })
    {
      if (degree[end] < 2)
      {
        incident[end][degree[end]] = static_cast<int>(e);
      }
      ++degree[end];
    }
  }
  return edges;
}

// Every curve vertex needs exactly two edges; a vertex of none is ignored with a warning.
void check_vertex_degrees(const TextTokens& tokens, const std::string& name, const RawPlane& raw,
  const VertexEdges& edges, std::vector<std::string>& warnings)
{
  const int nv = static_cast<int>(raw.vertices.size());
  for (int v = 0; v < nv; ++v)
  {
    const int line = raw.vertexLines[v];
    if (edges.degree[v] == 1)
    {
      fail_at(tokens, line, name + ", vertex " + std::to_string(v) + ": only one edge (line " +
        std::to_string(raw.edges[edges.incident[v][0]].line) + ") ends here, so the curve is not "
        "closed; every curve vertex needs exactly two edges");
    }
    if (edges.degree[v] > 2)
    {
      fail_at(tokens, line, name + ", vertex " + std::to_string(v) + ": " +
        std::to_string(edges.degree[v]) + " edges meet here (curves touch or branch); every "
        "curve vertex needs exactly two edges");
    }
    if (edges.degree[v] == 0)
    {
      warnings.push_back(tokens.source() + ":" + std::to_string(line) + ": " + name +
        ", vertex " + std::to_string(v) + " belongs to no edge and is ignored");
    }
  }
}

// The plane of the stated equation: the sign of d (or a refit) judged on the vertices that
// belong to curves. `vertices` are projected onto a refitted plane.
Plane fit_plane(const TextTokens& tokens, const std::string& name, const RawPlane& raw,
  const std::vector<int>& degree, std::vector<Eigen::Vector3d>& vertices,
  std::vector<std::string>& warnings)
{
  const int nv = static_cast<int>(raw.vertices.size());
  std::vector<Eigen::Vector3d> used;
  used.reserve(nv);
  for (int v = 0; v < nv; ++v)
  {
    if (degree[v] == 2)
    {
      used.push_back(raw.vertices[v]);
    }
  }
  Plane plane;
  std::string detail;
  switch (plane_from_equation(raw.abc, raw.d, used, PlaneEquationTolerances(), plane, &detail))
  {
    case PlaneEquationFit::Stated:
    case PlaneEquationFit::FlippedD:
      break;
    case PlaneEquationFit::Refitted:
    {
      // Measured on the vertices kept (unused ones are dropped below).
      std::ostringstream moved;
      moved << project_onto_plane(plane, used);
      project_onto_plane(plane, vertices);
      warnings.push_back(tokens.source() + ":" + std::to_string(raw.line) + ": " + name + ": " +
        detail + "; using the plane fitted to the vertices instead, onto which its " +
        std::to_string(used.size()) + " vertices were projected (moved by up to " +
        moved.str() + ")");
      break;
    }
    case PlaneEquationFit::Mismatch:
      fail_at(tokens, raw.line, name + ": the plane equation does not match its " +
        std::to_string(used.size()) + " vertices: " + detail);
  }
  return plane;
}

// The cycle through vertex s (its lowest), walked from there and oriented with its material
// on the left; refused when the material changes side or changes along it.
Curve walk_cycle(const TextTokens& tokens, const std::string& name, const RawPlane& raw,
  const VertexEdges& edges, int s, const std::vector<Eigen::Vector3d>& vertices,
  std::vector<char>& done)
{
  const std::vector<std::array<int, 2>>& incident = edges.incident;
  std::vector<int> cycle;
  int forward = 0, backward = 0;
  int firstFlip = -1;
  int firstOther = -1; // first edge whose material differs from the cycle's first edge
  int v = s;
  int e = incident[s][0];
  bool firstForward = true;
  const int material = std::max(raw.edges[e].left, raw.edges[e].right);
  while (true)
  {
    done[v] = 1;
    cycle.push_back(v);
    const Edge& edge = raw.edges[e];
    const int w = edge.i == v ? edge.j : edge.i;
    // The material side: left of i->j when l1 is the material, else left of j->i.
    const int from = edge.left != 0 ? edge.i : edge.j;
    const bool isForward = from == v;
    if (cycle.size() == 1)
    {
      firstForward = isForward;
    }
    else if (isForward != firstForward && firstFlip < 0)
    {
      firstFlip = e;
    }
    (isForward ? forward : backward) += 1;
    if (std::max(edge.left, edge.right) != material && firstOther < 0)
    {
      firstOther = e;
    }
    if (w == s)
    {
      break;
    }
    e = incident[w][0] == e ? incident[w][1] : incident[w][0];
    v = w;
  }
  if (cycle.size() < 3)
  {
    fail_at(tokens, raw.edges[incident[s][0]].line, name + ", curve through vertex " +
      std::to_string(s) + ": a closed curve needs at least 3 vertices, this one has " +
      std::to_string(cycle.size()) + " (duplicate edge?)");
  }
  if (firstFlip >= 0)
  {
    fail_at(tokens, raw.edges[firstFlip].line, name + ", curve through vertex " +
      std::to_string(s) + ": the material changes sides along the curve at this edge (labels "
      "must keep the same side of a closed curve)");
  }
  if (firstOther >= 0)
  {
    const Edge& other = raw.edges[firstOther];
    fail_at(tokens, other.line, name + ", curve through vertex " + std::to_string(s) +
      ": material " + std::to_string(std::max(other.left, other.right)) + " at this edge, "
      "but material " + std::to_string(material) + " at line " +
      std::to_string(raw.edges[incident[s][0]].line) + "; a closed curve bounds one material");
  }
  if (backward > 0)
  {
    std::reverse(cycle.begin() + 1, cycle.end());
  }
  Curve curve;
  curve.label = material;
  curve.points.reserve(cycle.size());
  for (int k : cycle)
  {
    curve.points.push_back(vertices[k]);
  }
  return curve;
}

// Checks one plane's edges and turns them into oriented curves appended to `set`.
void build_curves(const TextTokens& tokens, int p, const RawPlane& raw, CrossSectionSet& set,
  std::vector<std::string>& warnings)
{
  const std::string name = plane_name(p);
  const int nv = static_cast<int>(raw.vertices.size());
  const VertexEdges edges = check_edges(tokens, name, raw);
  check_vertex_degrees(tokens, name, raw, edges, warnings);
  std::vector<Eigen::Vector3d> vertices = raw.vertices; // projected when the plane is refitted
  const Plane plane = fit_plane(tokens, name, raw, edges.degree, vertices, warnings);
  const int planeIndex = static_cast<int>(set.planes.size());
  set.planes.push_back(plane);

  // Cycles, each walked from its lowest vertex.
  std::vector<char> done(nv, 0);
  for (int s = 0; s < nv; ++s)
  {
    if (edges.degree[s] != 2 || done[s])
    {
      continue;
    }
    Curve curve = walk_cycle(tokens, name, raw, edges, s, vertices, done);
    curve.plane = planeIndex;
    set.curves.push_back(std::move(curve));
  }
}

} // namespace

bool read_contour_stream(std::istream& in, const std::string& source, CrossSectionSet& set,
  std::string* error, std::vector<std::string>* warnings)
{
  std::string text;
  if (!read_stream_to_string(in, source, text, error))
  {
    return false;
  }
  CrossSectionSet result;
  result.source = source;
  result.labelsExplicit = true;
  const bool parsed = run_parser(source,
    [&](std::vector<std::string>& found) {
      TextTokens tokens(std::move(text), source);
      if (tokens.at_end())
      {
        tokens.fail("the file is empty");
      }
      const long long planes =
        tokens.read_integer("the plane count", 0, std::numeric_limits<int>::max());
      // Every plane takes at least six numbers (a b c d nv ne).
      tokens.require_tokens(static_cast<std::uint64_t>(planes) * 6,
        std::to_string(planes) + " planes");
      for (int p = 0; p < planes; ++p)
      {
        RawPlane raw;
        read_plane(tokens, p, raw);
        build_curves(tokens, p, raw, result, found);
      }
      std::string_view extra;
      if (tokens.next(extra))
      {
        tokens.fail("unexpected data after the last of the " + std::to_string(planes) +
          " planes (is the plane count or a vertex or edge count wrong?)");
      }
    },
    error, warnings);
  if (!parsed)
  {
    return false;
  }
  set = std::move(result);
  return true;
}

bool read_contour(const std::string& path, CrossSectionSet& set, std::string* error,
  std::vector<std::string>* warnings)
{
  std::string text;
  if (!read_file_to_string(path, text, error))
  {
    return false;
  }
  std::istringstream in(std::move(text));
  return read_contour_stream(in, path, set, error, warnings);
}

bool write_contour_stream(const CrossSectionSet& set, std::ostream& out, std::string* error)
{
  auto failed = [error](const std::string& message) {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  const int planes = static_cast<int>(set.planes.size());
  std::vector<std::vector<int>> curvesOf(planes);
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    const Curve& curve = set.curves[c];
    const std::string name = "curve " + std::to_string(c);
    if (curve.plane < 0 || curve.plane >= planes)
    {
      return failed(name + ": plane index " + std::to_string(curve.plane) + " out of range (" +
        std::to_string(planes) + " planes)");
    }
    if (curve.label <= 0)
    {
      return failed(name + ": label " + std::to_string(curve.label) +
        " (the inside of a curve must have a positive material label)");
    }
    if (curve.points.size() < 3)
    {
      return failed(name + ": " + std::to_string(curve.points.size()) +
        " points; a closed curve needs at least 3");
    }
    curvesOf[curve.plane].push_back(static_cast<int>(c));
  }
  out << planes << "\n";
  for (int p = 0; p < planes; ++p)
  {
    const Plane& plane = set.planes[p];
    const Eigen::Vector3d n = plane.normal.normalized();
    const double d = -n.dot(plane.origin);
    if (!n.allFinite() || !std::isfinite(d))
    {
      return failed("plane " + std::to_string(p) + ": non-finite origin or normal");
    }
    std::size_t nv = 0;
    for (int c : curvesOf[p])
    {
      nv += set.curves[c].points.size();
    }
    out << format_double(n.x()) << " " << format_double(n.y()) << " " << format_double(n.z())
        << " " << format_double(d) << "\n"
        << nv << " " << nv << "\n";
    for (int c : curvesOf[p])
    {
      const Curve& curve = set.curves[c];
      for (std::size_t k = 0; k < curve.points.size(); ++k)
      {
        const Eigen::Vector3d& x = curve.points[k];
        if (!x.allFinite())
        {
          return failed("curve " + std::to_string(c) + " (plane " + std::to_string(p) +
            "), vertex " + std::to_string(k) + ": non-finite coordinates");
        }
        out << format_double(x.x()) << " " << format_double(x.y()) << " "
            << format_double(x.z()) << "\n";
      }
    }
    // Edges as in the shipped files: each curve reversed, outside (0) on the left, the
    // material on the right; the reader turns them back (see contour_format.h).
    std::size_t base = 0;
    for (int c : curvesOf[p])
    {
      const Curve& curve = set.curves[c];
      const std::size_t m = curve.points.size();
      for (std::size_t k = 0; k < m; ++k)
      {
        out << base + (k + 1) % m << " " << base + k << " 0 " << curve.label << "\n";
      }
      base += m;
    }
  }
  if (!out)
  {
    return failed("write error");
  }
  return true;
}

bool write_contour(const CrossSectionSet& set, const std::string& path, std::string* error)
{
  return write_stream_atomically(path,
    [&set](std::ostream& out, std::string* message) {
      return write_contour_stream(set, out, message);
    },
    error);
}

} // namespace tcr
