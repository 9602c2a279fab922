// Arcs, face regions and loops of the section curves on a plane arrangement.
//
// Passes (index_faces_by_signs first labels the faces of each plane by their sign vectors):
//  1. split vertices (CurveCutting::find_split_vertices, merge_split_vertices): for every curve
//     (on plane A) and every other plane B, each vertex gets a symbolic side of B (within eps
//     counts as positive, the validation's rule). Where the side changes between two
//     consecutive vertices, the positive one must lie ON B: that vertex is where the curve
//     crosses the line A∩B. Split vertices of all curves are merged by position (after
//     validation they are exact copies) into ArrangementVertex (check_crossing_points);
//  2. arcs (CurveCutting::join_zero_length_runs, cut_arcs): maximal runs between split vertices
//     (a curve without any is one closed arc). The face of an arc is found by its sign vector
//     against every other plane: the side of its point farthest from that plane, the same rule
//     that labels the faces, so an arc running along a line still finds the face on the
//     positive side;
//  3. loops (collect_cell_arcs, chain_cell_loops): in each cell, the arcs of its faces, reversed
//     where the cell sees the face from the negative side of its plane, are chained at their
//     shared vertices. Within one cell each vertex has exactly one arc arriving and one leaving
//     (one arc per plane through the vertex can lie on the cell); anything else is an
//     inconsistent labelling and is reported;
//  4. face regions (face_regions, through FaceRegionTracing): on each face, seen from the plane
//     normal, the arc end points are placed on the face polygon; walking the polygon
//     counter-clockwise and turning onto the arc met at each end point (forward if it starts
//     there, reversed if it ends there) traces each region with the region on the left, so a
//     region is inside exactly when its arcs are run forward. Closed arcs are nested by
//     point-in-polygon tests.
#include "arrangement/curve_arrangement.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>

namespace tcr
{

double Arc::length() const
{
  double s = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    s += (points[i] - points[i - 1]).norm();
  }
  if (closed() && points.size() > 1)
  {
    s += (points.front() - points.back()).norm();
  }
  return s;
}

namespace
{

std::string num(int i)
{
  return std::to_string(i);
}

// " at (x, y, z) on planes a, b, ..." (1-based plane numbers, as the validation names them).
std::string vertex_text(const ArrangementVertex& v)
{
  char text[96];
  std::snprintf(text, sizeof(text), " at (%.6g, %.6g, %.6g) on planes", v.position.x(),
    v.position.y(), v.position.z());
  std::string s = text;
  for (std::size_t k = 0; k < v.planes.size(); ++k)
  {
    s += (k ? ", " : " ") + std::to_string(v.planes[k] + 1);
  }
  return s;
}

// Side of a point set against a plane: the sign of its farthest point (+ when all are ON).
signed char side_of(const PlaneArrangement& pa, int plane, const std::vector<Eigen::Vector3d>& pts)
{
  double best = 0.0;
  for (const Eigen::Vector3d& p : pts)
  {
    const double d = pa.signed_distance(plane, p);
    if (std::abs(d) > std::abs(best))
    {
      best = d;
    }
  }
  return (std::abs(best) <= pa.eps || best > 0) ? 1 : -1;
}

struct Frame
{
  Eigen::Vector3d origin, u, v;
  Eigen::Vector2d to2d(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - origin;
    return Eigen::Vector2d(d.dot(u), d.dot(v));
  }
};

// The state of pass 4 on one face of an input plane: the face polygon in the plane's 2D frame,
// the arc end points placed on it in counter-clockwise order, the closed arcs, and the outlines
// of the regions traced so far.
struct FaceRegionTracing
{
  struct Event
  {
    double pos;
    int arc;
    bool start;
  };

  FaceRegionTracing(const CrossSectionSet& set_, const PlaneArrangement& pa_, int faceId_,
    const std::vector<Arc>& arcs_, FaceCurves& fc_)
    : set(set_)
    , pa(pa_)
    , faceId(faceId_)
    , face(pa_.faces[faceId_])
    , arcs(arcs_)
    , fc(fc_)
  {
  }

