// Gluing tiles (see tile_gluing.h for the passes). Everything is exact combinatorics on indices
// plus exact comparisons of coordinates; no geometry is constructed, so the curve vertices keep
// their input coordinates bit for bit. Deterministic: vertices are numbered in tile order, and
// removals keep the order of the remaining triangles.
//
// merge_tiles runs the passes of tile_gluing.h on a TileGluing, the state they share:
//  1. merge_snapped_vertices
//  2. collapse_zero_length_edges
//  3-4. repair_until_clean: remove_degenerate_and_folded_triangles on the current contraction,
//     then the repairs snap_pinch_vertices, collapse_bubbles and snap_folds_over_curve_edges,
//     until none of them snaps a vertex
//     then resolve_pinched_vertices: a neck or a gap for each fan snapping pressed onto a vertex
//  5. compact_surface, then check_surface
#include "surfacing/tile_gluing.h"
#include "core/edge_key.h"
#include "core/union_find.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace tcr
{

namespace
{
struct KeyHash
{
  std::size_t operator()(const TileVertexKey& k) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (double x : k)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};


// +1 when (a, b, c) is an even permutation of its sorted order, -1 when odd.
int orientation_sign(const std::array<int, 3>& t)
{
  int inversions = (t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2]);
  return inversions % 2 == 0 ? 1 : -1;
}

// The state of the gluing: the merged vertices and triangles of pass 1, the contraction of the
// vertices (union-find) that passes 2 and 4 grow, and the triangles that survive it (passes 3-4).
struct TileGluing
{
  explicit TileGluing(GlueReport& r)
    : report(r)
  {
  }

  GlueReport& report;
  std::vector<Eigen::Vector3d> points;
  std::vector<char> curve;
  std::vector<int> curveEnd; // surface vertex of the curve end of an interpolated vertex
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleCell, triangleContour;
  std::vector<int> parent;
  std::vector<std::array<int, 3>> kept;
  std::vector<int> keptCell, keptContour;
  std::vector<char> removed;

  /// Pass 1: one surface vertex per snapped key, so that the tiles close along the curves.
  void merge_snapped_vertices(const std::vector<Tile>& tiles);
  /// Pass 2: merges the ends of edges that snapping made zero-length.
  void collapse_zero_length_edges();
  /// Merges the classes of a and b; a curve vertex stays the representative, so curves never
  /// move.
  void unite(int a, int b);
  /// Passes 3 and 4 on the current contraction: the triangles that snapping made degenerate or
  /// folded go, keeping every directed edge matched by its reverse.
  void remove_degenerate_and_folded_triangles();
  /// Pinch repair: snaps the interpolated end of an overused edge at a curve vertex onto it.
  /// Collects the overused edges with both ends on curves for the fold repair.
  int snap_pinch_vertices(std::unordered_set<std::uint64_t>& overusedCurveEdges);
  /// Edge-connected groups of the surviving triangles, for the bubble collapse.
  void group_triangles_by_edges(std::unordered_map<int, std::vector<int>>& trianglesOfGroup,
    std::unordered_map<int, std::vector<int>>& groupsOfVertex);
  /// Bubble collapse: contracts closed spheres hanging at one curve vertex into it.
  int collapse_bubbles();
  /// Fold repair, the last resort: snaps the fold of a tile over an overused curve edge.
  int snap_folds_over_curve_edges(const std::unordered_set<std::uint64_t>& overusedCurveEdges);
  /// Passes 3-4 and the repairs, until the repairs have nothing left to snap.
  void repair_until_clean();
  /// Pinched vertices: a fan that snapping pressed onto a vertex gets the neck or the
  /// separation its contour had (by the candidates' Euler characteristics). Returns changes.
  int resolve_pinched_vertices(const std::map<std::pair<int, int>, int>& expectedEuler);
  bool resolve_pinch_at(int c,
    const std::vector<int>& star,
    const std::map<std::pair<int, int>, int>& expectedEuler);
  /// Euler characteristic of some triangles of `kept`; `closed`: every edge in two of them.
  int euler_of(const std::vector<int>& list, bool* closed = nullptr) const;
  /// Euler characteristic of the surviving triangles of one cell's contour.
  int contour_euler(int cell, int contour) const;
  bool bridge_fans(int c, const std::vector<int>& own, const std::vector<int>& others);
  void split_fan(int c, const std::vector<int>& own);
  /// Pass 5: the surviving triangles on the vertices they use, in order.
  void compact_surface(GluedSurface& glued) const;
};

void TileGluing::merge_snapped_vertices(const std::vector<Tile>& tiles)
{
  std::unordered_map<TileVertexKey, int, KeyHash> vertexOfKey;
  for (const Tile& tile : tiles)
  {
    report.unsnappedBoundaryCrossings += tile.unsnappedBoundaryCrossings;
    std::vector<int> global(tile.points.size());
    for (std::size_t i = 0; i < tile.points.size(); ++i)
    {
      ++report.tileVertices;
      const auto& p = tile.points[i];
      if (tile.vertexBoundaryVertex[i] >= 0)
      {
        const auto inserted = vertexOfKey.emplace(p, static_cast<int>(points.size()));
        if (!inserted.second)
        {
          global[i] = inserted.first->second;
          ++report.mergedSnappedVertices;
          continue;
        }
      }
      global[i] = static_cast<int>(points.size());
      points.emplace_back(p[0], p[1], p[2]);
      curve.push_back(tile.vertexBoundaryVertex[i] >= 0 ? 1 : 0);
      curveEnd.push_back(-1);
    }
    // The snapped vertex of each interpolated vertex's curve end, when the tile has it.
    std::unordered_map<int, int> snappedOf;
    for (std::size_t i = 0; i < tile.points.size(); ++i)
    {
      if (tile.vertexBoundaryVertex[i] >= 0)
      {
        snappedOf[tile.vertexBoundaryVertex[i]] = global[i];
      }
    }
    for (std::size_t i = 0; i < tile.points.size() && i < tile.vertexCurveEnd.size(); ++i)
    {
      const auto found = snappedOf.find(tile.vertexCurveEnd[i]);
      if (tile.vertexBoundaryVertex[i] < 0 && found != snappedOf.end())
      {
        curveEnd[global[i]] = found->second;
      }
    }
    for (std::size_t t = 0; t < tile.triangles.size(); ++t)
    {
      const auto& tri = tile.triangles[t];
      triangles.push_back({ global[tri[0]], global[tri[1]], global[tri[2]] });
      triangleCell.push_back(tile.cell);
      triangleContour.push_back(tile.triangleContour[t]);
    }
  }
}

void TileGluing::collapse_zero_length_edges()
{
  const int nv = static_cast<int>(points.size());
  parent.resize(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = find_root(parent, tri[k]), b = find_root(parent, tri[(k + 1) % 3]);
      if (a != b && points[a] == points[b])
      {
        unite(a, b);
        ++report.zeroLengthEdgesCollapsed;
      }
    }
  }
}

