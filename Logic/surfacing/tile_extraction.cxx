// Marching tetrahedra with snapping (paper Sec. 6). One pass per contour:
//  1. extract_level_set at the contour's symbolic level labels every crossed edge with its
//     level-set component; the contour's components are those whose loops equal its loops
//     (select_contour_components).
//  2. Every crossed edge of those components gets one tile vertex, created on first use: the
//     curve end of a boundary edge with exactly one end on a section curve (snapping), else the
//     linear interpolation of the level along the edge (ContourExtraction::tile_vertex).
//  3. Every tetrahedron whose crossed edges belong to the contour gets its 1 or 2 triangles
//     (ContourExtraction::cut_selected_tetrahedra).
//
// Orientation without geometry: for a positively oriented tetrahedron (v0, v1, v2, v3), the
// faces opposite v0..v3 are outward as (1 2 3), (0 3 2), (0 1 3), (0 2 1). With one vertex s
// above the level, the cut triangle on the edges from s, taken in the order of the outward face
// opposite s, has the normal of that face: away from s, from inside to outside. With two above
// (a, b) and two below (c, d), (a, b, c, d) an even permutation, the quadrilateral
// (ac, ad, bd, bc) is outward (checked on the reference tetrahedron; TestTileExtraction checks
// every case against the gradient). Being combinatorial, this holds for slivers too.
//
// Why clamp to [delta, 1 - delta]: representative levels may equal a vertex value, the tie
// being broken symbolically (contour_topology.h). Unclamped, every crossed edge at that vertex
// would put its contour vertex on it, making zero-area triangles that are not snapping's and that
// the glue step would have to collapse; clamping keeps them distinct and moves them by at most
// delta of an edge.
#include "surfacing/tile_extraction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace tcr
{

namespace
{
const int kOpposite[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

bool is_even_permutation(const std::array<int, 4>& p)
{
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      inversions += p[i] > p[j] ? 1 : 0;
    }
  }
  return inversions % 2 == 0;
}

double squared_distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

int edge_index(const TetTopology& topology, int a, int b)
{
  const std::array<int, 2> key = { std::min(a, b), std::max(a, b) };
  const auto it = std::lower_bound(topology.edges.begin(), topology.edges.end(), key);
  return (it != topology.edges.end() && *it == key) ? static_cast<int>(it - topology.edges.begin())
                                                    : -1;
}

/// Pass 1, which part of the level set is the contour: marks the components whose loops are
/// the contour's. Sets error and returns false when there is none.
bool select_contour_components(const LevelSet& levelSet,
  const TilingContour& contour,
  int contourIndex,
  int cell,
  std::vector<char>& selected,
  std::string& error)
{
  selected.assign(levelSet.components.size(), 0);
  int selectedCount = 0;
  for (std::size_t c = 0; c < levelSet.components.size(); ++c)
  {
    if (levelSet.components[c].loops == contour.loops)
    {
      selected[c] = 1;
      ++selectedCount;
    }
  }
  if (selectedCount == 0)
  {
    std::string loops;
    for (int l : contour.loops)
    {
      loops += (loops.empty() ? "" : " ") + std::to_string(l);
    }
    error = "cell " + std::to_string(cell) + ", contour " + std::to_string(contourIndex) +
            ": no level-set component at level " + std::to_string(contour.level.value) +
            " is bounded by exactly loops {" + loops + "}";
    return false;
  }
  return true;
}

// The state of one contour's extraction (passes 2 and 3): its inputs, the tile it adds to, and
// the tile vertex of each crossed mesh edge and of each snapped boundary vertex.
struct ContourExtraction
{
  const TetMesh& mesh;
  const TetTopology& topology;
  const std::vector<int>& nodeOfVertex; // CellContourTree::nodeOfVertex
  const std::vector<double>& nodeValue; // CellContourTree::nodeValue, or blended values
  const TilingContour& contour;
  int contourIndex;
  const TileExtractionOptions& options;
  Tile& tile;
  // Tile vertex of each mesh edge, and of each snapped boundary vertex (shared by all contours
  // of the tile, so one curve vertex is one tile vertex).
  std::unordered_map<int, int> vertexOfEdge;
  std::unordered_map<int, int> vertexOfBoundaryVertex;

  /// The function value of mesh vertex v.
  double value(int v) const { return nodeValue[nodeOfVertex[v]]; }
  /// Whether mesh vertex v is above the contour's symbolic level.
  bool above(int v) const
  {
    const int n = nodeOfVertex[v];
    const double x = nodeValue[n];
    return x > contour.level.value || (x == contour.level.value && n > contour.level.tieBreak);
  }
  /// Whether mesh vertex v is a boundary vertex on a section curve (a snapping target).
  bool on_curve(int v) const { return v < mesh.boundaryVertexCount && mesh.curveLoop[v] >= 0; }

  /// Finds the snapped vertices the tile's earlier contours made, so that they are shared.
  void index_snapped_vertices();
  /// Pass 2: the tile vertex of crossed mesh edge e, created on first use.
  int tile_vertex(int e);
  /// Appends triangle (p, q, r) cut from tetrahedron t to the tile.
  void add_triangle(int t, int p, int q, int r);
  /// Pass 3: the triangles of every tetrahedron that the contour crosses.
  void cut_selected_tetrahedra(const LevelSet& levelSet, const std::vector<char>& selected);
};

void ContourExtraction::index_snapped_vertices()
{
  for (std::size_t i = 0; i < tile.points.size(); ++i)
  {
    if (tile.vertexBoundaryVertex[i] >= 0)
    {
      vertexOfBoundaryVertex[tile.vertexBoundaryVertex[i]] = static_cast<int>(i);
    }
  }
}

// A snapped vertex is the curve end of a boundary edge with exactly one end on a section
// curve; any other crossing is interpolated, clamped to [delta, 1 - delta] along the edge.
int ContourExtraction::tile_vertex(int e)
{
  const auto found = vertexOfEdge.find(e);
  if (found != vertexOfEdge.end())
  {
    return found->second;
  }
  const int a = topology.edges[e][0], b = topology.edges[e][1];
  int id = -1;
  if (options.snap && topology.boundaryEdge[e])
  {
    const bool ca = on_curve(a), cb = on_curve(b);
    if (ca != cb)
    {
      const int s = ca ? a : b;
      const auto snapped = vertexOfBoundaryVertex.find(s);
      if (snapped != vertexOfBoundaryVertex.end())
      {
        id = snapped->second;
      }
      else
      {
        id = static_cast<int>(tile.points.size());
        tile.points.push_back(mesh.points[s]);
        tile.vertexEdge.push_back(-1);
        tile.vertexBoundaryVertex.push_back(s);
        tile.vertexContour.push_back(contourIndex);
        tile.vertexCurveEnd.push_back(-1);
        vertexOfBoundaryVertex[s] = id;
      }
    }
    else
    {
      ++tile.unsnappedBoundaryCrossings;
    }
  }
  if (id < 0)
  {
    const double fa = value(a), fb = value(b);
    double t = fb != fa ? (contour.level.value - fa) / (fb - fa) : 0.5;
    t = std::min(std::max(t, options.delta), 1.0 - options.delta);
    const auto& pa = mesh.points[a];
    const auto& pb = mesh.points[b];
    id = static_cast<int>(tile.points.size());
    tile.points.push_back(
      { pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2]) });
    tile.vertexEdge.push_back(e);
    tile.vertexBoundaryVertex.push_back(-1);
    tile.vertexContour.push_back(contourIndex);
    tile.vertexCurveEnd.push_back(on_curve(a) != on_curve(b) ? (on_curve(a) ? a : b) : -1);
  }
  vertexOfEdge[e] = id;
  return id;
}

