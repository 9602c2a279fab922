// Edge graph and vertex weights of a tetrahedral mesh. Edges are found by sorting the six
// (min, max) keys of every tetrahedron: no hashing, so the order is deterministic.
#include "exploration/tet_mesh.h"

#include <algorithm>
#include <cmath>

namespace tcr
{

void tet_mesh_edges(
  const std::vector<std::array<int, 4>>& tets, std::vector<std::array<int, 2>>& edges)
{
  static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  edges.clear();
  edges.reserve(tets.size() * 6);
  for (const auto& t : tets)
  {
    for (const auto& p : pairs)
    {
      const int a = t[p[0]];
      const int b = t[p[1]];
      edges.push_back({ std::min(a, b), std::max(a, b) });
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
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
