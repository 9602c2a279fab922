#include "validation/curve_smoothing.h"

#include "core/plane_line.h"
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
  // Half the length at most: farther points are nearer the other way round (the second pass
  // filters a shorter curve than the first when the first took out a large zigzag).
  double length = 0.0;
  for (const double l : segment)
  {
    length += l;
  }
  const double reach = std::min(3.0 * sigma, 0.5 * length);
  const double scale = -0.5 / (sigma * sigma);
  std::vector<Eigen::Vector3d> out(n);
  for (int i = 0; i < n; ++i)
  {
    Eigen::Vector3d sum = share[i] * p[i];
    double weight = share[i];
    // Forward, then backward (within half the length, each point is met once).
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
    // The last vertex against the first, round the wrap.
    if (kept.size() > 3 && (kept.back() - kept.front()).norm() < cluster)
    {
      kept.pop_back();
      changed = true;
    }
    p.swap(kept);
  }
  return p;
}
} // namespace

double smoothing_width(const std::vector<Eigen::Vector3d>& points, double sigma)
{
  // A twentieth of the length at most: a small island keeps its shape (a circle loses 0.3 % of
  // its radius at sigma = R / 3 with the compensation).
  return std::min(sigma, closed_arc_lengths(points).back() / 20.0);
}

std::vector<Eigen::Vector3d> smooth_closed_curve(
  const std::vector<Eigen::Vector3d>& points, double sigma, bool compensated)
{
  sigma = smoothing_width(points, sigma);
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
// One plane's curves, each in one form, projected into the plane.
std::vector<std::vector<Eigen::Vector2d>> plane_polygons(
  const Plane& plane, const std::vector<const std::vector<Eigen::Vector3d>*>& forms)
{
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  for (const std::vector<Eigen::Vector3d>* form : forms)
  {
    polygons.push_back(project_to_plane(plane, *form));
  }
  return polygons;
}

// inside[i][j]: whether curve j lies inside curve i (its first vertex does; the curves are
// apart, so every vertex does alike).
std::vector<std::vector<char>> nesting(const std::vector<std::vector<Eigen::Vector2d>>& polygons)
{
  const std::size_t n = polygons.size();
  std::vector<std::vector<char>> inside(n, std::vector<char>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      inside[i][j] = i != j && point_in_polygon(polygons[j][0], polygons[i]);
    }
  }
  return inside;
}

// The curves of one plane that must give way in their current forms, given the plane's
// nesting as the curves were given: of two curves whose forms clash, or whose nesting changed
// (a finger of an outer curve pulled in past an island near its tip), the one that moved more
// there (both, when they moved alike); a curve clashing with itself. `moved(k, i)` is how far
// curve k's vertex i moved, `moved(k, -1)` its largest move.
template <class Moved>
std::vector<char> curves_to_give_way(const std::vector<std::vector<Eigen::Vector2d>>& polygons,
  const std::vector<std::vector<char>>& givenNesting, double eps, Moved moved)
{
  std::vector<char> give(polygons.size(), 0);
  auto decide = [&](int a, int b, double ma, double mb) {
    if (a == b || ma >= mb)
    {
      give[a] = 1;
    }
    if (a != b && mb >= ma)
    {
      give[b] = 1;
    }
  };
  for (const auto& [s, t] : clashing_segments(polygons, eps))
  {
    auto at = [&](const Segment& g) {
      const int n = static_cast<int>(polygons[g.curve].size());
      return std::max(moved(g.curve, g.index), moved(g.curve, (g.index + 1) % n));
    };
    decide(s.curve, t.curve, at(s), at(t));
  }
  const std::vector<std::vector<char>> now = nesting(polygons);
  for (std::size_t i = 0; i < polygons.size(); ++i)
  {
    for (std::size_t j = 0; j < polygons.size(); ++j)
    {
      if (now[i][j] != givenNesting[i][j])
      {
        decide(static_cast<int>(i), static_cast<int>(j), moved(i, -1), moved(j, -1));
      }
    }
  }
  return give;
}

