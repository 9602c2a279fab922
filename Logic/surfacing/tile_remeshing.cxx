// Tile-by-tile isotropic remeshing (see tile_remeshing.h).
//
// Why CGAL's isotropic_remeshing: its splits, collapses and flips have exactly the constraints
// we need (constrained vertices untouched, protected edges neither split nor collapsed,
// collapses guarded by the link condition so the topology cannot change). Its tangential
// relaxation is switched off (number_of_relaxation_steps 0; CGAL 5.5's faulted on two
// reconstructed surfaces, tangential_relaxation.h replaces it), and so is its projection (onto
// the input surface, on which the splits already lie).
#include "surfacing/tile_remeshing.h"
#include "core/edge_key.h"
#include "core/union_find.h"
#include "surfacing/delaunay_flips.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <vtkSMPTools.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <numeric>
#include <unordered_map>

namespace tcr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using VertexIndex = Mesh::Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;

} // namespace

bool TileRemesher::build(
  const TriangleSurface& surface, const std::vector<char>& fixed, const std::vector<int>& tile)
{
  const int nv = static_cast<int>(surface.points.size());
  const int nf = static_cast<int>(surface.triangles.size());
  Input.clear();
  Pieces.clear();
  BuiltVertices = nv;
  if (static_cast<int>(fixed.size()) != nv || static_cast<int>(tile.size()) != nf)
  {
    return false;
  }
  int tiles = 0;
  for (const int t : tile)
  {
    if (t < 0)
    {
      return false;
    }
    tiles = std::max(tiles, t + 1);
  }
  for (const std::array<int, 3>& tri : surface.triangles)
  {
    for (const int v : tri)
    {
      if (v < 0 || v >= nv)
      {
        return false;
      }
    }
  }
  // Two corners at a vertex are one local vertex when their triangles, of one tile, share an
  // edge at it: the corners (3 f + k) of a fan end up in one set, separate fans stay apart.
  std::vector<int> corner(3 * static_cast<std::size_t>(nf));
  std::iota(corner.begin(), corner.end(), 0);
  std::unordered_map<std::uint64_t, int> firstSide; // edge -> 3 f + k of its first side
  firstSide.reserve(static_cast<std::size_t>(nf) * 2);
  for (int f = 0; f < nf; ++f)
  {
    const std::array<int, 3>& tri = surface.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const auto found = firstSide.emplace(edge_key(tri[k], tri[(k + 1) % 3]), 3 * f + k);
      const int g = found.first->second / 3;
      if (found.second || tile[g] != tile[f])
      {
        continue;
      }
      for (const int v : { tri[k], tri[(k + 1) % 3] })
      {
        const std::array<int, 3>& other = surface.triangles[g];
        const int j = other[0] == v ? 0 : (other[1] == v ? 1 : 2);
        corner[find_root(corner, 3 * f + (tri[0] == v ? 0 : (tri[1] == v ? 1 : 2)))] =
          find_root(corner, 3 * g + j);
      }
    }
  }
  Input.resize(tiles);
  std::vector<int> localOf(3 * static_cast<std::size_t>(nf), -1); // corner root -> local vertex
  for (int f = 0; f < nf; ++f)
  {
    Piece& piece = Input[tile[f]];
    piece.faces.push_back(f);
    std::array<int, 3> local;
    for (int k = 0; k < 3; ++k)
    {
      int& l = localOf[find_root(corner, 3 * f + k)];
      if (l < 0)
      {
        const int v = surface.triangles[f][k];
        l = static_cast<int>(piece.points.size());
        piece.points.push_back(surface.points[v]);
        piece.origin.push_back(v);
        piece.fixed.push_back(fixed[v]);
      }
      local[k] = l;
    }
    piece.triangles.push_back(local);
  }
  Pieces = Input;
  return true;
}