  const CrossSectionSet& set;
  const PlaneArrangement& pa;
  const int faceId;
  const ArrangementFace& face;
  const std::vector<Arc>& arcs;
  FaceCurves& fc;
  Frame fr;
  std::vector<Eigen::Vector2d> poly; // the face polygon in the frame
  int m = 0;                         // its vertex count
  // Closed arcs: their 2D polygons and areas.
  std::vector<int> closedArcs;
  std::vector<std::vector<Eigen::Vector2d>> closedPoly;
  std::vector<double> closedArea;
  std::vector<Event> events; // open arc end points by position on the polygon
  int E = 0;                 // their count
  std::vector<std::vector<Eigen::Vector2d>> outline; // of each open region, for the nesting

  void frame_face_polygon();
  void collect_arc_ends();
  Eigen::Vector3d point_at(double pos) const;
  bool trace_open_regions(std::string& error);
  void add_whole_face_region();
  bool nest_closed_arcs(std::string& error);
};

// Sets up the 2D frame of the face's plane and the face polygon in it.
void FaceRegionTracing::frame_face_polygon()
{
  const Plane& plane = pa.planes[face.plane];
  fr.origin = plane.origin;
  plane_basis(plane.normal, fr.u, fr.v);
  for (int v : face.vertices)
  {
    poly.push_back(fr.to2d(pa.vertices[v]));
  }
  m = static_cast<int>(poly.size());
}

// Keeps the closed arcs apart (they bound regions of their own) and places both end points of
// every open arc on the face polygon, as positions j + t on its edges, sorted counter-clockwise.
void FaceRegionTracing::collect_arc_ends()
{
  for (int a : fc.arcs)
  {
    const Arc& arc = arcs[a];
    if (arc.closed())
    {
      closedArcs.push_back(a);
      std::vector<Eigen::Vector2d> cp;
      for (const Eigen::Vector3d& p : arc.points)
      {
        cp.push_back(fr.to2d(p));
      }
      closedArea.push_back(signed_area(cp));
      closedPoly.push_back(std::move(cp));
      continue;
    }
    for (int end = 0; end < 2; ++end)
    {
      const Eigen::Vector2d p = fr.to2d(end == 0 ? arc.points.front() : arc.points.back());
      double bestD = 1e300, bestPos = 0.0;
      for (int j = 0; j < m; ++j)
      {
        const Eigen::Vector2d a0 = poly[j], a1 = poly[(j + 1) % m];
        const Eigen::Vector2d e = a1 - a0;
        const double t = std::clamp((p - a0).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
        const double d = (a0 + t * e - p).norm();
        if (d < bestD)
        {
          bestD = d;
          bestPos = j + t;
        }
      }
      if (bestPos >= m)
      {
        bestPos -= m;
      }
      events.push_back({ bestPos, a, end == 0 });
    }
  }
  std::sort(events.begin(), events.end(),
    [](const Event& x, const Event& y) { return x.pos < y.pos; });
  E = static_cast<int>(events.size());
}

// The point of the face polygon at position pos (edge j = floor(pos), parameter pos - j).
Eigen::Vector3d FaceRegionTracing::point_at(double pos) const
{
  const int j = std::min(static_cast<int>(pos), m - 1);
  const double t = pos - j;
  const Eigen::Vector3d a0 = pa.vertices[face.vertices[j]];
  const Eigen::Vector3d a1 = pa.vertices[face.vertices[(j + 1) % m]];
  return Eigen::Vector3d(a0 + t * (a1 - a0));
}

// The regions touching the face polygon, by the walk that alternates polygon pieces and open
// arcs; each is inside when its arcs run forward, and all its arcs must agree.
bool FaceRegionTracing::trace_open_regions(std::string& error)
{
  // Open regions by the walk; their 2D outlines for nesting the closed arcs.
  std::vector<char> visited(E, 0);
  for (int k0 = 0; k0 < E; ++k0)
  {
    if (visited[k0])
    {
      continue;
    }
    FaceRegion region;
    std::vector<Eigen::Vector2d> ol;
    int forwardCount = 0, reversedCount = 0;
    int k = k0;
    for (int guard = 0; !visited[k] && guard <= E; ++guard)
    {
      visited[k] = 1;
      const int k1 = (k + 1) % E;
      RegionStep piece;
      const double p0 = events[k].pos;
      double p1 = events[k1].pos;
      if (k1 == 0)
      {
        p1 += m; // the last piece wraps round the polygon
      }
      piece.boundary.push_back(point_at(p0));
      for (int j = static_cast<int>(std::floor(p0)) + 1; j < p1; ++j)
      {
        piece.boundary.push_back(pa.vertices[face.vertices[j % m]]);
      }
      piece.boundary.push_back(point_at(p1 >= m ? p1 - m : p1));
      for (const Eigen::Vector3d& q : piece.boundary)
      {
        ol.push_back(fr.to2d(q));
      }
      region.outer.push_back(std::move(piece));
      const Event& ev = events[k1];
      RegionStep step;
      step.arc = ev.arc;
      step.reversed = !ev.start;
      (step.reversed ? reversedCount : forwardCount)++;
      const std::vector<Eigen::Vector3d>& ap = arcs[ev.arc].points;
      for (std::size_t i = 0; i < ap.size(); ++i)
      {
        ol.push_back(fr.to2d(step.reversed ? ap[ap.size() - 1 - i] : ap[i]));
      }
      region.outer.push_back(std::move(step));
      // Continue from the other end of the arc.
      int next = -1;
      for (int e = 0; e < E; ++e)
      {
        if (e != k1 && events[e].arc == ev.arc)
        {
          next = e;
          break;
        }
      }
      if (next < 0)
      {
        error = "face " + num(faceId) + " on plane " + num(face.plane + 1) + ": arc " + num(ev.arc) +
          " has only one end on the face boundary";
        return false;
      }
      k = next;
    }
    if (forwardCount > 0 && reversedCount > 0)
    {
      error = "face " + num(faceId) + " on plane " + num(face.plane + 1) +
        ": a region is bounded by arcs that disagree on which side is inside (the curves on "
        "this plane are not consistently oriented)";
      return false;
    }
    region.inside = forwardCount > 0;
    fc.regions.push_back(std::move(region));
    outline.push_back(std::move(ol));
  }
  return true;
}

// A face that no open arc crosses is one region, possibly with holes: its label is the outside
// of its outermost closed arc or, without closed arcs, the parity of the curves around it.
void FaceRegionTracing::add_whole_face_region()
{
  FaceRegion whole; // the whole face, possibly with holes
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v : face.vertices)
  {
    c += pa.vertices[v];
  }
  c /= m;
  // Label outside every closed arc of the face: from the outermost one, else by parity.
  int outermost = -1;
  for (std::size_t i = 0; i < closedArcs.size(); ++i)
  {
    if (outermost < 0 || std::abs(closedArea[i]) > std::abs(closedArea[outermost]))
    {
      outermost = static_cast<int>(i);
    }
  }
  if (outermost >= 0)
  {
    whole.inside = !(closedArea[outermost] > 0);
  }
  else
  {
    const Eigen::Vector2d c2 = fr.to2d(c);
    bool inside = false;
    for (const Curve& curve : set.curves)
    {
      if (curve.plane == face.plane)
      {
        std::vector<Eigen::Vector2d> cp;
        for (const Eigen::Vector3d& p : curve.points)
        {
          cp.push_back(fr.to2d(p));
        }
        inside ^= point_in_polygon(c2, cp);
      }
    }
    whole.inside = inside;
  }
  fc.regions.push_back(std::move(whole));
}

// One region per closed arc, made a hole of the region directly around it; the two sides of a
// closed arc must have different labels.
bool FaceRegionTracing::nest_closed_arcs(std::string& error)
{
  const int openRegions = static_cast<int>(fc.regions.size());

  // Closed arcs: one region each, nested in the smallest closed arc or open region around them.
  for (std::size_t i = 0; i < closedArcs.size(); ++i)
  {
    FaceRegion r;
    r.closedArc = closedArcs[i];
    r.inside = closedArea[i] > 0;
    fc.regions.push_back(std::move(r));
  }
  for (std::size_t i = 0; i < closedArcs.size(); ++i)
  {
    const Eigen::Vector2d p = closedPoly[i].front();
    int parent = -1;
    for (std::size_t j = 0; j < closedArcs.size(); ++j)
    {
      if (j != i && std::abs(closedArea[j]) > std::abs(closedArea[i]) &&
        point_in_polygon(p, closedPoly[j]) &&
        (parent < 0 || std::abs(closedArea[j]) < std::abs(closedArea[parent])))
      {
        parent = static_cast<int>(j);
      }
    }
    int host = parent >= 0 ? openRegions + parent : -1;
    if (host < 0)
    {
      for (int r = 0; r < static_cast<int>(outline.size()) && host < 0; ++r)
      {
        if (point_in_polygon(p, outline[r]))
        {
          host = r;
        }
      }
      if (host < 0)
      {
        host = 0; // E == 0: the whole face; or a point on an outline within rounding
      }
    }
    fc.regions[host].holes.push_back(closedArcs[i]);
    if (fc.regions[host].inside == fc.regions[openRegions + i].inside)
    {
      error = "face " + num(faceId) + " on plane " + num(face.plane + 1) + ": curve " +
        num(arcs[closedArcs[i]].curve + 1) + " has the same label on both sides";
      return false;
    }
  }
  return true;
}

// Regions of one face (pass 4).
bool face_regions(const CrossSectionSet& set, const PlaneArrangement& pa, int faceId,
  const std::vector<Arc>& arcs, FaceCurves& fc, std::string& error)
{
  const ArrangementFace& face = pa.faces[faceId];
  fc.regions.clear();
  if (face.plane < 0)
  {
    fc.regions.push_back(FaceRegion()); // box sides are outside
    return true;
  }
  FaceRegionTracing tracing(set, pa, faceId, arcs, fc);
  tracing.frame_face_polygon();
  tracing.collect_arc_ends();
  if (!tracing.trace_open_regions(error))
  {
    return false;
  }
  if (tracing.E == 0)
  {
    tracing.add_whole_face_region();
  }
  return tracing.nest_closed_arcs(error);
}

// Faces of each input plane, keyed by their sign vector against the other planes.
using FacesBySigns = std::vector<std::map<std::vector<signed char>, int>>;

// Labels the faces on input planes by their sign vectors, the key by which arcs find their face.
FacesBySigns index_faces_by_signs(const PlaneArrangement& pa)
{
  const int np = static_cast<int>(pa.planes.size());
  // Faces of each plane by sign vector against the other planes.
  FacesBySigns faceBySigns(np);
  for (int f = 0; f < static_cast<int>(pa.faces.size()); ++f)
  {
    const ArrangementFace& face = pa.faces[f];
    if (face.plane < 0)
    {
      continue;
    }
    std::vector<Eigen::Vector3d> pts;
    for (int v : face.vertices)
    {
      pts.push_back(pa.vertices[v]);
    }
    std::vector<signed char> key;
    for (int b = 0; b < np; ++b)
    {
      if (b != face.plane)
      {
        key.push_back(side_of(pa, b, pts));
      }
    }
    faceBySigns[face.plane].emplace(std::move(key), f);
  }
  return faceBySigns;
}

// Adds plane to the ascending plane list of v unless it is there.
void add_plane(ArrangementVertex& v, int plane)
{
  if (std::find(v.planes.begin(), v.planes.end(), plane) == v.planes.end())
  {
    v.planes.insert(std::upper_bound(v.planes.begin(), v.planes.end(), plane), plane);
  }
}

// The state of passes 1 and 2 on curve c (on plane A): the planes splitting each of its
// vertices, the split vertices in curve order and the arrangement vertex of each.
struct CurveCutting
{
  CurveCutting(const PlaneArrangement& pa_, CurveArrangement& out_, int c_, int A_,
    const std::vector<Eigen::Vector3d>& pts_, int n_)
    : pa(pa_)
    , out(out_)
    , np(static_cast<int>(pa_.planes.size()))
    , eps(pa_.eps)
    , c(c_)
    , A(A_)
    , pts(pts_)
    , n(n_)
    , splitBy(n_)
  {
  }

