// Contour topologies of one cell, in five passes:
// 1. contract the boundary regions (union-find over boundary edges joining equal seeds;
//    contract_boundary_regions);
// 2. contour tree of the contracted graph (contour_tree.h; count_interior_extrema);
// 3. loops per arc: for each loop, the tree path from its outside region to its inside region
//    (find_regions_next_to_loops, collect_loops_of_arcs);
// 4. cut arcs into stretches of constant genus (Euler change at a vertex from its link;
//    cut_arcs_at_euler_changes);
// 5. genus per stretch: marching tetrahedra at its representative level, counted
//    combinatorially (no geometry, so no round-off), the component bounded by exactly the arc's
//    loops gives chi and b, and g = (2 - b - chi) / 2. Only the components next to the
//    stretch's first loop are walked (LoopComponents, measure_genus_per_level).
#include "exploration/contour_topology.h"
#include "core/union_find.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>

namespace tcr
{
namespace
{


void unite(std::vector<int>& parent, int a, int b)
{
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b)
  {
    // The smaller index stays root: components are then numbered deterministically.
    if (a < b)
    {
      parent[b] = a;
    }
    else
    {
      parent[a] = b;
    }
  }
}

bool above(const std::vector<int>& nodeOfVertex, const std::vector<double>& nodeValue, int v,
  const SymbolicLevel& level)
{
  const int n = nodeOfVertex[v];
  const double x = nodeValue[n];
  return x > level.value || (x == level.value && n > level.tieBreak);
}

// The representative level of an arc from critical node l to critical node h (Sec. 4.3): 0.5
// when the arc spans it, else just inside the end closest to 0.5.
SymbolicLevel representative_level(const std::vector<double>& value, int l, int h)
{
  const SymbolicLevel half;
  const bool lowBelow = value[l] < half.value;          // key(l) < (0.5, -0.5)
  const bool highAbove = value[h] >= half.value;        // key(h) > (0.5, -0.5)
  if (lowBelow && highAbove)
  {
    return half;
  }
  SymbolicLevel level;
  if (!highAbove)
  {
    level.value = value[h]; // just below h
    level.tieBreak = h - 0.5;
  }
  else
  {
    level.value = value[l]; // just above l
    level.tieBreak = l + 0.5;
  }
  return level;
}

} // namespace