void TileGluing::unite(int a, int b)
{
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (curve[b] && !curve[a])
  {
    std::swap(a, b);
  }
  parent[b] = a; // a curve vertex stays the representative
}

// Drops triangles with a repeated vertex, then folded pairs (same vertices, opposite
// orientations), first come first paired.
void TileGluing::remove_degenerate_and_folded_triangles()
{
  kept.clear();
  keptCell.clear();
  keptContour.clear();
  report.degenerateTrianglesRemoved = 0;
  report.foldedPairsRemoved = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k)
    {
      tri[k] = find_root(parent, triangles[t][k]);
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      ++report.degenerateTrianglesRemoved;
      continue;
    }
    kept.push_back(tri);
    keptCell.push_back(triangleCell[t]);
    keptContour.push_back(triangleContour[t]);
  }
  removed.assign(kept.size(), 0);
  std::map<std::array<int, 3>, std::vector<int>> bySet;
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    std::array<int, 3> key = kept[t];
    std::sort(key.begin(), key.end());
    bySet[key].push_back(static_cast<int>(t));
  }
  for (const auto& [key, list] : bySet)
  {
    if (list.size() < 2)
    {
      continue;
    }
    std::vector<int> positive, negative;
    for (int t : list)
    {
      (orientation_sign(kept[t]) > 0 ? positive : negative).push_back(t);
    }
    const std::size_t pairs = std::min(positive.size(), negative.size());
    for (std::size_t i = 0; i < pairs; ++i)
    {
      removed[positive[i]] = removed[negative[i]] = 1;
      ++report.foldedPairsRemoved;
    }
  }
}