void ContourExtraction::add_triangle(int t, int p, int q, int r)
{
  tile.triangles.push_back({ p, q, r });
  tile.triangleContour.push_back(contourIndex);
  tile.triangleTet.push_back(t);
}

// One triangle for one vertex on one side, the quadrilateral split along its shorter diagonal
// for two on each side; oriented as the header comment explains.
void ContourExtraction::cut_selected_tetrahedra(const LevelSet& levelSet,
  const std::vector<char>& selected)
{
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const auto& v = mesh.tets[t];
    std::array<char, 4> up;
    int upCount = 0;
    for (int i = 0; i < 4; ++i)
    {
      up[i] = above(v[i]) ? 1 : 0;
      upCount += up[i];
    }
    if (upCount == 0 || upCount == 4)
    {
      continue;
    }
    // All crossed edges of a tetrahedron lie in one component (they are joined through it).
    const auto upEnd = std::find(up.begin(), up.end(), 1) - up.begin();
    const auto downEnd = std::find(up.begin(), up.end(), 0) - up.begin();
    const int first = edge_index(topology, v[upEnd], v[downEnd]);
    const int component = first >= 0 ? levelSet.componentOfEdge[first] : -1;
    if (component < 0 || !selected[component])
    {
      continue;
    }
    const auto cut = [&](int i, int j) { return tile_vertex(edge_index(topology, v[i], v[j])); };
    const int ti = static_cast<int>(t);
    if (upCount == 1 || upCount == 3)
    {
      const char lonely = upCount == 1 ? 1 : 0;
      const int s = static_cast<int>(std::find(up.begin(), up.end(), lonely) - up.begin());
      const int x = cut(s, kOpposite[s][0]), y = cut(s, kOpposite[s][1]);
      const int z = cut(s, kOpposite[s][2]);
      if (upCount == 1)
      {
        add_triangle(ti, x, y, z);
      }
      else
      {
        add_triangle(ti, x, z, y);
      }
      continue;
    }
    std::array<int, 4> p; // a, b above; c, d below; (a, b, c, d) even
    int na = 0, nc = 2;
    for (int i = 0; i < 4; ++i)
    {
      p[up[i] ? na++ : nc++] = i;
    }
    if (!is_even_permutation(p))
    {
      std::swap(p[2], p[3]);
    }
    const int ac = cut(p[0], p[2]), ad = cut(p[0], p[3]), bd = cut(p[1], p[3]);
    const int bc = cut(p[1], p[2]);
    if (squared_distance(tile.points[ac], tile.points[bd]) <=
        squared_distance(tile.points[ad], tile.points[bc]))
    {
      add_triangle(ti, ac, ad, bd);
      add_triangle(ti, ac, bd, bc);
    }
    else
    {
      add_triangle(ti, ac, ad, bc);
      add_triangle(ti, ad, bd, bc);
    }
  }
}

