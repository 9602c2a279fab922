// Meshing one cell for the random walk (paper Sec. 4.1).
//
// Passes: validate the boundary (TetGen is only ever handed checked input), refine boundary
// chords, run TetGen with -p (piecewise linear complex: one facet per boundary triangle),
// -Y (no Steiner points on the boundary: the face triangulation shared with the neighbouring
// cell is kept), -z (zero-based), -Q (quiet), -q (quality), -a (volume limit) and -S (Steiner
// cap, which bounds the refinement on any input), then check that the boundary came back
// unchanged, then split inconsistent edges.
//
// In code: validate_cell_boundary (validate_boundary_sizes, measure_boundary_points,
// validate_point_labels, validate_triangle_edges, validate_vertex_links,
// validate_outward_sphere, validate_faces, validate_curve_edges), refine_cell_boundary, then
// tetrahedralize_cell: compose_tetgen_switches, run_tetgen_attempts (attempt_point_order,
// permute_boundary, restore_point_order), copy_tetgen_mesh, validate_boundary_kept,
// attach_boundary_labels, split_inconsistent_edges.
//
// Guard: Debian's libtet is built with TETLIBRARY, so TetGen throws an int on the errors it
// detects, but it can also segfault or loop forever (ARCHITECTURE.md). With `isolate`, TetGen
// runs in a child process (tetgen_process.h: the toporecon-helper helper, or a fork()ed copy
// where there is none) with a CPU-time limit. A crash or a hang then costs one cell, not the
// program.
#include "exploration/cell_mesh.h"

#include "core/tetgen_process.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <mutex>
#include <set>


namespace tcr
{
namespace
{

using Point = std::array<double, 3>;

Point sub(const Point& a, const Point& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Point cross(const Point& a, const Point& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const Point& a)
{
  return std::sqrt(dot(a, a));
}

std::string cell_name(const CellBoundary& b)
{
  return b.cellId >= 0 ? "cell " + std::to_string(b.cellId) : std::string("cell");
}

// Area of the 2D convex hull of points (Andrew's monotone chain).
double hull_area(std::vector<std::array<double, 2>> p)
{
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3)
  {
    return 0.0;
  }
  auto turn = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                const std::array<double, 2>& b)
  { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0)
    {
      --k;
    }
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
  {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i - 1]) <= 0)
    {
      --k;
    }
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  double area = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i)
  {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % h.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * std::abs(area);
}

double boundary_volume(const std::vector<Point>& points, const std::vector<std::array<int, 3>>& t)
{
  double volume = 0.0;
  for (const auto& tri : t)
  {
    volume += dot(points[tri[0]], cross(points[tri[1]], points[tri[2]])) / 6.0;
  }
  return volume;
}

std::mutex& tetgen_mutex()
{
  static std::mutex m;
  return m;
}

// The state of the boundary validation: the boundary, where the first fault goes, and what the
// later checks reuse from the earlier ones.
struct BoundaryCheck
{
  BoundaryCheck(const CellBoundary& boundary, std::string& error_)
    : b(boundary)
    , error(error_)
    , cell(cell_name(boundary))
    , V(boundary.points.size())
    , F(boundary.triangles.size())
  {
  }

  const CellBoundary& b;
  std::string& error;
  std::string cell; // the cell's name, for messages
  std::size_t V = 0;
  std::size_t F = 0;
  double scale = 0.0; // bounding-box diagonal: the unit of the tolerances
  std::map<std::pair<int, int>, int> directed; // uses of each directed triangle edge
};

// Array sizes first: every later check indexes the per-point and per-triangle arrays.
bool validate_boundary_sizes(BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  const std::size_t F = check.F;
  if (V < 4 || F < 4)
  {
    error = cell + ": boundary has " + std::to_string(V) + " points and " + std::to_string(F) +
      " triangles; a closed surface needs at least 4 of each";
    return false;
  }
  if (b.faceId.size() != F || b.triangleInside.size() != F || b.seed.size() != V ||
    b.curveLoop.size() != V)
  {
    error = cell + ": faceId and triangleInside need one value per triangle, seed and curveLoop "
                   "one per point";
    return false;
  }
  return true;
}

// Finite coordinates, and the bounding-box diagonal that scales the area and planarity
// tolerances.
bool measure_boundary_points(BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  Point lo = b.points[0], hi = b.points[0];
  for (const auto& p : b.points)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(p[k]))
      {
        error = cell + ": a boundary point is not finite";
        return false;
      }
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  check.scale = norm(sub(hi, lo));
  return true;
}

