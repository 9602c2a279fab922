// Arcs, face regions and loops of the section curves on a plane arrangement.
//
// Passes:
//  1. split vertices: for every curve (on plane A) and every other plane B, each vertex gets a
//     symbolic side of B (within eps counts as positive, the validation's rule). Where the side
//     changes between two consecutive vertices, the positive one must lie ON B: that vertex is
//     where the curve crosses the line A∩B. Split vertices of all curves are merged by position
//     (after validation they are exact copies) into ArrangementVertex;
//  2. arcs: maximal runs between split vertices (a curve without any is one closed arc). The
//     face of an arc is found by its sign vector against every other plane: the side of its
//     point farthest from that plane, the same rule that labels the faces, so an arc running
//     along a line still finds the face on the positive side;
//  3. loops: in each cell, the arcs of its faces, reversed where the cell sees the face from the
//     negative side of its plane, are chained at their shared vertices. Within one cell each
//     vertex has exactly one arc arriving and one leaving (one arc per plane through the vertex
//     can lie on the cell); anything else is an inconsistent labelling and is reported;
//  4. face regions: on each face, seen from the plane normal, the arc end points are placed on
//     the face polygon; walking the polygon counter-clockwise and turning onto the arc met at
//     each end point (forward if it starts there, reversed if it ends there) traces each region
//     with the region on the left, so a region is inside exactly when its arcs are run forward.
//     Closed arcs are nested by point-in-polygon tests.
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
  const Plane& plane = pa.planes[face.plane];
  Frame fr;
  fr.origin = plane.origin;
  plane_basis(plane.normal, fr.u, fr.v);
  std::vector<Eigen::Vector2d> poly;
  for (int v : face.vertices)
  {
    poly.push_back(fr.to2d(pa.vertices[v]));
  }
  const int m = static_cast<int>(poly.size());

  // Closed arcs: their 2D polygons and areas.
  std::vector<int> closedArcs;
  std::vector<std::vector<Eigen::Vector2d>> closedPoly;
  std::vector<double> closedArea;
  struct Event
  {
    double pos;
    int arc;
    bool start;
  };
  std::vector<Event> events;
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
  const int E = static_cast<int>(events.size());
  auto point_at = [&](double pos)
  {
    const int j = std::min(static_cast<int>(pos), m - 1);
    const double t = pos - j;
    const Eigen::Vector3d a0 = pa.vertices[face.vertices[j]];
    const Eigen::Vector3d a1 = pa.vertices[face.vertices[(j + 1) % m]];
    return Eigen::Vector3d(a0 + t * (a1 - a0));
  };

  // Open regions by the walk; their 2D outlines for nesting the closed arcs.
  std::vector<std::vector<Eigen::Vector2d>> outline;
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
        error = "face " + num(faceId) + " on plane " + num(face.plane) + ": arc " + num(ev.arc) +
          " has only one end on the face boundary";
        return false;
      }
      k = next;
    }
    if (forwardCount > 0 && reversedCount > 0)
    {
      error = "face " + num(faceId) + " on plane " + num(face.plane) +
        ": a region is bounded by arcs that disagree on which side is inside (the curves on "
        "this plane are not consistently oriented)";
      return false;
    }
    region.inside = forwardCount > 0;
    fc.regions.push_back(std::move(region));
    outline.push_back(std::move(ol));
  }
  if (E == 0)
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
      error = "face " + num(faceId) + " on plane " + num(face.plane) + ": curve " +
        num(arcs[closedArcs[i]].curve) + " has the same label on both sides";
      return false;
    }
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
  const double eps = pa.eps;
  out.curveArcs.resize(set.curves.size());
  out.faces.resize(pa.faces.size());
  out.cells.resize(pa.cells.size());

  // Faces of each plane by sign vector against the other planes.
  std::vector<std::map<std::vector<signed char>, int>> faceBySigns(np);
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

  // Passes 1 and 2, curve by curve.
  auto vertex_id = [&](const Eigen::Vector3d& p)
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
  };
  auto add_plane = [](ArrangementVertex& v, int plane)
  {
    if (std::find(v.planes.begin(), v.planes.end(), plane) == v.planes.end())
    {
      v.planes.insert(std::upper_bound(v.planes.begin(), v.planes.end(), plane), plane);
    }
  };
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    const Curve& curve = set.curves[c];
    const int A = curve.plane;
    const std::vector<Eigen::Vector3d>& pts = curve.points;
    const int n = static_cast<int>(pts.size());
    if (A < 0 || A >= np || n < 3)
    {
      error = "curve " + num(c) + " has no valid plane or fewer than 3 points";
      return false;
    }
    std::vector<std::vector<int>> splitBy(n);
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
          error = "curve " + num(c) + " on plane " + num(A) + " crosses plane " + num(B) +
            " between its vertices " + num(i) + " and " + num(j) +
            " without a vertex on the planes' common line; run the validation with repair "
            "first";
          return false;
        }
        if (std::find(splitBy[v].begin(), splitBy[v].end(), B) != splitBy[v].end())
        {
          error = "curve " + num(c) + " on plane " + num(A) + " touches the line where it meets "
            "plane " + num(B) + " at its vertex " + num(v) +
            " from the negative side without crossing it; move the vertex off the line";
          return false;
        }
        splitBy[v].push_back(B);
      }
    }
    std::vector<int> splits;
    for (int i = 0; i < n; ++i)
    {
      if (!splitBy[i].empty())
      {
        splits.push_back(i);
      }
    }
    if (splits.size() == 1)
    {
      error = "curve " + num(c) + " on plane " + num(A) + " crosses other planes only once";
      return false;
    }
    std::vector<int> ids(n, -1);
    for (int i : splits)
    {
      ids[i] = vertex_id(pts[i]);
      add_plane(out.vertices[ids[i]], A);
      for (int B : splitBy[i])
      {
        add_plane(out.vertices[ids[i]], B);
      }
    }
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
        error = "the arc of curve " + num(c) + " on plane " + num(A) + " starting at vertex " +
          num(arc.first) + " lies in no face of the arrangement (is the curve inside the box?)";
        return false;
      }
      arc.face = it->second;
      const int id = static_cast<int>(out.arcs.size());
      out.faces[arc.face].arcs.push_back(id);
      out.curveArcs[c].push_back(id);
      out.arcs.push_back(std::move(arc));
    }
  }
  for (std::size_t v = 0; v < out.vertices.size(); ++v)
  {
    if (out.vertices[v].planes.size() < 2)
    {
      error = "crossing point " + num(static_cast<int>(v)) + " lies on one plane only";
      return false;
    }
  }

  // Pass 3: loops.
  for (int cell = 0; cell < static_cast<int>(pa.cells.size()); ++cell)
  {
    std::vector<std::pair<int, bool>> open;
    std::map<int, int> leaving; // start vertex -> index into open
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
