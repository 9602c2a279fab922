// Validation and repair of cross-section sets.
//
// The checks run as passes over the whole set; each pass assumes what the earlier ones
// established (finite numbers before a bounding box, simple curves before nesting, nesting
// before crossing intervals), so a pass that finds errors stops the chain.
//
// Crossing lines. Where planes A and B cross in the line L = p0 + t d, a point of L is inside
// the object exactly when it is inside on A and inside on B, so the inside intervals that A's
// curves cut out of L must equal B's. Because the curves of a plane are simple and properly
// nested (checked before), walking along L the inside state flips at every crossing of any curve
// of the plane; sorting the crossing parameters therefore gives the intervals without needing
// orientation. A vertex of A's curve within 1e-9 of the diagonal of plane B (so on L, or a
// rounding away from it) counts as lying on B's positive side, exactly as the arrangement
// decides it (curve_arrangement.h): a curve touching L without crossing it adds no crossing,
// and validation and arrangement agree on every crossing.
// Matching crossings are moved to their common midpoint q on L and written into both curves
// as the same coordinates: an existing vertex within the snap radius is moved there (which
// keeps short edges out of the later meshes), otherwise q is inserted into the segment. A
// vertex already placed on one crossing line is never moved by another.
#include "validation/validate_cross_sections.h"

#include "core/plane_line.h"
#include "core/segment_distance.h"