// Seed labels 0/1 and curve loops in range, curve points being labelled 1.
bool validate_point_labels(const BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  for (std::size_t v = 0; v < V; ++v)
  {
    if (b.seed[v] != 0 && b.seed[v] != 1)
    {
      error = cell + ": point " + std::to_string(v) + " has seed label " +
        std::to_string(b.seed[v]) + "; boundary seeds are 0 or 1";
      return false;
    }
    if (b.curveLoop[v] >= b.loopCount || (b.curveLoop[v] >= 0 && b.seed[v] != 1))
    {
      error = cell + ": point " + std::to_string(v) + " has curve loop " +
        std::to_string(b.curveLoop[v]) + " (loops: " + std::to_string(b.loopCount) +
        "); curve points are labelled 1";
      return false;
    }
  }
  return true;
}

// A closed, consistently oriented edge structure: indices in range, no degenerate triangle,
// each directed edge used once and its reverse too, every point used. Records the directed
// edges for the Euler characteristic and the curve-edge check.
bool validate_triangle_edges(BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  const std::size_t F = check.F;
  const double scale = check.scale;
  std::map<std::pair<int, int>, int>& directed = check.directed;
  std::vector<int> used(V, 0);
  for (std::size_t f = 0; f < F; ++f)
  {
    const auto& t = b.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= V)
      {
        error = cell + ": triangle " + std::to_string(f) + " has a vertex out of range";
        return false;
      }
      ++used[t[k]];
    }
    const double area = 0.5 * norm(cross(sub(b.points[t[1]], b.points[t[0]]),
                                  sub(b.points[t[2]], b.points[t[0]])));
    if (!(area > 1e-14 * scale * scale))
    {
      error = cell + ": triangle " + std::to_string(f) + " is degenerate (area " +
        std::to_string(area) + ")";
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (++directed[{ t[k], t[(k + 1) % 3] }] > 1)
      {
        error = cell + ": edge (" + std::to_string(t[k]) + ", " + std::to_string(t[(k + 1) % 3]) +
          ") is used twice in the same direction: the surface is not consistently oriented or "
          "not manifold";
        return false;
      }
    }
  }
  for (const auto& [e, count] : directed)
  {
    if (directed.find({ e.second, e.first }) == directed.end())
    {
      error = cell + ": edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) +
        ") has one triangle: the boundary is not closed";
      return false;
    }
  }
  for (std::size_t v = 0; v < V; ++v)
  {
    if (used[v] == 0)
    {
      error = cell + ": point " + std::to_string(v) + " is in no triangle";
      return false;
    }
  }
  return true;
}

// Manifold at every vertex, which the edge checks alone do not ensure (two cones meeting at a
// point pass them).
bool validate_vertex_links(const BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  // Vertex manifoldness: the link of each vertex is one cycle.
  std::vector<std::vector<std::pair<int, int>>> link(V);
  for (const auto& t : b.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      link[t[k]].push_back({ t[(k + 1) % 3], t[(k + 2) % 3] });
    }
  }
  for (std::size_t v = 0; v < V; ++v)
  {
    std::map<int, int> next(link[v].begin(), link[v].end());
    int steps = 0;
    int x = link[v][0].first;
    do
    {
      x = next[x];
      ++steps;
    } while (x != link[v][0].first && steps <= static_cast<int>(link[v].size()));
    if (steps != static_cast<int>(link[v].size()))
    {
      error = cell + ": the surface is not manifold at point " + std::to_string(v);
      return false;
    }
  }
  return true;
}

// A sphere (Euler characteristic 2) facing outward (positive enclosed volume).
bool validate_outward_sphere(const BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  const std::size_t F = check.F;
  const std::map<std::pair<int, int>, int>& directed = check.directed;
  const long long euler = static_cast<long long>(V) - static_cast<long long>(directed.size() / 2) +
    static_cast<long long>(F);
  if (euler != 2)
  {
    error = cell + ": the boundary has Euler characteristic " + std::to_string(euler) +
      "; a cell boundary is a sphere (2)";
    return false;
  }
  if (!(boundary_volume(b.points, b.triangles) > 0.0))
  {
    error = cell + ": the boundary encloses a non-positive volume (triangles face inward?)";
    return false;
  }
  return true;
}

