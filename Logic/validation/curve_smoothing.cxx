#include "validation/curve_smoothing.h"

#include "core/segment_distance.h"
#include "validation/plane_polygon_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tcr
{

namespace
{
// One Gaussian pass: each point the weighted mean of the points within 3 sigma along the curve,
// each weighted by the curve length it stands for (half its two segments), so that unevenly
// spaced vertices (a dense stretch beside a sparse one) do not pull the mean their way.
std::vector<Eigen::Vector3d> gaussian_pass(const std::vector<Eigen::Vector3d>& p, double sigma)
{
  const int n = static_cast<int>(p.size());
  std::vector<double> segment(n); // segment i: from point i to point i + 1
  for (int i = 0; i < n; ++i)
  {
    segment[i] = (p[(i + 1) % n] - p[i]).norm();
  }
  std::vector<double> share(n);
  for (int i = 0; i < n; ++i)
  {
    share[i] = 0.5 * (segment[(i + n - 1) % n] + segment[i]);
  }
  const double reach = 3.0 * sigma;
  const double scale = -0.5 / (sigma * sigma);
  std::vector<Eigen::Vector3d> out(n);
  for (int i = 0; i < n; ++i)
  {
    Eigen::Vector3d sum = share[i] * p[i];
    double weight = share[i];
    // Forward, then backward, never visiting a point twice on a short curve.
    int visited = 1;
    double arc = 0.0;
    for (int k = 1; visited < n; ++k, ++visited)
    {
      arc += segment[(i + k - 1) % n];
      if (arc > reach)
      {
        break;
      }
      const int j = (i + k) % n;
      const double w = share[j] * std::exp(scale * arc * arc);
      sum += w * p[j];
      weight += w;
    }
    arc = 0.0;
    for (int k = 1; visited < n; ++k, ++visited)
    {
      arc += segment[(i - k + n) % n];
      if (arc > reach)
      {
        break;
      }
      const int j = (i - k + n) % n;
      const double w = share[j] * std::exp(scale * arc * arc);
      sum += w * p[j];
      weight += w;
    }
    out[i] = weight > 0.0 ? Eigen::Vector3d(sum / weight) : p[i];
  }
  return out;
}
// The smoothed curve without the vertices that carry no shape: those within `cluster` of the
// vertex kept before them, or within `flat` of the chord from it to the next. Smoothing
// straightens a marching-squares curve's needle edges (vertices 4e-5 mm apart) into nearly
// straight runs, and the face triangulation made zero-area triangles of them (a torus on 3
// planes at a 3 % grid, smoothed by 0.5 mm). Never fewer than 3 vertices.
std::vector<Eigen::Vector3d> without_flat_vertices(std::vector<Eigen::Vector3d> p, double flat, double cluster)
{
  for (bool changed = true; changed && p.size() > 3;)
  {
    changed = false;
    std::vector<Eigen::Vector3d> kept{ p[0] };
    for (std::size_t i = 1; i < p.size(); ++i)
    {
      const Eigen::Vector3d& before = kept.back();
      const Eigen::Vector3d& after = p[(i + 1) % p.size()];
      const bool room = kept.size() + (p.size() - i) > 3;
      if (room && ((p[i] - before).norm() < cluster || point_segment_distance(p[i], before, after) < flat))
      {
        changed = true;
        continue;
      }
      kept.push_back(p[i]);
    }
    p.swap(kept);
  }
  return p;
}
} // namespace

std::vector<Eigen::Vector3d> smooth_closed_curve(
  const std::vector<Eigen::Vector3d>& points, double sigma, bool compensated)
{
  double length = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    length += (points[(i + 1) % points.size()] - points[i]).norm();
  }
  // A twentieth of the length at most: a small island keeps its shape (a circle loses 0.3 % of
  // its radius at sigma = R / 3 with the compensation).
  sigma = std::min(sigma, length / 20.0);
  if (!(sigma > 0.0) || points.size() < 4)
  {
    return points;
  }
  const std::vector<Eigen::Vector3d> once = gaussian_pass(points, sigma);
  if (!compensated)
  {
    return once;
  }
  const std::vector<Eigen::Vector3d> twice = gaussian_pass(once, sigma);
  std::vector<Eigen::Vector3d> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    out[i] = 2.0 * once[i] - twice[i];
  }
  return out;
}

namespace validation
{

namespace
{
// The smoothed curves of one plane (ids, at `level` of their `forms`; 2 is as given) without
// their flat vertices, where that keeps the plane's curves apart: a curve that would clash
// keeps all its smoothed vertices (the plane was clean with them).
void remove_flat_vertices(CrossSectionSet& set, const std::vector<int>& ids, const std::vector<int>& level,
  const std::vector<std::array<std::vector<Eigen::Vector3d>, 3>>& forms, double flat, double cluster,
  double eps, int& removed)
{
  if (ids.empty())
  {
    return;
  }
  const Plane& plane = set.planes[set.curves[ids[0]].plane];
  std::vector<std::vector<Eigen::Vector3d>> pruned(ids.size());
  std::vector<char> prune(ids.size(), 0);
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    if (level[k] < 2)
    {
      pruned[k] = without_flat_vertices(forms[k][level[k]], flat, cluster);
      prune[k] = pruned[k].size() < forms[k][level[k]].size();
    }
  }
  for (bool changed = true; changed;)
  {
    std::vector<std::vector<Eigen::Vector2d>> polygons;
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      polygons.push_back(project_to_plane(plane, prune[k] ? pruned[k] : set.curves[ids[k]].points));
    }
    changed = false;
    for (const auto& [s, t] : clashing_segments(polygons, eps))
    {
      for (const int k : { s.curve, t.curve })
      {
        changed = changed || prune[k];
        prune[k] = 0;
      }
    }
  }
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    if (prune[k])
    {
      std::vector<Eigen::Vector3d>& points = set.curves[ids[k]].points;
      removed += static_cast<int>(points.size() - pruned[k].size());
      points = pruned[k];
    }
  }
}
} // namespace