#include <algorithm>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace tcr
{

int ValidationReport::errors() const
{
  return static_cast<int>(std::count_if(findings.begin(), findings.end(),
    [](const Finding& f) { return f.severity == Severity::Error; }));
}

int ValidationReport::warnings() const
{
  return static_cast<int>(findings.size()) - errors();
}

std::string ValidationReport::first_error() const
{
  for (const Finding& f : findings)
  {
    if (f.severity == Severity::Error)
    {
      return f.message;
    }
  }
  return std::string();
}

namespace
{

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...)
{
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

std::string point_text(const Eigen::Vector3d& p)
{
  return fmt("(%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
}

bool finite(const Eigen::Vector3d& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Messages number planes, curves and vertices from 1, as a user counts them in a file or a
// Slicer scene; the Finding fields keep 0-based indices for programs.
struct Reporter
{
  ValidationReport& report;
  std::string source;

  Finding& add(Severity s, const std::string& code, const std::string& message)
  {
    Finding f;
    f.severity = s;
    f.code = code;
    f.message = source.empty() ? message : source + ": " + message;
    report.findings.push_back(f);
    return report.findings.back();
  }
};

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

struct Segment
{
  int curve; // index into the plane's curve list
  int index; // segment i runs from point i to point i+1 (cyclically)
  Eigen::Vector2d a, b;
  double minX, maxX;
};

// Calls visit(s, t) for every pair of segments whose bounding boxes, grown by eps, overlap
// (a sweep along x; sorts `segs`). visit returns false to stop.
template <class Visit>
void close_segment_pairs(std::vector<Segment>& segs, double eps, Visit visit)
{
  std::sort(segs.begin(), segs.end(),
    [](const Segment& s, const Segment& t) { return s.minX < t.minX; });
  for (std::size_t i = 0; i < segs.size(); ++i)
  {
    const Segment& s = segs[i];
    for (std::size_t j = i + 1; j < segs.size() && segs[j].minX <= s.maxX + eps; ++j)
    {
      const Segment& t = segs[j];
      if (std::min(s.a.y(), s.b.y()) > std::max(t.a.y(), t.b.y()) + eps ||
        std::min(t.a.y(), t.b.y()) > std::max(s.a.y(), s.b.y()) + eps)
      {
        continue;
      }
      if (!visit(s, t))
      {
        return;
      }
    }
  }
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

double polyline_length(const std::vector<Eigen::Vector3d>& p, std::size_t from, std::size_t to)
{
  double length = 0.0;
  for (std::size_t i = from; i < to; ++i)
  {
    length += (p[i + 1] - p[i]).norm();
  }
  return length;
}

// Pass 5a: a curve that crosses itself in a small loop (a segmentation's contour around a
// pixel, a slip of the mouse) has the loop cut off at the crossing. "Small" is against the
// curve's length (options.smallLoopFraction); a larger crossing is left for pass 5's error.
// The inside differs from the even-odd reading of the curve only within the loop.
void untangle_small_loops(CrossSectionSet& set, double fraction, double eps, bool repair,
  Reporter& r)
{
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    Curve& curve = set.curves[c];
    const Plane& plane = set.planes[curve.plane];
    int loops = 0, largestLoop = 0;
    double largestShare = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    // Each cut removes at least one vertex, so this ends; the bound only caps hostile input.
    for (int round = 0; round < 1000 && curve.points.size() > 3; ++round)
    {
      std::vector<Eigen::Vector3d>& p = curve.points;
      const int n = static_cast<int>(p.size());
      std::vector<Segment> segs = plane_segments({ project_to_plane(plane, p) });
      int si = -1, sj = -1;
      double along = 0.0;
      close_segment_pairs(segs, eps, [&](const Segment& s, const Segment& t) {
        const int d = std::abs(s.index - t.index);
        double u = 0.0;
        if (d > 1 && d < n - 1 && segments_cross_properly(s.a, s.b, t.a, t.b, u))
        {
          si = std::min(s.index, t.index);
          sj = std::max(s.index, t.index);
          along = s.index == si ? u : 0.0;
          if (s.index != si)
          {
            segments_cross_properly(t.a, t.b, s.a, s.b, along);
          }
          return false;
        }
        return true;
      });
      if (si < 0)
      {
        break;
      }
      // Segments si (p[si] -> p[si+1]) and sj cross at x: one loop is x, p[si+1..sj], the
      // other x, p[sj+1..], p[..si].
      const Eigen::Vector3d x = p[si] + along * (p[si + 1] - p[si]);
      const double total = polyline_length(p, 0, n - 1) + (p[0] - p[n - 1]).norm();
      const double inner = (x - p[si + 1]).norm() + polyline_length(p, si + 1, sj) +
        (p[sj] - x).norm();
      const bool cutInner = inner <= total - inner;
      const double loop = std::min(inner, total - inner);
      if (loop > fraction * total)
      {
        break;
      }
      if (loops == 0)
      {
        first = x;
      }
      ++loops;
      const int loopVertices = cutInner ? sj - si : n - (sj - si);
      largestLoop = std::max(largestLoop, loopVertices);
      largestShare = std::max(largestShare, loop / total);
      if (!repair)
      {
        break;
      }
      std::vector<Eigen::Vector3d> kept;
      if (cutInner)
      {
        kept.assign(p.begin(), p.begin() + si + 1);
        kept.push_back(x);
        kept.insert(kept.end(), p.begin() + sj + 1, p.end());
      }
      else
      {
        kept.push_back(x);
        kept.insert(kept.end(), p.begin() + si + 1, p.begin() + sj + 1);
      }
      if (kept.size() < 3)
      {
        break;
      }
      p = std::move(kept);
    }
    if (loops > 0)
    {
      Finding& f = r.add(Severity::Warning, "small-loop",
        fmt("curve %d on plane %d crosses itself near %s in a small loop (%d in all, the "
            "largest %d vertices, %.2g %% of the curve's length); %s",
          c + 1, curve.plane + 1, point_text(first).c_str(), loops, largestLoop,
          100.0 * largestShare,
          repair ? "cut off at the crossing" : "not cut off (repair is off)"));
      f.plane = curve.plane;
      f.curve = c;
    }
  }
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

// Pass 5b: two curves of a plane that touch (share a vertex, or a vertex lies on the other's
// segment; segmentations of two lobes do this) are separated by moving the touching vertex
// away from the other curve, across its own bisector, by a tenth of its shorter edge (small
// against the curve's sampling, large against every tolerance downstream). A move that would
// meet another curve is not made; pass 5 then reports the touch.
void separate_touching_curves(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  double separation, double eps, bool repair, Reporter& r)
{
  for (int p = 0; p < static_cast<int>(byPlane.size()); ++p)
  {
    const Plane& plane = set.planes[p];
    Eigen::Vector3d u, v;
    plane_basis(plane.normal, u, v);
    std::vector<std::vector<Eigen::Vector2d>> polygons;
    for (int c : byPlane[p])
    {
      polygons.push_back(project_to_plane(plane, set.curves[c].points));
    }
    // Touching vertices: an end of one curve's segment within eps of another curve's segment,
    // without the two crossing (a crossing is an error, not a touch).
    std::vector<std::pair<int, int>> touching; // (polygon, vertex)
    std::vector<Segment> segs = plane_segments(polygons);
    close_segment_pairs(segs, eps, [&](const Segment& s, const Segment& t) {
      double along = 0.0;
      if (s.curve == t.curve || segments_cross_properly(s.a, s.b, t.a, t.b, along))
      {
        return true;
      }
      const auto add = [&](const Segment& from, bool end, const Segment& onto) {
        const Eigen::Vector2d& x = end ? from.b : from.a;
        if (point_segment_distance(x, onto.a, onto.b) <= eps)
        {
          const int n = static_cast<int>(polygons[from.curve].size());
          touching.emplace_back(from.curve, end ? (from.index + 1) % n : from.index);
        }
      };
      add(s, false, t);
      add(s, true, t);
      add(t, false, s);
      add(t, true, s);
      return touching.size() <= 10000; // hostile input: stop collecting, pass 5 refuses it
    });
    std::sort(touching.begin(), touching.end());
    touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
    int moved = 0;
    double longest = 0.0;
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
    std::vector<std::pair<int, int>> curvePairs;
    for (const auto& [k, i] : touching)
    {
      std::vector<Eigen::Vector2d>& poly = polygons[k];
      const int n = static_cast<int>(poly.size());
      const Eigen::Vector2d x = poly[i];
      // Still touching? (moving the other curve's shared vertex may have parted them.)
      int other = -1;
      double edge = std::min((poly[(i + 1) % n] - x).norm(), (poly[(i + n - 1) % n] - x).norm());
      for (const Segment& s : plane_segments(polygons))
      {
        if (s.curve != k && point_segment_distance(x, s.a, s.b) <= eps)
        {
          other = s.curve;
          edge = std::min(edge, (s.b - s.a).norm());
        }
      }
      if (other < 0)
      {
        continue;
      }
      const Eigen::Vector2d chord = poly[(i + 1) % n] - poly[(i + n - 1) % n];
      if (chord.norm() == 0.0 || !repair)
      {
        continue;
      }
      const Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
      const double step = separation * edge;
      // Of the two sides, the one that keeps the curves apart and lies farther from the
      // other curve.
      int best = 0;
      double bestGap = -1.0;
      for (const int side : { 1, -1 })
      {
        const Eigen::Vector2d q = x + side * step * normal;
        if (!move_keeps_curves_apart(polygons, k, i, q, eps))
        {
          continue;
        }
        double gap = std::numeric_limits<double>::infinity();
        const int mn = static_cast<int>(polygons[other].size());
        for (int j = 0; j < mn; ++j)
        {
          gap = std::min(gap,
            point_segment_distance(q, polygons[other][j], polygons[other][(j + 1) % mn]));
        }
        if (gap > bestGap)
        {
          bestGap = gap;
          best = side;
        }
      }
      if (best == 0)
      {
        continue;
      }
      poly[i] = x + best * step * normal;
      Eigen::Vector3d& point = set.curves[byPlane[p][k]].points[i];
      point += best * step * (normal.x() * u + normal.y() * v);
      if (moved == 0)
      {
        where = point;
      }
      ++moved;
      longest = std::max(longest, step);
      const std::pair<int, int> pair(
        std::min(byPlane[p][k], byPlane[p][other]), std::max(byPlane[p][k], byPlane[p][other]));
      if (std::find(curvePairs.begin(), curvePairs.end(), pair) == curvePairs.end())
      {
        curvePairs.push_back(pair);
      }
    }
    if (moved > 0)
    {
      Finding& f = r.add(Severity::Warning, "touching-curves",
        fmt("curves %d and %d on plane %d touch near %s%s; %d vertices were moved apart, by "
            "up to %.3g",
          curvePairs.front().first + 1, curvePairs.front().second + 1, p + 1,
          point_text(where).c_str(),
          curvePairs.size() > 1 ? fmt(" (and %zu more pairs)", curvePairs.size() - 1).c_str()
                                : "",
          moved, longest));
      f.plane = p;
      f.curve = curvePairs.front().first;
      f.otherCurve = curvePairs.front().second;
    }
  }
}

// Pass 1: numbers and indices.
bool check_numbers(CrossSectionSet& set, Reporter& r)
{
  bool ok = true;
  const int nPlanes = static_cast<int>(set.planes.size());
  for (int p = 0; p < nPlanes; ++p)
  {
    Plane& plane = set.planes[p];
    const double len = plane.normal.norm();
    if (!finite(plane.origin) || !finite(plane.normal) || !(len > 1e-12))
    {
      Finding& f = r.add(Severity::Error, "bad-plane",
        fmt("plane %d has a non-finite point or a zero or non-finite normal", p + 1));
      f.plane = p;
      ok = false;
      continue;
    }
    plane.normal /= len;
  }
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    const Curve& curve = set.curves[c];
    if (curve.plane < 0 || curve.plane >= nPlanes)
    {
      Finding& f = r.add(Severity::Error, "bad-plane-index",
        fmt("curve %d refers to plane %d, but there are %d planes", c + 1, curve.plane + 1,
          nPlanes));
      f.curve = c;
      ok = false;
    }
    if (curve.label <= 0)
    {
      Finding& f = r.add(Severity::Error, "bad-label",
        fmt("curve %d has inside label %d; inside labels must be positive (0 is outside)",
          c + 1, curve.label));
      f.curve = c;
      ok = false;
    }
    for (int v = 0; v < static_cast<int>(curve.points.size()); ++v)
    {
      if (!finite(curve.points[v]))
      {
        Finding& f = r.add(Severity::Error, "not-finite",
          fmt("vertex %d of curve %d (plane %d) is not a finite number (NaN or infinity)", v + 1,
            c + 1, curve.plane + 1));
        f.curve = c;
        f.plane = curve.plane;
        f.vertex = v;
        ok = false;
        break;
      }
    }
  }
  return ok;
}

// Pass 2: duplicate points and degenerate curves.
bool check_points(CrossSectionSet& set, double dupTol, bool repair, Reporter& r)
{
  bool ok = true;
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    Curve& curve = set.curves[c];
    std::vector<Eigen::Vector3d> kept;
    kept.reserve(curve.points.size());
    for (const Eigen::Vector3d& p : curve.points)
    {
      if (kept.empty() || (p - kept.back()).norm() > dupTol)
      {
        kept.push_back(p);
      }
    }
    while (kept.size() > 1 && (kept.front() - kept.back()).norm() <= dupTol)
    {
      kept.pop_back();
    }
    const std::size_t removed = curve.points.size() - kept.size();
    if (kept.size() < 3)
    {
      Finding& f = r.add(Severity::Error, "too-few-points",
        fmt("curve %d on plane %d has %zu distinct points; a closed curve needs at least 3", c + 1,
          curve.plane + 1, kept.size()));
      f.curve = c;
      f.plane = curve.plane;
      ok = false;
      continue;
    }
    if (removed > 0)
    {
      Finding& f = r.add(Severity::Warning, "duplicate-points",
        fmt("curve %d on plane %d repeats %zu consecutive point(s); %s", c + 1, curve.plane + 1,
          removed, repair ? "removed" : "not removed (repair is off)"));
      f.curve = c;
      f.plane = curve.plane;
      if (repair)
      {
        curve.points = std::move(kept);
      }
    }
  }
  return ok;
}

// Pass 3: every point on its plane; projection makes the later faces exactly planar.
bool check_planarity(CrossSectionSet& set, double tol, bool repair, Reporter& r)
{
  bool ok = true;
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    Curve& curve = set.curves[c];
    const Plane& plane = set.planes[curve.plane];
    int worst = -1;
    double worstDist = 0.0;
    for (int v = 0; v < static_cast<int>(curve.points.size()); ++v)
    {
      const double d = std::abs((curve.points[v] - plane.origin).dot(plane.normal));
      if (d > worstDist)
      {
        worstDist = d;
        worst = v;
      }
    }
    if (worstDist > tol)
    {
      Finding& f = r.add(Severity::Error, "off-plane",
        fmt("vertex %d of curve %d is %.3g from its plane %d at %s; the tolerance is %.3g", worst + 1,
          c + 1, worstDist, curve.plane + 1, point_text(curve.points[worst]).c_str(), tol));
      f.curve = c;
      f.plane = curve.plane;
      f.vertex = worst;
      ok = false;
    }
    else if (repair)
    {
      for (Eigen::Vector3d& p : curve.points)
      {
        p -= plane.normal * (p - plane.origin).dot(plane.normal);
      }
    }
  }
  return ok;
}

// Pass 4: two planes that are the same plane (within tolerance) cannot both hold curves.
bool check_coincident_planes(const CrossSectionSet& set, double tol, Reporter& r)
{
  bool ok = true;
  const int n = static_cast<int>(set.planes.size());
  std::vector<int> count(n, 0);
  for (const Curve& c : set.curves)
  {
    ++count[c.plane];
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = i + 1; j < n; ++j)
    {
      const Plane& a = set.planes[i];
      const Plane& b = set.planes[j];
      if (a.normal.cross(b.normal).norm() > 1e-6 ||
        std::abs((b.origin - a.origin).dot(a.normal)) > tol)
      {
        continue;
      }
      if (count[i] == 0 && count[j] == 0)
      {
        Finding& f = r.add(Severity::Warning, "duplicate-plane",
          fmt("planes %d and %d are the same plane (neither holds curves)", i + 1, j + 1));
        f.plane = i;
        f.otherPlane = j;
        continue;
      }
      Finding& f = r.add(Severity::Error, "coincident-planes",
        fmt("planes %d and %d are the same plane but are listed separately with %d and %d "
            "curves; put all curves of one slice on one plane",
          i + 1, j + 1, count[i], count[j]));
      f.plane = i;
      f.otherPlane = j;
      ok = false;
    }
  }
  return ok;
}

// Pass 5: curves of a plane must be simple and must not touch each other.
bool check_simplicity(const CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  double eps, Reporter& r)
{
  bool ok = true;
  for (int p = 0; p < static_cast<int>(byPlane.size()); ++p)
  {
    const Plane& plane = set.planes[p];
    std::vector<std::vector<Eigen::Vector2d>> poly;
    for (int c : byPlane[p])
    {
      poly.push_back(project_to_plane(plane, set.curves[c].points));
    }
    std::vector<Segment> segs = plane_segments(poly);
    // Report each offending pair of curves once.
    std::vector<std::pair<int, int>> reported;
    close_segment_pairs(segs, eps, [&](const Segment& s, const Segment& t) {
      if (s.curve == t.curve)
      {
        const int n = static_cast<int>(poly[s.curve].size());
        const int d = std::abs(s.index - t.index);
        if (d == 1 || d == n - 1)
        {
          // Neighbours share a vertex; they only fail when the curve folds back on itself.
          const bool sFirst = (s.index + 1) % n == t.index;
          const Segment& first = sFirst ? s : t;
          const Segment& second = sFirst ? t : s;
          if (point_segment_distance(second.b, first.a, first.b) > eps &&
            point_segment_distance(first.a, second.a, second.b) > eps)
          {
            return true;
          }
        }
        else if (!segments_meet(s.a, s.b, t.a, t.b, eps))
        {
          return true;
        }
      }
      else if (!segments_meet(s.a, s.b, t.a, t.b, eps))
      {
        return true;
      }
      const std::pair<int, int> key(std::min(s.curve, t.curve), std::max(s.curve, t.curve));
      if (std::find(reported.begin(), reported.end(), key) != reported.end())
      {
        return true;
      }
      reported.push_back(key);
      const int ca = byPlane[p][s.curve], cb = byPlane[p][t.curve];
      const Eigen::Vector3d where = set.curves[ca].points[s.index];
      if (s.curve == t.curve)
      {
        Finding& f = r.add(Severity::Error, "self-intersection",
          fmt("curve %d on plane %d intersects itself near %s (segments %d and %d)", ca + 1,
            p + 1, point_text(where).c_str(), std::min(s.index, t.index) + 1,
            std::max(s.index, t.index) + 1));
        f.plane = p;
        f.curve = ca;
        f.vertex = s.index;
      }
      else
      {
        Finding& f = r.add(Severity::Error, "curves-cross",
          fmt("curves %d and %d on plane %d cross or touch near %s", std::min(ca, cb) + 1,
            std::max(ca, cb) + 1, p + 1, point_text(where).c_str()));
        f.plane = p;
        f.curve = std::min(ca, cb);
        f.otherCurve = std::max(ca, cb);
      }
      ok = false;
      return true;
    });
  }
  return ok;
}

// Pass 6: orientation from nesting among the curves of one label. A curve at even depth
// bounds an inside region (CCW).
bool check_orientation(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  bool repair, Reporter& r)
{
  bool ok = true;
  for (int p = 0; p < static_cast<int>(byPlane.size()); ++p)
  {
    const std::vector<int>& ids = byPlane[p];
    std::vector<std::vector<Eigen::Vector2d>> poly;
    for (int c : ids)
    {
      poly.push_back(project_to_plane(set.planes[p], set.curves[c].points));
    }
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      int depth = 0;
      int parent = -1;
      double parentArea = 0.0;
      for (std::size_t m = 0; m < ids.size(); ++m)
      {
        if (m != k && set.curves[ids[m]].label == set.curves[ids[k]].label &&
          point_in_polygon(poly[k][0], poly[m]))
        {
          ++depth;
          const double a = std::abs(signed_area(poly[m]));
          if (parent < 0 || a < parentArea)
          {
            parent = ids[m];
            parentArea = a;
          }
        }
      }
      const double area = signed_area(poly[k]);
      const bool wantCCW = depth % 2 == 0;
      if ((area > 0) == wantCCW)
      {
        continue;
      }
      Curve& curve = set.curves[ids[k]];
      const std::string where = parent < 0 ? std::string("is outermost")
                                           : fmt("lies inside curve %d", parent + 1);
      if (set.labelsExplicit)
      {
        Finding& f = r.add(Severity::Error, "inconsistent-labels",
          fmt("curve %d on plane %d %s, so its inside must be %s, but its labels say the "
              "opposite",
            ids[k] + 1, p + 1, where.c_str(),
            wantCCW ? "the region it encloses" : "the region around it (it is a hole)"));
        f.plane = p;
        f.curve = ids[k];
        ok = false;
        continue;
      }
      Finding& f = r.add(Severity::Warning, "reversed",
        fmt("curve %d on plane %d %s and ran the wrong way round; %s", ids[k] + 1, p + 1,
          where.c_str(), repair ? "reversed" : "not reversed (repair is off)"));
      f.plane = p;
      f.curve = ids[k];
      if (repair)
      {
        std::reverse(curve.points.begin(), curve.points.end());
      }
    }
  }
  return ok;
}