// One face: planar within `tolerance`, its triangles facing along its normal, every boundary
// point on the inner side of its plane (convexity), and its triangles not overlapping.
bool validate_face(const BoundaryCheck& check, int face, const std::vector<int>& tris,
  double tolerance)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  const double scale = check.scale;
  Point normal = { 0, 0, 0 };
  double area = 0.0;
  std::set<int> vertices;
  for (int f : tris)
  {
    const auto& t = b.triangles[f];
    const Point n = cross(sub(b.points[t[1]], b.points[t[0]]), sub(b.points[t[2]], b.points[t[0]]));
    for (int k = 0; k < 3; ++k)
    {
      normal[k] += n[k];
      vertices.insert(t[k]);
    }
    area += 0.5 * norm(n);
  }
  const double length = norm(normal);
  for (int k = 0; k < 3; ++k)
  {
    normal[k] /= length;
  }
  const Point origin = b.points[*vertices.begin()];
  for (int v : vertices)
  {
    const double d = dot(sub(b.points[v], origin), normal);
    if (std::abs(d) > tolerance)
    {
      error = cell + ": face " + std::to_string(face) + " is not planar: point " +
        std::to_string(v) + " is " + std::to_string(d) + " off its plane (tolerance " +
        std::to_string(tolerance) + "); project the face onto its plane first";
      return false;
    }
  }
  for (int f : tris)
  {
    const auto& t = b.triangles[f];
    const Point n = cross(sub(b.points[t[1]], b.points[t[0]]), sub(b.points[t[2]], b.points[t[0]]));
    if (dot(n, normal) <= 0.0)
    {
      error = cell + ": triangle " + std::to_string(f) + " is folded over on face " +
        std::to_string(face);
      return false;
    }
  }
  for (std::size_t v = 0; v < V; ++v)
  {
    if (dot(sub(b.points[v], origin), normal) > tolerance)
    {
      error = cell + ": point " + std::to_string(v) + " lies outside the plane of face " +
        std::to_string(face) + ": the cell is not convex";
      return false;
    }
  }
  // Overlap: the triangles of a face must add up to the area of the face polygon, which is
  // the convex hull of its points (the cell is convex, so every face is).
  Point e1 = std::abs(normal[0]) < 0.9 ? Point{ 1, 0, 0 } : Point{ 0, 1, 0 };
  e1 = cross(normal, e1);
  const double l1 = norm(e1);
  for (int k = 0; k < 3; ++k)
  {
    e1[k] /= l1;
  }
  const Point e2 = cross(normal, e1);
  std::vector<std::array<double, 2>> planar;
  for (int v : vertices)
  {
    const Point d = sub(b.points[v], origin);
    planar.push_back({ dot(d, e1), dot(d, e2) });
  }
  const double hull = hull_area(planar);
  if (area > hull * (1.0 + 1e-9) + 1e-14 * scale * scale)
  {
    error = cell + ": the triangles of face " + std::to_string(face) + " overlap (area " +
      std::to_string(area) + " > face area " + std::to_string(hull) + ")";
    return false;
  }
  return true;
}

// Every face in increasing faceId order, so that the first fault reported is the first face's.
bool validate_faces(const BoundaryCheck& check, const CellMeshOptions& options)
{
  const CellBoundary& b = check.b;
  const std::size_t F = check.F;
  const double scale = check.scale;
  // Faces: planar, outward triangles, convex cell, no overlap.
  std::map<int, std::vector<int>> trianglesOfFace;
  for (std::size_t f = 0; f < F; ++f)
  {
    trianglesOfFace[b.faceId[f]].push_back(static_cast<int>(f));
  }
  const double tolerance = options.planarityTolerance * scale;
  for (const auto& [face, tris] : trianglesOfFace)
  {
    if (!validate_face(check, face, tris, tolerance))
    {
      return false;
    }
  }
  return true;
}

// Curve segments are edges of the triangulation joining two points of one loop, so that the
// mesh can carry the curves exactly.
bool validate_curve_edges(const BoundaryCheck& check)
{
  const CellBoundary& b = check.b;
  std::string& error = check.error;
  const std::string& cell = check.cell;
  const std::size_t V = check.V;
  const std::map<std::pair<int, int>, int>& directed = check.directed;
  for (const auto& e : b.curveEdges)
  {
    if (e[0] < 0 || e[1] < 0 || static_cast<std::size_t>(e[0]) >= V ||
      static_cast<std::size_t>(e[1]) >= V ||
      (directed.find({ e[0], e[1] }) == directed.end()))
    {
      error = cell + ": curve segment (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
        ") is not an edge of the boundary triangulation";
      return false;
    }
    if (b.curveLoop[e[0]] < 0 || b.curveLoop[e[0]] != b.curveLoop[e[1]])
    {
      error = cell + ": curve segment (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
        ") joins points that are not on one loop";
      return false;
    }
  }
  return true;
}

} // namespace

bool validate_cell_boundary(
  const CellBoundary& b, const CellMeshOptions& options, std::string& error)
{
  BoundaryCheck check(b, error);
  return validate_boundary_sizes(check) && measure_boundary_points(check) &&
    validate_point_labels(check) && validate_triangle_edges(check) &&
    validate_vertex_links(check) && validate_outward_sphere(check) &&
    validate_faces(check, options) && validate_curve_edges(check);
}