  const PlaneArrangement& pa;
  CurveArrangement& out;
  const int np;
  const double eps;
  const int c;
  const int A;
  const std::vector<Eigen::Vector3d>& pts;
  const int n;
  std::vector<std::vector<int>> splitBy; // #n: the planes B splitting the curve at vertex i
  std::vector<int> splits;               // the split vertices, ascending
  std::vector<int> ids;                  // #n: the ArrangementVertex of a split vertex, else -1

  int vertex_id(const Eigen::Vector3d& p);
  bool find_split_vertices(std::string& error);
  bool merge_split_vertices(std::string& error);
  void join_zero_length_runs();
  bool cut_arcs(const FacesBySigns& faceBySigns, std::string& error);
};

// The arrangement vertex at p, added when there is none yet.
int CurveCutting::vertex_id(const Eigen::Vector3d& p)
{
  // Validation writes the same coordinates into both curves; the tolerance only absorbs
  // hand-made inputs.
  for (std::size_t i = 0; i < out.vertices.size(); ++i)
  {
    if ((out.vertices[i].position - p).norm() <= eps)
    {
      return static_cast<int>(i);
    }
  }
  out.vertices.push_back({ p, {} });
  return static_cast<int>(out.vertices.size()) - 1;
}

// Pass 1 on the curve: the vertices where it crosses the line of its plane with each other
// plane; refuses a crossing between vertices and a touch from the negative side, and counts
// touches from the positive side.
bool CurveCutting::find_split_vertices(std::string& error)
{
  std::vector<signed char> s(n);
  std::vector<char> on(n);
  for (int B = 0; B < np; ++B)
  {
    if (B == A || pa.planes[A].normal.cross(pa.planes[B].normal).norm() < 1e-12)
    {
      continue; // parallel planes have no common line
    }
    for (int i = 0; i < n; ++i)
    {
      const double d = pa.signed_distance(B, pts[i]);
      s[i] = d >= -eps ? 1 : -1;
      on[i] = std::abs(d) <= eps;
    }
    for (int i = 0; i < n; ++i)
    {
      const int j = (i + 1) % n;
      if (s[i] == s[j])
      {
        if (on[j] && s[i] > 0 && s[(j + 1) % n] > 0 && !on[i] && !on[(j + 1) % n])
        {
          ++out.touchingVertices;
        }
        continue;
      }
      const int v = s[i] > 0 ? i : j;
      if (!on[v])
      {
        error = "curve " + num(c + 1) + " on plane " + num(A + 1) + " crosses plane " + num(B + 1) +
          " between its vertices " + num(i + 1) + " and " + num(j + 1) +
          " without a vertex on the planes' common line; run the validation with repair "
          "first";
        return false;
      }
      if (std::find(splitBy[v].begin(), splitBy[v].end(), B) != splitBy[v].end())
      {
        error = "curve " + num(c + 1) + " on plane " + num(A + 1) + " touches the line where it meets "
          "plane " + num(B + 1) + " at its vertex " + num(v + 1) +
          " from the negative side without crossing it; move the vertex off the line";
        return false;
      }
      splitBy[v].push_back(B);
    }
  }
  return true;
}

// Pass 1, continued: merges the split vertices by position into the arrangement vertices,
// each with the planes it lies on; a curve split only once cannot be cut into arcs.
bool CurveCutting::merge_split_vertices(std::string& error)
{
  for (int i = 0; i < n; ++i)
  {
    if (!splitBy[i].empty())
    {
      splits.push_back(i);
    }
  }
  if (splits.size() == 1)
  {
    error = "curve " + num(c + 1) + " on plane " + num(A + 1) + " crosses other planes only once";
    return false;
  }
  ids.assign(n, -1);
  for (int i : splits)
  {
    ids[i] = vertex_id(pts[i]);
    add_plane(out.vertices[ids[i]], A);
    for (int B : splitBy[i])
    {
      add_plane(out.vertices[ids[i]], B);
    }
  }
  return true;
}

// Drops the split vertices that would start a run of no length.
void CurveCutting::join_zero_length_runs()
{
  // Two crossing vertices at one place (a point where three planes meet, which the validation
  // may insert once per pair of planes): the run between them has no length and lies on no
  // face, so it joins the following arc and both ends are the same vertex.
  for (std::size_t k = 0; splits.size() > 2 && k < splits.size();)
  {
    const int prev = splits[(k + splits.size() - 1) % splits.size()];
    bool degenerate = ids[prev] == ids[splits[k]];
    for (int i = prev; degenerate && i != splits[k]; i = (i + 1) % n)
    {
      degenerate = (pts[i] - pts[prev]).norm() <= eps;
    }
    if (degenerate)
    {
      splits.erase(splits.begin() + static_cast<std::ptrdiff_t>(k));
      continue;
    }
    ++k;
  }
}

// Pass 2 on the curve: its arcs between consecutive split vertices (or the whole curve as one
// closed arc), each put on the face with its sign vector; refuses an arc that lies in no face.
bool CurveCutting::cut_arcs(const FacesBySigns& faceBySigns, std::string& error)
{
  const int arcCount = splits.empty() ? 1 : static_cast<int>(splits.size());
  for (int k = 0; k < arcCount; ++k)
  {
    Arc arc;
    arc.curve = c;
    arc.plane = A;
    if (splits.empty())
    {
      arc.first = 0;
      arc.points = pts;
      for (int i = 0; i < n; ++i)
      {
        arc.curveIndices.push_back(i);
      }
    }
    else
    {
      const int i0 = splits[k], i1 = splits[(k + 1) % splits.size()];
      arc.first = i0;
      arc.vertex0 = ids[i0];
      arc.vertex1 = ids[i1];
      for (int i = i0;; i = (i + 1) % n)
      {
        arc.points.push_back(pts[i]);
        arc.curveIndices.push_back(i);
        if (i == i1 && arc.points.size() > 1)
        {
          break;
        }
      }
    }
    std::vector<signed char> key;
    for (int B = 0; B < np; ++B)
    {
      if (B != A)
      {
        key.push_back(side_of(pa, B, arc.points));
      }
    }
    auto it = faceBySigns[A].find(key);
    if (it == faceBySigns[A].end())
    {
      error = "the arc of curve " + num(c + 1) + " on plane " + num(A + 1) +
        " starting at vertex " + num(arc.first + 1) + " lies in no face of the arrangement (is the curve inside the box?)";
      return false;
    }
    arc.face = it->second;
    const int id = static_cast<int>(out.arcs.size());
    out.faces[arc.face].arcs.push_back(id);
    out.curveArcs[c].push_back(id);
    out.arcs.push_back(std::move(arc));
  }
  return true;
}

// Passes 1 and 2 on curve c: its split vertices, then its arcs on their faces.
bool cut_curve_into_arcs(const CrossSectionSet& set, const PlaneArrangement& pa,
  const FacesBySigns& faceBySigns, int c, CurveArrangement& out, std::string& error)
{
  const int np = static_cast<int>(pa.planes.size());
  const Curve& curve = set.curves[c];
  const int A = curve.plane;
  const std::vector<Eigen::Vector3d>& pts = curve.points;
  const int n = static_cast<int>(pts.size());
  if (A < 0 || A >= np || n < 3)
  {
    error = "curve " + num(c + 1) + " has no valid plane or fewer than 3 points";
    return false;
  }
  CurveCutting cutting(pa, out, c, A, pts, n);
  if (!cutting.find_split_vertices(error) || !cutting.merge_split_vertices(error))
  {
    return false;
  }
  cutting.join_zero_length_runs();
  return cutting.cut_arcs(faceBySigns, error);
}

// Every crossing point must lie on at least two planes.
bool check_crossing_points(const CurveArrangement& out, std::string& error)
{
  for (std::size_t v = 0; v < out.vertices.size(); ++v)
  {
    if (out.vertices[v].planes.size() < 2)
    {
      error = "crossing point " + num(static_cast<int>(v)) + " lies on one plane only";
      return false;
    }
  }
  return true;
}

// Pass 3, first half: the arcs on the faces of a cell, in the direction the cell runs them. A
// closed arc is a loop by itself; each open one is listed (open) by its start vertex (leaving),
// of which there must be one per vertex.
bool collect_cell_arcs(const PlaneArrangement& pa, int cell, CurveArrangement& out,
  std::vector<std::pair<int, bool>>& open, std::map<int, int>& leaving, std::string& error)
{
  for (int f : pa.cells[cell].faces)
  {
    if (pa.faces[f].plane < 0)
    {
      continue;
    }
    const bool rev = pa.outward_sign(f, cell) < 0;
    for (int a : out.faces[f].arcs)
    {
      if (out.arcs[a].closed())
      {
        Loop loop;
        loop.arcs.push_back(a);
        loop.reversed.push_back(rev);
        out.cells[cell].loops.push_back(std::move(loop));
        continue;
      }
      const int start = rev ? out.arcs[a].vertex1 : out.arcs[a].vertex0;
      if (!leaving.emplace(start, static_cast<int>(open.size())).second)
      {
        error = "cell " + num(cell) + ": two arcs leave crossing point " + num(start) +
          "; the curves of its planes disagree on which side is inside there";
        return false;
      }
      open.emplace_back(a, rev);
    }
  }
  return true;
}

// Pass 3, second half: chains the open arcs of a cell into loops, each continuing with the arc
// that leaves the vertex where the previous one ends.
bool chain_cell_loops(int cell, const std::vector<std::pair<int, bool>>& open,
  const std::map<int, int>& leaving, CurveArrangement& out, std::string& error)
{
  std::vector<char> used(open.size(), 0);
  for (std::size_t i0 = 0; i0 < open.size(); ++i0)
  {
    if (used[i0])
    {
      continue;
    }
    Loop loop;
    std::size_t i = i0;
    while (!used[i])
    {
      used[i] = 1;
      const Arc& arc = out.arcs[open[i].first];
      loop.arcs.push_back(open[i].first);
      loop.reversed.push_back(open[i].second);
      const int end = open[i].second ? arc.vertex0 : arc.vertex1;
      loop.turns.push_back(end);
      auto it = leaving.find(end);
      if (it == leaving.end())
      {
        error = "cell " + num(cell) + ": the loop through crossing point " + num(end) +
          vertex_text(out.vertices[end]) + " does not continue (no arc of a neighbouring "
          "face leaves it); the curves do not meet there on both planes";
        return false;
      }
      i = static_cast<std::size_t>(it->second);
    }
    if (i != i0)
    {
      error = "cell " + num(cell) + ": arcs do not close into loops";
      return false;
    }
    out.cells[cell].loops.push_back(std::move(loop));
  }
  return true;
}

} // namespace

