// Validation and repair of cross-section sets.
//
// The checks run as passes over the whole set; each pass assumes what the earlier ones
// established (finite numbers before a bounding box, simple curves before nesting, nesting
// before crossing intervals), so a pass that finds errors stops the chain.
// Crossing lines are checked in crossing_check.cxx; the messages and the plane-polygon
// geometry both passes use are in finding_reporter.h and plane_polygon_geometry.h.
#include "validation/validate_cross_sections.h"

#include "validation/crossing_check.h"
#include "validation/curve_roughness.h"
#include "validation/curve_smoothing.h"
#include "validation/finding_reporter.h"
#include "validation/plane_polygon_geometry.h"

#include "core/segment_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
using namespace validation;

bool finite(const Eigen::Vector3d& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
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
// pixel, a slip of the mouse, a jittered spike) has the loop cut off at the crossing. "Small"
// is against the curve's length or its vertex count (options.smallLoopFraction; a loop of few
// vertices up to a quarter of the length); a larger crossing is left for pass 5's error.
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
      const int loopVertices = cutInner ? sj - si : n - (sj - si);
      // Small by length, or by vertices: jitter's spikes run out and back, a loop of three
      // vertices was 5.3 % of a jittered torus curve's length (Docs/Validation.md).
      if (loop > fraction * total && !(loopVertices <= fraction * n && loop <= 0.25 * total))
      {
        break;
      }
      if (loops == 0)
      {
        first = x;
      }
      ++loops;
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
      if (!segments_clash(s, t, poly, eps))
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

// Pass 6c: curves that zigzag about their smooth course (curve_roughness.h), when no smoothing
// was asked for: the surface will follow every zigzag, so say so and by how much to smooth.
void warn_of_rough_curves(const CrossSectionSet& set, const ValidationOptions& options, Reporter& r)
{
  const CurveRoughness rough = measure_curve_roughness(set);
  r.report.curveRoughness = rough.medianRatio;
  if (options.curveSmoothing > 0.0 || !(options.roughCurvesRatio > 0.0) ||
    !(rough.medianRatio > options.roughCurvesRatio))
  {
    return;
  }
  // Four times the spacing, to two significant digits: on jittered tori (0.2-0.6 mm, 8 oblique
  // planes) it took the crease along the curves down to 1.0-1.5 times its neighbours' angle,
  // where twice the spacing left 1.3-1.7 and folds at 0.6 mm (Docs/Validation.md).
  r.report.suggestedSmoothing = std::stod(fmt("%.2g", 4.0 * rough.medianSpacing));
  const Curve& worst = set.curves[rough.roughestCurve];
  Finding& f = r.add(Severity::Warning, "rough-curves",
    fmt("the curves zigzag about their smooth course by %.2g of their vertex spacing (median "
        "of %d curves; curve %d on plane %d the most, %.2g): the surface passes through every "
        "vertex and will crease along the curves; curve smoothing of %.2g (four times the spacing, "
        "in the curves' units: --smooth-curves, or the Curve smoothing field) smooths them in "
        "their planes first",
      rough.medianRatio, rough.curvesMeasured, rough.roughestCurve + 1, worst.plane + 1,
      rough.largestRatio, r.report.suggestedSmoothing));
  f.plane = worst.plane;
  f.curve = rough.roughestCurve;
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
  if (options.repair)
  {
    smooth_curves(set, byPlane, options.curveSmoothing, options.duplicateTolerance * diag, r);
  }
  warn_of_rough_curves(set, options, r);
  const std::size_t before = set.vertex_count();
  std::vector<Curve> unsnapped = set.curves;
  if (!check_crossings(set, byPlane, options, diag, r) || !options.repair)
  {
    return report;
  }
  // Every repair is reported: the user's curves changed.
  if (report.crossingPointsInserted > 0 || report.verticesMoved > 0 || report.verticesRemoved > 0)
  {
    const std::string removedText = report.verticesRemoved == 0 ? std::string()
      : fmt(", and %d vertices within %.3g of a line were removed (the curve rerouted through "
            "its crossing, or a poke that could not be moved back)",
          report.verticesRemoved, sliver_depth(options, diag));
    r.add(Severity::Warning, "crossing-repair",
      fmt("where planes cross, %d crossing points were inserted into the curves and %d curve "
          "vertices were moved onto the planes' common lines (by at most %.3g, %.2g of the "
          "bounding-box diagonal), so that both planes' curves share them%s",
        report.crossingPointsInserted, report.verticesMoved, report.largestMove,
        report.largestMove / diag, removedText.c_str()));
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