void refine_cell_boundary(CellBoundary& b, CellMeshReport& report)
{
  std::set<std::pair<int, int>> curve;
  for (const auto& e : b.curveEdges)
  {
    curve.insert({ std::min(e[0], e[1]), std::max(e[0], e[1]) });
  }
  auto add_point = [&b](const Point& p)
  {
    b.points.push_back(p);
    b.seed.push_back(0);
    b.curveLoop.push_back(-1);
    return static_cast<int>(b.points.size()) - 1;
  };
  // Chords: one at a time, since each split changes the triangles around it.
  for (bool changed = true; changed;)
  {
    changed = false;
    std::map<std::pair<int, int>, std::vector<int>> trianglesOfEdge;
    for (std::size_t f = 0; f < b.triangles.size(); ++f)
    {
      const auto& t = b.triangles[f];
      for (int k = 0; k < 3; ++k)
      {
        const int a = t[k], c = t[(k + 1) % 3];
        trianglesOfEdge[{ std::min(a, c), std::max(a, c) }].push_back(static_cast<int>(f));
      }
    }
    for (const auto& [e, tris] : trianglesOfEdge)
    {
      if (b.seed[e.first] != 1 || b.seed[e.second] != 1 || curve.count(e) || tris.size() != 2 ||
        b.triangleInside[tris[0]] || b.triangleInside[tris[1]])
      {
        continue;
      }
      const Point& p = b.points[e.first];
      const Point& q = b.points[e.second];
      const int m = add_point({ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) });
      for (int f : tris)
      {
        std::array<int, 3> t = b.triangles[f];
        int k = 0;
        while (!((t[k] == e.first || t[k] == e.second) &&
          (t[(k + 1) % 3] == e.first || t[(k + 1) % 3] == e.second)))
        {
          ++k;
        }
        const int a = t[k], c = t[(k + 1) % 3], d = t[(k + 2) % 3];
        b.triangles[f] = { a, m, d };
        b.triangles.push_back({ m, c, d });
        b.faceId.push_back(b.faceId[f]);
        b.triangleInside.push_back(b.triangleInside[f]);
      }
      ++report.boundaryChordsSplit;
      changed = true;
      break;
    }
  }
  const std::size_t F = b.triangles.size();
  for (std::size_t f = 0; f < F; ++f)
  {
    const auto t = b.triangles[f];
    if (b.triangleInside[f] || b.seed[t[0]] != 1 || b.seed[t[1]] != 1 || b.seed[t[2]] != 1)
    {
      continue;
    }
    Point c = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        c[j] += b.points[t[k]][j] / 3.0;
      }
    }
    const int m = add_point(c);
    b.triangles[f] = { t[0], t[1], m };
    for (int k = 1; k < 3; ++k)
    {
      b.triangles.push_back({ t[k], t[(k + 1) % 3], m });
      b.faceId.push_back(b.faceId[f]);
      b.triangleInside.push_back(0);
    }
    ++report.boundaryTrianglesSplit;
  }
}

int split_inconsistent_edges(TetMesh& mesh)
{
  std::set<std::pair<int, int>> boundaryEdges;
  for (const auto& t : mesh.boundaryTriangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], c = t[(k + 1) % 3];
      boundaryEdges.insert({ std::min(a, c), std::max(a, c) });
    }
  }
  std::vector<std::array<int, 2>> edges;
  tet_mesh_edges(mesh.tets, edges);
  std::map<std::pair<int, int>, int> midpoint;
  for (const auto& e : edges)
  {
    const int a = e[0], c = e[1];
    if (mesh.seed[a] >= 0 && mesh.seed[a] == mesh.seed[c] && !boundaryEdges.count({ a, c }))
    {
      const int m = static_cast<int>(mesh.points.size());
      const auto& p = mesh.points[a];
      const auto& q = mesh.points[c];
      mesh.points.push_back({ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) });
      mesh.seed.push_back(-1);
      mesh.curveLoop.push_back(-1);
      midpoint[{ a, c }] = m;
    }
  }
  if (midpoint.empty())
  {
    return 0;
  }
  // Each tetrahedron is bisected at its first marked edge in the global (min, max) order, and
  // its children again; a face shared by two tetrahedra sees its own marked edges in the same
  // order from both sides, so the subdivision is conforming. Children keep the orientation.
  std::vector<std::array<int, 4>> result;
  result.reserve(mesh.tets.size() * 2);
  std::vector<std::array<int, 4>> stack;
  static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  for (const auto& tet : mesh.tets)
  {
    stack.push_back(tet);
    while (!stack.empty())
    {
      const std::array<int, 4> t = stack.back();
      stack.pop_back();
      int best = -1;
      std::pair<int, int> bestKey;
      for (int k = 0; k < 6; ++k)
      {
        const int a = t[pairs[k][0]], c = t[pairs[k][1]];
        const std::pair<int, int> key = { std::min(a, c), std::max(a, c) };
        if (midpoint.count(key) && (best < 0 || key < bestKey))
        {
          best = k;
          bestKey = key;
        }
      }
      if (best < 0)
      {
        result.push_back(t);
        continue;
      }
      const int m = midpoint[bestKey];
      std::array<int, 4> first = t, second = t;
      first[pairs[best][1]] = m;  // replace one end by the midpoint in each child
      second[pairs[best][0]] = m;
      stack.push_back(second);
      stack.push_back(first);
    }
  }
  mesh.tets.swap(result);
  return static_cast<int>(midpoint.size());
}