// How far the vertices of `form` moved from `given` (index i), or the largest move (i < 0).
double vertex_move(const std::vector<Eigen::Vector3d>& form, const std::vector<Eigen::Vector3d>& given, int i)
{
  if (i >= 0)
  {
    return (form[i] - given[i]).norm();
  }
  double largest = 0.0;
  for (std::size_t k = 0; k < given.size(); ++k)
  {
    largest = std::max(largest, (form[k] - given[k]).norm());
  }
  return largest;
}
// Moves the vertices of curve c near its crossing with the line where its plane meets `other`
// (at arc length `at`) by delta (along the line) times cos^2 of their arc distance over
// `width`, narrowed to keep off the curve's crossings with every other plane. Moves along the
// line keep every vertex's side of `other`; a move that changes a vertex's side of another
// plane is not made. Returns whether the curve moved.
bool spread_along_line(const CrossSectionSet& set, Curve& c, int other, double at,
  const Eigen::Vector3d& delta, double width, double eps)
{
  const std::vector<Eigen::Vector3d>& p = c.points;
  const std::size_t n = p.size();
  const std::vector<double> arc = closed_arc_lengths(p);
  const double length = arc.back();
  auto distance = [&](double a) {
    const double d = std::abs(a - at);
    return std::min(d, length - d);
  };
  for (int q = 0; q < static_cast<int>(set.planes.size()); ++q)
  {
    if (q == c.plane || q == other)
    {
      continue;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      if (positive_side(set.planes[q], p[i], eps) != positive_side(set.planes[q], p[(i + 1) % n], eps))
      {
        width = std::min(width, 0.45 * distance(0.5 * (arc[i] + arc[i + 1])));
      }
    }
  }
  if (!(width > 0.0))
  {
    return false;
  }
  std::vector<Eigen::Vector3d> moved = p;
  const double halfPi = 0.5 * 3.14159265358979323846;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double s = distance(arc[i]);
    if (s < width)
    {
      const double w = std::cos(halfPi * s / width);
      moved[i] += w * w * delta;
      for (int q = 0; q < static_cast<int>(set.planes.size()); ++q)
      {
        if (q != c.plane && q != other &&
          positive_side(set.planes[q], moved[i], eps) != positive_side(set.planes[q], p[i], eps))
        {
          return false;
        }
      }
    }
  }
  c.points.swap(moved);
  return true;
}

// Where two crossing planes' smoothed curves (of one label) cross their common line in the
// same number of places, each pair of crossings is brought to its midpoint by spreading the
// move over `width` of each curve (4 smoothing widths: over 2, a circle of 64 vertices bent
// 9 degrees more at the crossing, over 4, 2.6). Smoothed independently, two planes' curves disagree there
// by up to about the noise (a torus jittered by 0.4 mm: up to 1 mm), and the crossing pass
// then snapped each curve to the midpoint with a kink: the surface creased at every crossing
// (curve edges within 2 mm of one bent 33 degrees on average, 5 elsewhere). Disagreements of
// more than `width` are left to the crossing pass. Where one curve cannot move (its move would
// change a side of another plane), the other goes the whole way. Returns the crossings
// aligned; `largestShift` gets the longest single shift along a line.
int align_crossings(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  double width, double eps, double& largestShift)
{
  int aligned = 0;
  const int planes = static_cast<int>(set.planes.size());
  for (int a = 0; a < planes; ++a)
  {
    for (int b = a + 1; b < planes; ++b)
    {
      Eigen::Vector3d p0, d;
      if (byPlane[a].empty() || byPlane[b].empty() || !plane_line(set.planes[a], set.planes[b], 1e-9, p0, d))
      {
        continue;
      }
      std::vector<int> labels;
      for (const int c : byPlane[a])
      {
        labels.push_back(set.curves[c].label);
      }
      std::sort(labels.begin(), labels.end());
      labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
      for (const int label : labels)
      {
        auto crossings = [&](int own, int other, std::vector<int>& ids) {
          std::vector<const std::vector<Eigen::Vector3d>*> polygons;
          for (const int c : byPlane[own])
          {
            if (set.curves[c].label == label)
            {
              ids.push_back(c);
              polygons.push_back(&set.curves[c].points);
            }
          }
          return polygon_line_crossings(polygons, set.planes[other], eps, p0, d);
        };
        std::vector<int> idsA, idsB;
        std::vector<PolygonLineCrossing> xa = crossings(a, b, idsA), xb = crossings(b, a, idsB);
        if (xa.empty() || xa.size() != xb.size())
        {
          continue;
        }
        const std::size_t count = xa.size();
        // Moves `x`'s curve along the line so that its crossing goes to t = target.
        auto spread = [&](const PolygonLineCrossing& x, const std::vector<int>& ids, int other, double target) {
          Curve& c = set.curves[ids[x.polygon]];
          const std::vector<double> arc = closed_arc_lengths(c.points);
          const double at = arc[x.segment] + x.along * (arc[x.segment + 1] - arc[x.segment]);
          const bool moved = spread_along_line(set, c, other, at, (target - x.t) * d, width, eps);
          largestShift = std::max(largestShift, moved ? std::abs(target - x.t) * d.norm() : 0.0);
          return moved;
        };
        // The crossings again after a move: a curve crossing the line twice within `width`
        // moved its other crossing too.
        auto refresh = [&]() {
          std::vector<int> ia, ib;
          xa = crossings(a, b, ia);
          xb = crossings(b, a, ib);
          return xa.size() == count && xb.size() == count;
        };
        for (std::size_t k = 0; k < count; ++k)
        {
          if (std::abs(xa[k].t - xb[k].t) > width)
          {
            continue;
          }
          const double q = 0.5 * (xa[k].t + xb[k].t);
          const bool movedA = spread(xa[k], idsA, b, q);
          const bool movedB = spread(xb[k], idsB, a, q);
          if ((movedA || movedB) && !refresh())
          {
            break; // a move changed how often a curve crosses the line: leave the rest
          }
          bool both = movedA && movedB;
          if (movedA != movedB)
          {
            // The other curve could not move there: this one goes the whole way to it.
            both = movedA ? spread(xa[k], idsA, b, xb[k].t) : spread(xb[k], idsB, a, xa[k].t);
            if (both && !refresh())
            {
              break;
            }
          }
          aligned += both ? 1 : 0;
        }
      }
    }
  }
  return aligned;
}