// The Euler characteristic and boundary curves of each level-set component a contour is made
// of, sorted: its topology as the exploration measured it (combinatorial, before snapping).
using ComponentShapes = std::vector<std::array<int, 2>>;

// extract_contour on node values that may differ from the tree's (the blended levels);
// `shapes`, when given, receives the contour's ComponentShapes.
bool extract_contour_from(const TetMesh& mesh,
  const TetTopology& topology,
  const std::vector<int>& nodeOfVertex,
  const std::vector<double>& nodeValue,
  const TilingContour& contour,
  int contourIndex,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error,
  ComponentShapes* shapes = nullptr)
{
  LevelSet levelSet;
  extract_level_set(mesh, topology, nodeOfVertex, nodeValue, contour.level, levelSet);
  std::vector<char> selected;
  if (!select_contour_components(levelSet, contour, contourIndex, tile.cell, selected, error))
  {
    return false;
  }
  if (shapes)
  {
    shapes->clear();
    for (std::size_t c = 0; c < selected.size(); ++c)
    {
      if (selected[c])
      {
        shapes->push_back({ levelSet.components[c].euler(), levelSet.components[c].boundaryCurves });
      }
    }
    std::sort(shapes->begin(), shapes->end());
  }

  ContourExtraction extraction{ mesh, topology, nodeOfVertex, nodeValue, contour, contourIndex,
    options, tile, {}, {} };
  extraction.index_snapped_vertices();
  extraction.cut_selected_tetrahedra(levelSet, selected);
  return true;
}