// One crossing of a curve with a line.
struct Crossing
{
  double t;     // parameter along the line
  int curve;    // index into set.curves
  int segment;  // the segment [segment, segment+1) that crosses
  double along; // position in the segment, 0..1
};

// The crossings of a plane's curves with a line (plane_line.h), with curve ids.
std::vector<Crossing> line_crossings(const CrossSectionSet& set, const std::vector<int>& ids,
  const Plane& other, double eps, const Eigen::Vector3d& p0, const Eigen::Vector3d& d)
{
  std::vector<const std::vector<Eigen::Vector3d>*> polygons;
  for (int c : ids)
  {
    polygons.push_back(&set.curves[c].points);
  }
  std::vector<Crossing> out;
  for (const PolygonLineCrossing& x : polygon_line_crossings(polygons, other, eps, p0, d))
  {
    out.push_back({ x.t, ids[x.polygon], x.segment, x.along });
  }
  return out;
}

std::string intervals_text(const std::vector<Crossing>& x)
{
  if (x.empty())
  {
    return "no inside part";
  }
  std::string s;
  for (std::size_t i = 0; i + 1 < x.size(); i += 2)
  {
    s += (s.empty() ? "" : ", ") + fmt("[%.4g, %.4g]", x[i].t, x[i + 1].t);
  }
  return "inside on " + s;
}