// What the smoothing did, over all planes.
struct SmoothingTally
{
  int smoothed = 0, plain = 0, kept = 0, removed = 0;
  double largest = 0.0, total = 0.0;
  std::size_t vertices = 0;
};

// Smooths the curves `ids` of plane p: each takes the first form that keeps the plane's
// curves apart and nested as given, then loses its flat vertices where that keeps it so.
void smooth_plane(CrossSectionSet& set, int p, const std::vector<int>& ids, double sigma, double eps,
  SmoothingTally& t)
{
  // Flat: a millionth of the diagonal (eps is a thousandth of that).
  const double flat = 1e3 * eps;
  const Plane& plane = set.planes[p];
  if (ids.empty())
  {
    return;
  }
  const std::size_t n = ids.size();
  // Per curve, in the order tried: compensated, plain Gaussian (no overshoot: the
  // compensation can put a loop into a zigzag tighter than sigma), as given (level 2).
  std::vector<std::array<std::vector<Eigen::Vector3d>, 3>> forms(n);
  std::vector<int> level(n, 0);
  std::vector<char> unchanged(n, 0); // too few points to smooth: neither smoothed nor kept
  std::vector<double> givenArea(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    givenArea[k] = signed_area(plane, set.curves[ids[k]]);
  }
  auto turned = [&](std::size_t k, int l) {
    return signed_area(project_to_plane(plane, forms[k][l])) * givenArea[k] <= 0.0;
  };
  std::vector<const std::vector<Eigen::Vector3d>*> current(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::vector<Eigen::Vector3d>& points = set.curves[ids[k]].points;
    forms[k] = { smooth_closed_curve(points, sigma, true), smooth_closed_curve(points, sigma, false), points };
    unchanged[k] = forms[k][0] == points;
    level[k] = unchanged[k] ? 2 : 0;
    while (level[k] < 2 && turned(k, level[k]))
    {
      ++level[k];
    }
    current[k] = &forms[k][2];
  }
  const std::vector<std::vector<char>> givenNesting = nesting(plane_polygons(plane, current));
  // Until the plane is clean: the curves as given were simple, apart and nested as now
  // (checked before this pass), and a curve at level 2 has moved 0, so its partner gives way.
  for (bool changed = true; changed;)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      current[k] = &forms[k][level[k]];
    }
    const std::vector<char> give = curves_to_give_way(plane_polygons(plane, current), givenNesting, eps,
      [&](std::size_t k, int i) { return vertex_move(*current[k], forms[k][2], i); });
    changed = false;
    for (std::size_t k = 0; k < n; ++k)
    {
      if (give[k] && level[k] < 2)
      {
        do
        {
          ++level[k];
        } while (level[k] < 2 && turned(k, level[k]));
        changed = true;
      }
    }
  }
  // The flat vertices of the smoothed forms, removed where the plane stays clean without them
  // (a curve that would clash keeps them: the plane was clean with them).
  std::vector<std::vector<Eigen::Vector3d>> pruned(n);
  std::vector<char> prune(n, 0);
  for (std::size_t k = 0; k < n; ++k)
  {
    if (level[k] < 2)
    {
      const double cluster = 1e-3 * smoothing_width(forms[k][2], sigma);
      pruned[k] = without_flat_vertices(forms[k][level[k]], flat, cluster);
      prune[k] = pruned[k].size() < forms[k][level[k]].size();
    }
  }
  for (bool changed = true; changed;)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      current[k] = prune[k] ? &pruned[k] : &forms[k][level[k]];
    }
    // Moves do not matter here: every curve that must give way keeps its vertices.
    const std::vector<char> give = curves_to_give_way(plane_polygons(plane, current), givenNesting, eps,
      [](std::size_t, int) { return 0.0; });
    changed = false;
    for (std::size_t k = 0; k < n; ++k)
    {
      if (give[k] && prune[k])
      {
        prune[k] = 0;
        changed = true;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    Curve& c = set.curves[ids[k]];
    if (level[k] == 2)
    {
      t.kept += unchanged[k] ? 0 : 1;
      continue;
    }
    ++(level[k] == 0 ? t.smoothed : t.plain);
    const std::vector<Eigen::Vector3d>& form = forms[k][level[k]];
    for (std::size_t i = 0; i < c.points.size(); ++i)
    {
      const double move = (form[i] - c.points[i]).norm();
      t.largest = std::max(t.largest, move);
      t.total += move;
      ++t.vertices;
    }
    if (prune[k])
    {
      t.removed += static_cast<int>(form.size() - pruned[k].size());
    }
    c.points = prune[k] ? pruned[k] : form;
  }
}