// Pinch repair: an edge (c, v) in three or more triangles, c a curve vertex and v
// interpolated on a mesh edge ending at c, is a chord that snapping the boundary crossings
// alone turned into a pinch (an interior mesh vertex next to the curve on both sides of a
// sharp turn). Snapping v onto c too removes it; v moves by less than one mesh edge.
// Returns the vertices snapped.
int TileGluing::snap_pinch_vertices(std::unordered_set<std::uint64_t>& overusedCurveEdges)
{
  std::unordered_map<std::uint64_t, int> uses;
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    for (int k = 0; removed[t] == 0 && k < 3; ++k)
    {
      const std::uint32_t a = kept[t][k], b = kept[t][(k + 1) % 3];
      ++uses[edge_key(a, b)];
    }
  }
  int merged = 0;
  for (const auto& [key, count] : uses)
  {
    if (count < 3)
    {
      continue;
    }
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    if (curve[a] && curve[b])
    {
      overusedCurveEdges.insert(key);
    }
    for (const auto& [c, v] : { std::make_pair(a, b), std::make_pair(b, a) })
    {
      // v may have been snapped onto another curve vertex earlier in this pass: never merge
      // two curve vertices.
      if (curve[c] && !curve[v] && curveEnd[v] >= 0 && find_root(parent, curveEnd[v]) == c &&
          !curve[find_root(parent, v)])
      {
        unite(c, v);
        ++merged;
      }
    }
  }
  return merged;
}

// The groups are the classes of the surviving triangles joined through shared edges; a vertex
// lists each group it is in once.
void TileGluing::group_triangles_by_edges(
  std::unordered_map<int, std::vector<int>>& trianglesOfGroup,
  std::unordered_map<int, std::vector<int>>& groupsOfVertex)
{
  const int nk = static_cast<int>(kept.size());
  std::vector<int> group(nk);
  std::iota(group.begin(), group.end(), 0);
  std::unordered_map<std::uint64_t, std::vector<int>> trianglesOfEdge;
  for (int t = 0; t < nk; ++t)
  {
    for (int k = 0; removed[t] == 0 && k < 3; ++k)
    {
      const std::uint32_t a = kept[t][k], b = kept[t][(k + 1) % 3];
      trianglesOfEdge[edge_key(a, b)].push_back(t);
    }
  }
  for (const auto& [key, list] : trianglesOfEdge)
  {
    for (std::size_t i = 1; i < list.size(); ++i)
    {
      group[find_root(group, list[i])] = find_root(group, list[0]);
    }
  }
  // Per group: triangles, and the groups each vertex is in.
  for (int t = 0; t < nk; ++t)
  {
    if (removed[t])
    {
      continue;
    }
    const int g = find_root(group, t);
    trianglesOfGroup[g].push_back(t);
    for (int v : kept[t])
    {
      auto& list = groupsOfVertex[v];
      if (std::find(list.begin(), list.end(), g) == list.end())
      {
        list.push_back(g);
      }
    }
  }
}