bool build_curve_arrangement(const CrossSectionSet& set, const PlaneArrangement& pa,
  CurveArrangement& out, std::string& error)
{
  error.clear();
  out = CurveArrangement();
  const int np = static_cast<int>(pa.planes.size());
  if (np != static_cast<int>(set.planes.size()))
  {
    error = "the arrangement was built for another set of planes";
    return false;
  }
  out.curveArcs.resize(set.curves.size());
  out.faces.resize(pa.faces.size());
  out.cells.resize(pa.cells.size());

  const FacesBySigns faceBySigns = index_faces_by_signs(pa);

  // Passes 1 and 2, curve by curve.
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    if (!cut_curve_into_arcs(set, pa, faceBySigns, c, out, error))
    {
      return false;
    }
  }
  if (!check_crossing_points(out, error))
  {
    return false;
  }

  // Pass 3: loops.
  for (int cell = 0; cell < static_cast<int>(pa.cells.size()); ++cell)
  {
    std::vector<std::pair<int, bool>> open;
    std::map<int, int> leaving; // start vertex -> index into open
    if (!collect_cell_arcs(pa, cell, out, open, leaving, error) ||
      !chain_cell_loops(cell, open, leaving, out, error))
    {
      return false;
    }
  }

  // Pass 4: face regions.
  for (int f = 0; f < static_cast<int>(pa.faces.size()); ++f)
  {
    if (!face_regions(set, pa, f, out.arcs, out.faces[f], error))
    {
      return false;
    }
  }
  return true;
}

} // namespace tcr
