// Face triangulations of the arrangement: shared edge subdivisions, one constrained Delaunay
// triangulation per face, inside/outside labels and seeds.
//
// Passes (the header's numbering): triangulate_arrangement runs index_edges (1a),
// locate_curve_points (1b), subdivide_edges and check_crossings_placed (1c), triangulate_faces
// (2) and number_face_points and merge_seeds (3). Pass 2 runs triangulate_face on each face: a
// FaceTriangulator sets up the plane frame, collects the boundary points, adds the arc
// constraints, checks the orientation, builds the constrained triangulation, splits outside
// curve joins (labelling the regions each time), places the Steiner points and collects the
// triangles and seeds.
//
// Why it is built this way:
// - Sharing must be exact, so nothing that two faces see is decided twice. Edge points are
//   computed once per arrangement edge (keyed by its two global vertex ids), crossing vertices
//   get one global point, and the CGAL mesher used (Delaunay_mesher_no_edge_refinement_2) never
//   puts a point on a constrained edge: a circumcentre that would encroach one is dropped. The
//   polygon and the arcs therefore come out exactly as given, and a face is never re-meshed by
//   a neighbour.
// - Terminology: a *curve point* on an edge is a crossing vertex (CurveArrangement::vertices) or
//   an arc point within tol of the edge (a curve touching the line from the positive side, or
//   the zero-length runs the validation leaves at triple points). tol = 2 eps of the plane
//   arrangement, the arrangement's own ON test. A curve point within tol of a polygon corner is
//   that corner (a triple point).
// - Between two curve points on an edge at least one point is inserted, and outside edges or
//   triangles joining only curve vertices are split inside the face, so that vertices of seed 1
//   are joined only through inside regions or along the curves (cell_mesh.h's
//   refine_cell_boundary then has nothing to do, and both cells agree by construction).
// - Labels come from the arcs' orientation (inside on the left seen from the plane normal's tip,
//   curve_arrangement.h): every triangle on a constrained arc segment votes, the vote floods
//   across unconstrained edges; two different votes in one component are an error. A face
//   without arcs takes its single region's label (box sides: outside).
// - CGAL's kernel: Exact_predicates_inexact_constructions_kernel (exact orientation and
//   in-circle tests, so near-collinear curve points cannot break the triangulation), and
//   No_constraint_intersection_requiring_constructions_tag: crossing constraints throw, which
//   is reported (validated input has none), instead of silently inventing a point on an arc.
// - CGAL is GPL-3.0-or-later, compatible with the project's AGPL-3.0 (Docs/FaceTriangulation.md).
#include "exploration/face_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <unordered_map>

