// Edge graph and vertex weights of a tetrahedral mesh. Edges are found by sorting the six
// (min, max) keys of every tetrahedron, bucketed by the smaller vertex: no hashing, so the
// order is deterministic.
#include "exploration/tet_mesh.h"

#include <algorithm>
#include <cmath>

namespace tcr
{

void tet_mesh_edges(
  const std::vector<std::array<int, 4>>& tets, std::vector<std::array<int, 2>>& edges)
{
  // Bucketed by the smaller vertex, then each short bucket sorted: the same sorted, unique list
  // as one sort of all 6 T pairs, in a fraction of the time on the large cell meshes.
  static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  edges.clear();
  int vertices = 0;
  for (const auto& t : tets)
  {
    for (int v : t)
    {
      vertices = std::max(vertices, v + 1);
    }
  }
  std::vector<int> start(static_cast<std::size_t>(vertices) + 1, 0);
  for (const auto& t : tets)
  {
    for (const auto& p : pairs)
    {
      ++start[std::min(t[p[0]], t[p[1]]) + 1];
    }
  }
  for (int v = 0; v < vertices; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<int> other(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& t : tets)
  {
    for (const auto& p : pairs)
    {
      const int a = t[p[0]];
      const int b = t[p[1]];
      other[fill[std::min(a, b)]++] = std::max(a, b);
    }
  }
  edges.reserve(other.size() / 4);
  for (int a = 0; a < vertices; ++a)
  {
    const auto first = other.begin() + start[a];
    const auto last = other.begin() + start[a + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it)
    {
      if (it == first || *it != *(it - 1))
      {
        edges.push_back({ a, *it });
      }
    }
  }
}

double tet_volume(const std::array<double, 3>& a, const std::array<double, 3>& b,
  const std::array<double, 3>& c, const std::array<double, 3>& d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
  return det / 6.0;
}

void tet_vertex_weights(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 4>>& tets, std::vector<double>& weights)
{
  weights.assign(points.size(), 0.0);
  for (const auto& t : tets)
  {
    const double v = std::abs(tet_volume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]));
    for (int k = 0; k < 4; ++k)
    {
      weights[t[k]] += v;
    }
  }
}

} // namespace tcr