// Bubble collapse (completes the pinch repair): snapping the boundary crossings at c, and then
// a pinch vertex v, onto c contracts the whole boundary of a disc S of the contour (the part
// of the contour cut off by the chord through v) into c, so S becomes a closed sphere that
// touches the rest of the surface only at c. All of its vertices but c are interpolated
// vertices on mesh edges ending at c. Snapping them onto c as well makes every triangle of S
// degenerate: S disappears, which is the contraction of S into c, and nothing else changes.
// A candidate is an edge-connected set of triangles that is closed, has Euler
// characteristic 2, contains c, and whose other vertices are used by no other triangle and
// all have curve end c; c must keep triangles outside it. Returns the vertices snapped.
int TileGluing::collapse_bubbles()
{
  std::unordered_map<int, std::vector<int>> trianglesOfGroup;
  std::unordered_map<int, std::vector<int>> groupsOfVertex;
  group_triangles_by_edges(trianglesOfGroup, groupsOfVertex);
  int snapped = 0;
  std::vector<int> order;
  for (const auto& [g, list] : trianglesOfGroup)
  {
    order.push_back(g);
  }
  std::sort(order.begin(), order.end()); // deterministic
  for (int g : order)
  {
    const std::vector<int>& list = trianglesOfGroup[g];
    // The pinch vertex: the one curve vertex, which other groups use too.
    int c = -1;
    bool ok = true;
    // A bubble has one curve vertex: a group with two is rejected at once (the main surface
    // is one large group, so this check comes before any per-group bookkeeping).
    std::vector<int> others;
    for (std::size_t i = 0; ok && i < list.size(); ++i)
    {
      for (const int v : kept[list[i]])
      {
        if (curve[v])
        {
          ok = ok && (c < 0 || c == v);
          c = v;
        }
        else
        {
          others.push_back(v);
        }
      }
    }
    if (!ok || c < 0 || groupsOfVertex[c].size() < 2)
    {
      continue;
    }
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    bool closed = false;
    ok = ok && euler_of(list, &closed) == 2 && closed;
    for (int v : others)
    {
      ok = ok && groupsOfVertex[v].size() == 1 && curveEnd[v] >= 0 &&
           find_root(parent, curveEnd[v]) == c;
    }
    if (!ok)
    {
      continue;
    }
    for (int v : others)
    {
      unite(c, v);
      ++snapped;
    }
    auto& cGroups = groupsOfVertex[c];
    cGroups.erase(std::find(cGroups.begin(), cGroups.end(), g));
  }
  return snapped;
}

// The last resort, when neither a pinch nor a bubble explains what is left: a curve edge
// (a, b) in three or more triangles, where one cell's tile folds over the curve, its
// triangles on both sides of the edge with their third vertex interpolated next to a or b
// (found by the soak run: a cup cut by 9 oblique planes). Snapping those vertices onto
// their curve end makes the fold's triangles degenerate; the ones that reach the curve
// edge from elsewhere (third vertex on a curve or on an edge away from it) stay.
// Returns the vertices snapped.
int TileGluing::snap_folds_over_curve_edges(
  const std::unordered_set<std::uint64_t>& overusedCurveEdges)
{
  int folds = 0;
  for (std::size_t t = 0; !overusedCurveEdges.empty() && t < kept.size(); ++t)
  {
    for (int k = 0; removed[t] == 0 && k < 3; ++k)
    {
      const std::uint32_t a = kept[t][k], b = kept[t][(k + 1) % 3];
      const int v = kept[t][(k + 2) % 3];
      if (!overusedCurveEdges.count(edge_key(a, b)) || curve[v] || curveEnd[v] < 0)
      {
        continue;
      }
      const int end = find_root(parent, curveEnd[v]);
      if ((end == static_cast<int>(a) || end == static_cast<int>(b)) &&
          !curve[find_root(parent, v)])
      {
        unite(end, v);
        ++report.foldsSnapped;
        ++folds;
      }
    }
  }
  return folds;
}

// Each repair snaps vertices onto curve vertices, which makes more triangles degenerate or
// folded, so passes 3-4 run again after every repair that snapped something. The repairs are
// tried in order of preference: a bubble only when there is no pinch, a fold only when there
// is neither.
void TileGluing::repair_until_clean()
{
  for (;;)
  {
    remove_degenerate_and_folded_triangles();
    std::unordered_set<std::uint64_t> overusedCurveEdges; // both ends on curves
    int merged = snap_pinch_vertices(overusedCurveEdges);
    int folds = 0;
    report.pinchesSnapped += merged;
    if (merged == 0)
    {
      merged = collapse_bubbles();
      report.bubblesCollapsed += merged;
    }
    if (merged == 0)
    {
      folds = snap_folds_over_curve_edges(overusedCurveEdges);
    }
    merged += folds;
    if (merged == 0)
    {
      break;
    }
  }
}

