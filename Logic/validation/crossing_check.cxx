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
#include "validation/crossing_check.h"

#include "core/plane_line.h"
#include "core/segment_distance.h"
#include "validation/plane_polygon_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace tcr
{
namespace validation
{

namespace
{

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

// How a crossing point q gets into its curve: the segment's nearer end moved onto it (when free
// and within the snap radius, else q put in), q put into the segment, the segment's start or
// end moved onto it (the same fallbacks), or the curve rerouted through q (a few vertices next
// to the segment removed). A jagged curve can fold one way and not another.
enum class SnapMode
{
  Nearest,
  Insert,
  MoveStart,
  MoveEnd,
  Reroute
};

struct SnapWay
{
  SnapMode mode = SnapMode::Nearest;
  int before = 0, after = 0; // Reroute: vertices removed up to the segment's start, from its end
};

struct Edit
{
  int curve;
  int segment;
  double along;
  Eigen::Vector3d q;
  SnapWay way;
};

// Whether x lies on `plane` as a point placed on one of its lines does: within 100 eps, the
// rounding of a snapped point's coordinates.
bool on_plane(const Plane& plane, const Eigen::Vector3d& x, double eps)
{
  return std::abs((x - plane.origin).dot(plane.normal)) <= 100.0 * eps;
}

// Whether the vertices `ids` of `pts` and the point q lie on one side of every plane but
// `own` and `other`: a repair that keeps them so changes no crossing of those planes' lines.
bool one_side_of_other_planes(const CrossSectionSet& set, const std::vector<Eigen::Vector3d>& pts,
  const std::vector<int>& ids, const Eigen::Vector3d& q, int own, int other, double eps)
{
  for (int c = 0; c < static_cast<int>(set.planes.size()); ++c)
  {
    if (c == own || c == other)
    {
      continue;
    }
    const bool side = positive_side(set.planes[c], q, eps);
    for (const int v : ids)
    {
      if (positive_side(set.planes[c], pts[v], eps) != side)
      {
        return false;
      }
    }
  }
  return true;
}

// `v` without its flagged entries, with `q` put in right after entry `after` when after >= 0.
template <class T>
void remove_flagged(std::vector<T>& v, const std::vector<char>& flagged, int after = -1, const T& q = T())
{
  std::vector<T> kept;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    if (!flagged[i])
    {
      kept.push_back(v[i]);
    }
    if (static_cast<int>(i) == after)
    {
      kept.push_back(q);
    }
  }
  v = std::move(kept);
}

// The curves of `curve`'s plane projected into it; `k` gets `curve`'s index among them.
std::vector<std::vector<Eigen::Vector2d>> plane_polygons(const CrossSectionSet& set, int curve, int& k)
{
  const int planeIndex = set.curves[curve].plane;
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  k = -1;
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    if (set.curves[c].plane == planeIndex)
    {
      k = c == curve ? static_cast<int>(polygons.size()) : k;
      polygons.push_back(project_to_plane(set.planes[planeIndex], set.curves[c].points));
    }
  }
  return polygons;
}

// Whether moving vertex v of `curve` onto q (a point of the line where its plane meets
// `otherPlane`) keeps the crossings of every line as they are. A vertex with both neighbours
// on the other side of `otherPlane` is a poke of one vertex: on the line it counts as positive,
// so from the negative side both its crossings go, and from the positive side both are then at
// q, and the second one's snap lays a segment along the line (the cells beside it saw an inside
// point bounded by no loop: "no tiling set"). Every move must also keep the vertex on its side
// of every other plane (the nearest end's: of those q is not on).
bool snap_move_keeps_sides(const CrossSectionSet& set, int curve, int v, const Eigen::Vector3d& q,
  int otherPlane, bool fallback, double eps)
{
  const std::vector<Eigen::Vector3d>& pts = set.curves[curve].points;
  const int n = static_cast<int>(pts.size());
  const Plane& other = set.planes[otherPlane];
  const bool side = positive_side(other, pts[v], eps);
  if (side != positive_side(other, pts[(v + 1) % n], eps) &&
    side != positive_side(other, pts[(v + n - 1) % n], eps))
  {
    return false;
  }
  if (fallback)
  {
    return one_side_of_other_planes(set, pts, { v }, q, set.curves[curve].plane, otherPlane, eps);
  }
  // The nearest end too, except across a plane that q itself lies on (three planes meeting at
  // a curve point, where the vertex belongs on all three lines): where two lines cross a curve
  // a vertex apart, moving the vertex onto one line carried it across the other plane, whose
  // crossing then lay on a segment without a vertex on its line (a torus jittered by 0.3 of
  // its spacing, smoothed: "arrangement: curve 12 on plane 4 crosses plane 6 between its
  // vertices 54 and 55").
  for (int c = 0; c < static_cast<int>(set.planes.size()); ++c)
  {
    const Plane& p = set.planes[c];
    if (c != set.curves[curve].plane && c != otherPlane && !on_plane(p, q, eps) &&
      positive_side(p, q, eps) != positive_side(p, pts[v], eps))
    {
      return false;
    }
  }
  return true;
}

// The vertex of the crossing's curve that snapping q in `mode` moves onto q, or -1 when q is put
// into the segment.
int snap_moved_vertex(const CrossSectionSet& set, const std::vector<char>& pin, int curve,
  int segment, double along, const Eigen::Vector3d& q, double snapRadius, SnapMode mode,
  int otherPlane, double eps)
{
  const int n = static_cast<int>(set.curves[curve].points.size());
  int v = -1;
  switch (mode)
  {
    case SnapMode::Nearest: v = along < 0.5 ? segment : (segment + 1) % n; break;
    case SnapMode::MoveStart: v = segment; break;
    case SnapMode::MoveEnd: v = (segment + 1) % n; break;
    case SnapMode::Insert:
    case SnapMode::Reroute: return -1;
  }
  if (pin[v] || (set.curves[curve].points[v] - q).norm() > snapRadius ||
    !snap_move_keeps_sides(set, curve, v, q, otherPlane, mode != SnapMode::Nearest, eps))
  {
    return -1;
  }
  return v;
}

// A reroute of e's curve through q (a point of the line where its plane meets `otherPlane`):
// the curve goes from vertex `a`, e.way.before vertices before the crossing segment's start,
// straight to q and on to vertex `b`, e.way.after after its end. A curve running along the
// line just off it (a jagged curve grazing the line) can meet the detour from its crossing to
// a point shifted along the line, and no move of the segment's ends avoids that. Allowed when
// the removed vertices are free, on their end's side of `otherPlane` and within `depth` of it
// (the arc between a and b then crosses the line once, as the new path does), the curve keeps
// at least 3 vertices and the new path (the removed vertices, a, b and q) stays on one side
// of every other plane. `removed` gets the removed vertices' flags.
bool reroute_ends(const CrossSectionSet& set, const std::vector<char>& pin, const Edit& e,
  int otherPlane, double depth, double eps, int& a, int& b, std::vector<char>& removed)
{
  const std::vector<Eigen::Vector3d>& pts = set.curves[e.curve].points;
  const int n = static_cast<int>(pts.size());
  if (e.way.before + e.way.after + 3 > n)
  {
    return false;
  }
  const Plane& other = set.planes[otherPlane];
  const auto height = [&](const Eigen::Vector3d& x) { return (x - other.origin).dot(other.normal); };
  const int i0 = e.segment, i1 = (e.segment + 1) % n;
  a = (i0 - e.way.before + n) % n;
  b = (i1 + e.way.after) % n;
  const bool sideA = positive_side(other, pts[i0], eps);
  const bool sideB = positive_side(other, pts[i1], eps);
  if (sideA == sideB || positive_side(other, pts[a], eps) != sideA ||
    positive_side(other, pts[b], eps) != sideB)
  {
    return false;
  }
  removed.assign(n, 0);
  std::vector<int> path = { a, b };
  for (int s = 0; s < e.way.before; ++s)
  {
    const int v = (i0 - s + n) % n;
    removed[v] = 1;
    path.push_back(v);
    if (pin[v] || std::abs(height(pts[v])) > depth || positive_side(other, pts[v], eps) != sideA)
    {
      return false;
    }
  }
  for (int s = 0; s < e.way.after; ++s)
  {
    const int v = (i1 + s) % n;
    removed[v] = 1;
    path.push_back(v);
    if (pin[v] || std::abs(height(pts[v])) > depth || positive_side(other, pts[v], eps) != sideB)
    {
      return false;
    }
  }
  return one_side_of_other_planes(set, pts, path, e.q, set.curves[e.curve].plane, otherPlane, eps);
}

// Applies a crossing snap to a curve (met on this line by `otherPlane`): moves a nearby unpinned
// vertex onto q (snap_moved_vertex), reroutes the curve through q (reroute_ends) or inserts q
// into the segment. Returns whether q was put in; counts a moved vertex and the longest move,
// or the removed vertices, in `report`. `origin` (each vertex's index before the line's snaps,
// -1 for a point put in) follows the curve's edits.
bool apply_snap(CrossSectionSet& set, std::vector<std::vector<char>>& pinned,
  std::vector<int>& origin, const Edit& e, double snapRadius, double depth, int otherPlane,
  double eps, ValidationReport& report)
{
  std::vector<Eigen::Vector3d>& pts = set.curves[e.curve].points;
  std::vector<char>& pin = pinned[e.curve];
  const int n = static_cast<int>(pts.size());
  const int i0 = e.segment, i1 = (e.segment + 1) % n;
  if (pts[i0] == e.q || pts[i1] == e.q)
  {
    return false; // already placed by another pair of planes through this point
  }
  int a = -1, b = -1;
  std::vector<char> removed;
  if (e.way.mode == SnapMode::Reroute &&
    reroute_ends(set, pin, e, otherPlane, depth, eps, a, b, removed))
  {
    remove_flagged(pts, removed, a, e.q);
    remove_flagged(pin, removed, a, char(1));
    remove_flagged(origin, removed, a, -1);
    report.verticesRemoved += e.way.before + e.way.after;
    return true;
  }
  const int v = snap_moved_vertex(set, pin, e.curve, e.segment, e.along, e.q, snapRadius,
    e.way.mode, otherPlane, eps);
  if (v >= 0)
  {
    ++report.verticesMoved;
    report.largestMove = std::max(report.largestMove, (pts[v] - e.q).norm());
    pts[v] = e.q;
    pin[v] = 1;
    return false;
  }
  pts.insert(pts.begin() + i0 + 1, e.q);
  pin.insert(pin.begin() + i0 + 1, 1);
  origin.insert(origin.begin() + i0 + 1, -1);
  return true;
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

// The candidate pokes among `mine` (one plane's crossings with its line with `other`, in order
// along it): entry k is the poke of crossings k and k+1 when they are of one curve at most
// `width` apart, neither on a segment with an end already placed on a line, with an arc
// between that holds no other crossing of the curve and whose vertices (at most 64, and at
// least 3 fewer than the curve's) are none placed on a line and none farther than `depth` from
// `other`; otherwise its count is 0. Which candidates go is for align_crossings to choose: of
// three crossings close together either pair can be the poke.
std::vector<Poke> poke_candidates(const CrossSectionSet& set,
  const std::vector<std::vector<char>>& pinned, const std::vector<Crossing>& mine,
  const Plane& other, double width, double depth)
{
  std::vector<Poke> out(mine.size(), Poke{ -1, 0, 0 });
  for (std::size_t k = 0; k + 1 < mine.size(); ++k)
  {
    if (mine[k].curve != mine[k + 1].curve || mine[k + 1].t - mine[k].t > width)
    {
      continue;
    }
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
    bool movable = count >= 1 && count <= 64 && count <= n - 3 &&
      !pinned[mine[k].curve][from] && !pinned[mine[k].curve][(to + 1) % n];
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
      out[k] = { mine[k].curve, from, count };
    }
  }
  return out;
}

// Pairs the two planes' crossings of a line in order, each pair within `tol`, leaving out
// candidate pokes (poke_candidates) of A (when allowA) and of B (when allowB): the fewest
// pokes, then the least poke width plus paired gaps. The crossings of a candidate poke
// narrower than `mustDrop` may not be paired (noise that fine would fold a curve snapped to
// it). False when no such pairing exists; else the pokes left out in `chosenA`, `chosenB`.
bool align_crossings(const std::vector<Crossing>& xa, const std::vector<Crossing>& xb,
  const std::vector<Poke>& pa, const std::vector<Poke>& pb, bool allowA, bool allowB,
  double tol, double mustDrop, std::vector<Poke>& chosenA, std::vector<Poke>& chosenB)
{
  const std::size_t na = xa.size(), nb = xb.size();
  const auto narrow = [&](const std::vector<Crossing>& x, const std::vector<Poke>& p,
                        std::size_t k) {
    return (k < p.size() && p[k].count > 0 && x[k + 1].t - x[k].t < mustDrop) ||
      (k > 0 && p[k - 1].count > 0 && x[k].t - x[k - 1].t < mustDrop);
  };
  struct Cost
  {
    int pokes = std::numeric_limits<int>::max();
    double width = 0.0;
    int move = -1; // 0 paired, 1 A's poke left out, 2 B's
    bool operator<(const Cost& o) const
    {
      return pokes != o.pokes ? pokes < o.pokes : width < o.width;
    }
  };
  std::vector<Cost> dp((na + 1) * (nb + 1));
  const auto at = [&](std::size_t i, std::size_t j) -> Cost& { return dp[i * (nb + 1) + j]; };
  at(0, 0).pokes = 0;
  const auto relax = [&](std::size_t i, std::size_t j, const Cost& from, int pokes, double width,
                       int move) {
    Cost c{ from.pokes + pokes, from.width + width, move };
    if (c < at(i, j))
    {
      at(i, j) = c;
    }
  };
  for (std::size_t i = 0; i <= na; ++i)
  {
    for (std::size_t j = 0; j <= nb; ++j)
    {
      const Cost here = at(i, j);
      if (here.pokes == std::numeric_limits<int>::max())
      {
        continue;
      }
      if (i < na && j < nb && std::abs(xa[i].t - xb[j].t) <= tol && !narrow(xa, pa, i) &&
        !narrow(xb, pb, j))
      {
        relax(i + 1, j + 1, here, 0, std::abs(xa[i].t - xb[j].t), 0);
      }
      if (allowA && i + 1 < na && pa[i].count > 0)
      {
        relax(i + 2, j, here, 1, xa[i + 1].t - xa[i].t, 1);
      }
      if (allowB && j + 1 < nb && pb[j].count > 0)
      {
        relax(i, j + 2, here, 1, xb[j + 1].t - xb[j].t, 2);
      }
    }
  }
  chosenA.clear();
  chosenB.clear();
  if (at(na, nb).pokes == std::numeric_limits<int>::max())
  {
    return false;
  }
  for (std::size_t i = na, j = nb; i > 0 || j > 0;)
  {
    const int move = at(i, j).move;
    if (move == 0)
    {
      --i;
      --j;
    }
    else if (move == 1)
    {
      i -= 2;
      chosenA.push_back(pa[i]);
    }
    else
    {
      j -= 2;
      chosenB.push_back(pb[j]);
    }
  }
  return !chosenA.empty() || !chosenB.empty();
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
// rule counts as positive), else half the snap radius beyond it. A poke whose moved vertices
// would make its curve meet itself or another (poke_keeps_curves_simple; a one-vertex poke
// of a jagged curve moved onto the line can land on its curve's next segment) has them
// removed instead, when its curve keeps at least 3 vertices and the segment that then joins
// its neighbours meets nothing. All or nothing: when a poke can be neither moved nor removed,
// every curve (and its `pinned` flags) goes back as it was and the result is false. `moved`
// and `removed` get the numbers of vertices (and `longest` the longest move, `where` the first
// place).
bool move_pokes_back(CrossSectionSet& set, std::vector<std::vector<char>>& pinned,
  const std::vector<Poke>& pokes, const Plane& own, const Plane& other, const Eigen::Vector3d& d,
  double eps, double snapRadius, int& moved, int& removed, double& longest, Eigen::Vector3d& where)
{
  moved = 0;
  removed = 0;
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
  struct Saved
  {
    int curve;
    std::vector<Eigen::Vector3d> points;
    std::vector<char> pinned;
    std::vector<char> drop; // vertices to remove
  };
  std::vector<Saved> saved;
  const auto refuse = [&]() {
    for (Saved& c : saved)
    {
      set.curves[c.curve].points = std::move(c.points);
      pinned[c.curve] = std::move(c.pinned);
    }
    moved = 0;
    removed = 0;
    longest = 0.0;
    return false;
  };
  std::vector<Poke> dropped;
  for (const Poke& poke : pokes)
  {
    std::vector<Eigen::Vector3d>& pts = set.curves[poke.curve].points;
    const int n = static_cast<int>(pts.size());
    auto it = std::find_if(saved.begin(), saved.end(), [&](const Saved& c) { return c.curve == poke.curve; });
    if (it == saved.end())
    {
      saved.push_back({ poke.curve, pts, pinned[poke.curve], std::vector<char>(n, 0) });
      it = saved.end() - 1;
    }
    const bool positiveSide = distance(pts[poke.from]) >= -eps; // the neighbour before it
    std::vector<Eigen::Vector3d> before;
    int movedHere = 0;
    double longestHere = 0.0;
    Eigen::Vector3d whereHere = Eigen::Vector3d::Zero();
    for (int s = 1; s <= poke.count; ++s)
    {
      const int v = (poke.from + s) % n;
      before.push_back(pts[v]);
      const double target = positiveSide ? 0.0 : -0.5 * snapRadius;
      move_vertex(pts[v], ((target - distance(pts[v])) / rate) * m, movedHere, longestHere, whereHere);
    }
    if (poke_keeps_curves_simple(set, poke, eps))
    {
      if (moved + removed == 0)
      {
        where = whereHere;
      }
      moved += movedHere;
      longest = std::max(longest, longestHere);
      continue;
    }
    for (int s = 1; s <= poke.count; ++s)
    {
      const int v = (poke.from + s) % n;
      pts[v] = before[s - 1];
      it->drop[v] = 1;
    }
    if (moved + removed == 0)
    {
      where = before.front();
    }
    removed += poke.count;
    dropped.push_back(poke);
  }
  for (const Poke& poke : dropped)
  {
    const Saved& c = *std::find_if(saved.begin(), saved.end(), [&](const Saved& x) { return x.curve == poke.curve; });
    const int kept = static_cast<int>(std::count(c.drop.begin(), c.drop.end(), 0));
    if (kept < 3)
    {
      return refuse();
    }
  }
  for (Saved& c : saved)
  {
    if (std::none_of(c.drop.begin(), c.drop.end(), [](char x) { return x != 0; }))
    {
      continue;
    }
    remove_flagged(set.curves[c.curve].points, c.drop);
    remove_flagged(pinned[c.curve], c.drop);
    for (Poke& poke : dropped)
    {
      if (poke.curve == c.curve)
      {
        // The segment joining its neighbours: `from` is kept, after the kept vertices before it.
        const int from = static_cast<int>(std::count(c.drop.begin(), c.drop.begin() + poke.from, 0));
        poke = { poke.curve, from, 0 };
      }
    }
  }
  for (const Poke& shortcut : dropped)
  {
    if (!poke_keeps_curves_simple(set, shortcut, eps))
    {
      return refuse();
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
// tenth of its edges, less where that would make a jagged curve meet itself or another; where
// no lift keeps the curves apart, the vertex is removed when that moves its curve at most
// `depth` (its neighbours are joined off the line). Returns the number of vertices moved (the
// longest move and the first place in `longest` and `where`); `removed` gets the number removed.
int lift_touching_vertices(CrossSectionSet& set, std::vector<std::vector<char>>& pinned,
  double onLine, double eps, double snapRadius, double depth, double parallelTolerance,
  double& longest, Eigen::Vector3d& where, int& removed)
{
  removed = 0;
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
  // Nor make its curve meet itself or another (a jagged curve: 0.3 mm of jitter on a torus).
  const auto lift_keeps_curves_apart = [&](std::size_t curve, int v, const Eigen::Vector3d& to) {
    int k = -1;
    const std::vector<std::vector<Eigen::Vector2d>> polygons =
      plane_polygons(set, static_cast<int>(curve), k);
    const Plane& plane = set.planes[set.curves[curve].plane];
    return move_keeps_curves_apart(polygons, k, v, project_to_plane(plane, { to })[0], eps);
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
      for (int v = 0; v < static_cast<int>(pts.size()); ++v)
      {
        const int count = static_cast<int>(pts.size());
        const Eigen::Vector3d& prev = pts[(v + count - 1) % count];
        const Eigen::Vector3d& next = pts[(v + 1) % count];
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
        if (std::abs(rate) < 1e-6)
        {
          continue;
        }
        // Less where the whole lift would fold a jagged curve.
        bool lifted = false;
        for (const double part : { 1.0, 0.25, 0.0625 })
        {
          const Eigen::Vector3d step = ((part * target - height(pts[v])) / rate) * m;
          if (part * target > 2.0 * onLine && sides_kept(A, B, pts[v], pts[v] + step) &&
            lift_keeps_curves_apart(c, v, pts[v] + step))
          {
            move_vertex(pts[v], step, moved, longest, where);
            lifted = true;
            break;
          }
        }
        if (lifted || count <= 3)
        {
          continue;
        }
        // Else the vertex goes, when that moves its curve at most `depth` and keeps it apart
        // from the others and on its side of every other plane: its neighbours, on the
        // positive side, are then joined off the line.
        const double t = std::clamp((pts[v] - prev).dot(next - prev) / std::max((next - prev).squaredNorm(), 1e-300), 0.0, 1.0);
        const Eigen::Vector3d onChord = prev + t * (next - prev);
        const bool sidesAgree = one_side_of_other_planes(
          set, pts, { (v + count - 1) % count, (v + 1) % count }, pts[v], A, B, eps);
        if (sidesAgree && (onChord - pts[v]).norm() <= depth &&
          lift_keeps_curves_apart(c, v, onChord))
        {
          if (moved + removed == 0)
          {
            where = pts[v];
          }
          pts.erase(pts.begin() + v);
          pinned[c].erase(pinned[c].begin() + v);
          ++removed;
          --v;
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
  bool snap = true;            // false in the first passes: pokes only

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
  if (xa.empty() || !opt.repair || !snap)
  {
    return true;
  }
  snap_crossings(line, xa, xb, worst);
  return true;
}

// Pokes of the planes' curves across the line (poke_candidates: at most opt.sliverTolerance
// deep and 5 times that long), moved back (or removed) when that makes the two planes'
// crossings agree (align_crossings). Tried in turn until one can be made: the pokes of both
// planes (noise on both), of the plane with more crossings alone, of the other alone; first
// with every poke narrower than the snap radius left out, then without that rule. The
// crossings are then recomputed.
void CrossingCheck::remove_line_slivers(
  const Line& line, std::vector<Crossing>& xa, std::vector<Crossing>& xb)
{
  // Shallow is what makes a poke noise: a curve grazing the line at a small angle crosses it
  // over a stretch many times its depth (a double torus cut by 3 planes an axis, its curves
  // wobbled by 0.5 mm: 5 mm along the line, under 0.5 mm deep).
  const double depth = sliver_depth(opt, diag);
  const double width = std::max(snapRadius, 5.0 * opt.sliverTolerance * diag);
  const std::vector<Poke> pa = poke_candidates(set, pinned, xa, line.B, width, depth);
  const std::vector<Poke> pb = poke_candidates(set, pinned, xb, line.A, width, depth);
  const auto any = [](const std::vector<Poke>& p) {
    return std::any_of(p.begin(), p.end(), [](const Poke& k) { return k.count > 0; });
  };
  if (!any(pa) && !any(pb))
  {
    return;
  }
  const bool moreOnA = xa.size() >= xb.size();
  const std::pair<bool, bool> options[] = { { true, true }, { moreOnA, !moreOnA },
    { !moreOnA, moreOnA } }; // (A's pokes may go, B's may)
  std::vector<std::pair<std::vector<Poke>, std::vector<Poke>>> tried;
  for (const double mustDrop : { snapRadius, 0.0 })
  {
    for (const auto& [allowA, allowB] : options)
    {
      std::vector<Poke> chosenA, chosenB;
      if (!align_crossings(xa, xb, pa, pb, allowA, allowB, tol, mustDrop, chosenA, chosenB))
      {
        continue;
      }
      const auto same = [](const std::vector<Poke>& x, const std::vector<Poke>& y) {
        return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), [](const Poke& p, const Poke& q) {
          return p.curve == q.curve && p.from == q.from && p.count == q.count;
        });
      };
      if (std::any_of(tried.begin(), tried.end(), [&](const auto& t) {
            return same(t.first, chosenA) && same(t.second, chosenB);
          }))
      {
        continue; // refused already
      }
      tried.push_back({ chosenA, chosenB });
      struct Moved
      {
        int own, other, vertices, removed;
        double longest;
        Eigen::Vector3d where;
      };
      std::vector<Moved> done;
      // A's curves as they were, for B's refusal after A's move.
      std::vector<std::tuple<int, std::vector<Eigen::Vector3d>, std::vector<char>>> before;
      if (!chosenA.empty() && !chosenB.empty())
      {
        for (const Poke& p : chosenA)
        {
          before.emplace_back(p.curve, set.curves[p.curve].points, pinned[p.curve]);
        }
      }
      bool ok = true;
      for (const bool onA : { true, false })
      {
        const std::vector<Poke>& chosen = onA ? chosenA : chosenB;
        if (!ok || chosen.empty())
        {
          continue;
        }
        Moved m{ onA ? line.i : line.j, onA ? line.j : line.i, 0, 0, 0.0, Eigen::Vector3d::Zero() };
        ok = move_pokes_back(set, pinned, chosen, onA ? line.A : line.B, onA ? line.B : line.A,
          line.d, samePoint, snapRadius, m.vertices, m.removed, m.longest, m.where);
        if (ok)
        {
          done.push_back(m);
        }
      }
      if (!ok)
      {
        for (auto& [curve, points, pins] : before)
        {
          set.curves[curve].points = std::move(points); // A's pokes back too: B's could not move
          pinned[curve] = std::move(pins);
        }
        continue;
      }
      for (const Moved& m : done)
      {
        ++pokesMoved;
        r.report.verticesMoved += m.vertices;
        r.report.verticesRemoved += m.removed;
        r.report.largestMove = std::max(r.report.largestMove, m.longest);
        const std::string movedText =
          fmt("%d vertices of the poke were moved back across the line (by up to %.3g)",
            m.vertices, m.longest);
        const std::string removedText = fmt("%d vertices of the poke were removed (moved back, "
                                            "they would have crossed their curve)",
          m.removed);
        const std::string what = m.removed == 0 ? movedText
          : m.vertices == 0                     ? removedText
                                                : movedText + "; " + removedText;
        Finding& f = r.add(Severity::Warning, "crossing-sliver",
          fmt("a curve on plane %d crosses the line where it meets plane %d twice close together "
              "near %s, where plane %d's curves do not cross it: %s",
            m.own + 1, m.other + 1, point_text(m.where).c_str(), m.other + 1, what.c_str()));
        f.plane = m.own;
        f.otherPlane = m.other;
      }
      xa = line_crossings(set, line.labelled[line.i], line.B, samePoint, line.p0, line.d);
      xb = line_crossings(set, line.labelled[line.j], line.A, samePoint, line.p0, line.d);
      return;
    }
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

// Whether the snap apply_snap would make of edit e keeps the curves of its plane apart (a
// jagged curve grazing the line can meet the detour to a point shifted along it): a vertex
// moved onto q (snap_moved_vertex), the curve rerouted through q, else q put into the segment.
bool snap_keeps_curves_apart(const CrossSectionSet& set,
  const std::vector<std::vector<char>>& pinned, const Edit& e, double snapRadius, double depth,
  int otherPlane, double eps)
{
  const int planeIndex = set.curves[e.curve].plane;
  const Plane& plane = set.planes[planeIndex];
  int k = -1;
  std::vector<std::vector<Eigen::Vector2d>> polygons = plane_polygons(set, e.curve, k);
  std::vector<Eigen::Vector2d>& own = polygons[k];
  const int n = static_cast<int>(own.size());
  const Eigen::Vector2d q2 = project_to_plane(plane, { e.q })[0];
  // The edit must not lay a new segment along the line (two crossings snapped one after the
  // other onto a vertex and its neighbour, or a reroute from a vertex already on the line): it
  // lies on the edge between faces, and the cells beside it saw an inside point bounded by no
  // loop ("no tiling set"). A curve that already runs along the line may keep doing so.
  const std::vector<Eigen::Vector3d>& pts = set.curves[e.curve].points;
  if (pts[e.segment] == e.q || pts[(e.segment + 1) % n] == e.q)
  {
    return true; // q is the curve's already: apply_snap leaves it
  }
  const Plane& other = set.planes[otherPlane];
  const auto on_line = [&](int v) {
    return on_plane(other, pts[v], eps);
  };
  if (e.way.mode == SnapMode::Reroute)
  {
    int a = -1, b = -1;
    std::vector<char> removed;
    if (!reroute_ends(set, pinned[e.curve], e, otherPlane, depth, eps, a, b, removed) ||
      on_line(a) || on_line(b))
    {
      return false;
    }
    // q goes in after a, which follows the kept vertices before it.
    const int at = static_cast<int>(std::count(removed.begin(), removed.begin() + a, 0)) + 1;
    remove_flagged(own, removed, a, q2);
    return move_keeps_curves_apart(polygons, k, at, q2, eps);
  }
  const int v = snap_moved_vertex(set, pinned[e.curve], e.curve, e.segment, e.along, e.q,
    snapRadius, e.way.mode, otherPlane, eps);
  if (v >= 0)
  {
    return (on_line(v) || (!on_line((v + n - 1) % n) && !on_line((v + 1) % n))) &&
      move_keeps_curves_apart(polygons, k, v, q2, eps);
  }
  if (on_line(e.segment) != on_line((e.segment + 1) % n))
  {
    return false;
  }
  // Nor, put in, cross another plane's line the segment does not (near where three planes
  // meet), nor move a crossing off the vertex that holds it: where the segment crosses plane C
  // at an end on C's line (placed there by C's own snap), q must lie on the other end's side,
  // or the crossing moves to the new segment from that end to q, which has no vertex on C's
  // line (two lines crossing a jittered curve a vertex apart: "arrangement: curve 12 on plane
  // 4 crosses plane 6 between its vertices 54 and 55").
  for (int c = 0; c < static_cast<int>(set.planes.size()); ++c)
  {
    const Plane& p = set.planes[c];
    if (c == planeIndex || c == otherPlane)
    {
      continue;
    }
    const auto on_c = [&](const Eigen::Vector3d& x) { return on_plane(p, x, eps); };
    if (on_c(e.q))
    {
      continue; // where three planes meet: q is on C's line too, and holds the crossing
    }
    const int i0 = e.segment, i1 = (e.segment + 1) % n;
    const bool s0 = positive_side(p, pts[i0], eps), s1 = positive_side(p, pts[i1], eps);
    const bool sq = positive_side(p, e.q, eps);
    if ((s0 == s1 && sq != s0) || (s0 != s1 && on_c(pts[i1]) && !on_c(pts[i0]) && sq != s0) ||
      (s0 != s1 && on_c(pts[i0]) && !on_c(pts[i1]) && sq != s1))
    {
      return false;
    }
  }
  // The crossing point put into the segment first (no change of shape), then moved to q.
  const Eigen::Vector2d onSegment =
    own[e.segment] + e.along * (own[(e.segment + 1) % n] - own[e.segment]);
  own.insert(own.begin() + e.segment + 1, onSegment);
  return move_keeps_curves_apart(polygons, k, e.segment + 1, q2, eps);
}

// Agreeing crossings become one shared vertex of both curves, midway unless that folds a curve
// (`worst` is their largest disagreement): then elsewhere between the two crossings (either
// plane's own first), with the segments' nearer ends moved; then with the point put in or the
// other end moved; then with the curve rerouted through it (a jagged curve grazing the line
// folds one way and not another). When nothing keeps both curves apart, the midpoint: the
// final simplicity check reports it.
void CrossingCheck::snap_crossings(const Line& line, const std::vector<Crossing>& xa,
  const std::vector<Crossing>& xb, double worst)
{
  std::vector<SnapWay> ways = { { SnapMode::Nearest }, { SnapMode::Insert },
    { SnapMode::MoveStart }, { SnapMode::MoveEnd } };
  const std::size_t moves = ways.size();
  for (int removed = 1; removed <= 3; ++removed)
  {
    for (int before = 0; before <= removed; ++before)
    {
      ways.push_back({ SnapMode::Reroute, before, removed - before });
    }
  }
  // Places between the two crossings (0 at A's, 1 at B's): the midpoint and either plane's own
  // first, then the sixteenths nearest the middle first (a jagged curve keeps apart only
  // near its own crossing, the two ranges can meet anywhere between).
  std::vector<double> places = { 0.5, 0.0, 1.0, 0.25, 0.75 };
  for (int d = 1; d < 8; ++d)
  {
    for (const int sign : { -1, 1 })
    {
      if (d % 4 != 0)
      {
        places.push_back(0.5 + sign * d / 16.0);
      }
    }
  }
  const double depth = sliver_depth(opt, diag);
  // Each crossing is snapped, and the next one tested, on the curves as the snaps before it
  // left them (two crossings a segment apart each kept a jagged curve apart alone and folded
  // it together). `origin` maps an edited curve's vertices to their indices before this line.
  std::vector<std::vector<int>> origin(set.curves.size());
  const auto now = [&](const Crossing& x, Crossing& c) {
    c = x;
    std::vector<int>& o = origin[x.curve];
    if (o.empty())
    {
      o.resize(set.curves[x.curve].points.size());
      std::iota(o.begin(), o.end(), 0);
    }
    const auto it = std::find(o.begin(), o.end(), x.segment);
    c.segment = static_cast<int>(it - o.begin());
    return it != o.end();
  };
  for (std::size_t k = 0; k < xa.size(); ++k)
  {
    Crossing ca, cb;
    if (!now(xa[k], ca) || !now(xb[k], cb))
    {
      continue; // an earlier reroute took the segment (not expected: its arc crosses once)
    }
    Edit ea{ ca.curve, ca.segment, ca.along, line.p0 + line.d * (0.5 * (xa[k].t + xb[k].t)), {} };
    Edit eb{ cb.curve, cb.segment, cb.along, ea.q, {} };
    // Where three or more planes meet on a curve, an earlier pair already placed a vertex
    // here: reuse its coordinates so that every plane's curve holds the same single point.
    const Eigen::Vector3d* placed = pinned_vertex_near(set, pinned, ca, ea.q, samePoint);
    if (!placed)
    {
      placed = pinned_vertex_near(set, pinned, cb, ea.q, samePoint);
    }
    if (placed)
    {
      ea.q = eb.q = *placed;
    }
    else
    {
      // A crossing at a vertex on the line (the side rule puts the crossing there: a curve
      // running along the line, or a vertex an earlier snap put on it) is tried at that vertex
      // next after the midpoint: a segment along the line there is already the curve's.
      std::vector<Eigen::Vector3d> points = { line.p0 + line.d * (0.5 * (xa[k].t + xb[k].t)) };
      for (const Crossing* x : { &ca, &cb })
      {
        const std::vector<Eigen::Vector3d>& pts = set.curves[x->curve].points;
        const Plane& other = x == &ca ? line.B : line.A;
        for (const int v : { x->segment, (x->segment + 1) % static_cast<int>(pts.size()) })
        {
          if (points.size() == 1 && on_plane(other, pts[v], samePoint))
          {
            points.push_back(pts[v]);
          }
        }
      }
      for (std::size_t f = 1; f < places.size(); ++f)
      {
        points.push_back(line.p0 + line.d * (xa[k].t + places[f] * (xb[k].t - xa[k].t)));
      }
      // The first way of `ways[0, count)` that keeps e's curves apart with q at p.
      const auto first_way = [&](Edit e, const Eigen::Vector3d& p, int other, std::size_t count) {
        e.q = p;
        for (std::size_t w = 0; w < count; ++w)
        {
          e.way = ways[w];
          if (snap_keeps_curves_apart(set, pinned, e, snapRadius, depth, other, samePoint))
          {
            return static_cast<int>(w);
          }
        }
        return -1;
      };
      bool found = false;
      for (const std::size_t count : { std::size_t(1), moves, ways.size() })
      {
        for (std::size_t f = 0; f < points.size() && !found; ++f)
        {
          const Eigen::Vector3d& p = points[f];
          const int wa = first_way(ea, p, line.j, count);
          const int wb = wa < 0 ? -1 : first_way(eb, p, line.i, count);
          if (wb >= 0)
          {
            found = true;
            ea.q = eb.q = p;
            ea.way = ways[wa];
            eb.way = ways[wb];
          }
        }
        if (found)
        {
          break;
        }
      }
    }
    if (apply_snap(set, pinned, origin[ea.curve], ea, snapRadius, depth, line.j, samePoint, r.report))
    {
      ++r.report.crossingPointsInserted;
    }
    if (apply_snap(set, pinned, origin[eb.curve], eb, snapRadius, depth, line.i, samePoint, r.report))
    {
      ++r.report.crossingPointsInserted;
    }
  }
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
  int removed = 0;
  const int lifted = lift_touching_vertices(set, pinned, onLine, samePoint, snapRadius,
    sliver_depth(opt, diag), opt.parallelTolerance, longest, where, removed);
  if (lifted + removed > 0)
  {
    r.report.verticesMoved += lifted;
    r.report.verticesRemoved += removed;
    r.report.largestMove = std::max(r.report.largestMove, longest);
    const std::string removedText = removed == 0 ? std::string()
      : fmt("; %d, which no lift kept clear of their curves, were removed", removed);
    r.add(Severity::Warning, "crossing-touch",
      fmt("%d curve vertices (the first near %s) lay on the line where their plane meets "
          "another without crossing it; %d were lifted off the line by up to %.3g%s",
        lifted + removed, point_text(where).c_str(), lifted, longest, removedText.c_str()));
  }
}

} // namespace

double sliver_depth(const ValidationOptions& opt, double diag)
{
  return std::max(opt.planeTolerance, opt.sliverTolerance) * diag;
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
  // Pokes first, on every line, before any crossing is snapped: a poke next to the point
  // where three planes meet holds vertices that snapping the third plane's line would pin
  // (and so keep from moving), which refused a torus on 8 oblique planes jittered by 0.3 mm.
  check.reportMismatch = false;
  bool ok = true, settled = false;
  if (opt.repair)
  {
    check.snap = false;
    for (int pass = 0; pass < 3 && !settled; ++pass)
    {
      const int before = check.pokesMoved;
      check_every_line();
      settled = check.pokesMoved == before;
    }
    check.snap = true;
    settled = false;
  }
  // A poke moved back for one line may cross or leave another line of its plane checked
  // before it: the lines are checked again until no poke moves (a few passes; each later pass
  // finds the crossings already shared). Disagreements are reported by the last pass only.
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

} // namespace validation
} // namespace tcr