void tet_topology(const std::vector<std::array<int, 4>>& tets, TetTopology& topology)
{
  topology = TetTopology();
  tet_mesh_edges(tets, topology.edges);
  // The edges are sorted, so those of vertex a (as the smaller end) are one run; an id is a
  // search in that short run.
  int vertices = 0;
  for (const auto& t : tets)
  {
    for (int v : t)
    {
      vertices = std::max(vertices, v + 1);
    }
  }
  std::vector<int> edgeStart(static_cast<std::size_t>(vertices) + 1, 0);
  for (const auto& e : topology.edges)
  {
    ++edgeStart[e[0] + 1];
  }
  for (int v = 0; v < vertices; ++v)
  {
    edgeStart[v + 1] += edgeStart[v];
  }
  auto edge_id = [&topology, &edgeStart](int a, int b)
  {
    if (b < a)
    {
      std::swap(a, b);
    }
    const auto first = topology.edges.begin() + edgeStart[a];
    const auto last = topology.edges.begin() + edgeStart[a + 1];
    return static_cast<int>(
      std::lower_bound(first, last, std::array<int, 2>{ a, b }) - topology.edges.begin());
  };
  static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  static const int opposite[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  const std::size_t T = tets.size();
  topology.tetEdges.resize(T);
  // Faces bucketed by their smallest vertex, each bucket sorted: the sorted unique list of all
  // 4 T sorted triples, and a face's id found in its bucket.
  std::vector<int> faceStart(static_cast<std::size_t>(vertices) + 1, 0);
  std::vector<std::array<int, 3>> allFaces(4 * T);
  for (std::size_t t = 0; t < T; ++t)
  {
    for (int k = 0; k < 6; ++k)
    {
      topology.tetEdges[t][k] = edge_id(tets[t][pairs[k][0]], tets[t][pairs[k][1]]);
    }
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f = { tets[t][opposite[k][0]], tets[t][opposite[k][1]],
        tets[t][opposite[k][2]] };
      std::sort(f.begin(), f.end());
      allFaces[4 * t + k] = f;
      ++faceStart[f[0] + 1];
    }
  }
  for (int v = 0; v < vertices; ++v)
  {
    faceStart[v + 1] += faceStart[v];
  }
  std::vector<std::array<int, 3>> sorted(allFaces.size());
  {
    std::vector<int> fill(faceStart.begin(), faceStart.end() - 1);
    for (const auto& f : allFaces)
    {
      sorted[fill[f[0]]++] = f;
    }
  }
  topology.faces.clear();
  std::vector<int> multiplicity;
  std::vector<int> uniqueStart(static_cast<std::size_t>(vertices) + 1, 0);
  for (int v = 0; v < vertices; ++v)
  {
    const auto first = sorted.begin() + faceStart[v];
    const auto last = sorted.begin() + faceStart[v + 1];
    std::sort(first, last);
    uniqueStart[v] = static_cast<int>(topology.faces.size());
    for (auto it = first; it != last; ++it)
    {
      if (it == first || *it != *(it - 1))
      {
        topology.faces.push_back(*it);
        multiplicity.push_back(0);
      }
      ++multiplicity.back();
    }
  }
  uniqueStart[vertices] = static_cast<int>(topology.faces.size());
  topology.tetFaces.resize(T);
  for (std::size_t t = 0; t < T; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::array<int, 3>& f = allFaces[4 * t + k];
      const auto first = topology.faces.begin() + uniqueStart[f[0]];
      const auto last = topology.faces.begin() + uniqueStart[f[0] + 1];
      topology.tetFaces[t][k] =
        static_cast<int>(std::lower_bound(first, last, f) - topology.faces.begin());
    }
  }
  topology.faceEdges.resize(topology.faces.size());
  topology.boundaryFace.assign(topology.faces.size(), 0);
  topology.boundaryEdge.assign(topology.edges.size(), 0);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    const auto& v = topology.faces[f];
    topology.faceEdges[f] = { edge_id(v[0], v[1]), edge_id(v[0], v[2]), edge_id(v[1], v[2]) };
    if (multiplicity[f] == 1)
    {
      topology.boundaryFace[f] = 1;
      for (int e : topology.faceEdges[f])
      {
        topology.boundaryEdge[e] = 1;
      }
    }
  }
}

void extract_level_set(const TetMesh& mesh, const TetTopology& topology,
  const std::vector<int>& nodeOfVertex, const std::vector<double>& nodeValue,
  const SymbolicLevel& level, LevelSet& levelSet)
{
  const std::size_t E = topology.edges.size();
  std::vector<char> side(mesh.points.size());
  for (std::size_t v = 0; v < side.size(); ++v)
  {
    side[v] = above(nodeOfVertex, nodeValue, static_cast<int>(v), level) ? 1 : 0;
  }
  std::vector<char> crossed(E);
  for (std::size_t e = 0; e < E; ++e)
  {
    crossed[e] = side[topology.edges[e][0]] != side[topology.edges[e][1]];
  }
  std::vector<int> parent(E);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& te : topology.tetEdges)
  {
    int first = -1;
    for (int e : te)
    {
      if (crossed[e])
      {
        if (first < 0)
        {
          first = e;
        }
        else
        {
          unite(parent, first, e);
        }
      }
    }
  }
  levelSet = LevelSet();
  levelSet.componentOfEdge.assign(E, -1);
  std::vector<int> idOfRoot(E, -1);
  for (std::size_t e = 0; e < E; ++e)
  {
    if (!crossed[e])
    {
      continue;
    }
    const int r = find_root(parent, static_cast<int>(e));
    if (idOfRoot[r] < 0)
    {
      idOfRoot[r] = static_cast<int>(levelSet.components.size());
      levelSet.components.emplace_back();
    }
    const int c = idOfRoot[r];
    levelSet.componentOfEdge[e] = c;
    ++levelSet.components[c].vertices;
  }
  for (std::size_t t = 0; t < topology.tetEdges.size(); ++t)
  {
    for (int e : topology.tetEdges[t])
    {
      if (crossed[e])
      {
        ++levelSet.components[levelSet.componentOfEdge[e]].faces;
        break;
      }
    }
  }
  // Boundary cycles: crossed boundary edges joined through crossed boundary faces.
  std::vector<int> boundaryParent(E);
  std::iota(boundaryParent.begin(), boundaryParent.end(), 0);
  for (std::size_t f = 0; f < topology.faces.size(); ++f)
  {
    int a = -1, b = -1;
    for (int e : topology.faceEdges[f])
    {
      if (crossed[e])
      {
        (a < 0 ? a : b) = e;
      }
    }
    if (a < 0)
    {
      continue;
    }
    ++levelSet.components[levelSet.componentOfEdge[a]].edges;
    if (topology.boundaryFace[f] && b >= 0)
    {
      unite(boundaryParent, a, b);
    }
  }
  std::vector<std::vector<int>> loops(levelSet.components.size());
  for (std::size_t e = 0; e < E; ++e)
  {
    if (!crossed[e] || !topology.boundaryEdge[e])
    {
      continue;
    }
    const int c = levelSet.componentOfEdge[e];
    if (find_root(boundaryParent, static_cast<int>(e)) == static_cast<int>(e))
    {
      ++levelSet.components[c].boundaryCurves;
    }
    for (int v : topology.edges[e])
    {
      if (mesh.seed[v] == 1 && mesh.curveLoop[v] >= 0)
      {
        loops[c].push_back(mesh.curveLoop[v]);
      }
    }
  }
  for (std::size_t c = 0; c < loops.size(); ++c)
  {
    std::sort(loops[c].begin(), loops[c].end());
    loops[c].erase(std::unique(loops[c].begin(), loops[c].end()), loops[c].end());
    levelSet.components[c].loops = loops[c];
  }
}