// Pinched vertices, after the snapping repairs: a vertex c whose triangles form two or more
// fans (discs touching only at c, every edge in two triangles). Snapping pressed a sheet of a
// contour onto c that, unsnapped, passed next to it: apart from the sheet through c, or joined
// to it by a thin neck. The contour's Euler characteristic tells which, as the selection
// counted the unsnapped contour: one more than the candidate's means a pinched neck, and the
// fan gets a bridge of two triangles to that contour's other fan at c (Euler - 1); one less
// means the sheets were apart, and the fan gets an apex of its own at its ring's centroid
// (Euler + 1). Only a fan of one contour whose ring has no curve vertex changes, so no curve
// moves. Found by the soak run (genus 3, 9 oblique planes: a cone of one cell's tile pressed
// onto a crossing point). One change per pass, until a pass changes nothing.
int TileGluing::resolve_pinched_vertices(const std::map<std::pair<int, int>, int>& expectedEuler)
{
  int changes = 0;
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<std::vector<int>> star(points.size());
    for (std::size_t t = 0; t < kept.size(); ++t)
    {
      for (int k = 0; removed[t] == 0 && k < 3; ++k)
      {
        star[kept[t][k]].push_back(static_cast<int>(t));
      }
    }
    const int nv = static_cast<int>(star.size());
    for (int c = 0; c < nv; ++c)
    {
      if (star[c].size() >= 6 && resolve_pinch_at(c, star[c], expectedEuler))
      {
        ++changes;
        changed = true;
        break; // the stars are stale now: the next pass starts afresh (pinches are rare)
      }
    }
  }
  return changes;
}

int TileGluing::euler_of(const std::vector<int>& list, bool* closed) const
{
  std::set<int> vertices;
  std::map<std::uint64_t, int> edgeUses;
  for (const int t : list)
  {
    for (int k = 0; k < 3; ++k)
    {
      vertices.insert(kept[t][k]);
      ++edgeUses[edge_key(kept[t][k], kept[t][(k + 1) % 3])];
    }
  }
  if (closed)
  {
    *closed = std::all_of(edgeUses.begin(), edgeUses.end(), [](const auto& e) { return e.second == 2; });
  }
  return static_cast<int>(vertices.size()) - static_cast<int>(edgeUses.size()) +
    static_cast<int>(list.size());
}

int TileGluing::contour_euler(int cell, int contour) const
{
  std::vector<int> list;
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    if (!removed[t] && keptCell[t] == cell && keptContour[t] == contour)
    {
      list.push_back(static_cast<int>(t));
    }
  }
  return euler_of(list);
}