// psi of TileExtractionOptions::blendInset for every mesh vertex: the distance below the
// cell's boundary planes (the cell is convex: the nearest of its face planes), over
// `depthFraction` of the largest; 0 on the boundary vertices, at most 1.
std::vector<double> boundary_depth(const TetMesh& mesh, double depthFraction)
{
  // The face planes, each once (boundary triangles of one face share its plane; two faces of a
  // convex cell never share an outward normal, so the normal alone tells them apart).
  std::vector<std::array<double, 4>> planes;
  for (const auto& t : mesh.boundaryTriangles)
  {
    const auto& a = mesh.points[t[0]];
    const auto& b = mesh.points[t[1]];
    const auto& c = mesh.points[t[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double sides = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) *
      (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
    if (!(length > 1e-8 * sides))
    {
      continue; // a sliver's normal is rounding: its plane could cut the cell
    }
    const std::array<double, 4> plane = { n[0] / length, n[1] / length, n[2] / length,
      (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / length };
    const bool known = std::any_of(planes.begin(), planes.end(), [&](const std::array<double, 4>& q) {
      return plane[0] * q[0] + plane[1] * q[1] + plane[2] * q[2] > 1.0 - 1e-9;
    });
    if (!known)
    {
      planes.push_back(plane);
    }
  }
  std::vector<double> depth(mesh.points.size(), 0.0);
  double deepest = 0.0;
  for (std::size_t v = static_cast<std::size_t>(mesh.boundaryVertexCount); v < depth.size(); ++v)
  {
    const auto& x = mesh.points[v];
    double d = std::numeric_limits<double>::infinity();
    for (const auto& q : planes)
    {
      d = std::min(d, q[3] - (q[0] * x[0] + q[1] * x[1] + q[2] * x[2])); // outward normals
    }
    depth[v] = std::isfinite(d) ? std::max(0.0, d) : 0.0;
    deepest = std::max(deepest, depth[v]);
  }
  const double full = depthFraction * deepest;
  for (double& d : depth)
  {
    d = full > 0.0 ? std::min(1.0, d / full) : 0.0;
  }
  return depth;
}

bool spans_half(const SymbolicLevel& level)
{
  const SymbolicLevel half;
  return level.value == half.value && level.tieBreak == half.tieBreak;
}

// The tile again at the blended levels (TileExtractionOptions::blendInset); false when a
// contour is not found there or its components differ from `plainShapes` (per contour) in
// number, Euler characteristic or boundary curves.
bool extract_blended_tile(const CellExploration& exploration,
  const TetTopology& topology,
  const CellCandidate& candidate,
  const TileExtractionOptions& options,
  const Tile& plain,
  const std::vector<ComponentShapes>& plainShapes,
  Tile& blended)
{
  const TetMesh& mesh = exploration.mesh;
  const CellContourTree& tree = exploration.contourTree;
  const std::vector<double> psi = boundary_depth(mesh, options.blendDepth);
  blended = Tile();
  blended.cell = plain.cell;
  blended.contourEuler = plain.contourEuler;
  std::vector<double> values; // blended node values (contours at 0.5 use the tree's own)
  for (std::size_t k = 0; k < candidate.contours.size(); ++k)
  {
    TilingContour contour = candidate.contours[k];
    const bool blend = !spans_half(contour.level);
    if (blend)
    {
      if (contour.topology < 0 || contour.topology >= static_cast<int>(tree.topologies.size()))
      {
        return false; // no stretch to blend within: the paper's levels
      }
      if (values.empty())
      {
        values = tree.nodeValue; // region nodes keep theirs; every interior node is set below
      }
      const ContourTopology& stretch = tree.topologies[contour.topology];
      const double inset = options.blendInset * (stretch.high - stretch.low);
      const double level = stretch.high < 0.5 ? stretch.high - inset : stretch.low + inset;
      for (std::size_t v = static_cast<std::size_t>(mesh.boundaryVertexCount); v < psi.size(); ++v)
      {
        const int n = tree.nodeOfVertex[v];
        if (n >= tree.regionCount)
        {
          values[n] = tree.nodeValue[n] - (level - 0.5) * psi[v];
        }
      }
      contour.level = SymbolicLevel();
    }
    std::string error;
    ComponentShapes shapes;
    if (!extract_contour_from(mesh, topology, tree.nodeOfVertex, blend ? values : tree.nodeValue,
          contour, static_cast<int>(k), options, blended, error, &shapes) ||
      shapes != plainShapes[k])
    {
      return false;
    }
  }
  return true;
}

} // namespace

bool extract_contour(const TetMesh& mesh,
  const TetTopology& topology,
  const CellContourTree& tree,
  const TilingContour& contour,
  int contourIndex,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error)
{
  return extract_contour_from(mesh, topology, tree.nodeOfVertex, tree.nodeValue, contour,
    contourIndex, options, tile, error);
}

bool extract_tile(const CellExploration& exploration,
  const TetTopology& topology,
  const CellCandidate& candidate,
  int cell,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error)
{
  tile = Tile();
  tile.cell = cell;
  std::vector<ComponentShapes> shapes(candidate.contours.size());
  for (std::size_t k = 0; k < candidate.contours.size(); ++k)
  {
    const TilingContour& contour = candidate.contours[k];
    tile.contourEuler.push_back(2 - 2 * contour.genus - static_cast<int>(contour.loops.size()));
    if (!extract_contour_from(exploration.mesh, topology, exploration.contourTree.nodeOfVertex,
          exploration.contourTree.nodeValue, contour, static_cast<int>(k), options, tile, error,
          &shapes[k]))
    {
      return false;
    }
  }
  // Only contours between two or more loops pinch (a tube's neck); a one-loop cap just inside
  // its end nearly touches another contour instead, and lowering its level swelled the thin
  // walls of a cup (volume overlap 0.72 -> 0.66). A tile with such a cap keeps the plain
  // levels altogether, so that all its contours stay level sets of one blended family.
  const auto offHalf = [](const TilingContour& c) { return !spans_half(c.level); };
  if (options.blendInset > 0.0 &&
    std::any_of(candidate.contours.begin(), candidate.contours.end(), offHalf) &&
    std::none_of(candidate.contours.begin(), candidate.contours.end(),
      [&](const TilingContour& c) { return offHalf(c) && c.loops.size() < 2; }))
  {
    Tile blended;
    if (extract_blended_tile(exploration, topology, candidate, options, tile, shapes, blended))
    {
      tile = std::move(blended);
      tile.levels = Tile::Levels::Blended;
    }
    else
    {
      tile.levels = Tile::Levels::Refused;
    }
  }
  return true;
}

bool extract_tile(const CellExploration& exploration,
  const CellCandidate& candidate,
  int cell,
  const TileExtractionOptions& options,
  Tile& tile,
  std::string& error)
{
  if (exploration.topology.tetEdges.size() == exploration.mesh.tets.size() && !exploration.mesh.tets.empty())
  {
    return extract_tile(exploration, exploration.topology, candidate, cell, options, tile, error);
  }
  TetTopology topology; // an exploration made without explore_cell
  tet_topology(exploration.mesh.tets, topology);
  return extract_tile(exploration, topology, candidate, cell, options, tile, error);
}

} // namespace tcr