namespace
{

// Pass 1: numbers the nodes of the contracted graph (every boundary region of one seed label
// becomes one node of value 0 or 1, regions first, then every interior vertex) and lists its
// edges, sorted and without repeats. Fails on an edge between equal seeds through the interior
// or a non-finite indicator value.
bool contract_boundary_regions(const TetMesh& mesh, const TetTopology& topology,
  const std::vector<double>& f, CellContourTree& result, int& nodes,
  std::vector<std::array<int, 2>>& edges, std::string& message)
{
  const int V = static_cast<int>(mesh.points.size());
  std::vector<int> parent(V);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t e = 0; e < topology.edges.size(); ++e)
  {
    const int a = topology.edges[e][0];
    const int b = topology.edges[e][1];
    if (mesh.seed[a] >= 0 && mesh.seed[a] == mesh.seed[b])
    {
      if (!topology.boundaryEdge[e])
      {
        message = "inconsistent edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") between two seeds labelled " + std::to_string(mesh.seed[a]) +
          " runs through the cell interior: split it first (split_inconsistent_edges)";
        return false;
      }
      unite(parent, a, b);
    }
  }
  result.nodeOfVertex.assign(V, -1);
  std::vector<int> nodeOfRoot(V, -1);
  nodes = 0;
  for (int v = 0; v < V; ++v)
  {
    if (mesh.seed[v] >= 0)
    {
      const int r = find_root(parent, v);
      if (nodeOfRoot[r] < 0)
      {
        nodeOfRoot[r] = nodes++;
        result.nodeValue.push_back(mesh.seed[v] == 1 ? 1.0 : 0.0);
      }
      result.nodeOfVertex[v] = nodeOfRoot[r];
    }
  }
  result.regionCount = nodes;
  for (int v = 0; v < V; ++v)
  {
    if (mesh.seed[v] < 0)
    {
      if (!std::isfinite(f[v]))
      {
        message = "the indicator is not finite at vertex " + std::to_string(v);
        return false;
      }
      // An interior value lies strictly between the seeds' 0 and 1 (strong maximum principle),
      // but rounding can make it exactly 0 or 1 where all neighbours are seeds of one label.
      // Held strictly inside, it cannot tie with a region, so every region stays an extremum
      // of the order (a region in the middle of an arc has no link to measure below).
      const double inside = std::min(std::max(f[v], std::nextafter(0.0, 1.0)), std::nextafter(1.0, 0.0));
      result.nodeOfVertex[v] = nodes++;
      result.nodeValue.push_back(inside);
    }
  }
  edges.reserve(topology.edges.size());
  for (const auto& e : topology.edges)
  {
    const int a = result.nodeOfVertex[e[0]];
    const int b = result.nodeOfVertex[e[1]];
    if (a != b)
    {
      edges.push_back({ std::min(a, b), std::max(a, b) });
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return true;
}

// Pass 2, after the contour tree: counts the leaves of the tree that are not boundary regions,
// and warns about them, since each one breaks the one-leaf-per-region picture of the header.
void count_interior_extrema(int nodes, CellContourTree& result)
{
  const ContourTree& tree = result.tree;
  std::vector<int> upCount(nodes, 0), downCount(nodes, 0);
  for (const auto& a : tree.augmentedArcs)
  {
    ++upCount[a[0]];
    ++downCount[a[1]];
  }
  for (int n : tree.nodes)
  {
    if ((upCount[n] == 0 || downCount[n] == 0) && n >= result.regionCount)
    {
      ++result.interiorExtrema;
    }
  }
  if (result.interiorExtrema > 0)
  {
    result.warnings.push_back(std::to_string(result.interiorExtrema) +
      " interior extrema of the indicator (round-off where it is flat: with positive weights "
      "the walk has none in exact arithmetic)");
  }
}

// Pass 3a: finds the inside and outside region next to every loop (result.loopInside,
// result.loopOutside), refusing a loop vertex that is not a seed labelled 1 and a loop that
// touches two regions of one side or none.
bool find_regions_next_to_loops(const TetMesh& mesh, const TetTopology& topology,
  CellContourTree& result, std::string& message)
{
  const int V = static_cast<int>(mesh.points.size());
  const int loopCount = mesh.loopCount;
  result.loopInside.assign(loopCount, -1);
  result.loopOutside.assign(loopCount, -1);
  for (int v = 0; v < V; ++v)
  {
    const int L = mesh.curveLoop[v];
    if (L < 0)
    {
      continue;
    }
    if (L >= loopCount || mesh.seed[v] != 1)
    {
      message = "vertex " + std::to_string(v) + " on loop " + std::to_string(L) +
        " must be a seed labelled 1 with a loop below loopCount";
      return false;
    }
    int& inside = result.loopInside[L];
    if (inside >= 0 && inside != result.nodeOfVertex[v])
    {
      message = "loop " + std::to_string(L) + " touches two inside regions";
      return false;
    }
    inside = result.nodeOfVertex[v];
  }
  for (std::size_t e = 0; e < topology.edges.size(); ++e)
  {
    if (!topology.boundaryEdge[e])
    {
      continue;
    }
    for (int k = 0; k < 2; ++k)
    {
      const int v = topology.edges[e][k];
      const int w = topology.edges[e][1 - k];
      const int L = mesh.curveLoop[v];
      if (L >= 0 && mesh.seed[w] == 0)
      {
        int& outside = result.loopOutside[L];
        if (outside >= 0 && outside != result.nodeOfVertex[w])
        {
          message = "loop " + std::to_string(L) + " touches two outside regions";
          return false;
        }
        outside = result.nodeOfVertex[w];
      }
    }
  }
  for (int L = 0; L < loopCount; ++L)
  {
    if (result.loopInside[L] < 0 || result.loopOutside[L] < 0)
    {
      message = "loop " + std::to_string(L) + " has no " +
        (result.loopInside[L] < 0 ? "vertex" : "outside vertex next to it") +
        " on the cell boundary";
      return false;
    }
  }
  return true;
}

// Pass 3b: the loops of each arc (arcLoops, per arc in increasing loop order): the arcs on the
// tree path from a loop's outside region to its inside region are the ones whose contours run
// next to it.
bool collect_loops_of_arcs(int loopCount, const CellContourTree& result,
  std::vector<std::vector<int>>& arcLoops, std::string& message)
{
  const ContourTree& tree = result.tree;
  const int A = static_cast<int>(tree.arcs.size());
  const int N = static_cast<int>(tree.nodes.size());
  std::vector<std::vector<std::pair<int, int>>> incident(N); // (arc, other node index)
  for (int a = 0; a < A; ++a)
  {
    const int l = tree.nodeOfVertex[tree.arcs[a].lower];
    const int h = tree.nodeOfVertex[tree.arcs[a].upper];
    incident[l].push_back({ a, h });
    incident[h].push_back({ a, l });
  }
  arcLoops.assign(A, std::vector<int>());
  for (int L = 0; L < loopCount; ++L)
  {
    const int from = tree.nodeOfVertex[result.loopOutside[L]];
    const int to = tree.nodeOfVertex[result.loopInside[L]];
    std::vector<int> viaArc(N, -2);
    std::queue<int> queue;
    queue.push(from);
    viaArc[from] = -1;
    while (!queue.empty() && viaArc[to] == -2)
    {
      const int x = queue.front();
      queue.pop();
      for (const auto& [a, y] : incident[x])
      {
        if (viaArc[y] == -2)
        {
          viaArc[y] = a;
          queue.push(y);
        }
      }
    }
    if (viaArc[to] == -2)
    {
      message = "loop " + std::to_string(L) + ": its inside and outside regions are not joined "
        "in the contour tree";
      return false;
    }
    for (int x = to; x != from;)
    {
      const int a = viaArc[x];
      arcLoops[a].push_back(L);
      const int l = tree.nodeOfVertex[tree.arcs[a].lower];
      x = (l == x) ? tree.nodeOfVertex[tree.arcs[a].upper] : l;
    }
  }
  return true;
}

// The state of pass 4: what is needed to read the change of the contour's Euler characteristic
// off the link of a vertex.
struct VertexLinks
{
  const TetMesh& mesh;
  const CellContourTree& result;
  std::vector<int> vertexOfNode;              // #nodes: vertex of an interior node, else -1
  std::vector<std::vector<int>> tetsOfVertex; // #V: the tetrahedra around each vertex

  // Indexes the vertex of every interior node and the tetrahedra around every vertex, once for
  // all arcs.
  void build(int nodes)
  {
    const int V = static_cast<int>(mesh.points.size());
    vertexOfNode.assign(nodes, -1);
    for (int v = 0; v < V; ++v)
    {
      if (result.nodeOfVertex[v] >= result.regionCount)
      {
        vertexOfNode[result.nodeOfVertex[v]] = v;
      }
    }
    tetsOfVertex.resize(V);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    {
      for (int v : mesh.tets[t])
      {
        tetsOfVertex[v].push_back(static_cast<int>(t));
      }
    }
  }

  // True when vertex w is above node n in the tree's (value, index) order.
  bool key_above(int w, int n) const
  {
    const std::vector<double>& value = result.nodeValue;
    const int m = result.nodeOfVertex[w];
    return value[m] > value[n] || (value[m] == value[n] && m > n);
  }

  // The change of the contour's Euler characteristic when the level passes node n: passing
  // vertex v changes it by chi(upper link of v) - chi(lower link of v) (the rest of the contour
  // is unchanged and the two link parts are glued along the same circles).
  int euler_change(int n) const
  {
    const int v = vertexOfNode[n];
    if (v < 0)
    {
      return 1; // a region inside an arc (cannot happen after the clamp above): cut there
    }
    std::vector<int> linkVertices;
    std::vector<std::array<int, 2>> linkEdges;
    int chi[2] = { 0, 0 }; // [0]: lower link, [1]: upper link
    for (int t : tetsOfVertex[v])
    {
      std::array<int, 3> tri;
      int k = 0;
      for (int w : mesh.tets[t])
      {
        if (w != v)
        {
          tri[k++] = w;
        }
      }
      std::sort(tri.begin(), tri.end());
      const bool up0 = key_above(tri[0], n), up1 = key_above(tri[1], n), up2 = key_above(tri[2], n);
      if (up0 == up1 && up1 == up2)
      {
        ++chi[up0 ? 1 : 0];
      }
      linkEdges.push_back({ tri[0], tri[1] });
      linkEdges.push_back({ tri[0], tri[2] });
      linkEdges.push_back({ tri[1], tri[2] });
      linkVertices.insert(linkVertices.end(), tri.begin(), tri.end());
    }
    std::sort(linkVertices.begin(), linkVertices.end());
    linkVertices.erase(std::unique(linkVertices.begin(), linkVertices.end()), linkVertices.end());
    std::sort(linkEdges.begin(), linkEdges.end());
    linkEdges.erase(std::unique(linkEdges.begin(), linkEdges.end()), linkEdges.end());
    for (int w : linkVertices)
    {
      ++chi[key_above(w, n) ? 1 : 0];
    }
    for (const auto& e : linkEdges)
    {
      const bool u0 = key_above(e[0], n), u1 = key_above(e[1], n);
      if (u0 == u1)
      {
        --chi[u0 ? 1 : 0];
      }
    }
    return chi[1] - chi[0];
  }
};

// Pass 4: cuts every arc at the vertices where the contour's Euler characteristic changes and
// appends one ContourTopology per stretch (result.topologies, by arc, then along the arc), with
// its loops, value range and representative level.
void cut_arcs_at_euler_changes(const TetMesh& mesh, int nodes,
  const std::vector<std::vector<int>>& arcLoops, CellContourTree& result,
  std::vector<int>& eulerChangeAtUpper)
{
  VertexLinks links{ mesh, result, {}, {} };
  links.build(nodes);
  const ContourTree& tree = result.tree;
  const std::vector<double>& value = result.nodeValue;
  const int A = static_cast<int>(tree.arcs.size());
  for (int a = 0; a < A; ++a)
  {
    int start = tree.arcs[a].lower;
    std::vector<int> cuts, changes;
    for (int n : tree.arcs[a].vertices)
    {
      const int change = links.euler_change(n);
      if (change != 0)
      {
        cuts.push_back(n);
        changes.push_back(change);
      }
    }
    cuts.push_back(tree.arcs[a].upper);
    changes.push_back(0); // the arc ends there
    std::size_t c = 0;
    std::vector<int> loops = arcLoops[a];
    std::sort(loops.begin(), loops.end());
    for (int end : cuts)
    {
      ContourTopology t;
      t.arc = a;
      t.segmentLower = start;
      t.segmentUpper = end;
      t.loops = loops;
      t.low = value[start];
      t.high = value[end];
      t.level = representative_level(value, start, end);
      result.topologies.push_back(t);
      eulerChangeAtUpper.push_back(changes[c++]);
      start = end;
    }
  }
}

// The components of a level set that run next to one loop, found by walking the crossed
// edges from that loop's boundary edges instead of extracting the whole level set: a stretch's
// contour is a surface inside the cell, so the walk visits a small part of the mesh (dense
// curves give hundreds of stretches per cell, and a full extraction each cost most of the
// exploration). Counts as extract_level_set does, so the genus is the same.
class LoopComponents
{
public:
  LoopComponents(const TetMesh& mesh, const TetTopology& topology, const CellContourTree& tree)
    : Mesh(mesh)
    , Topology(topology)
    , Tree(tree)
  {
    const std::size_t E = topology.edges.size();
    // Tetrahedra around each edge (compressed rows).
    TetsOfEdgeStart.assign(E + 1, 0);
    for (const auto& te : topology.tetEdges)
    {
      for (int e : te)
      {
        ++TetsOfEdgeStart[e + 1];
      }
    }
    for (std::size_t e = 0; e < E; ++e)
    {
      TetsOfEdgeStart[e + 1] += TetsOfEdgeStart[e];
    }
    TetsOfEdge.resize(TetsOfEdgeStart[E]);
    std::vector<int> fill(TetsOfEdgeStart.begin(), TetsOfEdgeStart.end() - 1);
    for (std::size_t t = 0; t < topology.tetEdges.size(); ++t)
    {
      for (int e : topology.tetEdges[t])
      {
        TetsOfEdge[fill[e]++] = static_cast<int>(t);
      }
    }
    // Boundary edges at a curve vertex of each loop, in edge order: every component that
    // crosses the loop's strip crosses one of them (that is how extract_level_set finds loops).
    for (std::size_t e = 0; e < E; ++e)
    {
      if (!topology.boundaryEdge[e])
      {
        continue;
      }
      for (int v : topology.edges[e])
      {
        const int loop = mesh.seed[v] == 1 ? mesh.curveLoop[v] : -1;
        if (loop >= 0)
        {
          if (static_cast<int>(EdgesOfLoop.size()) <= loop)
          {
            EdgesOfLoop.resize(loop + 1);
          }
          if (EdgesOfLoop[loop].empty() || EdgesOfLoop[loop].back() != static_cast<int>(e))
          {
            EdgesOfLoop[loop].push_back(static_cast<int>(e));
          }
        }
      }
    }
    EdgeStamp.assign(E, 0);
    Parent.assign(E, 0);
    TetStamp.assign(topology.tetEdges.size(), 0);
    FaceStamp.assign(topology.faces.size(), 0);
  }

  /// The first component (in extract_level_set's order: by its smallest crossed edge) at
  /// `level` that crosses the strip of loops.front() and is bounded by exactly `loops`; false
  /// when there is none.
  bool find(const SymbolicLevel& level, const std::vector<int>& loops, LevelSetComponent& found)
  {
    const int first = loops.empty() ? -1 : loops.front();
    if (first < 0 || first >= static_cast<int>(EdgesOfLoop.size()))
    {
      return false;
    }
    ++Stamp;
    Level = level;
    std::vector<std::pair<int, LevelSetComponent>> components; // (smallest edge, component)
    for (int e : EdgesOfLoop[first])
    {
      if (EdgeStamp[e] != Stamp && crossed(e))
      {
        LevelSetComponent c;
        const int smallest = walk(e, c);
        components.emplace_back(smallest, std::move(c));
      }
    }
    std::sort(components.begin(), components.end(),
      [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [smallest, c] : components)
    {
      if (c.loops == loops)
      {
        found = std::move(c);
        return true;
      }
    }
    return false;
  }

private:
  bool crossed(int e) const
  {
    return above(Tree.nodeOfVertex, Tree.nodeValue, Topology.edges[e][0], Level) !=
      above(Tree.nodeOfVertex, Tree.nodeValue, Topology.edges[e][1], Level);
  }
  void mark(int e)
  {
    EdgeStamp[e] = Stamp;
    Parent[e] = e;
  }

  // The component through crossed edge `start`: counts, boundary cycles and loops. Returns its
  // smallest edge.
  int walk(int start, LevelSetComponent& c)
  {
    std::vector<int> queue{ start };
    std::vector<int> boundaryEdges;
    mark(start);
    int smallest = start;
    for (std::size_t q = 0; q < queue.size(); ++q)
    {
      const int e = queue[q];
      ++c.vertices;
      smallest = std::min(smallest, e);
      if (Topology.boundaryEdge[e])
      {
        boundaryEdges.push_back(e);
      }
      for (int k = TetsOfEdgeStart[e]; k < TetsOfEdgeStart[e + 1]; ++k)
      {
        const int t = TetsOfEdge[k];
        if (TetStamp[t] == Stamp)
        {
          continue;
        }
        TetStamp[t] = Stamp;
        ++c.faces;
        for (int f : Topology.tetFaces[t])
        {
          if (FaceStamp[f] != Stamp)
          {
            FaceStamp[f] = Stamp;
            face(f, c, queue);
          }
        }
      }
    }
    for (int e : boundaryEdges)
    {
      if (find_root(Parent, e) == e)
      {
        ++c.boundaryCurves;
      }
      for (int v : Topology.edges[e])
      {
        if (Mesh.seed[v] == 1 && Mesh.curveLoop[v] >= 0)
        {
          c.loops.push_back(Mesh.curveLoop[v]);
        }
      }
    }
    std::sort(c.loops.begin(), c.loops.end());
    c.loops.erase(std::unique(c.loops.begin(), c.loops.end()), c.loops.end());
    return smallest;
  }

  // A face of a visited tetrahedron: one edge of the contour when crossed; its crossed edges
  // join the walk, and on the boundary they join one boundary cycle.
  void face(int f, LevelSetComponent& c, std::vector<int>& queue)
  {
    int a = -1, b = -1;
    for (int e : Topology.faceEdges[f])
    {
      if (crossed(e))
      {
        (a < 0 ? a : b) = e;
        if (EdgeStamp[e] != Stamp)
        {
          mark(e);
          queue.push_back(e);
        }
      }
    }
    if (a < 0)
    {
      return;
    }
    ++c.edges;
    if (Topology.boundaryFace[f] && b >= 0)
    {
      unite(Parent, a, b);
    }
  }

  const TetMesh& Mesh;
  const TetTopology& Topology;
  const CellContourTree& Tree;
  std::vector<int> TetsOfEdgeStart, TetsOfEdge;
  std::vector<std::vector<int>> EdgesOfLoop;
  std::vector<int> EdgeStamp, TetStamp, FaceStamp, Parent;
  int Stamp = 0;
  SymbolicLevel Level;
};

// Pass 5: measures the genus of every stretch on the contour at its representative level that
// is bounded by exactly its loops; a stretch with no such contour, or an inconsistent one,
// keeps genus -1 and gets a warning. Along an arc the contour is one surface whose loops and
// boundary curves stay (no boundary vertex lies inside an arc) and whose Euler characteristic
// changes only at the cuts, by their link's change: so only an arc's first measurable stretch
// is walked (LoopComponents) and the next ones add the change at their lower cut.
void measure_genus_per_level(const TetMesh& mesh, const TetTopology& topology,
  const std::vector<int>& eulerChangeAtUpper, CellContourTree& result)
{
  struct Measured
  {
    bool found = false;
    int euler = 0;
    int boundaryCurves = 0;
  };
  const std::size_t count = result.topologies.size();
  std::vector<Measured> measured(count);
  LoopComponents components(mesh, topology, result);
  for (std::size_t i = 0; i < count; ++i)
  {
    const ContourTopology& t = result.topologies[i];
    if (t.loops.empty())
    {
      continue;
    }
    if (i > 0 && measured[i - 1].found && result.topologies[i - 1].arc == t.arc)
    {
      measured[i] = measured[i - 1];
      measured[i].euler += eulerChangeAtUpper[i - 1];
      continue;
    }
    LevelSetComponent match;
    if (components.find(t.level, t.loops, match))
    {
      measured[i].found = true;
      measured[i].euler = match.euler();
      measured[i].boundaryCurves = match.boundaryCurves;
    }
  }
  // The warnings in level order, as they have always been listed.
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const SymbolicLevel& x = result.topologies[a].level;
    const SymbolicLevel& y = result.topologies[b].level;
    return std::make_pair(x.value, x.tieBreak) < std::make_pair(y.value, y.tieBreak);
  });
  // Arcs without such a contour (round-off plateaus next to interior extrema give dozens in a
  // cell) are one warning, not one line each.
  std::vector<int> unmatched;
  for (const int i : order)
  {
    ContourTopology& t = result.topologies[i];
    if (!measured[i].found)
    {
      if (std::find(unmatched.begin(), unmatched.end(), t.arc) == unmatched.end())
      {
        unmatched.push_back(t.arc);
      }
      continue;
    }
    LevelSetComponent match;
    match.boundaryCurves = measured[i].boundaryCurves;
    match.faces = measured[i].euler; // chi alone decides the genus
    t.euler = match.euler();
    t.boundaryCurves = match.boundaryCurves;
    t.genus = match.genus();
    if (t.boundaryCurves != static_cast<int>(t.loops.size()) || t.genus < 0)
    {
      result.warnings.push_back("arc " + std::to_string(t.arc) + ": contour with " +
        std::to_string(t.boundaryCurves) + " boundary curves for " +
        std::to_string(t.loops.size()) + " loops, chi " + std::to_string(t.euler));
      t.genus = -1;
    }
  }
  if (!unmatched.empty())
  {
    std::string arcs;
    for (std::size_t k = 0; k < unmatched.size() && k < 10; ++k)
    {
      arcs += (k > 0 ? ", " : "") + std::to_string(unmatched[k]);
    }
    if (unmatched.size() > 10)
    {
      arcs += " and " + std::to_string(unmatched.size() - 10) + " more";
    }
    result.warnings.push_back((unmatched.size() == 1 ? "arc " : "arcs ") + arcs +
      ": no contour at the representative level is bounded by exactly the arc's loops");
  }
}

} // namespace