bool TileGluing::resolve_pinch_at(int c,
  const std::vector<int>& list,
  const std::map<std::pair<int, int>, int>& expectedEuler)
{
  // Fans: the star's triangles joined through the edges (c, w) they share.
  std::vector<int> fan(list.size());
  std::iota(fan.begin(), fan.end(), 0);
  std::map<int, std::vector<int>> spokes; // w -> star positions of the triangles on (c, w)
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    for (const int w : kept[list[i]])
    {
      if (w != c)
      {
        spokes[w].push_back(static_cast<int>(i));
      }
    }
  }
  for (const auto& [w, at] : spokes)
  {
    if (at.size() != 2)
    {
      return false; // an over-used edge: not a pinch between discs
    }
    fan[find_root(fan, at[1])] = find_root(fan, at[0]);
  }
  std::map<int, bool> movable; // fan root -> its ring has no curve vertex
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    movable.emplace(find_root(fan, static_cast<int>(i)), true);
  }
  if (movable.size() < 2)
  {
    return false;
  }
  for (const auto& [w, at] : spokes)
  {
    movable[find_root(fan, at[0])] &= !curve[w];
  }
  for (const auto& [root, ringFree] : movable)
  {
    if (!ringFree)
    {
      continue;
    }
    // The fan's contour, when it has one.
    std::pair<int, int> piece{ -1, -1 };
    bool one = true;
    std::vector<int> own, others; // triangles of this fan; of the other fans, same contour
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      const int t = list[i];
      const std::pair<int, int> of{ keptCell[t], keptContour[t] };
      if (find_root(fan, static_cast<int>(i)) == root)
      {
        one = one && (piece.first < 0 || piece == of);
        piece = of;
        own.push_back(t);
      }
    }
    const auto expected = expectedEuler.find(piece);
    if (!one || expected == expectedEuler.end())
    {
      continue;
    }
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      const int t = list[i];
      if (find_root(fan, static_cast<int>(i)) != root && keptCell[t] == piece.first &&
          keptContour[t] == piece.second)
      {
        others.push_back(t);
      }
    }
    const int excess = contour_euler(piece.first, piece.second) - expected->second;
    if (excess == 1 && bridge_fans(c, own, others))
    {
      ++report.pinchesBridged;
      return true;
    }
    if (excess == -1 && !others.empty()) // c stays on the contour, so the split adds 1
    {
      split_fan(c, own);
      ++report.pinchesSplit;
      return true;
    }
  }
  return false;
}

// (c, a, b) for triangle t, rotated so that c comes first (orientation kept).
std::array<int, 3> rotated_to(const std::array<int, 3>& t, int c)
{
  const int k = t[0] == c ? 0 : (t[1] == c ? 1 : 2);
  return { t[k], t[(k + 1) % 3], t[(k + 2) % 3] };
}

// Joins a fan to another at c by a neck: T_A = (c, a1, a2) of the other fan and T_B = (c, b1,
// b2) of this one become (a2, c, b1) and (b2, c, a1), and the quadrilateral a1 a2 b1 b2 left
// between them gets two triangles, so the link of c is one cycle. The pair with the shortest
// new edges, none of which may exist already.
bool TileGluing::bridge_fans(int c, const std::vector<int>& own, const std::vector<int>& others)
{
  // The surface's edges, made here only: bridges are rare, and the pass starts afresh after one.
  std::unordered_set<std::uint64_t> edges;
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    for (int k = 0; removed[t] == 0 && k < 3; ++k)
    {
      edges.insert(edge_key(kept[t][k], kept[t][(k + 1) % 3]));
    }
  }
  double best = std::numeric_limits<double>::infinity();
  std::array<std::array<int, 3>, 4> bestTriangles{};
  std::array<int, 2> bestPair{ -1, -1 };
  for (const int ta : others)
  {
    const auto [c1, a1, a2] = rotated_to(kept[ta], c);
    for (const int tb : own)
    {
      const auto [c2, b1, b2] = rotated_to(kept[tb], c);
      if (edges.count(edge_key(a2, b1)) || edges.count(edge_key(a1, b2)))
      {
        continue;
      }
      const double sides = (points[a2] - points[b1]).norm() + (points[a1] - points[b2]).norm();
      // The quadrilateral's shorter diagonal that is not an edge yet.
      for (const bool first : { true, false })
      {
        const int u = first ? a1 : a2, v = first ? b1 : b2;
        const double length = sides + (points[u] - points[v]).norm();
        if (edges.count(edge_key(u, v)) || !(length < best))
        {
          continue;
        }
        best = length;
        bestPair = { ta, tb };
        bestTriangles = { std::array<int, 3>{ a2, c, b1 }, std::array<int, 3>{ b2, c, a1 },
          first ? std::array<int, 3>{ a1, a2, b1 } : std::array<int, 3>{ a1, a2, b2 },
          first ? std::array<int, 3>{ a1, b1, b2 } : std::array<int, 3>{ a2, b1, b2 } };
      }
    }
  }
  if (bestPair[0] < 0)
  {
    return false;
  }
  kept[bestPair[0]] = bestTriangles[0];
  kept[bestPair[1]] = bestTriangles[1];
  for (int k = 2; k < 4; ++k)
  {
    kept.push_back(bestTriangles[k]);
    keptCell.push_back(keptCell[bestPair[0]]);
    keptContour.push_back(keptContour[bestPair[0]]);
    removed.push_back(0);
  }
  return true;
}

