#include "validation/plane_polygon_geometry.h"

#include "core/segment_distance.h"

namespace tcr
{
namespace validation
{

// Twice the signed area of triangle (a, b, c).
double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Whether closed segments ab and cd meet or come closer than eps.
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
  const Eigen::Vector2d& d, double eps)
{
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
  {
    return true;
  }
  return point_segment_distance(a, c, d) <= eps || point_segment_distance(b, c, d) <= eps ||
    point_segment_distance(c, a, b) <= eps || point_segment_distance(d, a, b) <= eps;
}

// The segments of a plane's curves (k indexes `polygons`).
std::vector<Segment> plane_segments(const std::vector<std::vector<Eigen::Vector2d>>& polygons)
{
  std::vector<Segment> segs;
  for (int k = 0; k < static_cast<int>(polygons.size()); ++k)
  {
    const auto& q = polygons[k];
    const int n = static_cast<int>(q.size());
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector2d& a = q[i];
      const Eigen::Vector2d& b = q[(i + 1) % n];
      segs.push_back({ k, i, a, b, std::min(a.x(), b.x()), std::max(a.x(), b.x()) });
    }
  }
  return segs;
}

bool segments_clash(const Segment& s, const Segment& t,
  const std::vector<std::vector<Eigen::Vector2d>>& polygons, double eps)
{
  if (s.curve == t.curve)
  {
    const int n = static_cast<int>(polygons[s.curve].size());
    const int d = std::abs(s.index - t.index);
    if (d == 1 || d == n - 1)
    {
      // Neighbours share a vertex; they only fail when the curve folds back on itself.
      const bool sFirst = (s.index + 1) % n == t.index;
      const Segment& first = sFirst ? s : t;
      const Segment& second = sFirst ? t : s;
      return point_segment_distance(second.b, first.a, first.b) <= eps ||
        point_segment_distance(first.a, second.a, second.b) <= eps;
    }
  }
  return segments_meet(s.a, s.b, t.a, t.b, eps);
}

std::vector<std::pair<Segment, Segment>> clashing_segments(
  const std::vector<std::vector<Eigen::Vector2d>>& polygons, double eps)
{
  std::vector<std::pair<Segment, Segment>> clashing;
  std::vector<Segment> segs = plane_segments(polygons);
  close_segment_pairs(segs, eps, [&](const Segment& s, const Segment& t) {
    if (segments_clash(s, t, polygons, eps))
    {
      clashing.emplace_back(s, t);
    }
    return true;
  });
  return clashing;
}

// Whether segments ab and cd cross at a single interior point of both (no touching).
bool segments_cross_properly(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c, const Eigen::Vector2d& d, double& t)
{
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
  {
    t = o3 / (o3 - o4); // where along ab
    return true;
  }
  return false;
}
// Whether replacing vertex v of polygon k by q keeps the plane's curves apart: the two new
// segments must stay more than eps from every other segment (the curve's own neighbouring
// segments only must not fold back onto them).
bool move_keeps_curves_apart(const std::vector<std::vector<Eigen::Vector2d>>& polygons, int k,
  int v, const Eigen::Vector2d& q, double eps)
{
  const int n = static_cast<int>(polygons[k].size());
  const Eigen::Vector2d& prev = polygons[k][(v + n - 1) % n];
  const Eigen::Vector2d& next = polygons[k][(v + 1) % n];
  const int before = (v + n - 1) % n, after = (v + 1) % n;
  for (const Segment& s : plane_segments(polygons))
  {
    const Eigen::Vector2d& a = s.a;
    const Eigen::Vector2d& b = s.b;
    if (s.curve == k)
    {
      const int i = s.index;
      if (i == v || i == before)
      {
        continue; // the two segments being replaced
      }
      if (i == (before + n - 1) % n || i == after)
      {
        // Shares next (or prev) with one new segment, which fails only by folding back onto
        // it; the other new segment shares nothing with it (unless the curve is a triangle)
        // and must not meet it at all.
        const bool atNext = i == after;
        const Eigen::Vector2d& far = atNext ? b : a;
        if (point_segment_distance(far, atNext ? q : prev, atNext ? next : q) <= eps ||
          point_segment_distance(q, a, b) <= eps)
        {
          return false;
        }
        if (n > 3 && (atNext ? segments_meet(prev, q, a, b, eps) : segments_meet(q, next, a, b, eps)))
        {
          return false;
        }
        continue;
      }
    }
    if (segments_meet(prev, q, a, b, eps) || segments_meet(q, next, a, b, eps))
    {
      return false;
    }
  }
  return true;
}

} // namespace validation
} // namespace tcr
