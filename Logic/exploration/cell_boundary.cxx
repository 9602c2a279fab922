// A cell's closed boundary from the shared face triangulations, and the closed-surface check.
//
// Nothing geometric is computed here: the faces were triangulated once (face_triangulation.cxx),
// so this only selects, flips and renumbers. The checks are still worth running on every cell:
// they are what TetGen -p -Y relies on, and a failure here names the cell instead of surfacing
// later as a TetGen crash or a hole in the glued surface.
#include "exploration/cell_boundary.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace tcr
{
namespace
{

std::int64_t edge_key(int a, int b)
{
  return (static_cast<std::int64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

} // namespace

std::string closed_surface_fault(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double* volume)
{
  const int V = static_cast<int>(points.size());
  std::unordered_map<std::int64_t, int> directed;
  directed.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (a < 0 || a >= V || a == b)
      {
        return "triangle " + std::to_string(t) + " has a bad or repeated vertex";
      }
      if (!directed.emplace(edge_key(a, b), static_cast<int>(t)).second)
      {
        return "edge (" + std::to_string(a) + ", " + std::to_string(b) +
               ") is used twice in the same direction (non-manifold or inconsistently oriented)";
      }
    }
  }
  for (const auto& [k, t] : directed)
  {
    const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffff);
    if (!directed.count(edge_key(b, a)))
    {
      return "edge (" + std::to_string(a) + ", " + std::to_string(b) +
             ") has one triangle only (the surface has a hole)";
    }
  }
  // Manifold at vertices: the link of v (edge b -> c of every triangle (v, b, c)) is one cycle.
  std::vector<std::vector<std::array<int, 2>>> link(V);
  for (const auto& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      link[tri[k]].push_back({ { tri[(k + 1) % 3], tri[(k + 2) % 3] } });
    }
  }
  for (int v = 0; v < V; ++v)
  {
    if (link[v].empty())
    {
      continue; // an unused point does no harm to the surface
    }
    std::unordered_map<int, int> next;
    for (const auto& e : link[v])
    {
      next[e[0]] = e[1];
    }
    int steps = 0;
    int b = link[v][0][0];
    do
    {
      auto it = next.find(b);
      if (it == next.end())
      {
        return "the triangles around vertex " + std::to_string(v) + " do not close";
      }
      b = it->second;
      ++steps;
    } while (b != link[v][0][0] && steps <= static_cast<int>(link[v].size()));
    if (steps != static_cast<int>(link[v].size()))
    {
      return "vertex " + std::to_string(v) + " is non-manifold (" + std::to_string(link[v].size()) +
             " triangles in more than one fan)";
    }
  }
  if (volume)
  {
    // Relative to the first point, for precision far from the origin.
    double sum = 0.0;
    const std::array<double, 3> o =
      points.empty() ? std::array<double, 3> { { 0, 0, 0 } } : points[0];
    for (const auto& tri : triangles)
    {
      double p[3][3];
      for (int k = 0; k < 3; ++k)
      {
        for (int d = 0; d < 3; ++d)
        {
          p[k][d] = points[tri[k]][d] - o[d];
        }
      }
      sum += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
             p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
             p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    }
    *volume = sum / 6.0;
  }
  return "";
}