// Gives a fan an apex of its own at the centroid of its ring: the same triangles, c replaced.
void TileGluing::split_fan(int c, const std::vector<int>& own)
{
  std::set<int> ring;
  for (const int t : own)
  {
    for (const int w : kept[t])
    {
      if (w != c)
      {
        ring.insert(w);
      }
    }
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const int w : ring)
  {
    centroid += points[w];
  }
  const int apex = static_cast<int>(points.size());
  points.push_back(centroid / static_cast<double>(ring.size()));
  curve.push_back(0);
  curveEnd.push_back(-1);
  parent.push_back(apex);
  for (const int t : own)
  {
    std::replace(kept[t].begin(), kept[t].end(), c, apex);
  }
}

void TileGluing::compact_surface(GluedSurface& glued) const
{
  const int nv = static_cast<int>(points.size());
  std::vector<int> newId(nv, -1);
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    if (removed[t])
    {
      continue;
    }
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k)
    {
      int& id = newId[kept[t][k]];
      if (id < 0)
      {
        id = static_cast<int>(glued.surface.points.size());
        glued.surface.points.push_back(points[kept[t][k]]);
        glued.curveVertex.push_back(curve[kept[t][k]]);
      }
      tri[k] = id;
    }
    glued.surface.triangles.push_back(tri);
    glued.triangleCell.push_back(keptCell[t]);
    glued.triangleContour.push_back(keptContour[t]);
  }
}
} // namespace

void merge_tiles(const std::vector<Tile>& tiles, GluedSurface& glued, GlueReport& report)
{
  glued = GluedSurface();
  report = GlueReport();

  TileGluing gluing(report);
  // Pass 1: merge snapped vertices by key.
  gluing.merge_snapped_vertices(tiles);
  // Pass 2: collapse zero-length edges.
  gluing.collapse_zero_length_edges();
  // Passes 3 and 4, with the pinch, bubble and fold repairs.
  gluing.repair_until_clean();
  std::map<std::pair<int, int>, int> expectedEuler; // (cell, contour) -> as selected
  for (const Tile& tile : tiles)
  {
    for (std::size_t k = 0; k < tile.contourEuler.size(); ++k)
    {
      expectedEuler[{ tile.cell, static_cast<int>(k) }] = tile.contourEuler[k];
    }
  }
  gluing.resolve_pinched_vertices(expectedEuler);
  // Pass 5: compact and check.
  gluing.compact_surface(glued);
  SurfaceCheckOptions checks;
  checks.selfIntersections = false;
  report.check = check_surface(glued.surface, checks);
}

bool glue_tiles(const std::vector<Tile>& tiles,
  GluedSurface& glued,
  GlueReport& report,
  std::string& error)
{
  error.clear();
  merge_tiles(tiles, glued, report);
  const SurfaceReport& r = report.check;
  if (r.triangles == 0)
  {
    error = "the glued tiles have no triangles";
  }
  else if (!r.closed())
  {
    error = "the glued surface is not closed: " + std::to_string(r.boundaryEdges) +
            " edges border one triangle (" + std::to_string(report.unsnappedBoundaryCrossings) +
            " boundary crossings could not be snapped to a curve)";
  }
  else if (!r.manifold())
  {
    error = "the glued surface is not manifold: " + std::to_string(r.nonManifoldEdges) +
            " edges in three or more triangles, " + std::to_string(r.nonManifoldVertices) +
            " vertices whose triangles are not one disc";
  }
  else if (!r.oriented())
  {
    error = "the glued surface is not consistently oriented along " +
            std::to_string(r.inconsistentEdges) + " edges";
  }
  return error.empty();
}

} // namespace tcr