// The smoothed crossings brought together (align_crossings), where that keeps every plane's
// curves apart and nested as smoothed; a plane that would not be is left as smoothed.
void align_smoothed_crossings(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  double sigma, double eps, double& largestShift)
{
  const std::vector<Curve> smoothedCurves = set.curves;
  largestShift = 0.0;
  align_crossings(set, byPlane, 4.0 * sigma, eps, largestShift);
  if (set.curves.size() != smoothedCurves.size())
  {
    return; // not expected: alignment moves vertices, it neither adds nor removes curves
  }
  bool movedAny = false;
  for (std::size_t c = 0; c < set.curves.size() && !movedAny; ++c)
  {
    movedAny = set.curves[c].points != smoothedCurves[c].points;
  }
  if (!movedAny)
  {
    return; // (a curve may move with no crossing counted as aligned: checked below all the same)
  }
  for (int p = 0; p < static_cast<int>(byPlane.size()); ++p)
  {
    const std::vector<int>& ids = byPlane[p];
    std::vector<const std::vector<Eigen::Vector3d>*> before, after;
    for (const int c : ids)
    {
      before.push_back(&smoothedCurves[c].points);
      after.push_back(&set.curves[c].points);
    }
    if (ids.empty())
    {
      continue;
    }
    const std::vector<char> give = curves_to_give_way(plane_polygons(set.planes[p], after),
      nesting(plane_polygons(set.planes[p], before)), eps, [](std::size_t, int) { return 0.0; });
    if (std::any_of(give.begin(), give.end(), [](char g) { return g != 0; }))
    {
      for (const int c : ids)
      {
        set.curves[c].points = smoothedCurves[c].points;
      }
    }
  }
  // The vertices' actual moves (a vertex can be shifted twice: half way, then the rest).
  largestShift = 0.0;
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    const std::vector<Eigen::Vector3d>& now = set.curves[c].points;
    const std::vector<Eigen::Vector3d>& was = smoothedCurves[c].points;
    for (std::size_t i = 0; i < now.size() && now.size() == was.size(); ++i)
    {
      largestShift = std::max(largestShift, (now[i] - was[i]).norm());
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
  SmoothingTally t;
  for (int p = 0; p < static_cast<int>(byPlane.size()); ++p)
  {
    smooth_plane(set, p, byPlane[p], sigma, eps, t);
  }
  double shift = 0.0;
  align_smoothed_crossings(set, byPlane, sigma, eps, shift);
  r.report.curvesSmoothed = t.smoothed + t.plain;
  // The smoothing's move plus the longest shift along a crossing line: a bound.
  r.report.largestSmoothingMove = t.largest + shift;
  const std::string plainText = t.plain == 0 ? std::string()
    : fmt(" (%d of them without the shrinkage compensation, which made them cross)", t.plain);
  const std::string removedText = t.removed == 0 ? std::string()
    : fmt("; %d vertices the smoothing left in a straight line or on top of each other were "
          "removed", t.removed);
  const std::string keptText = t.kept == 0 ? std::string()
    : fmt("; %d curves were kept as they were (smoothed, they would have crossed themselves or "
          "another curve, or turned over)", t.kept);
  r.add(Severity::Warning, "curve-smoothing",
    fmt("%d curves were smoothed in their planes (Gaussian width %.3g)%s: their vertices moved "
        "by %.3g on average, at most %.3g%s%s",
      t.smoothed + t.plain, sigma, plainText.c_str(), t.vertices > 0 ? t.total / t.vertices : 0.0,
      r.report.largestSmoothingMove,
      removedText.c_str(), keptText.c_str()));
}

} // namespace validation
} // namespace tcr