bool cell_contour_tree(const TetMesh& mesh, const std::vector<double>& f,
  CellContourTree& result, std::string& message)
{
  TetTopology topology;
  tet_topology(mesh.tets, topology);
  return cell_contour_tree(mesh, topology, f, result, message);
}

bool cell_contour_tree(const TetMesh& mesh, const TetTopology& topology,
  const std::vector<double>& f, CellContourTree& result, std::string& message)
{
  result = CellContourTree();
  message.clear();
  const int V = static_cast<int>(mesh.points.size());
  if (static_cast<int>(f.size()) != V || static_cast<int>(mesh.seed.size()) != V ||
    static_cast<int>(mesh.curveLoop.size()) != V)
  {
    message = "indicator, seed and curve-loop arrays need one value per mesh vertex";
    return false;
  }

  // 1. Contract boundary regions.
  int nodes = 0;
  std::vector<std::array<int, 2>> edges;
  if (!contract_boundary_regions(mesh, topology, f, result, nodes, edges, message))
  {
    return false;
  }

  // 2. The contour tree.
  if (!contour_tree(nodes, edges, result.nodeValue, result.tree, message))
  {
    message = "contour tree: " + message;
    return false;
  }
  count_interior_extrema(nodes, result);

  // 3. Regions next to each loop, and the arcs on the path between them.
  if (!find_regions_next_to_loops(mesh, topology, result, message))
  {
    return false;
  }
  std::vector<std::vector<int>> arcLoops;
  if (!collect_loops_of_arcs(mesh.loopCount, result, arcLoops, message))
  {
    return false;
  }

  // 4. Cut arcs where the contour's Euler characteristic changes.
  std::vector<int> eulerChangeAtUpper;
  cut_arcs_at_euler_changes(mesh, nodes, arcLoops, result, eulerChangeAtUpper);

  // 5. Genus of each stretch at its representative level, one extraction per distinct level.
  measure_genus_per_level(mesh, topology, eulerChangeAtUpper, result);
  return true;
}

} // namespace tcr
