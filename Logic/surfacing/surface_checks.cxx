// Surface checks. Topology is counted on the triangle list with hashed undirected edges; a
// vertex is manifold when the link formed by the edges opposite to it in its triangles is one
// cycle (interior) or one path (on a boundary). Geometry (self-intersections, distances of the
// curve vertices) goes through CGAL with exact predicates.
#include "surfacing/surface_checks.h"
#include "surfacing/intersection_tester.h"
#include "core/union_find.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <unordered_map>

namespace tcr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;

std::uint64_t edge_key(int a, int b)
{
  const std::uint32_t lo = static_cast<std::uint32_t>(std::min(a, b));
  const std::uint32_t hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

struct EdgeUse
{
  int count = 0;
  int forward = 0; // uses running from the smaller to the larger index
  int firstTriangle = -1;
};


// Whether the link of a vertex (the opposite edges of its triangles) is a single cycle or a
// single simple path. The link's distinct vertices are sorted in buffers the caller keeps and
// found by binary search, with no allocation per vertex: on a 130 k-triangle surface the
// hashed version (two maps per vertex) was most of the check's time.
struct LinkTest
{
  std::vector<int> vertex; // the link's distinct vertices, in order
  std::vector<int> degree; // their number of link edges
  std::vector<int> parent; // union-find over the link vertices, for connectedness

  int index_of(int v) const
  {
    return static_cast<int>(std::lower_bound(vertex.begin(), vertex.end(), v) - vertex.begin());
  }

  bool is_disc(const std::vector<std::array<int, 2>>& link)
  {
    vertex.clear();
    for (const auto& e : link)
    {
      vertex.push_back(e[0]);
      vertex.push_back(e[1]);
    }
    std::sort(vertex.begin(), vertex.end());
    vertex.erase(std::unique(vertex.begin(), vertex.end()), vertex.end());
    degree.assign(vertex.size(), 0);
    parent.resize(vertex.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto& e : link)
    {
      const int a = index_of(e[0]);
      const int b = index_of(e[1]);
      ++degree[a];
      ++degree[b];
      parent[find_root(parent, a)] = find_root(parent, b);
    }
    int ends = 0;
    for (const int d : degree)
    {
      if (d > 2)
      {
        return false;
      }
      ends += d == 1 ? 1 : 0;
    }
    if (ends != 0 && ends != 2)
    {
      return false;
    }
    // Every vertex of degree <= 2 with 0 or 2 ends: one cycle or one path exactly when connected.
    int roots = 0;
    for (std::size_t i = 0; i < parent.size(); ++i)
    {
      roots += find_root(parent, static_cast<int>(i)) == static_cast<int>(i) ? 1 : 0;
    }
    return roots == 1;
  }
};

// Fills r.vertices (those some usable triangle uses) and r.nonManifoldVertices.
void count_vertices(const TriangleSurface& surface, const std::vector<char>& usable, SurfaceReport& r)
{
  const int nv = static_cast<int>(surface.points.size());
  const int nf = static_cast<int>(surface.triangles.size());
  // Triangles around each vertex, as offsets into one array (counted first).
  std::vector<int> first(static_cast<std::size_t>(nv) + 1, 0);
  for (int t = 0; t < nf; ++t)
  {
    for (int k = 0; usable[t] && k < 3; ++k)
    {
      ++first[surface.triangles[t][k] + 1];
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    first[v + 1] += first[v];
  }
  std::vector<int> around(first[nv]);
  std::vector<int> next(first.begin(), first.end() - 1);
  for (int t = 0; t < nf; ++t)
  {
    for (int k = 0; usable[t] && k < 3; ++k)
    {
      around[next[surface.triangles[t][k]]++] = t;
    }
  }
  LinkTest linkTest;
  std::vector<std::array<int, 2>> link;
  for (int v = 0; v < nv; ++v)
  {
    if (first[v] == first[v + 1])
    {
      continue;
    }
    ++r.vertices;
    link.clear();
    for (int i = first[v]; i < first[v + 1]; ++i)
    {
      const std::array<int, 3>& tri = surface.triangles[around[i]];
      const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      link.push_back({ tri[(k + 1) % 3], tri[(k + 2) % 3] });
    }
    r.nonManifoldVertices += linkTest.is_disc(link) ? 0 : 1;
  }
}

std::string fmt(const char* format, int a, int b = 0)
{
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}
} // namespace

bool SurfaceReport::valid(int wantedGenus) const
{
  return problem(wantedGenus).empty();
}

std::string SurfaceReport::problem(int wantedGenus) const
{
  if (triangles == 0)
  {
    return "the surface has no triangles";
  }
  if (degenerateTriangles > 0)
  {
    return fmt("%d triangles are degenerate (repeated vertices or zero area)", degenerateTriangles);
  }
  if (boundaryEdges > 0)
  {
    return fmt("the surface is not closed: %d edges border only one triangle", boundaryEdges);
  }
  if (nonManifoldEdges > 0)
  {
    return fmt("%d edges are shared by three or more triangles", nonManifoldEdges);
  }
  if (nonManifoldVertices > 0)
  {
    return fmt("%d vertices are not manifold (their triangles do not form one disc)",
      nonManifoldVertices);
  }
  if (inconsistentEdges > 0)
  {
    return fmt("the triangles are not consistently oriented along %d edges", inconsistentEdges);
  }
  if (components != 1)
  {
    return fmt("the surface has %d connected components instead of 1", components);
  }
  if (genus != wantedGenus)
  {
    return fmt("the surface has genus %d instead of %d", genus, wantedGenus);
  }
  if (selfIntersections == kSelfIntersectionsUnchecked)
  {
    return "the self-intersection test could not run (a vertex coordinate is not finite)";
  }
  if (selfIntersections > 0)
  {
    return fmt("%d pairs of triangles intersect", selfIntersections);
  }
  if (curveVerticesOff > 0)
  {
    return fmt("%d input curve vertices are not on the surface", curveVerticesOff);
  }
  return std::string();
}

bool self_intersecting_pairs(
  const TriangleSurface& surface, std::vector<std::pair<int, int>>& pairs)
{
  pairs.clear();
  IntersectionTester tester;
  if (!tester.build(surface.points, surface.triangles))
  {
    return false;
  }
  tester.all_pairs(pairs);
  return true;
}

SurfaceReport check_surface(const TriangleSurface& surface, const SurfaceCheckOptions& options)
{
  SurfaceReport r;
  const int nv = static_cast<int>(surface.points.size());
  const int nf = static_cast<int>(surface.triangles.size());
  r.triangles = nf;

  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(static_cast<std::size_t>(nf) * 2);
  std::vector<char> usable(nf, 0); // triangles with three distinct valid corners
  for (int t = 0; t < nf; ++t)
  {
    const std::array<int, 3>& tri = surface.triangles[t];
    bool bad = false;
    for (int k = 0; k < 3; ++k)
    {
      bad = bad || tri[k] < 0 || tri[k] >= nv;
    }
    if (bad || tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      ++r.degenerateTriangles;
      continue;
    }
    const Eigen::Vector3d n = (surface.points[tri[1]] - surface.points[tri[0]])
                                .cross(surface.points[tri[2]] - surface.points[tri[0]]);
    if (!(n.squaredNorm() > 0.0))
    {
      ++r.degenerateTriangles;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      EdgeUse& e = edges[edge_key(a, b)];
      ++e.count;
      e.forward += a < b ? 1 : 0;
      if (e.firstTriangle < 0)
      {
        e.firstTriangle = t;
      }
    }
    usable[t] = 1;
  }
  r.edges = static_cast<int>(edges.size());
  for (const auto& [key, e] : edges)
  {
    r.boundaryEdges += e.count == 1 ? 1 : 0;
    r.nonManifoldEdges += e.count >= 3 ? 1 : 0;
    r.inconsistentEdges += e.count == 2 && e.forward != 1 ? 1 : 0;
  }

  count_vertices(surface, usable, r);

  // Components through shared edges.
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (int t = 0; t < nf; ++t)
  {
    const std::array<int, 3>& tri = surface.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const auto it = edges.find(edge_key(tri[k], tri[(k + 1) % 3]));
      if (it != edges.end())
      {
        parent[find_root(parent, t)] = find_root(parent, it->second.firstTriangle);
      }
    }
  }
  for (int t = 0; t < nf; ++t)
  {
    r.components += find_root(parent, t) == t ? 1 : 0;
  }
  r.euler = r.vertices - r.edges + r.triangles;
  if (r.closed() && r.manifold() && r.components == 1 && r.degenerateTriangles == 0 &&
    (2 - r.euler) % 2 == 0)
  {
    r.genus = (2 - r.euler) / 2;
  }

  // Geometry needs a valid combinatorial surface to mean anything.
  const bool wellFormed = r.degenerateTriangles == 0 && r.nonManifoldEdges == 0 &&
    r.nonManifoldVertices == 0 && r.inconsistentEdges == 0;
  if (options.selfIntersections && wellFormed && nf > 0)
  {
    std::vector<std::pair<int, int>> pairs;
    r.selfIntersections = self_intersecting_pairs(surface, pairs)
      ? static_cast<int>(pairs.size())
      : kSelfIntersectionsUnchecked;
  }

  if (!options.curveVertices.empty() && nf > 0)
  {
    using Triangle3 = Kernel::Triangle_3;
    using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle3>::iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
    std::vector<Triangle3> soup;
    soup.reserve(nf);
    for (const std::array<int, 3>& tri : surface.triangles)
    {
      if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0 || tri[0] >= nv || tri[1] >= nv || tri[2] >= nv)
      {
        continue;
      }
      auto P = [&](int i) {
        const Eigen::Vector3d& p = surface.points[i];
        return Point3(p.x(), p.y(), p.z());
      };
      soup.emplace_back(P(tri[0]), P(tri[1]), P(tri[2]));
    }
    Tree tree(soup.begin(), soup.end());
    tree.accelerate_distance_queries();
    r.curveVerticesOff = 0;
    for (const Eigen::Vector3d& p : options.curveVertices)
    {
      const double d = std::sqrt(CGAL::to_double(tree.squared_distance(Point3(p.x(), p.y(), p.z()))));
      r.curveDistance = std::max(r.curveDistance, d);
      r.curveVerticesOff += d > options.curveTolerance ? 1 : 0;
    }
  }
  return r;
}

} // namespace tcr