namespace
{

// The TetGen command line ("pYzQ" + "q" + "a" + "S", see the top of the file) for these
// options; the volume limit is relative to the refined cell's volume.
void compose_tetgen_switches(const CellMeshOptions& options, CellMeshReport& report)
{
  char volume[64];
  std::snprintf(volume, sizeof(volume), "%.6g", options.maxVolumeFraction * report.cellVolume);
  report.switches = "pYzQ";
  if (options.radiusEdgeRatio > 0.0)
  {
    char q[32];
    std::snprintf(q, sizeof(q), "q%.4g", options.radiusEdgeRatio);
    report.switches += q;
  }
  if (options.maxVolumeFraction > 0.0)
  {
    report.switches += std::string("a") + volume;
  }
  if (options.maxSteinerPoints > 0)
  {
    report.switches += "S" + std::to_string(options.maxSteinerPoints);
  }
}

// The point order of one attempt: the caller's order first, then a shuffle seeded by the
// attempt number, so that the attempts are the same on every run.
std::vector<int> attempt_point_order(std::size_t count, int attempt)
{
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  if (attempt > 0)
  {
    std::mt19937 shuffle(static_cast<unsigned>(attempt));
    for (std::size_t i = order.size(); i > 1; --i)
    {
      std::swap(order[i - 1], order[shuffle() % i]);
    }
  }
  return order;
}

// The boundary with its points reordered: point i of the result is point order[i] of `b`, and
// the triangles follow their points.
CellBoundary permute_boundary(const CellBoundary& b, const std::vector<int>& order)
{
  CellBoundary permuted = b;
  std::vector<int> position(b.points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    permuted.points[i] = b.points[order[i]];
    position[order[i]] = static_cast<int>(i);
  }
  for (auto& t : permuted.triangles)
  {
    for (int& v : t)
    {
      v = position[v];
    }
  }
  return permuted;
}

// Undoes permute_boundary on TetGen's output, so that the mesh does not depend on the attempt.
void restore_point_order(const std::vector<int>& order, TetGenOutput& out)
{
  // Back to the caller's order: boundary point i of the output is input point order[i].
  // An output without every boundary point (or with a negative index) is left as it is:
  // copy_tetgen_mesh refuses it, and permuting it would write outside the point array.
  const int n = static_cast<int>(order.size());
  if (out.points.size() < 3 * order.size())
  {
    return;
  }
  std::vector<double> points(out.points);
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      points[3 * order[i] + k] = out.points[3 * i + k];
    }
  }
  out.points = std::move(points);
  for (int& v : out.tets)
  {
    v = v >= 0 && v < n ? order[v] : v;
  }
}

// The first of `points` that TetGen's output does not have at the same index, bit for bit
// (-Y keeps the boundary points first and unmoved), or -1.
int first_moved_point(const TetGenOutput& out, const std::vector<Point>& points)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (3 * i + 2 >= out.points.size() ||
      Point{ out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2] } != points[i])
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// A rotation of the boundary about its centroid, for a retry in another frame (attempt k >= 1;
// fixed angles, so deterministic). Rotations keep volumes and radius-edge ratios, so the
// switches stay valid.
struct Frame
{
  Point centroid{ 0, 0, 0 };
  std::array<Point, 3> rows{}; // the rotation's rows

  Point to(const Point& p) const
  {
    const Point d = sub(p, centroid);
    return { dot(rows[0], d), dot(rows[1], d), dot(rows[2], d) };
  }
  Point from(const Point& q) const
  {
    Point p = centroid;
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < 3; ++k)
      {
        p[k] += rows[r][k] * q[r];
      }
    }
    return p;
  }
};