struct Edit
{
  int curve;
  int segment;
  double along;
  Eigen::Vector3d q;
};

// Applies crossing snaps to the curves of one plane: moves a nearby unpinned vertex onto q or
// inserts q into the segment. Returns the number of inserted points; counts the moved vertices
// and the longest move in `report`.
int apply_snaps(CrossSectionSet& set, std::vector<std::vector<char>>& pinned,
  std::vector<Edit> edits, double snapRadius, ValidationReport& report)
{
  int inserted = 0;
  // Work from the end of each curve so that earlier segment indices stay valid.
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.curve != b.curve ? a.curve < b.curve : a.segment > b.segment;
  });
  for (const Edit& e : edits)
  {
    std::vector<Eigen::Vector3d>& pts = set.curves[e.curve].points;
    std::vector<char>& pin = pinned[e.curve];
    const int n = static_cast<int>(pts.size());
    const int i0 = e.segment, i1 = (e.segment + 1) % n;
    if (pts[i0] == e.q || pts[i1] == e.q)
    {
      continue; // already placed by another pair of planes through this point
    }
    const int near = e.along < 0.5 ? i0 : i1;
    if (!pin[near] && (pts[near] - e.q).norm() <= snapRadius)
    {
      ++report.verticesMoved;
      report.largestMove = std::max(report.largestMove, (pts[near] - e.q).norm());
      pts[near] = e.q;
      pin[near] = 1;
      continue;
    }
    pts.insert(pts.begin() + i0 + 1, e.q);
    pin.insert(pin.begin() + i0 + 1, 1);
    ++inserted;
  }
  return inserted;
}

// The end of a crossing's segment that was already placed on a crossing line within `radius` of
// q, or null.
const Eigen::Vector3d* pinned_vertex_near(const CrossSectionSet& set,
  const std::vector<std::vector<char>>& pinned, const Crossing& x, const Eigen::Vector3d& q,
  double radius)
{
  const std::vector<Eigen::Vector3d>& pts = set.curves[x.curve].points;
  const int n = static_cast<int>(pts.size());
  for (const int i : { x.segment, (x.segment + 1) % n })
  {
    if (pinned[x.curve][i] && (pts[i] - q).norm() <= radius)
    {
      return &pts[i];
    }
  }
  return nullptr;
}

// Moves a curve vertex by `step` and keeps the tally a repair reports: how many vertices moved,
// the longest move, and where the first one was.
void move_vertex(Eigen::Vector3d& p, const Eigen::Vector3d& step, int& moved, double& longest,
  Eigen::Vector3d& where)
{
  if (moved == 0)
  {
    where = p;
  }
  longest = std::max(longest, step.norm());
  p += step;
  ++moved;
}

// A poke: a curve that crosses the line where its plane meets another twice close together
// only grazes the line there, a sliver of inside (or outside) that noise or rounding put on one
// side. Its vertices are the ones between the two crossings, the shorter way round.
struct Poke
{
  int curve, from, count;
};

