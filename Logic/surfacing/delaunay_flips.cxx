#include "surfacing/delaunay_flips.h"
#include "core/edge_key.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace tcr
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

// The angle between two vectors, robust near 0 and 180 degrees.
double angle_between(const Eigen::Vector3d& m, const Eigen::Vector3d& n)
{
  return std::atan2(m.cross(n).norm(), m.dot(n));
}

// The angle at `apex` of the triangle (apex, p, q).
double angle_at(const Eigen::Vector3d& apex, const Eigen::Vector3d& p, const Eigen::Vector3d& q)
{
  return angle_between(p - apex, q - apex);
}

struct EdgeUse
{
  int count = 0;
  std::array<int, 2> triangle{ { -1, -1 } };
};

class Flipper
{
public:
  Flipper(const std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles,
    const std::vector<char>& frozen, const std::vector<std::uint64_t>& held,
    const DelaunayFlipOptions& options)
    : P(points)
    , T(triangles)
    , Frozen(frozen)
    , Held(held.begin(), held.end())
    , MaxBend(options.maxBend * kPi / 180.0)
    , CapAngle(options.capAngle * kPi / 180.0)
  {
    Degree.assign(P.size(), 0);
    for (int t = 0; t < static_cast<int>(T.size()); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        EdgeUse& use = Edges[edge_key(T[t][k], T[t][(k + 1) % 3])];
        if (use.count < 2)
        {
          use.triangle[use.count] = t;
        }
        ++use.count;
      }
    }
    Border.assign(P.size(), 0);
    for (const auto& entry : Edges)
    {
      const int u = static_cast<int>(entry.first >> 32), v = static_cast<int>(entry.first & 0xffffffffu);
      ++Degree[u];
      ++Degree[v];
      if (entry.second.count == 1)
      {
        Border[u] = Border[v] = 1;
      }
    }
  }

  // One pass over the edges in key order; returns the flips made.
  int pass(DelaunayFlipReport& report)
  {
    std::vector<std::uint64_t> keys;
    keys.reserve(Edges.size());
    for (const auto& entry : Edges)
    {
      keys.push_back(entry.first);
    }
    std::sort(keys.begin(), keys.end());
    int flips = 0;
    for (const std::uint64_t key : keys)
    {
      const auto it = Edges.find(key);
      if (it != Edges.end() && try_flip(key, it->second, report))
      {
        ++flips;
      }
    }
    return flips;
  }

private:
  // After losing an edge, an interior vertex still has three neighbours, a border vertex two
  // (one triangle, a corner of the border).
  bool keeps_a_fan(int v) const { return Degree[v] > (Border[v] ? 2 : 3); }

  bool frozen(int t) const { return t < static_cast<int>(Frozen.size()) && Frozen[t]; }

  // The corner of triangle t opposite the edge (a, b), or -1.
  int opposite(int t, int a, int b) const
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = T[t][k];
      if (v != a && v != b)
      {
        return v;
      }
    }
    return -1;
  }

  bool try_flip(std::uint64_t key, const EdgeUse& use, DelaunayFlipReport& report)
  {
    if (use.count != 2 || Held.count(key) || frozen(use.triangle[0]) || frozen(use.triangle[1]))
    {
      return false;
    }
    // t1 runs a -> b, t2 runs b -> a (a consistently oriented pair).
    int t1 = use.triangle[0], t2 = use.triangle[1];
    int a = -1, b = -1;
    for (int k = 0; k < 3; ++k)
    {
      const int u = T[t1][k], v = T[t1][(k + 1) % 3];
      if (edge_key(u, v) == key)
      {
        a = u;
        b = v;
      }
    }
    bool reversed = false; // t2 must run b -> a
    for (int k = 0; k < 3; ++k)
    {
      reversed = reversed || (T[t2][k] == b && T[t2][(k + 1) % 3] == a);
    }
    const int c = a < 0 ? -1 : opposite(t1, a, b), d = a < 0 ? -1 : opposite(t2, a, b);
    if (!reversed || a < 0 || c < 0 || d < 0 || c == d || Edges.count(edge_key(c, d)) || !keeps_a_fan(a) ||
      !keeps_a_fan(b))
    {
      return false;
    }
    const Eigen::Vector3d &A = P[a], &B = P[b], &C = P[c], &D = P[d];
    const double gamma = angle_at(C, A, B), delta = angle_at(D, B, A);
    if (!(gamma + delta > kPi * (1.0 + 1e-6)))
    {
      return false;
    }
    const Eigen::Vector3d n1 = (B - A).cross(C - A), n2 = (A - B).cross(D - B);
    const bool cap = std::max(gamma, delta) > CapAngle;
    if (!cap && angle_between(n1, n2) > MaxBend)
    {
      return false; // a bent quad: the flip would change the shape
    }
    const Eigen::Vector3d m1 = (D - A).cross(C - A), m2 = (B - D).cross(C - D);
    const Eigen::Vector3d reference = n1 + n2;
    const double scale = std::max({ (A - B).squaredNorm(), (C - D).squaredNorm(), 1e-300 });
    if (m1.norm() <= 1e-12 * scale || m2.norm() <= 1e-12 * scale || m1.dot(reference) <= 0.0 ||
      m2.dot(reference) <= 0.0 || angle_between(m1, m2) > (cap ? 3.0 * MaxBend : MaxBend))
    {
      return false;
    }
    if (cap)
    {
      ++report.capsFlipped;
    }
    ++report.flips;
    // (a, b, c), (b, a, d) -> (a, d, c), (d, b, c): the edges (a, d) and (b, c) change triangle.
    T[t1] = { { a, d, c } };
    T[t2] = { { d, b, c } };
    Edges.erase(key);
    EdgeUse& cd = Edges[edge_key(c, d)];
    cd.count = 2;
    cd.triangle = { { t1, t2 } };
    replace(edge_key(a, d), t2, t1);
    replace(edge_key(b, c), t1, t2);
    --Degree[a];
    --Degree[b];
    ++Degree[c];
    ++Degree[d];
    return true;
  }

  void replace(std::uint64_t key, int from, int to)
  {
    EdgeUse& use = Edges[key];
    for (int& t : use.triangle)
    {
      if (t == from)
      {
        t = to;
      }
    }
  }

  const std::vector<Eigen::Vector3d>& P;
  std::vector<std::array<int, 3>>& T;
  const std::vector<char>& Frozen;
  const std::unordered_set<std::uint64_t> Held;
  const double MaxBend;
  const double CapAngle;
  std::unordered_map<std::uint64_t, EdgeUse> Edges;
  std::vector<int> Degree;
  std::vector<char> Border;
};
} // namespace

void flip_to_delaunay(const std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<int, 3>>& triangles,
  const std::vector<char>& frozen,
  const std::vector<std::uint64_t>& held,
  const DelaunayFlipOptions& options,
  DelaunayFlipReport& report)
{
  report = DelaunayFlipReport();
  Flipper flipper(points, triangles, frozen, held, options);
  while (report.passes < options.maxPasses)
  {
    ++report.passes;
    if (flipper.pass(report) == 0)
    {
      break;
    }
  }
}

} // namespace tcr