Frame rotated_frame(const CellBoundary& b, int k)
{
  Frame f;
  for (const Point& p : b.points)
  {
    for (int i = 0; i < 3; ++i)
    {
      f.centroid[i] += p[i] / static_cast<double>(b.points.size());
    }
  }
  // Rotation about z by a, then about x by c.
  const double a = 0.3 * k, c = 0.2 * k;
  const double ca = std::cos(a), sa = std::sin(a), cc = std::cos(c), sc = std::sin(c);
  f.rows = { Point{ ca, -sa, 0.0 }, Point{ cc * sa, cc * ca, -sc }, Point{ sc * sa, sc * ca, cc } };
  return f;
}

// Runs TetGen on the refined boundary, isolated or under the mutex, retrying a hang or a crash
// with other point orders, and a crash that every order met in rotated frames. `failure` is
// the last attempt's failure ("" on success) and `failures` lists them all.
void run_tetgen_attempts(const CellBoundary& b, const CellMeshOptions& options,
  CellMeshReport& report, TetGenOutput& out, std::string& failure, std::string& failures)
{
  // TetGen's boundary recovery (-Y: no points on the boundary) can run forever on some inputs,
  // and whether it does depends only on the order of the points (measured on the paper's hip
  // and hand examples). A run that does not finish within its share of the CPU-time limit is
  // therefore retried with the points in another, deterministic, order. The limit is on CPU
  // time, not wall time, so that a loaded machine takes the same attempts as an idle one.
  const int attempts = options.isolate ? std::max(1, options.attempts) : 1;
  const double cpuSeconds = std::ceil(std::max(1.0, options.timeoutSeconds / attempts));
  const double wallSeconds = std::max(60.0, 10.0 * cpuSeconds);
  const auto run = [&](const CellBoundary& input)
  {
    out = TetGenOutput();
    ++report.attempts;
    if (options.isolate)
    {
      return run_tetgen_isolated(
        input.points, input.triangles, report.switches, cpuSeconds, wallSeconds, out);
    }
    std::lock_guard<std::mutex> lock(tetgen_mutex());
    return run_tetgen(input.points, input.triangles, report.switches, out);
  };
  const auto crashed = [](const std::string& why)
  { return why.rfind("TetGen crashed", 0) == 0 || why.rfind("TetGen child", 0) == 0; };
  // TetGen 1.5.0 can also "succeed" with nothing: on a convex cell of 6 planes, 335 points, a
  // closed, consistently oriented, non-intersecting boundary (soak seed 2030, case 224), its
  // exterior removal met "an open face" and took every tetrahedron; the same boundary with the
  // points in another order, or in a rotated frame, gave 991. So an empty mesh is an attempt
  // that failed on the order, and is retried as a hang or a crash is.
  const std::string empty = "TetGen returned no tetrahedra";
  const auto emptied = [&](const std::string& why) { return why.rfind(empty, 0) == 0; };
  const auto check_not_empty = [&](const CellBoundary& input)
  {
    if (failure.empty() && (out.tets.empty() || out.points.size() < 3 * input.points.size()))
    {
      failure = empty + " (" + std::to_string(out.points.size() / 3) + " points for " +
        std::to_string(input.points.size()) + " boundary points)";
    }
  };
  for (int attempt = 0; attempt < attempts; ++attempt)
  {
    const std::vector<int> order = attempt_point_order(b.points.size(), attempt);
    failure = run(permute_boundary(b, order));
    check_not_empty(b);
    if (failure.empty())
    {
      restore_point_order(order, out);
      return;
    }
    failures += (failures.empty() ? "" : "; ") + failure;
    // Only a hang, a crash or an empty mesh depends on the point order; TetGen's own errors
    // do not.
    if (failure.find("of CPU time") == std::string::npos && !crashed(failure) && !emptied(failure))
    {
      return;
    }
  }
  // TetGen 1.5.0's assertion in finddirection ("nonconvex", the soak run: a thin wedge cell of
  // 16 points, every order and every switch) depends on the coordinates' rounding, not on the
  // order: the same cell meshes in a rotated frame. So when the orders end in a crash, two
  // rotated frames are tried (each with one more share of the CPU time). The boundary points
  // are then put back bit for bit, the Steiner points rotated back.
  const bool retryInFrames = options.isolate && (crashed(failure) || emptied(failure));
  for (int k = 1; k <= 2 && retryInFrames && !failure.empty(); ++k)
  {
    const Frame frame = rotated_frame(b, k);
    CellBoundary rotated = b;
    for (Point& p : rotated.points)
    {
      p = frame.to(p);
    }
    failure = run(rotated);
    check_not_empty(rotated);
    const int moved = failure.empty() ? first_moved_point(out, rotated.points) : -1;
    if (moved >= 0)
    {
      failure = "TetGen moved boundary point " + std::to_string(moved);
    }
    if (failure.empty())
    {
      ++report.rotatedFrames;
      const std::size_t n = b.points.size();
      for (std::size_t i = 0; 3 * i + 2 < out.points.size(); ++i)
      {
        const Point p = i < n ? b.points[i]
                              : frame.from({ out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2] });
        std::copy(p.begin(), p.end(), out.points.begin() + 3 * static_cast<std::ptrdiff_t>(i));
      }
      return;
    }
    failures += "; " + failure + " (rotated frame)";
  }
}