bool cell_boundary(const Arrangement& arrangement,
  const ArrangementTriangulation& tri,
  int cell,
  CellBoundary& b,
  std::vector<int>& pointIds,
  std::string& error)
{
  b = CellBoundary();
  pointIds.clear();
  error.clear();
  const PlaneArrangement& pa = arrangement.cells;
  const CurveArrangement& ca = arrangement.curves;
  const std::string name = "cell " + std::to_string(cell);
  if (cell < 0 || cell >= static_cast<int>(pa.cells.size()) ||
      tri.faces.size() != pa.faces.size() || ca.cells.size() != pa.cells.size())
  {
    error = name + ": no such cell, or the triangulation is not of this arrangement";
    return false;
  }
  b.cellId = cell;
  const std::vector<Loop>& loops = ca.cells[cell].loops;
  b.loopCount = static_cast<int>(loops.size());
  std::unordered_map<int, std::pair<int, bool>> arcLoop; // arc -> (loop, reversed)
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    for (std::size_t i = 0; i < loops[l].arcs.size(); ++i)
    {
      arcLoop[loops[l].arcs[i]] = { static_cast<int>(l), loops[l].reversed[i] };
    }
  }

  std::unordered_map<int, int> local; // global -> cell-local
  auto local_id = [&](int g)
  {
    auto it = local.find(g);
    if (it != local.end())
    {
      return it->second;
    }
    const int id = static_cast<int>(b.points.size());
    local.emplace(g, id);
    const Eigen::Vector3d& p = tri.points[g];
    b.points.push_back({ { p.x(), p.y(), p.z() } });
    b.seed.push_back(tri.seed[g]);
    b.curveLoop.push_back(-1);
    pointIds.push_back(g);
    return id;
  };
  for (int f : pa.cells[cell].faces)
  {
    const int sign = pa.outward_sign(f, cell);
    if (sign == 0)
    {
      error = name + ": face " + std::to_string(f) + " is listed but is not the cell's";
      return false;
    }
    const FaceTriangulation& ft = tri.faces[f];
    for (std::size_t t = 0; t < ft.triangles.size(); ++t)
    {
      std::array<int, 3> g;
      for (int k = 0; k < 3; ++k)
      {
        g[k] = local_id(ft.pointIds[ft.triangles[t][k]]);
      }
      if (sign < 0)
      {
        std::swap(g[1], g[2]);
      }
      b.triangles.push_back(g);
      b.faceId.push_back(f);
      b.triangleInside.push_back(ft.inside[t]);
    }
    for (std::size_t e = 0; e < ft.constrainedEdges.size(); ++e)
    {
      const int arc = ft.constrainedEdgeArc[e];
      auto it = arcLoop.find(arc);
      if (it == arcLoop.end())
      {
        error = name + ": arc " + std::to_string(arc) + " on face " + std::to_string(f) +
                " is in none of the cell's loops";
        return false;
      }
      const int l = it->second.first;
      std::array<int, 2> c = { { local_id(ft.pointIds[ft.constrainedEdges[e][0]]),
        local_id(ft.pointIds[ft.constrainedEdges[e][1]]) } };
      if (it->second.second)
      {
        std::swap(c[0], c[1]);
      }
      for (int v : c)
      {
        if (b.curveLoop[v] >= 0 && b.curveLoop[v] != l)
        {
          error = name + ": point " + std::to_string(pointIds[v]) + " lies on loops " +
                  std::to_string(b.curveLoop[v]) + " and " + std::to_string(l);
          return false;
        }
        b.curveLoop[v] = l;
        if (b.seed[v] != 1)
        {
          error = name + ": curve point " + std::to_string(pointIds[v]) + " has seed 0";
          return false;
        }
      }
      b.curveEdges.push_back(c);
    }
  }
  double volume = 0.0;
  const std::string fault = closed_surface_fault(b.points, b.triangles, &volume);
  if (!fault.empty())
  {
    error = name + ": the boundary triangulation is not a closed oriented surface: " + fault;
    return false;
  }
  const double expected = pa.cells[cell].volume;
  if (!(volume > 0.0) || std::abs(volume - expected) > 1e-6 * expected + 1e-12 * pa.box_volume())
  {
    error = name + ": the boundary encloses volume " + std::to_string(volume) +
            " but the cell's volume is " + std::to_string(expected);
    return false;
  }
  return true;
}

bool cell_boundary(const Arrangement& arrangement,
  const ArrangementTriangulation& triangulation,
  int cell,
  CellBoundary& boundary,
  std::string& error)
{
  std::vector<int> ids;
  return cell_boundary(arrangement, triangulation, cell, boundary, ids, error);
}

} // namespace tcr