// The pokes among `mine` (one plane's crossings with its line with `other`, in order along it):
// two consecutive crossings of one curve at most `width` apart, neither on a segment with an
// end already placed on a line, whose arc between holds no other crossing of the curve and
// whose vertices (at most 64) are none placed on a line and none farther than `depth` from
// `other`. `kept` gets
// the other crossings.
void find_pokes(const CrossSectionSet& set, const std::vector<std::vector<char>>& pinned,
  const std::vector<Crossing>& mine, const Plane& other, double width, double depth,
  std::vector<Poke>& pokes, std::vector<Crossing>& kept)
{
  pokes.clear();
  kept.clear();
  for (std::size_t k = 0; k < mine.size(); ++k)
  {
    if (k + 1 < mine.size() && mine[k].curve == mine[k + 1].curve &&
      mine[k + 1].t - mine[k].t <= width)
    {
      const std::vector<Eigen::Vector3d>& pts = set.curves[mine[k].curve].points;
      const int n = static_cast<int>(pts.size());
      int from = mine[k].segment, to = mine[k + 1].segment;
      if ((to - from + n) % n > (from - to + n) % n)
      {
        std::swap(from, to);
      }
      const int count = (to - from + n) % n;
      // A crossing at a vertex already shared with another plane is a real one, not a poke's;
      // and the poke's arc must hold no other crossing of its curve (a meandering curve).
      bool movable = count >= 1 && count <= 64 && !pinned[mine[k].curve][from] &&
        !pinned[mine[k].curve][(to + 1) % n];
      for (std::size_t o = 0; movable && o < mine.size(); ++o)
      {
        const int inside = (mine[o].segment - from + n) % n;
        movable = o == k || o == k + 1 || mine[o].curve != mine[k].curve || inside < 1 || inside >= count;
      }
      for (int s = 1; movable && s <= count; ++s)
      {
        const int v = (from + s) % n;
        movable = !pinned[mine[k].curve][v] &&
          std::abs((pts[v] - other.origin).dot(other.normal)) <= depth;
      }
      if (movable)
      {
        pokes.push_back({ mine[k].curve, from, count });
        ++k; // both crossings go
        continue;
      }
    }
    kept.push_back(mine[k]);
  }
}

// Whether two planes' crossings pair up in order within `tol`.
bool crossings_agree(const std::vector<Crossing>& a, const std::vector<Crossing>& b, double tol)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    if (std::abs(a[k].t - b[k].t) > tol)
    {
      return false;
    }
  }
  return true;
}

// Whether the segments of `poke`'s curve from its vertex `poke.from` over its moved vertices
// meet no other segment of the curves of its plane (nor fold back onto their neighbours): on a
// jagged curve, vertices moved onto the line can overlap along it.
bool poke_keeps_curves_simple(const CrossSectionSet& set, const Poke& poke, double eps)
{
  const int planeIndex = set.curves[poke.curve].plane;
  const Plane& plane = set.planes[planeIndex];
  const int n = static_cast<int>(set.curves[poke.curve].points.size());
  const std::vector<Eigen::Vector2d> own = project_to_plane(plane, set.curves[poke.curve].points);
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    if (set.curves[c].plane != planeIndex)
    {
      continue;
    }
    const std::vector<Eigen::Vector2d> q =
      c == poke.curve ? own : project_to_plane(plane, set.curves[c].points);
    const int m = static_cast<int>(q.size());
    for (int s = 0; s <= poke.count; ++s)
    {
      const int i = (poke.from + s) % n, i1 = (i + 1) % n;
      for (int t = 0; t < m; ++t)
      {
        const int t1 = (t + 1) % m;
        if (c == poke.curve && t == i)
        {
          continue;
        }
        if (c == poke.curve && (t1 == i || t == i1))
        {
          // Neighbours share a vertex: they fail only by folding back onto each other.
          const Eigen::Vector2d& farT = t1 == i ? q[t] : q[t1];
          const Eigen::Vector2d& farS = t1 == i ? own[i1] : own[i];
          if (n > 3 && (point_segment_distance(farT, own[i], own[i1]) <= eps ||
                         point_segment_distance(farS, q[t], q[t1]) <= eps))
          {
            return false;
          }
          continue;
        }
        if (segments_meet(own[i], own[i1], q[t], q[t1], eps))
        {
          return false;
        }
      }
    }
  }
  return true;
}

// Moves each poke's vertices back to their neighbours' side of `other`, across the line `d`
// within their plane `own`: onto the line when that side is the positive one (which the side
// rule counts as positive), else half the snap radius beyond it. All or nothing: when a moved
// poke would make its curve meet itself or another (poke_keeps_curves_simple), every curve
// goes back as it was and the result is false. `moved` gets the number of vertices moved (and
// `longest` the longest move, `where` the first place).
bool move_pokes_back(CrossSectionSet& set, const std::vector<Poke>& pokes, const Plane& own,
  const Plane& other, const Eigen::Vector3d& d, double eps, double snapRadius, int& moved,
  double& longest, Eigen::Vector3d& where)
{
  moved = 0;
  longest = 0.0;
  const Eigen::Vector3d m = own.normal.cross(d).normalized(); // in plane, across the line
  const double rate = m.dot(other.normal); // distance to `other` per unit along m
  if (std::abs(rate) < 1e-6 || pokes.empty())
  {
    return false;
  }
  const auto distance = [&](const Eigen::Vector3d& x) {
    return (x - other.origin).dot(other.normal);
  };
  std::vector<std::pair<int, std::vector<Eigen::Vector3d>>> saved;
  for (const Poke& poke : pokes)
  {
    std::vector<Eigen::Vector3d>& pts = set.curves[poke.curve].points;
    if (std::none_of(saved.begin(), saved.end(), [&](const auto& c) { return c.first == poke.curve; }))
    {
      saved.push_back({ poke.curve, pts });
    }
    const int n = static_cast<int>(pts.size());
    const bool positiveSide = distance(pts[poke.from]) >= -eps; // the neighbour before it
    for (int s = 1; s <= poke.count; ++s)
    {
      const int v = (poke.from + s) % n;
      const double target = positiveSide ? 0.0 : -0.5 * snapRadius;
      move_vertex(pts[v], ((target - distance(pts[v])) / rate) * m, moved, longest, where);
    }
    if (!poke_keeps_curves_simple(set, poke, eps))
    {
      for (auto& [curve, points] : saved)
      {
        set.curves[curve].points = std::move(points);
      }
      moved = 0;
      longest = 0.0;
      return false;
    }
  }
  return true;
}