// Copies TetGen's V points and its tetrahedra into the mesh, rejecting output that moved a
// boundary point or indexes out of range, and orients every tetrahedron positively.
bool copy_tetgen_mesh(const TetGenOutput& out, const CellBoundary& b, const std::string& cell,
  std::size_t V, TetMesh& mesh, std::string& error)
{
  const std::size_t n = b.points.size();
  if (V < n || out.tets.empty())
  {
    error = cell + ": TetGen returned " + std::to_string(V) + " points for " + std::to_string(n) +
      " boundary points";
    return false;
  }
  const int moved = first_moved_point(out, b.points);
  if (moved >= 0)
  {
    error = cell + ": TetGen moved boundary point " + std::to_string(moved);
    return false;
  }
  mesh.points.resize(V);
  for (std::size_t i = 0; i < V; ++i)
  {
    mesh.points[i] = { out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2] };
  }
  mesh.tets.resize(out.tets.size() / 4);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    std::array<int, 4> tet = { out.tets[4 * t], out.tets[4 * t + 1], out.tets[4 * t + 2],
      out.tets[4 * t + 3] };
    for (int v : tet)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= V)
      {
        error = cell + ": TetGen returned a tetrahedron with a vertex out of range";
        return false;
      }
    }
    const double vol = tet_volume(mesh.points[tet[0]], mesh.points[tet[1]], mesh.points[tet[2]],
      mesh.points[tet[3]]);
    if (vol < 0.0)
    {
      std::swap(tet[2], tet[3]);
    }
    mesh.tets[t] = tet;
  }
  return true;
}

