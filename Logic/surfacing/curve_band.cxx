#include "surfacing/curve_band.h"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace tcr
{

std::vector<double> distance_to_fixed(
  const TriangleSurface& surface, const std::vector<char>& fixed, double reach)
{
  const std::size_t n = surface.points.size();
  std::vector<std::vector<std::pair<int, double>>> neighbours(n);
  for (const std::array<int, 3>& t : surface.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      const double length = (surface.points[a] - surface.points[b]).norm();
      neighbours[a].push_back({ b, length });
      neighbours[b].push_back({ a, length });
    }
  }
  // Dijkstra from all fixed vertices at once, stopped at `reach`.
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t v = 0; v < n && v < fixed.size(); ++v)
  {
    if (fixed[v])
    {
      distance[v] = 0.0;
      queue.push({ 0.0, static_cast<int>(v) });
    }
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue; // a shorter path reached v already
    }
    for (const auto& [u, length] : neighbours[v])
    {
      const double through = d + length;
      if (through < distance[u] && through < reach)
      {
        distance[u] = through;
        queue.push({ through, u });
      }
    }
  }
  return distance;
}

int mark_curve_band(const TriangleSurface& surface, const std::vector<char>& fixed, double reach,
  std::vector<char>& excluded)
{
  const std::vector<double> distance = distance_to_fixed(surface, fixed, reach);
  excluded.resize(surface.triangles.size(), 0);
  int marked = 0;
  for (std::size_t f = 0; f < surface.triangles.size(); ++f)
  {
    const std::array<int, 3>& t = surface.triangles[f];
    if (!excluded[f] && distance[t[0]] < reach && distance[t[1]] < reach && distance[t[2]] < reach)
    {
      excluded[f] = 1;
      ++marked;
    }
  }
  return marked;
}

} // namespace tcr