// A curve vertex on the line where its plane A meets plane B that is not a crossing (the side
// rule puts it and both neighbours on B's positive side) touches the line. The face
// triangulation would make it a point of the line shared by the four faces around it, a curve
// point (seed 1) on the faces it lies on and an outside point on the other two: the cells on
// B's negative side would see an inside region bounded by no loop of theirs (found by the soak
// run: "no tiling set of contour topologies"). Lifting it a little into B's positive side, where
// the side rule already counts it, keeps every crossing as it was and makes the sides agree.
// The lift is at most half the snap radius, half its neighbours' height above the line and a
// tenth of its edges, so the curve stays simple and near where it was. Returns the number of
// vertices moved (the longest move and the first place in `longest` and `where`).
int lift_touching_vertices(CrossSectionSet& set, const std::vector<std::vector<char>>& pinned,
  double onLine, double eps, double snapRadius, double parallelTolerance, double& longest,
  Eigen::Vector3d& where)
{
  // The move must not carry the vertex across, or onto, any other plane's line.
  const auto sides_kept = [&](int A, int B, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    for (int C = 0; C < static_cast<int>(set.planes.size()); ++C)
    {
      if (C == A || C == B)
      {
        continue;
      }
      const double h0 = (from - set.planes[C].origin).dot(set.planes[C].normal);
      const double h1 = (to - set.planes[C].origin).dot(set.planes[C].normal);
      if ((h0 >= -eps) != (h1 >= -eps) || (std::abs(h1) <= onLine && std::abs(h0) > onLine))
      {
        return false;
      }
    }
    return true;
  };
  int moved = 0;
  const int planes = static_cast<int>(set.planes.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    std::vector<Eigen::Vector3d>& pts = set.curves[c].points;
    const int n = static_cast<int>(pts.size());
    const int A = set.curves[c].plane;
    if (n < 3 || A < 0 || A >= planes)
    {
      continue;
    }
    for (int B = 0; B < planes; ++B)
    {
      const Plane& own = set.planes[A];
      const Plane& other = set.planes[B];
      const Eigen::Vector3d d = own.normal.cross(other.normal);
      if (B == A || d.norm() <= parallelTolerance)
      {
        continue;
      }
      const Eigen::Vector3d m = own.normal.cross(d.normalized()); // in plane A, across the line
      const double rate = m.dot(other.normal);
      const auto height = [&](const Eigen::Vector3d& x) {
        return (x - other.origin).dot(other.normal);
      };
      for (int v = 0; v < n; ++v)
      {
        const Eigen::Vector3d& prev = pts[(v + n - 1) % n];
        const Eigen::Vector3d& next = pts[(v + 1) % n];
        if (pinned[c][v] || std::abs(height(pts[v])) > onLine || height(pts[v]) < -eps ||
          height(prev) < -eps || height(next) < -eps)
        {
          continue; // off the line, a crossing, or a vertex placed on a line on purpose
        }
        double target = std::min(0.5 * snapRadius, 0.1 * std::min((prev - pts[v]).norm(),
          (next - pts[v]).norm()));
        for (const Eigen::Vector3d* w : { &prev, &next })
        {
          if (height(*w) > onLine)
          {
            target = std::min(target, 0.5 * height(*w));
          }
        }
        if (!(target > 2.0 * onLine) || std::abs(rate) < 1e-6)
        {
          continue; // nowhere to go: the arrangement reports what remains
        }
        const Eigen::Vector3d step = ((target - height(pts[v])) / rate) * m;
        if (sides_kept(A, B, pts[v], pts[v] + step))
        {
          move_vertex(pts[v], step, moved, longest, where);
        }
      }
    }
  }
  return moved;
}

// Pass 7: curves of crossing planes agree on the common line; shared crossing points. The
// state every plane pair and label shares (tolerances, the vertices already pinned to a
// crossing); one pair and one label at a time: slivers, agreement, snapping.
struct CrossingCheck
{
  CrossSectionSet& set;
  const ValidationOptions& opt;
  double diag;
  Reporter& r;
  double tol;
  double snapRadius;
  double samePoint;
  std::vector<std::vector<char>> pinned;
  int pokesMoved = 0;          // pokes moved back so far (remove_line_slivers)
  bool reportMismatch = true;  // false in the passes whose disagreements a later pass reports
  bool moveSlivers = true;     // false in the reporting pass: it moves nothing that an earlier
                               // line could depend on

  // The line where planes i and j cross (through p0, along d) and the curves of one label.
  struct Line
  {
    int i, j;
    const Plane& A;
    const Plane& B;
    const Eigen::Vector3d& p0;
    const Eigen::Vector3d& d;
    const std::vector<std::vector<int>>& labelled;
  };

  bool check_line(const Line& line);
  void remove_line_slivers(
    const Line& line, std::vector<Crossing>& xa, std::vector<Crossing>& xb);
  void report_mismatch(const Line& line, const std::vector<Crossing>& xa,
    const std::vector<Crossing>& xb, std::size_t bad);
  void snap_crossings(const Line& line, const std::vector<Crossing>& xa,
    const std::vector<Crossing>& xb, double worst);
  void lift_touching();
};