// Compares the faces of the mesh that lie on one tetrahedron only with the given boundary
// triangles.
bool validate_boundary_kept(
  const TetMesh& mesh, const CellBoundary& b, const std::string& cell, std::string& error)
{
  // The boundary must come back unchanged (-Y), else the neighbours would not match.
  std::map<std::array<int, 3>, int> faces;
  static const int opposite[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  for (const auto& t : mesh.tets)
  {
    for (const auto& o : opposite)
    {
      std::array<int, 3> f = { t[o[0]], t[o[1]], t[o[2]] };
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  std::set<std::array<int, 3>> hull;
  for (const auto& [f, count] : faces)
  {
    if (count == 1)
    {
      hull.insert(f);
    }
  }
  std::set<std::array<int, 3>> given;
  for (auto t : b.triangles)
  {
    std::sort(t.begin(), t.end());
    given.insert(t);
  }
  if (hull != given)
  {
    error = cell + ": TetGen changed the boundary triangulation (" + std::to_string(hull.size()) +
      " boundary triangles for " + std::to_string(given.size()) + " given)";
    return false;
  }
  return true;
}

// Carries the boundary and its labels over to the n boundary vertices of the V-vertex mesh;
// TetGen's interior points get no seed and no loop.
void attach_boundary_labels(const CellBoundary& b, std::size_t V, TetMesh& mesh)
{
  const std::size_t n = b.points.size();
  mesh.boundaryTriangles = b.triangles;
  mesh.boundaryVertexCount = static_cast<int>(n);
  mesh.loopCount = b.loopCount;
  mesh.seed.assign(V, -1);
  mesh.curveLoop.assign(V, -1);
  for (std::size_t i = 0; i < n; ++i)
  {
    mesh.seed[i] = b.seed[i];
    mesh.curveLoop[i] = b.curveLoop[i];
  }
}

} // namespace

bool tetrahedralize_cell(const CellBoundary& input, const CellMeshOptions& options,
  TetMesh& mesh, CellMeshReport& report, std::string& error)
{
  report = CellMeshReport();
  mesh = TetMesh();
  if (!validate_cell_boundary(input, options, error))
  {
    return false;
  }
  CellBoundary b = input;
  refine_cell_boundary(b, report);
  const std::string cell = cell_name(b);
  report.cellVolume = boundary_volume(b.points, b.triangles);
  compose_tetgen_switches(options, report);

  TetGenOutput out;
  std::string failure;
  std::string failures;
  run_tetgen_attempts(b, options, report, out, failure, failures);
  if (!failure.empty())
  {
    error = cell + ": " + failures + " (switches -" + report.switches + ", " +
      std::to_string(report.attempts) + " attempt(s) with different point orders and frames)";
    return false;
  }
  const std::size_t V = out.points.size() / 3;
  const std::size_t n = b.points.size();
  if (!copy_tetgen_mesh(out, b, cell, V, mesh, error) ||
    !validate_boundary_kept(mesh, b, cell, error))
  {
    return false;
  }
  attach_boundary_labels(b, V, mesh);
  report.steinerPoints = static_cast<int>(V - n);
  report.inconsistentEdgesSplit = split_inconsistent_edges(mesh);
  return true;
}

CellBoundary box_cell_boundary(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
  int n, const std::vector<BoxDisc>& discs)
{
  CellBoundary b;
  std::map<std::array<int, 3>, int> idOfLattice;
  std::vector<int> faceOfVertex;
  auto vertex = [&](std::array<int, 3> ijk, int face)
  {
    auto it = idOfLattice.find(ijk);
    if (it != idOfLattice.end())
    {
      return it->second;
    }
    Point p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = ijk[k] == n ? hi[k] : lo[k] + (hi[k] - lo[k]) * ijk[k] / n;
    }
    const int id = static_cast<int>(b.points.size());
    b.points.push_back(p);
    // A vertex on a box edge belongs to several faces; discs never reach it.
    int on = 0;
    for (int k = 0; k < 3; ++k)
    {
      on += (ijk[k] == 0 || ijk[k] == n) ? 1 : 0;
    }
    faceOfVertex.push_back(on == 1 ? face : -1);
    idOfLattice[ijk] = id;
    return id;
  };
  for (int face = 0; face < 6; ++face)
  {
    const int axis = face / 2;
    const bool high = face % 2 == 1;
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        int q[4];
        const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
        for (int c = 0; c < 4; ++c)
        {
          std::array<int, 3> ijk;
          ijk[axis] = high ? n : 0;
          ijk[a1] = i + di[c];
          ijk[a2] = j + dj[c];
          q[c] = vertex(ijk, face);
        }
        // (a1, a2, axis) is right-handed, so q0 q1 q2 is counter-clockwise seen from +axis.
        if (high)
        {
          b.triangles.push_back({ q[0], q[1], q[2] });
          b.triangles.push_back({ q[0], q[2], q[3] });
        }
        else
        {
          b.triangles.push_back({ q[0], q[2], q[1] });
          b.triangles.push_back({ q[0], q[3], q[2] });
        }
        b.faceId.push_back(face);
        b.faceId.push_back(face);
      }
    }
  }
  const std::size_t V = b.points.size();
  std::vector<int> disc(V, -1);
  for (std::size_t v = 0; v < V; ++v)
  {
    for (std::size_t d = 0; d < discs.size(); ++d)
    {
      const int axis = discs[d].face / 2;
      if (faceOfVertex[v] != discs[d].face)
      {
        continue;
      }
      const double du = b.points[v][(axis + 1) % 3] - discs[d].u;
      const double dv = b.points[v][(axis + 2) % 3] - discs[d].v;
      if (du * du + dv * dv <= discs[d].radius * discs[d].radius)
      {
        disc[v] = static_cast<int>(d);
      }
    }
  }
  b.triangleInside.assign(b.triangles.size(), 0);
  b.seed.assign(V, 0);
  for (std::size_t f = 0; f < b.triangles.size(); ++f)
  {
    const auto& t = b.triangles[f];
    if (disc[t[0]] >= 0 && disc[t[0]] == disc[t[1]] && disc[t[0]] == disc[t[2]])
    {
      b.triangleInside[f] = 1;
      for (int v : t)
      {
        b.seed[v] = 1;
      }
    }
  }
  // Curve: edges with an inside triangle on one side and an outside one on the other.
  std::map<std::pair<int, int>, int> insideCount, count;
  for (std::size_t f = 0; f < b.triangles.size(); ++f)
  {
    const auto& t = b.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::pair<int, int> e = { std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) };
      ++count[e];
      insideCount[e] += b.triangleInside[f];
    }
  }
  b.curveLoop.assign(V, -1);
  b.loopCount = static_cast<int>(discs.size());
  for (const auto& [e, c] : count)
  {
    if (insideCount[e] == 1)
    {
      b.curveEdges.push_back({ e.first, e.second });
      b.curveLoop[e.first] = disc[e.first];
      b.curveLoop[e.second] = disc[e.second];
    }
  }
  return b;
}

} // namespace tcr