void smooth_curves(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  double sigma, double eps, Reporter& r)
{
  if (!(sigma > 0.0))
  {
    return;
  }
  int smoothed = 0, plain = 0, kept = 0, removed = 0;
  // Flat: a millionth of the diagonal (eps is a thousandth of that).
  const double flat = 1e3 * eps;
  double largest = 0.0, total = 0.0;
  std::size_t vertices = 0;
  for (int p = 0; p < static_cast<int>(byPlane.size()); ++p)
  {
    const Plane& plane = set.planes[p];
    const std::vector<int>& ids = byPlane[p];
    if (ids.empty())
    {
      continue;
    }
    // Per curve, in the order tried: compensated, plain Gaussian (no overshoot: the
    // compensation can put a loop into a zigzag tighter than sigma), as given. A form that
    // turns the curve over (a curve smaller than its zigzag) is skipped at once.
    std::vector<std::array<std::vector<Eigen::Vector3d>, 3>> forms(ids.size());
    std::vector<int> level(ids.size(), 0);
    auto turned = [&](std::size_t k, int l) {
      Curve c = set.curves[ids[k]];
      const double before = signed_area(plane, c);
      c.points = forms[k][l];
      return signed_area(plane, c) * before <= 0.0;
    };
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const std::vector<Eigen::Vector3d>& points = set.curves[ids[k]].points;
      forms[k] = { smooth_closed_curve(points, sigma, true), smooth_closed_curve(points, sigma, false), points };
      while (level[k] < 2 && turned(k, level[k]))
      {
        ++level[k];
      }
    }
    // Where two curves' forms clash, the one that moved more there takes its next form (both,
    // when they moved alike); a curve clashing with itself takes its next form. Until the
    // plane is clean: the curves as given were simple and apart (checked before this pass).
    auto moved = [&](const Segment& s) {
      const std::vector<Eigen::Vector3d>& form = forms[s.curve][level[s.curve]];
      const std::vector<Eigen::Vector3d>& given = forms[s.curve][2];
      const std::size_t n = given.size(), i = static_cast<std::size_t>(s.index);
      return std::max((form[i] - given[i]).norm(), (form[(i + 1) % n] - given[(i + 1) % n]).norm());
    };
    for (bool changed = true; changed;)
    {
      std::vector<std::vector<Eigen::Vector2d>> polygons;
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        polygons.push_back(project_to_plane(plane, forms[k][level[k]]));
      }
      std::vector<char> degrade(ids.size(), 0);
      for (const auto& [s, t] : clashing_segments(polygons, eps))
      {
        const double ms = moved(s), mt = moved(t);
        if (s.curve == t.curve || ms >= mt)
        {
          degrade[s.curve] = 1;
        }
        if (s.curve != t.curve && mt >= ms)
        {
          degrade[t.curve] = 1;
        }
      }
      changed = false;
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        if (degrade[k] && level[k] < 2)
        {
          do
          {
            ++level[k];
          } while (level[k] < 2 && turned(k, level[k]));
          changed = true;
        }
      }
    }
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      Curve& c = set.curves[ids[k]];
      if (level[k] == 2)
      {
        ++kept;
        continue;
      }
      ++(level[k] == 0 ? smoothed : plain);
      const std::vector<Eigen::Vector3d>& form = forms[k][level[k]];
      for (std::size_t i = 0; i < c.points.size(); ++i)
      {
        const double move = (form[i] - c.points[i]).norm();
        largest = std::max(largest, move);
        total += move;
        ++vertices;
      }
      c.points = form;
    }
    remove_flat_vertices(set, ids, level, forms, flat, 1e-3 * sigma, eps, removed);
  }
  r.report.curvesSmoothed = smoothed + plain;
  r.report.largestSmoothingMove = largest;
  const std::string plainText = plain == 0 ? std::string()
    : fmt(" (%d of them without the shrinkage compensation, which made them cross)", plain);
  const std::string removedText = removed == 0 ? std::string()
    : fmt("; %d vertices the smoothing left in a straight line or on top of each other were "
          "removed", removed);
  const std::string keptText = kept == 0 ? std::string()
    : fmt("; %d curves were kept as they were (smoothed, they would have crossed themselves or "
          "another curve, or turned over)", kept);
  r.add(Severity::Warning, "curve-smoothing",
    fmt("%d curves were smoothed in their planes (Gaussian width %.3g)%s: their vertices moved "
        "by %.3g on average, at most %.3g%s%s",
      smoothed + plain, sigma, plainText.c_str(), vertices > 0 ? total / vertices : 0.0, largest,
      removedText.c_str(), keptText.c_str()));
}

} // namespace validation
} // namespace tcr