// Each label is its own object: its curves' intervals must agree on every crossing line.
// Returns, per label (in increasing order), each plane's curves of that label.
std::vector<std::vector<std::vector<int>>> curves_by_label(
  const CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane)
{
  const int n = static_cast<int>(set.planes.size());
  std::vector<int> labels;
  for (const Curve& c : set.curves)
  {
    labels.push_back(c.label);
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  std::vector<std::vector<std::vector<int>>> byLabel(
    labels.size(), std::vector<std::vector<int>>(n));
  for (int p = 0; p < n; ++p)
  {
    for (int c : byPlane[p])
    {
      const std::size_t l =
        std::lower_bound(labels.begin(), labels.end(), set.curves[c].label) - labels.begin();
      byLabel[l][p].push_back(c);
    }
  }
  return byLabel;
}

bool check_crossings(CrossSectionSet& set, const std::vector<std::vector<int>>& byPlane,
  const ValidationOptions& opt, double diag, Reporter& r)
{
  // Crossing points of different lines closer than this are one point (planes meeting in a
  // point or a line on a curve); far below the arrangement's own tolerance.
  CrossingCheck check{ set, opt, diag, r, opt.crossingTolerance * diag,
    opt.planeTolerance * diag, std::max(opt.duplicateTolerance, 1e-12) * diag, {} };
  check.pinned.resize(set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    check.pinned[c].assign(set.curves[c].points.size(), 0);
  }
  const int n = static_cast<int>(set.planes.size());
  const std::vector<std::vector<std::vector<int>>> byLabel = curves_by_label(set, byPlane);
  const auto check_every_line = [&]() {
    bool ok = true;
    for (int i = 0; i < n; ++i)
    {
      for (int j = i + 1; j < n; ++j)
      {
        const Plane& A = set.planes[i];
        const Plane& B = set.planes[j];
        Eigen::Vector3d p0, d;
        if (!plane_line(A, B, opt.parallelTolerance, p0, d))
        {
          continue;
        }
        for (const std::vector<std::vector<int>>& labelled : byLabel)
        {
          if (!check.check_line({ i, j, A, B, p0, d, labelled }))
          {
            ok = false;
          }
        }
      }
    }
    return ok;
  };
  // A poke moved back for one line may cross or leave another line of its plane checked
  // before it: the lines are checked again until no poke moves (a few passes; each later pass
  // finds the crossings already shared). Disagreements are reported by the last pass only.
  check.reportMismatch = false;
  bool ok = true, settled = false;
  for (int pass = 0; pass < 3 && !settled; ++pass)
  {
    const int before = check.pokesMoved;
    ok = check_every_line();
    settled = check.pokesMoved == before;
  }
  if (!ok || !settled)
  {
    // Moves nothing more, so what it finds is what the curves are.
    check.reportMismatch = true;
    check.moveSlivers = false;
    ok = check_every_line();
  }
  if (ok && opt.repair)
  {
    check.lift_touching();
  }
  return ok;
}

// One label's curves on one crossing line: false when the two planes disagree.
bool CrossingCheck::check_line(const Line& line)
{
  // Sides as the arrangement decides them: of A's curves against B, of B's against A.
  std::vector<Crossing> xa =
    line_crossings(set, line.labelled[line.i], line.B, samePoint, line.p0, line.d);
  std::vector<Crossing> xb =
    line_crossings(set, line.labelled[line.j], line.A, samePoint, line.p0, line.d);
  if (opt.repair && moveSlivers && !crossings_agree(xa, xb, tol))
  {
    remove_line_slivers(line, xa, xb);
  }
  bool agree = xa.size() == xb.size();
  std::size_t bad = 0;
  double worst = 0.0;
  for (std::size_t k = 0; agree && k < xa.size(); ++k)
  {
    const double gap = std::abs(xa[k].t - xb[k].t);
    worst = std::max(worst, gap);
    if (gap > tol)
    {
      agree = false;
      bad = k;
    }
  }
  if (!agree)
  {
    if (reportMismatch)
    {
      report_mismatch(line, xa, xb, bad);
    }
    return false;
  }
  if (xa.empty() || !opt.repair)
  {
    return true;
  }
  snap_crossings(line, xa, xb, worst);
  return true;
}

// Pokes of the planes' curves across the line (find_pokes: at most opt.sliverTolerance deep and
// 5 times that long), moved back when that makes the two planes' crossings agree. Tried in
// turn until one can be made: the pokes of the plane with more crossings, of the other, then
// of both (noise on both planes). The crossings are then recomputed.
void CrossingCheck::remove_line_slivers(
  const Line& line, std::vector<Crossing>& xa, std::vector<Crossing>& xb)
{
  // Shallow is what makes a poke noise: a curve grazing the line at a small angle crosses it
  // over a stretch many times its depth (a double torus cut by 3 planes an axis, its curves
  // wobbled by 0.5 mm: 5 mm along the line, under 0.5 mm deep).
  const double depth = std::max(snapRadius, opt.sliverTolerance * diag);
  const double width = std::max(snapRadius, 5.0 * opt.sliverTolerance * diag);
  std::vector<Poke> pa, pb;
  std::vector<Crossing> ka, kb;
  find_pokes(set, pinned, xa, line.B, width, depth, pa, ka);
  find_pokes(set, pinned, xb, line.A, width, depth, pb, kb);
  const bool aAlone = !pa.empty() && crossings_agree(ka, xb, tol);
  const bool bAlone = !pb.empty() && crossings_agree(xa, kb, tol);
  const bool both = !pa.empty() && !pb.empty() && crossings_agree(ka, kb, tol);
  std::vector<std::pair<bool, bool>> options; // (move A's pokes, move B's)
  if (xa.size() >= xb.size())
  {
    if (aAlone) options.push_back({ true, false });
    if (bAlone) options.push_back({ false, true });
  }
  else
  {
    if (bAlone) options.push_back({ false, true });
    if (aAlone) options.push_back({ true, false });
  }
  if (both)
  {
    options.push_back({ true, true });
  }
  for (const auto& [moveA, moveB] : options)
  {
    struct Moved
    {
      int own, other, vertices;
      double longest;
      Eigen::Vector3d where;
    };
    std::vector<Moved> done;
    std::vector<std::pair<int, std::vector<Eigen::Vector3d>>> before; // for B's refusal after A's move
    if (moveA && moveB)
    {
      for (const Poke& p : pa)
      {
        before.push_back({ p.curve, set.curves[p.curve].points });
      }
    }
    bool ok = true;
    for (const bool onA : { true, false })
    {
      if (!ok || !(onA ? moveA : moveB))
      {
        continue;
      }
      Moved m{ onA ? line.i : line.j, onA ? line.j : line.i, 0, 0.0, Eigen::Vector3d::Zero() };
      ok = onA ? move_pokes_back(set, pa, line.A, line.B, line.d, samePoint, snapRadius,
                   m.vertices, m.longest, m.where)
               : move_pokes_back(set, pb, line.B, line.A, line.d, samePoint, snapRadius,
                   m.vertices, m.longest, m.where);
      if (ok)
      {
        done.push_back(m);
      }
    }
    if (!ok)
    {
      for (auto& [curve, points] : before)
      {
        set.curves[curve].points = std::move(points); // A's pokes back too: B's could not move
      }
      continue;
    }
    for (const Moved& m : done)
    {
      ++pokesMoved;
      r.report.verticesMoved += m.vertices;
      r.report.largestMove = std::max(r.report.largestMove, m.longest);
      Finding& f = r.add(Severity::Warning, "crossing-sliver",
        fmt("a curve on plane %d crosses the line where it meets plane %d twice close together "
            "near %s, where plane %d's curves do not cross it: %d vertices of the poke were "
            "moved back across the line (by up to %.3g)",
          m.own + 1, m.other + 1, point_text(m.where).c_str(), m.other + 1, m.vertices, m.longest));
      f.plane = m.own;
      f.otherPlane = m.other;
    }
    xa = line_crossings(set, line.labelled[line.i], line.B, samePoint, line.p0, line.d);
    xb = line_crossings(set, line.labelled[line.j], line.A, samePoint, line.p0, line.d);
    return;
  }
}

// The error for two planes' curves that disagree on their line; `bad` is the first crossing
// found apart when the counts are equal.
void CrossingCheck::report_mismatch(const Line& line, const std::vector<Crossing>& xa,
  const std::vector<Crossing>& xb, std::size_t bad)
{
  const int i = line.i;
  const int j = line.j;
  if (xa.size() != xb.size())
  {
    // Name the first place where the two lists part.
    bad = 0;
    while (bad < xa.size() && bad < xb.size() && std::abs(xa[bad].t - xb[bad].t) <= tol)
    {
      ++bad;
    }
  }
  const std::vector<Crossing>& ref = bad < xa.size() ? xa : xb;
  const Eigen::Vector3d where =
    ref.empty() ? line.p0 : line.p0 + line.d * ref[std::min(bad, ref.size() - 1)].t;
  const double gap = bad < xa.size() && bad < xb.size() ? std::abs(xa[bad].t - xb[bad].t)
                                                        : -1.0;
  const std::string gapText = gap >= 0 ? fmt("they differ by %.3g there", gap)
                                       : std::string("one plane's curves cross the line "
                                                     "where the other's do not");
  Finding& f = r.add(Severity::Error, "crossing-mismatch",
    fmt("curves on planes %d and %d disagree on the line where the planes cross, near %s: "
        "plane %d is %s, plane %d is %s along the line; %s, and the tolerance is %.3g",
      i + 1, j + 1, point_text(where).c_str(), i + 1, intervals_text(xa).c_str(), j + 1,
      intervals_text(xb).c_str(), gapText.c_str(), tol));
  f.plane = i;
  f.otherPlane = j;
}

// Whether the snap apply_snaps would make of q at crossing x keeps the curves of its plane
// apart (a jagged curve grazing the line can meet the detour to a point shifted along it):
// the nearer end of the segment moved onto q when it is free and within the snap radius, else
// q put into the segment.
bool snap_keeps_curves_apart(const CrossSectionSet& set,
  const std::vector<std::vector<char>>& pinned, const Crossing& x, const Eigen::Vector3d& q,
  double snapRadius, double eps)
{
  const int planeIndex = set.curves[x.curve].plane;
  const Plane& plane = set.planes[planeIndex];
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  int k = -1;
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    if (set.curves[c].plane == planeIndex)
    {
      if (c == x.curve)
      {
        k = static_cast<int>(polygons.size());
      }
      polygons.push_back(project_to_plane(plane, set.curves[c].points));
    }
  }
  std::vector<Eigen::Vector2d>& own = polygons[k];
  const int n = static_cast<int>(own.size());
  const Eigen::Vector2d q2 = project_to_plane(plane, { q })[0];
  const std::vector<Eigen::Vector3d>& pts = set.curves[x.curve].points;
  const int near = x.along < 0.5 ? x.segment : (x.segment + 1) % n;
  if (!pinned[x.curve][near] && (pts[near] - q).norm() <= snapRadius)
  {
    return move_keeps_curves_apart(polygons, k, near, q2, eps);
  }
  // The crossing point put into the segment first (no change of shape), then moved to q.
  const Eigen::Vector2d onSegment =
    own[x.segment] + x.along * (own[(x.segment + 1) % n] - own[x.segment]);
  own.insert(own.begin() + x.segment + 1, onSegment);
  return move_keeps_curves_apart(polygons, k, x.segment + 1, q2, eps);
}