namespace tcr
{
namespace
{

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo
{
  int id = -1; // local point id; -1 for a point the mesher added
};
struct FaceInfo
{
  int component = -1;
  bool domain = false;
  bool inside = false;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fb =
  CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, CGAL::Delaunay_mesh_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Itag = CGAL::No_constraint_intersection_requiring_constructions_tag;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Criteria>;

std::string num(double x)
{
  return std::to_string(x);
}
std::string num(int x)
{
  return std::to_string(x);
}

double segment_distance(const Eigen::Vector3d& p,
  const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  double& t)
{
  const Eigen::Vector3d e = b - a;
  t = std::clamp((p - a).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * e - p).norm();
}

std::int64_t key(int a, int b)
{
  return (static_cast<std::int64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

// Douglas-Peucker on p[i0..i1], whose ends are kept: a run is split at its point farthest from
// the chord while that is farther than tol, at its middle point while the chord is longer than
// maxLength, and (keepOne) at its farthest point once even when the run is flat.
void simplify_run(const std::vector<Eigen::Vector3d>& p, int i0, int i1, double tol,
  double maxLength, bool keepOne, std::vector<char>& keep)
{
  std::vector<std::pair<int, int>> runs{ { i0, i1 } };
  while (!runs.empty())
  {
    const auto [a, b] = runs.back();
    runs.pop_back();
    if (b - a < 2)
    {
      continue;
    }
    int farthest = a + 1;
    double best = -1.0, t = 0.0;
    for (int i = a + 1; i < b; ++i)
    {
      const double d = segment_distance(p[i], p[a], p[b], t);
      if (d > best)
      {
        best = d;
        farthest = i;
      }
    }
    int split = -1;
    if (best > tol || (keepOne && a == i0 && b == i1))
    {
      split = farthest;
    }
    else if ((p[b] - p[a]).norm() > maxLength)
    {
      split = (a + b) / 2;
    }
    if (split > a && split < b)
    {
      keep[split] = 1;
      runs.push_back({ a, split });
      runs.push_back({ split, b });
    }
  }
}

// A point of an edge's subdivision before ids are final.
struct EdgeHit
{
  double t = 0.0;    // from v0 to v1
  int crossing = -1; // CurveArrangement vertex, or -1 for a touching arc point
  int arc = -1;
  int index = -1; // arc point index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// Everything one face's triangulation reads; filled serially, so the parallel pass only reads.
struct Shared
{
  const PlaneArrangement* pa = nullptr;
  const CurveArrangement* ca = nullptr;
  const TriangulationOptions* options = nullptr;
  double h = 0.0, tol = 0.0;
  const ArrangementTriangulation* out = nullptr;
  std::vector<std::vector<int>> arcPointIds; // #arcs: global id of each point, -1 interior
};

int id_of(CDT::Vertex_handle vh)
{
  return vh->info().id;
}

// The state of one face's triangulation, shared by its passes (triangulate_face runs them in
// order). Local ids index ft.points; ft and error are triangulate_face's outputs.
struct FaceTriangulator
{
  FaceTriangulator(const Shared& shared, int faceIndex, FaceTriangulation& result, std::string& err)
    : s(shared)
    , pa(*shared.pa)
    , ca(*shared.ca)
    , out(*shared.out)
    , f(faceIndex)
    , face(pa.faces[f])
    , m(static_cast<int>(face.vertices.size()))
    , where("face " + num(f) + " (plane " + num(face.plane) + ")")
    , baseInside(!ca.faces[f].regions.empty() && ca.faces[f].regions[0].inside)
    , hasArcs(!ca.faces[f].arcs.empty())
    , ft(result)
    , error(err)
  {
  }

  const Shared& s;
  const PlaneArrangement& pa;
  const CurveArrangement& ca;
  const ArrangementTriangulation& out;
  const int f;
  const ArrangementFace& face;
  const int m;
  const std::string where;
  const bool baseInside; // the label of a face without arcs
  const bool hasArcs;
  FaceTriangulation& ft;
  std::string& error;

  Eigen::Vector3d n;
  double offset = 0.0;
  Eigen::Vector3d u, v;                          // the 2D basis of the face plane
  Eigen::Vector3d o;                             // the 2D origin: the face's first vertex
  std::unordered_map<int, int> local;            // global id -> local id
  std::vector<int> sideStart;                    // sideStart[j] = loop index of corner j
  int B = 0;                                     // polygon points (with edge subdivisions)
  std::unordered_map<std::int64_t, int> arcEdge; // directed (a, b) -> arc
  std::vector<char> onArc;
  std::vector<std::array<int, 2>> constraints; // arc constraints, local ids
  CDT cdt;

  K::Point_2 to2d(const Eigen::Vector3d& p) const
  {
    return K::Point_2((p - o).dot(u), (p - o).dot(v));
  }

  int add_point(const Eigen::Vector3d& p)
  {
    ft.pointIds.push_back(-1);
    ft.points.push_back(p);
    return static_cast<int>(ft.points.size()) - 1;
  }

  bool on_side(int a, int j, int& off) const
  {
    const int len = sideStart[j + 1] - sideStart[j];
    off = (a - sideStart[j] + B) % B;
    if (j == m - 1 && a == 0)
    {
      off = len; // the first corner ends the last side
    }
    return a < B && off <= len;
  }

  void add_segment(int arc, int a, int b)
  {
    ft.constrainedEdges.push_back({ { a, b } });
    ft.constrainedEdgeArc.push_back(arc);
    arcEdge[key(a, b)] = arc;
  }

  // Starts ft afresh and sets up the face plane's 2D frame, in which CGAL works.
  void set_up_plane_frame()
  {
    ft = FaceTriangulation();
    ft.face = f;

    pa.plane_equation(face.plane, n, offset);
    plane_basis(n, u, v);
    o = pa.vertices[face.vertices[0]];
  }

  // The polygon from the shared edge subdivisions, so that neighbouring faces match point for
  // point along their common edges.
  void collect_boundary_points()
  {
    // Polygon with its edge subdivisions; sideStart[j] = loop index of corner j.
    sideStart.resize(m + 1);
    for (int j = 0; j < m; ++j)
    {
      sideStart[j] = static_cast<int>(ft.pointIds.size());
      const EdgeSubdivision& e = out.edges[out.faceEdges[f][j]];
      const bool forward = e.v0 == face.vertices[j];
      const int k = static_cast<int>(e.points.size());
      for (int i = 0; i + 1 < k; ++i)
      {
        const int g = forward ? e.points[i] : e.points[k - 1 - i];
        local[g] = static_cast<int>(ft.pointIds.size());
        ft.pointIds.push_back(g);
        ft.points.push_back(out.points[g]);
      }
    }
    B = static_cast<int>(ft.pointIds.size());
    sideStart[m] = B;
    ft.boundaryCount = B;
  }

  // Arcs as chains of local ids, segments along a polygon side replaced by its boundary points;
  // dense arcs simplified first (the header's pass 2).
  bool add_arc_constraints()
  {
    const std::vector<int>& arcs = ca.faces[f].arcs;
    std::vector<std::vector<char>> keep(arcs.size());
    for (std::size_t k = 0; k < arcs.size(); ++k)
    {
      keep[k] = simplification_mask(arcs[k]);
    }
    undo_crossing_simplifications(arcs, keep);
    for (std::size_t k = 0; k < arcs.size(); ++k)
    {
      std::vector<int> chain;
      if (!chain_arc_points(arcs[k], keep[k], chain))
      {
        return false;
      }
      constrain_arc_chain(arcs[k], chain);
    }
    return true;
  }

  // Which points of a dense arc stay: its ends and the points on the face's edges, and between
  // them what simplify_run keeps (segments within curveSimplification x h of the curve and no
  // longer than simplifiedSegmentLength x h). Every run keeps at least one point inside: between
  // two edge points (an open arc's ends are crossing points, on the edges) a chord could lie
  // along the polygon, and a closed arc keeps at least four points.
  std::vector<char> simplification_mask(int arc) const
  {
    const Arc& A = ca.arcs[arc];
    const std::vector<int>& gid = s.arcPointIds[arc];
    const int n = static_cast<int>(A.points.size());
    std::vector<char> keep(n, 1);
    const double tol = s.options->curveSimplification * s.h;
    if (!(tol > 0.0) || n < 4)
    {
      return keep;
    }
    double length = 0.0;
    for (int i = 0; i + 1 < n; ++i)
    {
      length += (A.points[i + 1] - A.points[i]).norm();
    }
    if (!(length < s.options->denseCurveSpacing * s.h * (n - 1)))
    {
      return keep;
    }
    std::fill(keep.begin(), keep.end(), 0);
    std::vector<int> anchors;
    for (int i = 0; i < n; ++i)
    {
      if (gid[i] >= 0 || i == 0 || i == n - 1)
      {
        keep[i] = 1;
        anchors.push_back(i);
      }
    }
    if (A.closed() && anchors.size() < 3)
    {
      int farthest = 0;
      for (int i = 1; i < n; ++i)
      {
        farthest = (A.points[i] - A.points[0]).squaredNorm() >
            (A.points[farthest] - A.points[0]).squaredNorm()
          ? i
          : farthest;
      }
      keep[farthest] = 1;
      anchors.insert(std::upper_bound(anchors.begin(), anchors.end(), farthest), farthest);
    }
    for (std::size_t k = 0; k + 1 < anchors.size(); ++k)
    {
      const bool keepOne = A.closed() || (gid[anchors[k]] >= 0 && gid[anchors[k + 1]] >= 0);
      // Longer than h, constrain_arc_chain would split the segment and it would not be one
      // edge of the glued surface.
      simplify_run(A.points, anchors[k], anchors[k + 1], tol,
        std::clamp(s.options->simplifiedSegmentLength, 0.0, 1.0) * s.h, keepOne, keep);
    }
    return keep;
  }

  // The kept points of one arc in 2D as the triangulation will see them (points on the face's
  // edges at their edge point), closed arcs closed, and for each segment the run of arc points
  // it stands for (first, last; last == first + 1 when it leaves nothing out).
  void kept_polyline(int arc, const std::vector<char>& keep, std::vector<K::Point_2>& line,
    std::vector<std::array<int, 2>>& runs) const
  {
    const Arc& A = ca.arcs[arc];
    const std::vector<int>& gid = s.arcPointIds[arc];
    line.clear();
    runs.clear();
    int last = -1;
    for (int i = 0; i < static_cast<int>(A.points.size()); ++i)
    {
      if (!keep[i])
      {
        continue;
      }
      if (last >= 0)
      {
        runs.push_back({ last, i });
      }
      line.push_back(to2d(gid[i] >= 0 ? out.points[gid[i]] : A.points[i]));
      last = i;
    }
    if (A.closed() && line.size() > 1)
    {
      if ((A.points[last] - A.points[0]).norm() <= s.tol)
      {
        line.back() = line.front(); // the arc repeats its first point (as chain_arc_points does)
      }
      else
      {
        runs.push_back({ last, last + 1 }); // back to the first point, which is kept
        line.push_back(line.front());
      }
    }
  }

  // A simplified arc keeps all its points when one of its segments crosses another arc or
  // itself, when another arc lies in the pocket between the segment and the points it leaves
  // out (it would change sides without crossing anything), or when a closed arc turns round
  // (its signed area changes sign). Repeated until none does, since an arc given back its
  // points can meet another arc's simplification.
  void undo_crossing_simplifications(const std::vector<int>& arcs, std::vector<std::vector<char>>& keep)
  {
    const std::size_t A = arcs.size();
    std::vector<std::vector<K::Point_2>> line(A);
    std::vector<std::vector<std::array<int, 2>>> runs(A);
    auto whole = [&](std::size_t k) {
      std::fill(keep[k].begin(), keep[k].end(), 1);
      kept_polyline(arcs[k], keep[k], line[k], runs[k]);
      ++ft.simplificationsUndone;
    };
    auto simplified = [&](std::size_t k) {
      return std::any_of(runs[k].begin(), runs[k].end(),
        [](const std::array<int, 2>& r) { return r[1] > r[0] + 1; });
    };
    for (std::size_t k = 0; k < A; ++k)
    {
      kept_polyline(arcs[k], keep[k], line[k], runs[k]);
      if (ca.arcs[arcs[k]].closed() && simplified(k))
      {
        std::vector<K::Point_2> full;
        for (const Eigen::Vector3d& p : ca.arcs[arcs[k]].points)
        {
          full.push_back(to2d(p));
        }
        if ((signed_area(full) > 0.0) != (signed_area(line[k]) > 0.0))
        {
          whole(k);
        }
      }
    }
    for (bool changed = true; changed;)
    {
      changed = false;
      for (std::size_t k = 0; k < A && !changed; ++k)
      {
        for (std::size_t i = 0; i < runs[k].size() && !changed; ++i)
        {
          if (runs[k][i][1] > runs[k][i][0] + 1 &&
            (crosses_any(line, k, i) || pocket_holds_an_arc(arcs, line, k, runs[k][i])))
          {
            whole(k);
            changed = true;
          }
        }
      }
    }
  }

  // Whether a point of another arc lies inside the polygon of a simplified segment and the arc
  // points it leaves out. An arc that reaches in without lying inside crosses the segment,
  // which crosses_any finds; one wholly inside has all its points there, so its first will do.
  bool pocket_holds_an_arc(const std::vector<int>& arcs,
    const std::vector<std::vector<K::Point_2>>& line, std::size_t k, const std::array<int, 2>& run) const
  {
    const Arc& arc = ca.arcs[arcs[k]];
    std::vector<K::Point_2> pocket;
    for (int i = run[0]; i <= run[1]; ++i)
    {
      pocket.push_back(to2d(arc.points[i % arc.points.size()]));
    }
    const CGAL::Bbox_2 box = CGAL::bbox_2(pocket.begin(), pocket.end());
    for (std::size_t m = 0; m < line.size(); ++m)
    {
      if (m != k && !line[m].empty() && CGAL::do_overlap(box, line[m].front().bbox()) &&
        CGAL::bounded_side_2(pocket.begin(), pocket.end(), line[m].front(), K()) ==
          CGAL::ON_BOUNDED_SIDE)
      {
        return true;
      }
    }
    return false;
  }

  static double signed_area(const std::vector<K::Point_2>& p)
  {
    double area2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      const K::Point_2& a = p[i];
      const K::Point_2& b = p[(i + 1) % p.size()];
      area2 += a.x() * b.y() - a.y() * b.x();
    }
    return area2;
  }

  // Whether segment i of arc k meets any segment of the other arcs, or a segment of its own arc
  // other than its neighbours (exact predicates; a shared end point is not a meeting).
  static bool crosses_any(const std::vector<std::vector<K::Point_2>>& line, std::size_t k, std::size_t i)
  {
    const K::Segment_2 seg(line[k][i], line[k][i + 1]);
    const CGAL::Bbox_2 box = seg.bbox();
    for (std::size_t m = 0; m < line.size(); ++m)
    {
      for (std::size_t j = 0; j + 1 < line[m].size(); ++j)
      {
        if (m == k && (j + 1 >= i && j <= i + 1))
        {
          continue; // itself and its neighbours, which share an end
        }
        const K::Segment_2 other(line[m][j], line[m][j + 1]);
        if (!CGAL::do_overlap(box, other.bbox()) || !CGAL::do_intersect(seg, other))
        {
          continue;
        }
        // Segments that share an end meet only there unless they overlap: collinear and leaving
        // the shared point the same way.
        const K::Point_2* shared = nullptr;
        const K::Point_2 *mine = nullptr, *theirs = nullptr;
        for (const auto& [p, q] : { std::pair(0, 0), std::pair(0, 1), std::pair(1, 0), std::pair(1, 1) })
        {
          if (!shared && seg.vertex(p) == other.vertex(q))
          {
            shared = &seg.vertex(p);
            mine = &seg.vertex(1 - p);
            theirs = &other.vertex(1 - q);
          }
        }
        if (!shared || (CGAL::collinear(*shared, *mine, *theirs) &&
                         CGAL::angle(*mine, *shared, *theirs) == CGAL::ACUTE))
        {
          return true;
        }
      }
    }
    return false;
  }

  // One arc's kept points as local ids: boundary points where the arc meets an edge, new points
  // elsewhere, repeated points dropped (closed arcs come back to their first point). The points
  // left out go into ft.simplified with the segment standing for them.
  bool chain_arc_points(int arc, const std::vector<char>& keep, std::vector<int>& chain)
  {
    const Arc& A = ca.arcs[arc];
    const std::vector<int>& gid = s.arcPointIds[arc];
    std::vector<std::vector<Eigen::Vector3d>> before; // before[j]: left out before chain[j]
    std::vector<Eigen::Vector3d> pending;
    auto leave_out = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d& last = pending.empty() ? ft.points[chain.back()] : pending.back();
      if ((p - last).norm() > s.tol)
      {
        pending.push_back(p);
      }
    };
    for (std::size_t i = 0; i < A.points.size(); ++i)
    {
      if (!keep[i] && !chain.empty())
      {
        leave_out(A.points[i]);
        continue;
      }
      int id = -1;
      if (gid[i] >= 0)
      {
        auto it = local.find(gid[i]);
        if (it == local.end())
        {
          error = where + ": arc " + num(arc) + " point " + num(static_cast<int>(i)) +
                  " lies on an edge that is not the face's";
          return false;
        }
        id = it->second;
        if (!chain.empty() && chain.back() >= B &&
            (ft.points[chain.back()] - ft.points[id]).norm() <= s.tol)
        {
          // A repeated point just before a boundary point: keep the latter, and drop the
          // former altogether (it was the last point added) so that no stray vertex remains.
          if (chain.back() == static_cast<int>(ft.points.size()) - 1)
          {
            ft.points.pop_back();
            ft.pointIds.pop_back();
          }
          chain.pop_back();
          pending.insert(pending.begin(), before.back().begin(), before.back().end());
          before.pop_back();
        }
      }
      else if (!chain.empty() && (ft.points[chain.back()] - A.points[i]).norm() <= s.tol)
      {
        continue; // zero-length segment (validation's repeated crossing points)
      }
      else
      {
        id = add_point(A.points[i]);
      }
      if (chain.empty() || chain.back() != id)
      {
        chain.push_back(id);
        before.push_back(std::move(pending));
        pending.clear();
      }
    }
    if (A.closed())
    {
      while (
        chain.size() > 1 && (ft.points[chain.back()] - ft.points[chain.front()]).norm() <= s.tol)
      {
        chain.pop_back();
        pending.insert(pending.begin(), before.back().begin(), before.back().end());
        before.pop_back();
      }
      if (chain.size() < 3)
      {
        error = where + ": closed arc " + num(arc) + " has fewer than 3 distinct points";
        return false;
      }
      chain.push_back(chain.front());
      before.push_back(std::move(pending));
      pending.clear();
    }
    record_simplified(chain, before);
    return true;
  }

  void record_simplified(const std::vector<int>& chain, std::vector<std::vector<Eigen::Vector3d>>& before)
  {
    for (std::size_t j = 1; j < chain.size(); ++j)
    {
      std::vector<Eigen::Vector3d>& left = before[j];
      const Eigen::Vector3d& b = ft.points[chain[j]];
      while (!left.empty() && (left.back() - b).norm() <= s.tol)
      {
        left.pop_back();
      }
      if (!left.empty())
      {
        ft.simplified.push_back({ ft.points[chain[j - 1]], b, std::move(left) });
      }
    }
  }

  // The constrained segments of one arc's chain: along a polygon side, the side's own pieces
  // (the boundary is constrained already); elsewhere, pieces of at most h.
  void constrain_arc_chain(int arc, const std::vector<int>& chain)
  {
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    {
      const int a = chain[i], b = chain[i + 1];
      bool alongSide = false;
      for (int j = 0; j < m && !alongSide; ++j)
      {
        int oa = 0, ob = 0;
        if (on_side(a, j, oa) && on_side(b, j, ob))
        {
          alongSide = true;
          const int step = ob > oa ? 1 : -1;
          for (int k = oa; k != ob; k += step)
          {
            add_segment(arc, (sideStart[j] + k) % B, (sideStart[j] + k + step) % B);
          }
        }
      }
      if (alongSide)
      {
        continue;
      }
      const Eigen::Vector3d pa3 = ft.points[a], pb3 = ft.points[b];
      const int pieces =
        s.options->subdivideArcs
          ? std::max(1, static_cast<int>(std::ceil((pb3 - pa3).norm() / s.h - 1e-9)))
          : 1;
      int prev = a;
      for (int k = 1; k < pieces; ++k)
      {
        const int q = add_point(pa3 + (pb3 - pa3) * (static_cast<double>(k) / pieces));
        add_segment(arc, prev, q);
        constraints.push_back({ { prev, q } });
        prev = q;
      }
      add_segment(arc, prev, b);
      constraints.push_back({ { prev, b } });
    }
  }

  // Rejects a polygon whose orientation would flip the inside/outside labels.
  bool check_polygon_orientation()
  {
    // The polygon must be counter-clockwise about its plane's normal (plane_arrangement.h).
    double area2 = 0.0;
    for (int i = 0; i < B; ++i)
    {
      const K::Point_2 p = to2d(ft.points[i]), q = to2d(ft.points[(i + 1) % B]);
      area2 += p.x() * q.y() - p.y() * q.x();
    }
    if (!(area2 > 0.0))
    {
      error = where + ": the polygon is not counter-clockwise about its plane's normal";
      return false;
    }
    return true;
  }

  // The CGAL triangulation of the polygon and the arcs, refined for shape and size with no
  // point on a constrained edge; marks the points on arcs.
  bool build_constrained_triangulation()
  {
    std::vector<CDT::Vertex_handle> handle(ft.points.size());
    for (std::size_t i = 0; i < ft.points.size(); ++i)
    {
      handle[i] = cdt.insert(to2d(ft.points[i]));
      if (handle[i]->info().id >= 0)
      {
        error = where + ": points " + num(handle[i]->info().id) + " and " +
                num(static_cast<int>(i)) + " coincide";
        return false;
      }
      handle[i]->info().id = static_cast<int>(i);
    }
    try
    {
      for (int i = 0; i < B; ++i)
      {
        cdt.insert_constraint(handle[i], handle[(i + 1) % B]);
      }
      for (const auto& c : constraints)
      {
        cdt.insert_constraint(handle[c[0]], handle[c[1]]);
      }
      if (cdt.number_of_vertices() != ft.points.size())
      {
        error = where + ": constraints cross (the curves intersect each other or the boundary)";
        return false;
      }
      Mesher mesher(cdt, Criteria(s.options->shapeBound, s.h));
      // CGAL's constructor leaves its seed mark uninitialised and refine_mesh() reads it (found
      // by UndefinedBehaviorSanitizer): clearing the (empty) seeds sets it.
      mesher.clear_seeds();
      mesher.refine_mesh();
    }
    catch (const std::exception& x)
    {
      error = where + ": the constrained triangulation failed (" + x.what() +
              "): section-curve segments cross each other or the face boundary";
      return false;
    }
    onArc.assign(ft.points.size(), 0);
    for (const auto& c : ft.constrainedEdges)
    {
      onArc[c[0]] = onArc[c[1]] = 1;
    }
    return true;
  }

  // Domain: the triangles not reachable from infinity without crossing a constraint.
  void mark_domain()
  {
    for (auto fh = cdt.all_faces_begin(); fh != cdt.all_faces_end(); ++fh)
    {
      fh->info() = FaceInfo();
      fh->info().domain = !cdt.is_infinite(fh);
    }
    std::queue<CDT::Face_handle> queue;
    cdt.infinite_face()->info().component = -2;
    queue.push(cdt.infinite_face());
    while (!queue.empty())
    {
      CDT::Face_handle fh = queue.front();
      queue.pop();
      fh->info().domain = false;
      for (int i = 0; i < 3; ++i)
      {
        CDT::Face_handle nb = fh->neighbor(i);
        if (!fh->is_constrained(i) && nb->info().component == -1)
        {
          nb->info().component = -2;
          queue.push(nb);
        }
      }
    }
  }

  // Components of the domain across unconstrained edges, each labelled by the arcs' votes
  // (mark_domain first).
  bool label_components()
  {
    std::queue<CDT::Face_handle> queue;
    int components = 0;
    for (auto f0 = cdt.finite_faces_begin(); f0 != cdt.finite_faces_end(); ++f0)
    {
      if (!f0->info().domain || f0->info().component >= 0)
      {
        continue;
      }
      const int comp = components++;
      int vote = -1; // -1 none, 0 outside, 1 inside
      std::vector<CDT::Face_handle> members;
      f0->info().component = comp;
      queue.push(f0);
      while (!queue.empty())
      {
        CDT::Face_handle fh = queue.front();
        queue.pop();
        members.push_back(fh);
        for (int i = 0; i < 3; ++i)
        {
          if (fh->is_constrained(i))
          {
            // The face is on the left of ccw(i) -> cw(i).
            const int a = id_of(fh->vertex(CDT::ccw(i))), b = id_of(fh->vertex(CDT::cw(i)));
            int thisVote = -1;
            if (arcEdge.count(key(a, b)))
            {
              thisVote = 1;
            }
            else if (arcEdge.count(key(b, a)))
            {
              thisVote = 0;
            }
            if (thisVote >= 0 && vote >= 0 && thisVote != vote)
            {
              error = where + ": a region lies on the inside of one arc and the outside of another";
              return false;
            }
            if (thisVote >= 0)
            {
              vote = thisVote;
            }
            continue;
          }
          CDT::Face_handle nb = fh->neighbor(i);
          if (nb->info().domain && nb->info().component == -1)
          {
            nb->info().component = comp;
            queue.push(nb);
          }
        }
      }
      if (vote < 0 && hasArcs)
      {
        error = where + ": a region touches no arc, so its label is unknown";
        return false;
      }
      const bool inside = vote < 0 ? baseInside : vote == 1;
      for (CDT::Face_handle fh : members)
      {
        fh->info().inside = inside;
      }
    }
    return true;
  }

  // Domain, components, labels.
  bool label_regions()
  {
    mark_domain();
    return label_components();
  }

  // Split outside chords and outside triangles with only curve corners (see the file comment).
  // Each pass inserts points strictly inside the face; a few passes suffice in practice, and a
  // leftover is still handled by refine_cell_boundary.
  bool split_outside_curve_joins()
  {
    for (int pass = 0; pass < 8; ++pass)
    {
      if (!label_regions())
      {
        return false;
      }
      if (!hasArcs)
      {
        break;
      }
      std::vector<K::Point_2> extra;
      find_outside_curve_joins(extra);
      if (extra.empty())
      {
        break;
      }
      for (const K::Point_2& p : extra)
      {
        CDT::Vertex_handle vh = cdt.insert(p);
        if (vh->info().id < 0)
        {
          vh->info().id = add_point(o + p.x() * u + p.y() * v);
          onArc.push_back(0);
        }
      }
    }
    return true;
  }

  // The points that split the outside triangulation's curve joins: the midpoint of each
  // unconstrained edge between two curve points, the centroid of each triangle whose corners
  // are all curve points and whose edges are all constrained.
  void find_outside_curve_joins(std::vector<K::Point_2>& extra)
  {
    std::vector<std::int64_t> seen;
    for (auto fh = cdt.finite_faces_begin(); fh != cdt.finite_faces_end(); ++fh)
    {
      if (!fh->info().domain || fh->info().inside)
      {
        continue;
      }
      int ids[3];
      bool allArc = true, allConstrained = true;
      for (int i = 0; i < 3; ++i)
      {
        ids[i] = id_of(fh->vertex(i));
        allArc = allArc && ids[i] >= 0 && onArc[ids[i]];
        allConstrained = allConstrained && fh->is_constrained(i);
      }
      for (int i = 0; i < 3; ++i)
      {
        const int a = ids[CDT::ccw(i)], b = ids[CDT::cw(i)];
        if (!fh->is_constrained(i) && a >= 0 && b >= 0 && onArc[a] && onArc[b])
        {
          const std::int64_t k = key(std::min(a, b), std::max(a, b));
          if (std::find(seen.begin(), seen.end(), k) == seen.end())
          {
            seen.push_back(k);
            extra.push_back(
              CGAL::midpoint(fh->vertex(CDT::ccw(i))->point(), fh->vertex(CDT::cw(i))->point()));
          }
        }
      }
      if (allArc && allConstrained)
      {
        extra.push_back(
          CGAL::centroid(fh->vertex(0)->point(), fh->vertex(1)->point(), fh->vertex(2)->point()));
      }
    }
  }

  // Gives the points the mesher added local ids, and puts every point not on a curve back
  // onto the face plane in 3D.
  void place_steiner_points()
  {
    // Points the mesher added: back to 3D, exactly onto the plane (to rounding).
    for (auto vh = cdt.finite_vertices_begin(); vh != cdt.finite_vertices_end(); ++vh)
    {
      if (vh->info().id < 0)
      {
        Eigen::Vector3d p = o + vh->point().x() * u + vh->point().y() * v;
        vh->info().id = add_point(p);
      }
    }
    for (std::size_t i = B; i < ft.points.size(); ++i)
    {
      Eigen::Vector3d& p = ft.points[i];
      if (!onArc.empty() && i < onArc.size() && onArc[i])
      {
        continue; // curve points stay as they are
      }
      p -= (n.dot(p) - offset) * n;
    }
    onArc.resize(ft.points.size(), 0);
    ft.steinerPoints = static_cast<int>(ft.points.size()) - B;
  }

  // The domain's triangles with their labels, and each point's seed (1 on an arc, else its
  // triangles' label, which must agree).
  bool collect_triangles_and_seeds()
  {
    std::vector<int> vertexLabel(ft.points.size(), -1);
    for (auto fh = cdt.finite_faces_begin(); fh != cdt.finite_faces_end(); ++fh)
    {
      if (!fh->info().domain)
      {
        continue;
      }
      std::array<int, 3> t;
      for (int i = 0; i < 3; ++i)
      {
        t[i] = id_of(fh->vertex(i));
        if (!onArc[t[i]])
        {
          if (vertexLabel[t[i]] >= 0 && vertexLabel[t[i]] != (fh->info().inside ? 1 : 0))
          {
            error = where + ": point " + num(t[i]) + " is both inside and outside";
            return false;
          }
          vertexLabel[t[i]] = fh->info().inside ? 1 : 0;
        }
      }
      ft.triangles.push_back(t);
      ft.inside.push_back(fh->info().inside ? 1 : 0);
    }
    ft.seed.resize(ft.points.size());
    for (std::size_t i = 0; i < ft.points.size(); ++i)
    {
      if (!onArc[i] && vertexLabel[i] < 0)
      {
        error = where + ": point " + num(static_cast<int>(i)) + " is in no triangle";
        return false;
      }
      ft.seed[i] = onArc[i] ? 1 : vertexLabel[i];
    }
    return true;
  }
};

// Constrained triangulation of one face; writes ft (local ids; Steiner and arc-interior points
// get pointIds -1, numbered globally afterwards).
bool triangulate_face(const Shared& s, int f, FaceTriangulation& ft, std::string& error)
{
  FaceTriangulator t(s, f, ft, error);
  t.set_up_plane_frame();
  t.collect_boundary_points();
  if (!t.add_arc_constraints() || !t.check_polygon_orientation() ||
      !t.build_constrained_triangulation() || !t.split_outside_curve_joins())
  {
    return false;
  }
  t.place_steiner_points();
  return t.collect_triangles_and_seeds();
}

// Pass 1a: edges, keyed by their two vertex ids, so that each is subdivided once for all the
// faces holding it.
void index_edges(const PlaneArrangement& pa, ArrangementTriangulation& out)
{
  std::map<std::pair<int, int>, int> edgeIndex;
  out.faceEdges.resize(pa.faces.size());
  for (std::size_t f = 0; f < pa.faces.size(); ++f)
  {
    const std::vector<int>& V = pa.faces[f].vertices;
    for (std::size_t j = 0; j < V.size(); ++j)
    {
      const int a = V[j], b = V[(j + 1) % V.size()];
      const std::pair<int, int> k(std::min(a, b), std::max(a, b));
      auto it = edgeIndex.find(k);
      if (it == edgeIndex.end())
      {
        it = edgeIndex.emplace(k, static_cast<int>(out.edges.size())).first;
        EdgeSubdivision e;
        e.v0 = k.first;
        e.v1 = k.second;
        out.edges.push_back(e);
      }
      out.faceEdges[f].push_back(it->second);
    }
  }
}

// The curve points found on the arrangement's corners and edges, between passes 1b and 1c.
struct CurvePointsOnEdges
{
  std::vector<int> crossingEdge;          // #crossing vertices: edge that holds it, -2 a corner
  std::vector<char> curveCorner;          // #PlaneArrangement vertices: 1 at a curve point
  std::vector<std::vector<EdgeHit>> hits; // #edges: curve points within tol, unsorted
};

// Pass 1b: curve points on edges and corners, found once per arc point so that every face
// holding an edge sees the same ones.
bool locate_curve_points(Shared& s,
  CurvePointsOnEdges& c,
  ArrangementTriangulation& out,
  std::string& error)
{
  const PlaneArrangement& pa = *s.pa;
  const CurveArrangement& ca = *s.ca;
  out.crossingPoint.assign(ca.vertices.size(), -1);
  c.crossingEdge.assign(ca.vertices.size(), -1);
  c.curveCorner.assign(pa.vertices.size(), 0);
  c.hits.resize(out.edges.size());
  s.arcPointIds.resize(ca.arcs.size());
  for (std::size_t f = 0; f < pa.faces.size(); ++f)
  {
    const std::vector<int>& V = pa.faces[f].vertices;
    const int m = static_cast<int>(V.size());
    for (int arc : ca.faces[f].arcs)
    {
      const Arc& A = ca.arcs[arc];
      const int np = static_cast<int>(A.points.size());
      s.arcPointIds[arc].assign(np, -1);
      for (int i = 0; i < np; ++i)
      {
        const bool end = !A.closed() && (i == 0 || i == np - 1);
        const int vertex = end ? (i == 0 ? A.vertex0 : A.vertex1) : -1;
        const Eigen::Vector3d p = end ? ca.vertices[vertex].position : A.points[i];
        int corner = -1, edge = -1;
        double bestD = 1e300, bestT = 0.0;
        for (int j = 0; j < m && corner < 0; ++j)
        {
          if ((p - pa.vertices[V[j]]).norm() <= s.tol)
          {
            corner = V[j];
          }
        }
        for (int j = 0; j < m && corner < 0; ++j)
        {
          const EdgeSubdivision& e = out.edges[out.faceEdges[f][j]];
          double t = 0.0;
          const double d = segment_distance(p, pa.vertices[e.v0], pa.vertices[e.v1], t);
          if (d < bestD)
          {
            bestD = d;
            bestT = t;
            edge = out.faceEdges[f][j];
          }
        }
        if (corner >= 0)
        {
          c.curveCorner[corner] = 1;
          s.arcPointIds[arc][i] = corner;
          if (vertex >= 0)
          {
            if (out.crossingPoint[vertex] >= 0 && out.crossingPoint[vertex] != corner)
            {
              error = "crossing vertex " + num(vertex) + " lies on two arrangement vertices";
              return false;
            }
            out.crossingPoint[vertex] = corner;
            c.crossingEdge[vertex] = -2;
          }
        }
        else if (bestD <= s.tol)
        {
          c.hits[edge].push_back({ bestT, vertex, arc, i, p });
        }
        else if (end)
        {
          error = "arc " + num(arc) + " on face " + num(static_cast<int>(f)) +
                  " ends at crossing vertex " + num(vertex) + ", which is " + num(bestD) +
                  " away from the face boundary";
          return false;
        }
      }
    }
  }
  return true;
}

// Pass 1c for one edge: group its hits into points (one global point per crossing vertex),
// then space the edge to <= h with at least one point between two curve points.
bool subdivide_edge(Shared& s,
  CurvePointsOnEdges& c,
  std::size_t ei,
  ArrangementTriangulation& out,
  std::string& error)
{
  const PlaneArrangement& pa = *s.pa;
  const CurveArrangement& ca = *s.ca;
  EdgeSubdivision& e = out.edges[ei];
  const Eigen::Vector3d a = pa.vertices[e.v0], b = pa.vertices[e.v1];
  const double len = (b - a).norm();
  std::vector<EdgeHit>& H = c.hits[ei];
  std::sort(H.begin(),
    H.end(),
    [](const EdgeHit& x, const EdgeHit& y)
    {
      return x.t != y.t
               ? x.t < y.t
               : (x.crossing != y.crossing ? x.crossing > y.crossing
                                           : (x.arc != y.arc ? x.arc < y.arc : x.index < y.index));
    });
  std::vector<double> ts { 0.0 };
  std::vector<int> ids { e.v0 };
  std::vector<char> curve { c.curveCorner[e.v0] };
  for (std::size_t k0 = 0; k0 < H.size();)
  {
    std::size_t k1 = k0;
    int crossing = -1;
    while (k1 < H.size() && (H[k1].t - H[k0].t) * len <= s.tol)
    {
      if (H[k1].crossing >= 0)
      {
        if (crossing >= 0 && crossing != H[k1].crossing)
        {
          error = "crossing vertices " + num(crossing) + " and " + num(H[k1].crossing) +
                  " coincide on an arrangement edge";
          return false;
        }
        crossing = H[k1].crossing;
      }
      ++k1;
    }
    int id = -1;
    if (crossing >= 0)
    {
      if (out.crossingPoint[crossing] >= 0 && c.crossingEdge[crossing] != static_cast<int>(ei))
      {
        error = "crossing vertex " + num(crossing) + " lies on two arrangement edges";
        return false;
      }
      if (out.crossingPoint[crossing] < 0)
      {
        out.crossingPoint[crossing] = static_cast<int>(out.points.size());
        c.crossingEdge[crossing] = static_cast<int>(ei);
        out.points.push_back(ca.vertices[crossing].position);
      }
      id = out.crossingPoint[crossing];
    }
    else
    {
      // A touching curve point goes onto the edge (it moves by less than tol), so that it
      // lies on the planes of all the faces holding the edge, not only on its curve's.
      id = static_cast<int>(out.points.size());
      out.points.push_back(a + H[k0].t * (b - a));
    }
    for (std::size_t k = k0; k < k1; ++k)
    {
      s.arcPointIds[H[k].arc][H[k].index] = id;
    }
    if (id != ids.back())
    {
      ts.push_back(H[k0].t);
      ids.push_back(id);
      curve.push_back(1);
    }
    k0 = k1;
  }
  ts.push_back(1.0);
  ids.push_back(e.v1);
  curve.push_back(c.curveCorner[e.v1]);
  e.points.clear();
  for (std::size_t k = 0; k + 1 < ids.size(); ++k)
  {
    e.points.push_back(ids[k]);
    const double d = (ts[k + 1] - ts[k]) * len;
    int pieces = std::max(1, static_cast<int>(std::ceil(d / s.h - 1e-9)));
    if (curve[k] && curve[k + 1])
    {
      pieces = std::max(pieces, 2); // seeds of 1 are joined only through an inside region
    }
    for (int q = 1; q < pieces; ++q)
    {
      const double t = ts[k] + (ts[k + 1] - ts[k]) * q / pieces;
      e.points.push_back(static_cast<int>(out.points.size()));
      out.points.push_back(a + t * (b - a));
    }
  }
  e.points.push_back(e.v1);
  return true;
}

// Pass 1c: group hits into points, then space every edge to <= h.
bool subdivide_edges(Shared& s,
  CurvePointsOnEdges& c,
  ArrangementTriangulation& out,
  std::string& error)
{
  for (std::size_t ei = 0; ei < out.edges.size(); ++ei)
  {
    if (!subdivide_edge(s, c, ei, out, error))
    {
      return false;
    }
  }
  return true;
}

// Every crossing vertex an arc ends at must have been placed on a corner or an edge.
bool check_crossings_placed(const CurveArrangement& ca,
  const ArrangementTriangulation& out,
  std::string& error)
{
  for (std::size_t v = 0; v < ca.vertices.size(); ++v)
  {
    if (out.crossingPoint[v] < 0)
    {
      bool used = false;
      for (const Arc& A : ca.arcs)
      {
        used = used || A.vertex0 == static_cast<int>(v) || A.vertex1 == static_cast<int>(v);
      }
      if (used)
      {
        error = "crossing vertex " + num(static_cast<int>(v)) + " lies on no face boundary";
        return false;
      }
    }
  }
  return true;
}

// Pass 2: faces, each into its own slot (so the result does not depend on the thread count);
// the first failing face, in face order, gives the error.
bool triangulate_faces(const Shared& s,
  const TriangulationOptions& options,
  ArrangementTriangulation& out,
  std::string& error)
{
  const int F = static_cast<int>(s.pa->faces.size());
  out.faces.resize(F);
  std::vector<std::string> errors(F);
  std::vector<char> ok(F, 0);
  auto work = [&](vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType f = begin; f < end; ++f)
    {
      try
      {
        ok[f] = triangulate_face(s, static_cast<int>(f), out.faces[f], errors[f]) ? 1 : 0;
      }
      catch (const std::exception& x)
      {
        errors[f] = "face " + num(static_cast<int>(f)) + ": " + x.what();
      }
    }
  };
  if (options.parallel)
  {
    vtkSMPTools::For(0, F, 1, work);
  }
  else
  {
    work(0, F);
  }
  for (int f = 0; f < F; ++f)
  {
    if (!ok[f])
    {
      error = errors[f].empty() ? "face " + num(f) + " failed" : errors[f];
      return false;
    }
  }
  return true;
}

// Pass 3a: global ids for face-interior points, in face order (deterministic for any thread
// count).
void number_face_points(ArrangementTriangulation& out)
{
  for (FaceTriangulation& ft : out.faces)
  {
    for (std::size_t i = 0; i < ft.pointIds.size(); ++i)
    {
      if (ft.pointIds[i] < 0)
      {
        ft.pointIds[i] = static_cast<int>(out.points.size());
        out.points.push_back(ft.points[i]);
      }
    }
  }
}

// Pass 3b: global seeds, 1 where any face holding the point says 1; disagreements are counted.
void merge_seeds(ArrangementTriangulation& out)
{
  std::vector<char> seen0(out.points.size(), 0), seen1(out.points.size(), 0);
  for (const FaceTriangulation& ft : out.faces)
  {
    for (std::size_t i = 0; i < ft.pointIds.size(); ++i)
    {
      (ft.seed[i] ? seen1 : seen0)[ft.pointIds[i]] = 1;
    }
  }
  out.seed.assign(out.points.size(), 0);
  for (std::size_t g = 0; g < out.points.size(); ++g)
  {
    out.seed[g] = seen1[g] ? 1 : 0;
    out.seedConflicts += seen0[g] && seen1[g] ? 1 : 0;
  }
}

} // namespace

bool triangulate_arrangement(const Arrangement& arrangement,
  const TriangulationOptions& options,
  ArrangementTriangulation& out,
  std::string& error)
{
  out = ArrangementTriangulation();
  error.clear();
  const PlaneArrangement& pa = arrangement.cells;
  const CurveArrangement& ca = arrangement.curves;
  const double diagonal = (pa.boxMax - pa.boxMin).norm();
  if (!(diagonal > 0.0) || !(options.density > 0.0))
  {
    error = "triangulation needs a non-empty box and a positive density";
    return false;
  }
  if (ca.faces.size() != pa.faces.size())
  {
    error = "the curve arrangement does not match the plane arrangement's faces";
    return false;
  }
  Shared s;
  s.pa = &pa;
  s.ca = &ca;
  s.options = &options;
  s.h = options.density * diagonal;
  s.tol = 2.0 * pa.eps + 1e-14 * diagonal;
  s.out = &out;
  out.h = s.h;
  out.points = pa.vertices;

  index_edges(pa, out);
  CurvePointsOnEdges curvePoints;
  if (!locate_curve_points(s, curvePoints, out, error) ||
      !subdivide_edges(s, curvePoints, out, error) || !check_crossings_placed(ca, out, error) ||
      !triangulate_faces(s, options, out, error))
  {
    return false;
  }
  number_face_points(out);
  merge_seeds(out);
  for (FaceTriangulation& ft : out.faces)
  {
    for (const SimplifiedCurveSegment& segment : ft.simplified)
    {
      out.droppedCurvePoints += static_cast<int>(segment.dropped.size());
      out.simplified.push_back(segment);
    }
    out.simplificationsUndone += ft.simplificationsUndone;
  }
  return true;
}

} // namespace tcr