bool TileRemesher::Remesh(Piece& piece, const std::vector<char>& excludedFaces, double target,
  int iterations, const DelaunayFlipOptions& flips)
{
  try
  {
    Mesh mesh;
    for (const Eigen::Vector3d& p : piece.points)
    {
      mesh.add_vertex(Point3(p.x(), p.y(), p.z()));
    }
    for (const std::array<int, 3>& t : piece.triangles)
    {
      if (mesh.add_face(VertexIndex(t[0]), VertexIndex(t[1]), VertexIndex(t[2])) == Mesh::null_face())
      {
        return false;
      }
    }
    auto origin = mesh.add_property_map<VertexIndex, int>("v:origin", -1).first;
    auto fixed = mesh.add_property_map<VertexIndex, char>("v:fixed", 0).first;
    auto locked = mesh.add_property_map<VertexIndex, bool>("v:locked", false).first;
    auto constrained = mesh.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
    auto kept = mesh.add_property_map<Mesh::Face_index, char>("f:excluded", 0).first;
    for (VertexIndex v : mesh.vertices())
    {
      origin[v] = piece.origin[v.idx()];
      fixed[v] = piece.fixed[v.idx()];
      // The tile's border is where it meets other tiles: held like a curve.
      locked[v] = piece.fixed[v.idx()] || mesh.is_border(v);
    }
    std::vector<Mesh::Face_index> range;
    for (Mesh::Face_index f : mesh.faces())
    {
      if (!excludedFaces[f.idx()])
      {
        range.push_back(f);
        continue;
      }
      kept[f] = 1; // never split (its edges are constrained), so the mark stays its own
      for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        locked[v] = true; // an excluded face keeps its shape
      }
    }
    for (Mesh::Edge_index e : mesh.edges())
    {
      const Mesh::Halfedge_index h = mesh.halfedge(e);
      const Mesh::Face_index f = mesh.face(h), g = mesh.face(mesh.opposite(h));
      constrained[e] = f == Mesh::null_face() || g == Mesh::null_face() ||
        excludedFaces[f.idx()] != excludedFaces[g.idx()];
    }
    if (range.empty())
    {
      return true;
    }
    PMP::isotropic_remeshing(range, target, mesh,
      PMP::parameters::number_of_iterations(iterations)
        .vertex_is_constrained_map(locked)
        .edge_is_constrained_map(constrained)
        .protect_constraints(true)
        .number_of_relaxation_steps(0)
        .do_project(false));
    mesh.collect_garbage();
    Piece out;
    out.faces = std::move(piece.faces);
    for (VertexIndex v : mesh.vertices())
    {
      const Point3& p = mesh.point(v);
      out.points.emplace_back(p.x(), p.y(), p.z());
      out.origin.push_back(origin[v]);
      out.fixed.push_back(fixed[v]);
    }
    std::vector<char> frozen;
    for (Mesh::Face_index f : mesh.faces())
    {
      std::array<int, 3> t;
      int k = 0;
      for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        t[k++] = static_cast<int>(v.idx());
      }
      out.triangles.push_back(t);
      frozen.push_back(kept[f]);
    }
    // CGAL's valence flips leave caps along the held border (delaunay_flips.h); the border
    // edges are in one triangle of the tile, so they are never flipped.
    flip_to_delaunay(out.points, out.triangles, frozen, {}, flips, out.flips);
    piece = std::move(out);
    return true;
  }
  catch (const std::exception&)
  {
    return false; // the caller keeps its own copy of the tile
  }
}

void TileRemesher::remesh(const std::vector<int>& tiles, const std::vector<char>& excluded,
  double targetEdgeLength, int iterations, TileRemeshReport& report)
{
  report = TileRemeshReport();
  std::vector<int> order;
  for (const int t : tiles)
  {
    if (t >= 0 && t < tile_count())
    {
      order.push_back(t);
    }
  }
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end()), order.end());
  // Largest tiles first, so that the last ones to start are small (the threads finish
  // together); the results do not depend on the order.
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return Input[a].faces.size() > Input[b].faces.size(); });
  std::vector<char> failed(order.size(), 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(order.size()), 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType i = first; i < last; ++i)
    {
      const Piece& input = Input[order[i]];
      std::vector<char> excludedFaces(input.faces.size(), 0);
      for (std::size_t f = 0; f < input.faces.size(); ++f)
      {
        excludedFaces[f] = input.faces[f] < static_cast<int>(excluded.size()) && excluded[input.faces[f]];
      }
      Piece piece = input;
      failed[i] =
        Remesh(piece, excludedFaces, targetEdgeLength, std::max(1, iterations), Flips) ? 0 : 1;
      Pieces[order[i]] = failed[i] ? input : std::move(piece);
    }
  });
  report.tilesRemeshed = static_cast<int>(order.size());
  report.tilesFailed = static_cast<int>(std::count(failed.begin(), failed.end(), 1));
}

DelaunayFlipReport TileRemesher::flips() const
{
  DelaunayFlipReport sum;
  for (const Piece& piece : Pieces)
  {
    sum.flips += piece.flips.flips;
    sum.capsFlipped += piece.flips.capsFlipped;
    sum.passes = std::max(sum.passes, piece.flips.passes);
  }
  return sum;
}

void TileRemesher::assemble(
  TriangleSurface& surface, std::vector<char>& fixed, std::vector<int>& tile) const
{
  surface = TriangleSurface();
  fixed.clear();
  tile.clear();
  std::vector<int> index(BuiltVertices, -1); // built vertex -> assembled vertex
  for (int t = 0; t < tile_count(); ++t)
  {
    const Piece& piece = Pieces[t];
    std::vector<int> local(piece.points.size());
    for (std::size_t v = 0; v < piece.points.size(); ++v)
    {
      const int o = piece.origin[v];
      if (o >= 0 && index[o] >= 0)
      {
        local[v] = index[o]; // a curve vertex met in an earlier tile (or another fan)
        continue;
      }
      local[v] = static_cast<int>(surface.points.size());
      surface.points.push_back(piece.points[v]);
      fixed.push_back(piece.fixed[v]);
      if (o >= 0)
      {
        index[o] = local[v];
      }
    }
    for (const std::array<int, 3>& tri : piece.triangles)
    {
      surface.triangles.push_back({ local[tri[0]], local[tri[1]], local[tri[2]] });
      tile.push_back(t);
    }
  }
}

} // namespace tcr