// Agreeing crossings become one shared vertex of both curves, midway unless that folds a curve
// (`worst` is their largest disagreement).
void CrossingCheck::snap_crossings(const Line& line, const std::vector<Crossing>& xa,
  const std::vector<Crossing>& xb, double worst)
{
  std::vector<Edit> ea, eb;
  for (std::size_t k = 0; k < xa.size(); ++k)
  {
    Eigen::Vector3d q = line.p0 + line.d * (0.5 * (xa[k].t + xb[k].t));
    // Where three or more planes meet on a curve, an earlier pair already placed a vertex
    // here: reuse its coordinates so that every plane's curve holds the same single point.
    const Eigen::Vector3d* placed = pinned_vertex_near(set, pinned, xa[k], q, samePoint);
    if (!placed)
    {
      placed = pinned_vertex_near(set, pinned, xb[k], q, samePoint);
    }
    if (placed)
    {
      q = *placed;
    }
    else if (!snap_keeps_curves_apart(set, pinned, xa[k], q, snapRadius, samePoint) ||
      !snap_keeps_curves_apart(set, pinned, xb[k], q, snapRadius, samePoint))
    {
      // The midpoint would fold a curve: one plane's own crossing instead, if that folds neither.
      for (const double t : { xa[k].t, xb[k].t })
      {
        const Eigen::Vector3d own = line.p0 + line.d * t;
        if (snap_keeps_curves_apart(set, pinned, xa[k], own, snapRadius, samePoint) &&
          snap_keeps_curves_apart(set, pinned, xb[k], own, snapRadius, samePoint))
        {
          q = own;
          break;
        }
      }
    }
    ea.push_back({ xa[k].curve, xa[k].segment, xa[k].along, q });
    eb.push_back({ xb[k].curve, xb[k].segment, xb[k].along, q });
  }
  r.report.crossingPointsInserted += apply_snaps(set, pinned, ea, snapRadius, r.report);
  r.report.crossingPointsInserted += apply_snaps(set, pinned, eb, snapRadius, r.report);
  if (worst > opt.planeTolerance * diag)
  {
    Finding& f = r.add(Severity::Warning, "crossing-snapped",
      fmt("curves on planes %d and %d disagreed by up to %.3g on their common line; the "
          "crossing points were snapped together",
        line.i + 1, line.j + 1, worst));
    f.plane = line.i;
    f.otherPlane = line.j;
  }
}

// After every line agrees: vertices touching a crossing line without crossing it.
void CrossingCheck::lift_touching()
{
  double longest = 0.0;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  // Well above the arrangement's ON test (1e-9 of its diagonal) and far below the snap radius.
  const double onLine = 1e-7 * diag;
  const int lifted = lift_touching_vertices(
    set, pinned, onLine, samePoint, snapRadius, opt.parallelTolerance, longest, where);
  if (lifted > 0)
  {
    r.report.verticesMoved += lifted;
    r.report.largestMove = std::max(r.report.largestMove, longest);
    r.add(Severity::Warning, "crossing-touch",
      fmt("%d curve vertices (the first near %s) lay on the line where their plane meets "
          "another without crossing it; they were lifted off the line by up to %.3g",
        lifted, point_text(where).c_str(), longest));
  }
}

} // namespace

ValidationReport validate_cross_sections(CrossSectionSet& set, const ValidationOptions& options)
{
  ValidationReport report;
  Reporter r{ report, set.source };
  if (!check_numbers(set, r))
  {
    return report;
  }
  const Bounds box = set.bounds();
  report.diagonal = box.diagonal();
  if (set.curves.empty())
  {
    r.add(Severity::Warning, "empty", "the input holds no curves");
    return report;
  }
  // A degenerate box (a single point) still needs positive tolerances.
  const double diag = report.diagonal > 0 ? report.diagonal : 1.0;
  if (!check_points(set, options.duplicateTolerance * diag, options.repair, r))
  {
    return report;
  }
  if (!check_planarity(set, options.planeTolerance * diag, options.repair, r))
  {
    return report;
  }
  if (!check_coincident_planes(set, options.planeTolerance * diag, r))
  {
    return report;
  }
  std::vector<std::vector<int>> byPlane(set.planes.size());
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    byPlane[set.curves[c].plane].push_back(c);
  }
  untangle_small_loops(set, options.smallLoopFraction, options.duplicateTolerance * diag,
    options.repair, r);
  separate_touching_curves(set, byPlane, options.touchSeparation,
    options.duplicateTolerance * diag, options.repair, r);
  if (!check_simplicity(set, byPlane, options.duplicateTolerance * diag, r))
  {
    return report;
  }
  if (!check_orientation(set, byPlane, options.repair, r))
  {
    return report;
  }
  const std::size_t before = set.vertex_count();
  std::vector<Curve> unsnapped = set.curves;
  if (!check_crossings(set, byPlane, options, diag, r) || !options.repair)
  {
    return report;
  }
  // Every repair is reported: the user's curves changed.
  if (report.crossingPointsInserted > 0 || report.verticesMoved > 0)
  {
    r.add(Severity::Warning, "crossing-repair",
      fmt("where planes cross, %d crossing points were inserted into the curves and %d curve "
          "vertices were moved onto the planes' common lines (by at most %.3g, %.2g of the "
          "bounding-box diagonal), so that both planes' curves share them",
        report.crossingPointsInserted, report.verticesMoved, report.largestMove,
        report.largestMove / diag));
  }
  // Snapping moves points by up to the snap radius and inserts others off their segments by up
  // to half the crossing tolerance: the curves must still be simple afterwards.
  bool moved = set.vertex_count() != before;
  for (std::size_t c = 0; !moved && c < set.curves.size(); ++c)
  {
    moved = set.curves[c].points != unsnapped[c].points;
  }
  if (moved)
  {
    const std::size_t first = report.findings.size();
    check_simplicity(set, byPlane, options.duplicateTolerance * diag, r);
    for (std::size_t k = first; k < report.findings.size(); ++k)
    {
      Finding& f = report.findings[k];
      f.code = "crossing-snap-invalid";
      f.message += " after the crossing points of crossing planes were snapped together; the "
                   "curves disagree too much near the planes' common line";
    }
  }
  return report;
}

} // namespace tcr
