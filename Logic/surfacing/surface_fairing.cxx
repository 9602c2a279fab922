// Refinement and fairing with the curves fixed (see surface_fairing.h for the iteration).
//
// The working mesh is a CGAL::Surface_mesh with these properties: "v:fixed" (curve vertices),
// "v:fixedPoint" (their input coordinates), "e:constrained" (edges
// between two fixed vertices, recomputed before each remeshing pass since flips can create new
// ones) and "f:patch" (index of the face's (cell, contour) tile). CGAL gives faces made by
// splits the patch of the face they were cut from, so the per-triangle origin survives
// refinement. Patch borders are curve edges (a tile meets another tile only along the curves),
// so the patch map adds no constraint of its own.
//
// Every moving step (relaxation, flow, Taubin pair, CGAL smoothing) is computed as a proposal
// of new positions on the plain arrays, repaired locally
// (repair_step_defects) and then written back. Remeshing changes the connectivity, so it cannot
// be repaired vertex by vertex: it runs tile by tile (tile_remeshing.h), and the tiles near an
// intersection it made are remeshed again with the faces there left out; only a change of
// topology (which has no place to point at) undoes the whole pass.
#include "surfacing/surface_fairing.h"
#include "core/edge_key.h"
#include "surfacing/curve_band.h"

#include "surfacing/intersection_tester.h"
#include "surfacing/surface_diffusion_flow.h"
#include "surfacing/tangential_relaxation.h"
#include "surfacing/tile_remeshing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Surface_mesh.h>
#if !defined(CGAL_EIGEN3_ENABLED)
#define CGAL_EIGEN3_ENABLED // Eigen is a public dependency of the module; smooth_shape needs it
#endif
#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <Eigen/Geometry>

#include <vtkSMPTools.h>

#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace tcr
{

const char* to_string(FairingSmoothing smoothing)
{
  switch (smoothing)
  {
    case FairingSmoothing::None:
      return "none";
    case FairingSmoothing::SurfaceDiffusion:
      return "diffusion";
    case FairingSmoothing::Taubin:
      return "taubin";
    case FairingSmoothing::MeanCurvatureFlow:
      return "flow";
    case FairingSmoothing::Fair:
      return "fair";
  }
  return "none";
}

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using VertexIndex = Mesh::Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;

struct WorkMesh
{
  Mesh mesh;
  Mesh::Property_map<VertexIndex, bool> fixed;
  Mesh::Property_map<VertexIndex, Point3> fixedPoint;
  Mesh::Property_map<Mesh::Edge_index, bool> constrained;
  Mesh::Property_map<Mesh::Face_index, int> patch;

  void attach()
  {
    fixed = mesh.add_property_map<VertexIndex, bool>("v:fixed", false).first;
    fixedPoint = mesh.add_property_map<VertexIndex, Point3>("v:fixedPoint", Point3()).first;
    constrained = mesh.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
    patch = mesh.add_property_map<Mesh::Face_index, int>("f:patch", -1).first;
  }
  WorkMesh() = default;
  WorkMesh(const WorkMesh& other)
    : mesh(other.mesh)
  {
    attach();
  }
  WorkMesh& operator=(const WorkMesh& other)
  {
    mesh = other.mesh;
    attach();
    return *this;
  }
};

// A curve edge joins two fixed vertices and separates two tiles: tiles meet only along the
// curves, so a chord between two curve vertices inside one tile is not one (and stays free to
// flip).
void mark_constraints(WorkMesh& w)
{
  for (Mesh::Edge_index e : w.mesh.edges())
  {
    const Mesh::Halfedge_index h = w.mesh.halfedge(e);
    const Mesh::Face_index f = w.mesh.face(h), g = w.mesh.face(w.mesh.opposite(h));
    w.constrained[e] = w.fixed[w.mesh.vertex(e, 0)] && w.fixed[w.mesh.vertex(e, 1)] &&
      (f == Mesh::null_face() || g == Mesh::null_face() || w.patch[f] != w.patch[g]);
  }
}

// The face of `h` (a triangle with one edge split at target(h)) cut into two from that vertex
// to its opposite corner; both halves keep the face's tile.
void split_face_at(WorkMesh& w, Mesh::Halfedge_index from, Mesh::Halfedge_index to)
{
  const int tile = w.patch[w.mesh.face(from)];
  const Mesh::Halfedge_index cut = CGAL::Euler::split_face(from, to, w.mesh);
  w.patch[w.mesh.face(cut)] = tile;
  w.patch[w.mesh.face(w.mesh.opposite(cut))] = tile;
}

// Splits every curve edge longer than `maxLength` into equal pieces, each new vertex on the
// segment and fixed like the curve's own. isotropic_remeshing requires protected edges no
// longer than 4/3 of its target; around longer ones its triangles are needles. Returns the
// number of vertices inserted.
int split_long_curve_edges(WorkMesh& w, double maxLength)
{
  mark_constraints(w);
  std::vector<Mesh::Halfedge_index> longEdges;
  for (Mesh::Edge_index e : w.mesh.edges())
  {
    if (w.constrained[e] &&
      CGAL::squared_distance(w.mesh.point(w.mesh.vertex(e, 0)), w.mesh.point(w.mesh.vertex(e, 1))) >
        maxLength * maxLength)
    {
      longEdges.push_back(w.mesh.halfedge(e));
    }
  }
  int inserted = 0;
  for (const Mesh::Halfedge_index h : longEdges)
  {
    const Point3 a = w.mesh.point(w.mesh.source(h));
    const Point3 b = w.mesh.point(w.mesh.target(h));
    const int pieces = static_cast<int>(std::ceil(std::sqrt(CGAL::squared_distance(a, b)) / maxLength));
    for (int i = 1; i < pieces; ++i)
    {
      // split_edge leaves h running from the new vertex to b, so h is split again next.
      const Mesh::Halfedge_index piece = CGAL::Euler::split_edge(h, w.mesh);
      const VertexIndex v = w.mesh.target(piece);
      const double t = static_cast<double>(i) / pieces;
      w.mesh.point(v) = Point3(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()),
        a.z() + t * (b.z() - a.z()));
      w.fixed[v] = true;
      w.fixedPoint[v] = w.mesh.point(v);
      if (!w.mesh.is_border(piece))
      {
        split_face_at(w, piece, w.mesh.next(h));
      }
      const Mesh::Halfedge_index back = w.mesh.opposite(piece);
      if (!w.mesh.is_border(back))
      {
        split_face_at(w, w.mesh.prev(back), w.mesh.next(back));
      }
      ++inserted;
    }
  }
  mark_constraints(w);
  return inserted;
}

void restore_fixed(WorkMesh& w)
{
  for (VertexIndex v : w.mesh.vertices())
  {
    if (w.fixed[v])
    {
      w.mesh.point(v) = w.fixedPoint[v];
    }
  }
}

// `w` made anew from arrays (patch: the tile of every triangle); vertices no triangle uses are
// left out, so that the mesh has no garbage. False when a triangle cannot be added.
bool fill_work_mesh(WorkMesh& result, const TriangleSurface& s, const std::vector<char>& fixed,
  const std::vector<int>& patch, int* badTriangle = nullptr)
{
  WorkMesh w; // `result` changes only on success
  w.attach();
  std::vector<char> used(s.points.size(), 0);
  for (const std::array<int, 3>& t : s.triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  std::vector<VertexIndex> vertex(s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    if (!used[i])
    {
      continue;
    }
    const Eigen::Vector3d& p = s.points[i];
    vertex[i] = w.mesh.add_vertex(Point3(p.x(), p.y(), p.z()));
    w.fixed[vertex[i]] = i < fixed.size() && fixed[i];
    w.fixedPoint[vertex[i]] = w.mesh.point(vertex[i]);
  }
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const auto& tri = s.triangles[t];
    const Mesh::Face_index f = w.mesh.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]);
    if (f == Mesh::null_face())
    {
      if (badTriangle)
      {
        *badTriangle = static_cast<int>(t);
      }
      return false;
    }
    w.patch[f] = patch[t];
  }
  mark_constraints(w);
  result = w;
  return true;
}

// The triangles of the edges that are in more than two triangles.
std::vector<int> triangles_of_shared_edges(const TriangleSurface& s)
{
  std::vector<std::pair<std::uint64_t, int>> uses; // (edge, triangle), sorted
  uses.reserve(3 * s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const auto& tri = s.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      uses.emplace_back(edge_key(tri[k], tri[(k + 1) % 3]), static_cast<int>(t));
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<int> found;
  for (std::size_t i = 0, j = 0; i < uses.size(); i = j)
  {
    for (j = i; j < uses.size() && uses[j].first == uses[i].first; ++j)
    {
    }
    for (std::size_t k = i; j - i > 2 && k < j; ++k)
    {
      found.push_back(uses[k].second);
    }
  }
  return found;
}

// The working mesh as arrays. The mesh has no garbage (collect_garbage after every pass), so
// vertex and face indices are 0..n-1 and equal the array positions.
TriangleSurface to_surface(const WorkMesh& w)
{
  TriangleSurface s;
  s.points.reserve(w.mesh.number_of_vertices());
  for (VertexIndex v : w.mesh.vertices())
  {
    const Point3& p = w.mesh.point(v);
    s.points.emplace_back(p.x(), p.y(), p.z());
  }
  s.triangles.reserve(w.mesh.number_of_faces());
  for (Mesh::Face_index f : w.mesh.faces())
  {
    std::array<int, 3> tri;
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(w.mesh.halfedge(f), w.mesh))
    {
      tri[k++] = static_cast<int>(v.idx());
    }
    s.triangles.push_back(tri);
  }
  return s;
}

std::vector<char> fixed_flags(const WorkMesh& w)
{
  std::vector<char> flags;
  flags.reserve(w.mesh.number_of_vertices());
  for (VertexIndex v : w.mesh.vertices())
  {
    flags.push_back(w.fixed[v] ? 1 : 0);
  }
  return flags;
}

void set_points(WorkMesh& w, const std::vector<Eigen::Vector3d>& points)
{
  for (VertexIndex v : w.mesh.vertices())
  {
    const Eigen::Vector3d& p = points[v.idx()];
    w.mesh.point(v) = Point3(p.x(), p.y(), p.z());
  }
  restore_fixed(w);
}

GluedSurface to_glued(const WorkMesh& w, const std::vector<std::pair<int, int>>& tiles)
{
  GluedSurface out;
  out.surface = to_surface(w);
  out.curveVertex = fixed_flags(w);
  for (Mesh::Face_index f : w.mesh.faces())
  {
    const int p = w.patch[f];
    out.triangleCell.push_back(p >= 0 ? tiles[p].first : -1);
    out.triangleContour.push_back(p >= 0 ? tiles[p].second : -1);
  }
  return out;
}

double mean_length(const WorkMesh& w, bool constrainedOnly)
{
  double sum = 0.0;
  int n = 0;
  for (Mesh::Edge_index e : w.mesh.edges())
  {
    if (constrainedOnly && !w.constrained[e])
    {
      continue;
    }
    sum += std::sqrt(
      CGAL::squared_distance(w.mesh.point(w.mesh.vertex(e, 0)), w.mesh.point(w.mesh.vertex(e, 1))));
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

// Whether more than 1 % of the curve edges are shorter than a tenth of `meanLength` (their
// mean): marching-squares contours, on whose tiny edges long flow steps fold the surface.
bool has_needle_edges(const WorkMesh& w, double meanLength)
{
  int edges = 0, needles = 0;
  for (Mesh::Edge_index e : w.mesh.edges())
  {
    if (w.constrained[e])
    {
      ++edges;
      const double length = std::sqrt(
        CGAL::squared_distance(w.mesh.point(w.mesh.vertex(e, 0)), w.mesh.point(w.mesh.vertex(e, 1))));
      needles += length < 0.1 * meanLength ? 1 : 0;
    }
  }
  return needles > 0.01 * edges;
}

// One Taubin lambda|mu pair (umbrella weights) on the arrays.
std::vector<Eigen::Vector3d> taubin_pair(
  const TriangleSurface& s, const std::vector<char>& fixed, double lambda, double mu)
{
  std::vector<std::vector<int>> ring(s.points.size());
  for (const std::array<int, 3>& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ring[t[k]].push_back(t[(k + 1) % 3]); // each neighbour once per oriented edge
    }
  }
  std::vector<Eigen::Vector3d> p = s.points;
  for (const double factor : { lambda, mu })
  {
    std::vector<Eigen::Vector3d> next = p;
    for (std::size_t v = 0; v < p.size(); ++v)
    {
      if (fixed[v] || ring[v].empty())
      {
        continue;
      }
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int u : ring[v])
      {
        sum += p[u] - p[v];
      }
      next[v] = p[v] + factor / static_cast<double>(ring[v].size()) * sum;
    }
    p = std::move(next);
  }
  return p;
}

// "" when `r` keeps the input's topology and is well formed.
std::string topology_fault(const SurfaceReport& r, const SurfaceReport& input)
{
  if (!r.closed() || !r.manifold() || !r.oriented() || r.degenerateTriangles > 0)
  {
    return r.problem(input.genus);
  }
  if (r.components != input.components || r.genus != input.genus)
  {
    return "the topology changed: " + std::to_string(r.components) + " components of genus " +
      std::to_string(r.genus) + " instead of " + std::to_string(input.components) +
      " of genus " + std::to_string(input.genus);
  }
  return std::string();
}

using Clock = std::chrono::steady_clock;

// The checks and the quality figures of `s`, side by side (they are independent, and each is
// partly serial).
void check_and_measure(const GluedSurface& s, const SurfaceCheckOptions& checks,
  SurfaceReport& report, SurfaceQuality& quality)
{
  vtkSMPTools::For(0, 2, 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType task = first; task < last; ++task)
    {
      if (task == 0)
      {
        report = check_surface(s.surface, checks);
      }
      else
      {
        quality = measure_surface_quality(s.surface, s.curveVertex);
      }
    }
  });
}

double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The fairing of one surface: the working mesh and what happens to it.
class Fairing
{
public:
  Fairing(const FairingOptions& options, FairingReport& report, const SurfaceReport& input)
    : Options(options)
    , Report(report)
    , Input(input)
  {
  }

  WorkMesh W;
  int Pairs = 0; // intersecting pairs of W (kept up to date by remesh and apply)
  // The pairs themselves, once a test has listed them (the input's check only counts them):
  // the local repair then tests a local move where it moved only.
  std::vector<std::pair<int, int>> PairList;
  bool PairListKnown = false;

  // One refinement pass (remesh_pass says how it is undone where it breaks a check).
  void remesh(int iteration)
  {
    const Clock::time_point start = Clock::now();
    remesh_pass(iteration);
    Report.remeshSeconds += seconds_since(start);
  }

  // One refinement pass, tile by tile (tile_remeshing.h). Where it makes two triangles
  // intersect, the tiles near the intersection are remeshed again from the mesh before the
  // pass with the faces there left out, a few times, and the other tiles keep their result;
  // only a fault that cannot be placed (a change of topology) undoes the whole pass.
  void remesh_pass(int iteration)
  {
    const TriangleSurface before = to_surface(W);
    std::vector<int> tileOf;
    for (Mesh::Face_index f : W.mesh.faces())
    {
      tileOf.push_back(W.patch[f]);
    }
    TileRemesher remesher;
    remesher.set_flips(Options.flips);
    if (!remesher.build(before, fixed_flags(W), tileOf))
    {
      undone(iteration, "undone: the surface could not be split into its tiles");
      return;
    }
    std::vector<char> excluded(before.triangles.size(), 0);
    std::vector<Eigen::AlignedBox3d> trouble;
    const int skipped = guard_faces(before, Report.targetEdgeLength, excluded);
    std::vector<int> tiles(remesher.tile_count());
    std::iota(tiles.begin(), tiles.end(), 0);
    const int iterations = iteration == 0 ? std::max(1, Options.firstPassRemeshIterations) : 1;
    const double target =
      Report.targetEdgeLength * (iteration == 0 ? std::max(1.0, Options.firstPassTargetScale) : 1.0);
    if (iteration == 0 && target > Report.targetEdgeLength && Options.firstPassCurveBand > 0.0)
    {
      // A coarse pass keeps off the curves' band (curve_band.h); the next passes refine it.
      Report.firstPassBandTriangles =
        mark_curve_band(before, fixed_flags(W), Options.firstPassCurveBand * target, excluded);
    }
    std::string fault;
    int tilesFailed = 0; // tiles the remesher refused, left as they were (over the attempts)
    std::vector<int> lastTile; // the last attempt's tile of every triangle, and its pairs
    std::vector<std::pair<int, int>> lastPairs;
    bool lastKnown = false;
    for (int attempt = 0; attempt < 4; ++attempt)
    {
      if (attempt > 0)
      {
        // The tiles of the intersecting triangles and of the faces left out near them.
        const std::vector<char> was = excluded;
        exclude_near(before, trouble, 2.0 * Report.targetEdgeLength, excluded);
        bool more = false;
        for (std::size_t f = 0; f < excluded.size(); ++f)
        {
          if (excluded[f] && !was[f])
          {
            tiles.push_back(tileOf[f]);
            more = true;
          }
        }
        if (!more)
        {
          break; // the same faces left out would give the same result again
        }
      }
      TileRemeshReport pass;
      remesher.remesh(tiles, excluded, target, iterations, pass);
      tilesFailed += pass.tilesFailed;
      TriangleSurface after;
      std::vector<char> fixed;
      std::vector<int> tileAfter;
      remesher.assemble(after, fixed, tileAfter);
      SurfaceCheckOptions checks;
      checks.selfIntersections = false; // tested below, pair by pair
      fault = topology_fault(check_surface(after, checks), Input);
      std::vector<int> troubled; // triangles to keep the remesher away from
      std::vector<std::pair<int, int>> pairs;
      if (!fault.empty())
      {
        // A tile that cannot see the others may make an edge between two curve vertices that
        // another tile has already: that edge is then in four triangles, which places it.
        troubled = triangles_of_shared_edges(after);
        if (troubled.empty())
        {
          break; // nowhere to point at: undo it all
        }
      }
      else if (Options.checkSelfIntersections &&
        !(lastKnown ? pairs_after_redo(after, tileAfter, lastTile, lastPairs, tiles, remesher.tile_count(), pairs)
                    : self_intersecting_pairs(after, pairs)))
      {
        fault = "the intersection test could not run";
        break;
      }
      lastKnown = fault.empty() && Options.checkSelfIntersections;
      lastTile = tileAfter;
      lastPairs = pairs;
      if (fault.empty() && (static_cast<int>(pairs.size()) <= Pairs || !Options.checkSelfIntersections))
      {
        if (!fill_work_mesh(W, after, fixed, tileAfter))
        {
          fault = "the remeshed surface is not a mesh";
          break;
        }
        Pairs = static_cast<int>(pairs.size());
        PairList = pairs;
        PairListKnown = Options.checkSelfIntersections;
        const DelaunayFlipReport flips = remesher.flips();
        Report.remeshFlips += flips.flips;
        Report.capsFlipped += flips.capsFlipped;
        if (attempt > 0 || skipped > 0)
        {
          ++Report.remeshLocallyUndone;
        }
        if (tilesFailed > 0)
        {
          Report.warnings.push_back("fairing iteration " + std::to_string(iteration + 1) + ": " +
            std::to_string(tilesFailed) + " tiles could not be remeshed and were left as they were");
        }
        return;
      }
      if (fault.empty())
      {
        fault = std::to_string(pairs.size()) + " pairs of triangles intersect (" +
          std::to_string(Pairs) + " before)";
        for (const auto& pair : pairs)
        {
          troubled.push_back(pair.first);
          troubled.push_back(pair.second);
        }
      }
      trouble.clear();
      tiles.clear();
      for (const int t : troubled)
      {
        Eigen::AlignedBox3d box;
        for (const int v : after.triangles[t])
        {
          box.extend(after.points[v]);
        }
        trouble.push_back(box);
        tiles.push_back(tileAfter[t]);
      }
    }
    undone(iteration, "undone: " + fault);
  }

  // The intersecting pairs of `after` when only the tiles in `redone` changed since the last
  // attempt (`lastTile`, `lastPairs`): the other tiles' triangles are the same and in the same
  // order within their tile (the assembly puts the tiles in order), so their pairs carry over
  // with their new indices, and only the redone tiles' triangles are tested anew.
  static bool pairs_after_redo(const TriangleSurface& after, const std::vector<int>& tileAfter,
    const std::vector<int>& lastTile, const std::vector<std::pair<int, int>>& lastPairs,
    const std::vector<int>& redone, int tileCount, std::vector<std::pair<int, int>>& pairs)
  {
    std::vector<char> isRedone(tileCount, 0);
    for (const int t : redone)
    {
      isRedone[t] = 1;
    }
    auto starts = [tileCount](const std::vector<int>& tile) {
      std::vector<int> start(tileCount + 1, 0);
      for (const int t : tile)
      {
        ++start[t + 1];
      }
      std::partial_sum(start.begin(), start.end(), start.begin());
      return start;
    };
    const std::vector<int> oldStart = starts(lastTile), newStart = starts(tileAfter);
    std::vector<std::pair<int, int>> previous;
    for (const auto& [a, b] : lastPairs)
    {
      const int ta = lastTile[a], tb = lastTile[b];
      if (!isRedone[ta] && !isRedone[tb])
      {
        const int na = newStart[ta] + a - oldStart[ta], nb = newStart[tb] + b - oldStart[tb];
        previous.emplace_back(std::min(na, nb), std::max(na, nb));
      }
    }
    std::sort(previous.begin(), previous.end());
    std::vector<int> moved;
    for (std::size_t t = 0; t < tileAfter.size(); ++t)
    {
      if (isRedone[tileAfter[t]])
      {
        moved.push_back(static_cast<int>(t));
      }
    }
    IntersectionTester tester;
    if (!tester.build(after.points, after.triangles))
    {
      return false;
    }
    tester.pairs_after_move(moved, previous, pairs);
    return true;
  }

  // Marks the faces CGAL must not see (non-finite corners, almost no area) and two rings
  // around them; returns how many faces were bad.
  static int guard_faces(const TriangleSurface& s, double target, std::vector<char>& excluded)
  {
    const double minArea = 1e-10 * target * target;
    std::vector<char> bad(s.points.size(), 0);
    int count = 0;
    for (const std::array<int, 3>& t : s.triangles)
    {
      const Eigen::Vector3d& a = s.points[t[0]];
      const Eigen::Vector3d& b = s.points[t[1]];
      const Eigen::Vector3d& c = s.points[t[2]];
      const bool finite = a.allFinite() && b.allFinite() && c.allFinite();
      if (!finite || !(0.5 * (b - a).cross(c - a).norm() > minArea))
      {
        ++count;
        for (int v : t)
        {
          bad[v] = 1;
        }
      }
    }
    for (int ring = 0; count > 0 && ring < 2; ++ring)
    {
      std::vector<char> grown = bad;
      for (const std::array<int, 3>& t : s.triangles)
      {
        if (bad[t[0]] || bad[t[1]] || bad[t[2]])
        {
          grown[t[0]] = grown[t[1]] = grown[t[2]] = 1;
        }
      }
      bad.swap(grown);
    }
    for (std::size_t f = 0; count > 0 && f < s.triangles.size(); ++f)
    {
      const std::array<int, 3>& t = s.triangles[f];
      if (bad[t[0]] || bad[t[1]] || bad[t[2]])
      {
        excluded[f] = 1;
      }
    }
    return count;
  }

  // Marks the faces of `s` whose bounding box comes within `margin` of a box in `trouble`
  // (a grid of cells `margin` wide finds the candidates).
  static void exclude_near(const TriangleSurface& s, const std::vector<Eigen::AlignedBox3d>& trouble,
    double margin, std::vector<char>& excluded)
  {
    const double cell = std::max(margin, 1e-12);
    auto key = [cell](const Eigen::Vector3d& p) {
      return std::array<long long, 3>{ static_cast<long long>(std::floor(p.x() / cell)),
        static_cast<long long>(std::floor(p.y() / cell)), static_cast<long long>(std::floor(p.z() / cell)) };
    };
    std::vector<Eigen::AlignedBox3d> near; // the trouble boxes grown by the margin
    std::map<std::array<long long, 3>, std::vector<int>> grid;
    for (const Eigen::AlignedBox3d& box : trouble)
    {
      near.emplace_back(Eigen::Vector3d(box.min().array() - margin),
        Eigen::Vector3d(box.max().array() + margin));
      const auto a = key(near.back().min()), b = key(near.back().max());
      for (long long x = a[0]; x <= b[0]; ++x)
        for (long long y = a[1]; y <= b[1]; ++y)
          for (long long z = a[2]; z <= b[2]; ++z)
            grid[{ x, y, z }].push_back(static_cast<int>(near.size()) - 1);
    }
    for (std::size_t f = 0; f < s.triangles.size(); ++f)
    {
      Eigen::AlignedBox3d box;
      for (const int v : s.triangles[f])
      {
        box.extend(s.points[v]);
      }
      const auto a = key(box.min()), b = key(box.max());
      for (long long x = a[0]; x <= b[0] && !excluded[f]; ++x)
        for (long long y = a[1]; y <= b[1] && !excluded[f]; ++y)
          for (long long z = a[2]; z <= b[2] && !excluded[f]; ++z)
          {
            const auto it = grid.find({ x, y, z });
            for (std::size_t k = 0; it != grid.end() && k < it->second.size() && !excluded[f]; ++k)
            {
              excluded[f] = near[it->second[k]].intersects(box) ? 1 : 0;
            }
          }
    }
  }

  // Before the first refinement: Taubin pairs with umbrella weights, which need no triangle
  // shape, take the marching-tetrahedra crumple out, so that the refinement's collapses and
  // flips (and the flow's cotangent weights) work on a surface that no longer folds onto itself.
  void presmooth()
  {
    const Clock::time_point start = Clock::now();
    const TriangleSurface surface = to_surface(W);
    const std::vector<char> fixed = fixed_flags(W);
    std::vector<Eigen::Vector3d> points = surface.points;
    for (int s = 0; s < Options.presmoothingSteps; ++s)
    {
      points = taubin_pair(TriangleSurface{ points, surface.triangles }, fixed,
        Options.taubinLambda, Options.taubinMu);
      ++Report.steps;
    }
    Report.smoothSeconds += seconds_since(start);
    apply(surface, std::move(points));
  }

  // The iteration's moves: relaxation passes, then smoothing steps, chained on the arrays and
  // checked once as one move (one exact intersection test per iteration, not one per step).
  // False (with Report.stopReason) when a smoothing step could not be taken; the steps before
  // it are kept.
  bool move(int iteration)
  {
    const Clock::time_point start = Clock::now();
    const TriangleSurface surface = to_surface(W);
    const std::vector<char> fixed = fixed_flags(W);
    TriangleSurface moving = surface;
    std::string why;
    for (int r = 0; Options.remesh && r < Options.relaxationSteps; ++r)
    {
      moving.points = relax_tangentially(moving, fixed);
      ++Report.steps;
    }
    bool ok = true;
    for (int s = 0; ok && s < shape_steps(); ++s)
    {
      std::vector<Eigen::Vector3d> next;
      bool taken = false;
      ok = shape_step(moving, fixed, next, taken, why);
      if (ok && taken)
      {
        moving.points = std::move(next);
        ++Report.steps;
        ++Report.shapeSteps;
      }
    }
    for (int s = 0; ok && s < Options.smoothingSteps; ++s)
    {
      std::vector<Eigen::Vector3d> next;
      ok = smoothing_step(moving, fixed, next, why);
      if (ok)
      {
        moving.points = std::move(next);
        ++Report.steps;
      }
    }
    Report.smoothSeconds += seconds_since(start);
    if (Options.iterationHook)
    {
      Options.iterationHook(iteration, moving);
    }
    apply(surface, std::move(moving.points));
    return ok || stop(iteration, why);
  }

  // The folds of FairingOptions::unfoldRounds: rounds of umbrella steps of the free vertices of
  // folded triangles, each repaired like any move and kept only when it leaves fewer folds.
  void unfold()
  {
    const Clock::time_point start = Clock::now();
    TriangleSurface surface = to_surface(W);
    const std::vector<std::pair<int, int>> neighbours = edge_neighbours(surface);
    std::vector<int> foldVertices;
    int folds = folded_edges(surface, neighbours, foldVertices);
    Report.foldsBeforeUnfolding = folds;
    for (int round = 0; folds > 0 && round < Options.unfoldRounds; ++round)
    {
      if (Options.progress && !Options.progress(1.0))
      {
        break; // cancelled: what the rounds so far did is kept (each is a checked move)
      }
      // Each vertex of a folded triangle to the centroid of its neighbours.
      std::vector<Eigen::Vector3d> proposal = surface.points;
      std::vector<Eigen::Vector3d> sum(surface.points.size(), Eigen::Vector3d::Zero());
      std::vector<int> count(surface.points.size(), 0);
      for (const auto& t : surface.triangles)
      {
        for (int k = 0; k < 3; ++k)
        {
          sum[t[k]] += surface.points[t[(k + 1) % 3]] + surface.points[t[(k + 2) % 3]];
          count[t[k]] += 2;
        }
      }
      // The fold's vertices and their neighbours: a fin's tip alone would only move along it.
      std::vector<char> patch(surface.points.size(), 0);
      for (const int v : foldVertices)
      {
        patch[v] = 1;
      }
      for (const auto& t : surface.triangles)
      {
        if (patch[t[0]] == 1 || patch[t[1]] == 1 || patch[t[2]] == 1)
        {
          for (const int v : t)
          {
            patch[v] = patch[v] == 1 ? 1 : 2;
          }
        }
      }
      for (std::size_t v = 0; v < patch.size(); ++v)
      {
        if (patch[v])
        {
          proposal[v] = sum[v] / std::max(1, count[v]);
        }
      }
      const int pairs = Pairs;
      const std::vector<std::pair<int, int>> pairList = PairList;
      const bool pairListKnown = PairListKnown;
      TriangleSurface moved{ apply(surface, std::move(proposal)), surface.triangles };
      std::vector<int> next;
      const int after = folded_edges(moved, neighbours, next);
      if (after >= folds)
      {
        set_points(W, surface.points); // this round did not help: back to before it
        Pairs = pairs;
        PairList = pairList;
        PairListKnown = pairListKnown;
        break;
      }
      ++Report.unfoldRounds;
      folds = after;
      surface = std::move(moved);
      foldVertices = std::move(next);
    }
    Report.foldsAfterUnfolding = folds;
    Report.unfoldSeconds = seconds_since(start); // its repairs are in repairSeconds too
  }

private:
  // The pairs of triangles that share an edge (each edge once); the unfolding's triangles do
  // not change, so its rounds look them up once.
  static std::vector<std::pair<int, int>> edge_neighbours(const TriangleSurface& s)
  {
    std::unordered_map<std::uint64_t, int> firstOf; // edge -> its first triangle (looked up only)
    firstOf.reserve(2 * s.triangles.size());
    std::vector<std::pair<int, int>> pairs;
    pairs.reserve(3 * s.triangles.size() / 2);
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
    {
      const auto& tri = s.triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        const auto found = firstOf.emplace(edge_key(tri[k], tri[(k + 1) % 3]), static_cast<int>(t));
        if (!found.second)
        {
          pairs.emplace_back(found.first->second, static_cast<int>(t));
        }
      }
    }
    return pairs;
  }

  // Edges whose two triangles (`neighbours`: edge_neighbours(s)) meet at more than
  // Options.foldAngle; `vertices` gets the vertices of those triangles (each once, increasing).
  int folded_edges(const TriangleSurface& s, const std::vector<std::pair<int, int>>& neighbours,
    std::vector<int>& vertices) const
  {
    const double cosine = std::cos(Options.foldAngle * M_PI / 180.0);
    std::vector<Eigen::Vector3d> normal(s.triangles.size());
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
    {
      const auto& tri = s.triangles[t];
      normal[t] = (s.points[tri[1]] - s.points[tri[0]]).cross(s.points[tri[2]] - s.points[tri[0]]);
      const double n = normal[t].norm();
      normal[t] = n > 0.0 ? Eigen::Vector3d(normal[t] / n) : Eigen::Vector3d::Zero();
    }
    std::vector<char> marked(s.points.size(), 0);
    int folds = 0;
    for (const auto& [a, b] : neighbours)
    {
      if (normal[a].dot(normal[b]) >= cosine)
      {
        continue;
      }
      ++folds;
      for (const int t : { a, b })
      {
        for (const int v : s.triangles[t])
        {
          marked[v] = 1;
        }
      }
    }
    vertices.clear();
    for (std::size_t v = 0; v < marked.size(); ++v)
    {
      if (marked[v])
      {
        vertices.push_back(static_cast<int>(v));
      }
    }
    return folds;
  }

  int shape_steps() const
  {
    return Options.smoothing == FairingSmoothing::SurfaceDiffusion && Options.shapeLength > 0.0
      ? Options.shapeSteps
      : 0;
  }

  // One long surface-diffusion step at the shape's scale (FairingOptions::shapeLength), the
  // moves along the normals only.
  // `taken` is false when the surface has no thickness to scale the step by (it is then not
  // counted).
  bool shape_step(const TriangleSurface& s, const std::vector<char>& fixed,
    std::vector<Eigen::Vector3d>& next, bool& taken, std::string& why)
  {
    taken = false;
    // The mean thickness 3 V / A (the radius of a ball, the radius of a long tube x 1.5).
    double volume = 0.0, area = 0.0;
    for (const std::array<int, 3>& t : s.triangles)
    {
      const Eigen::Vector3d& a = s.points[t[0]];
      const Eigen::Vector3d& b = s.points[t[1]];
      const Eigen::Vector3d& c = s.points[t[2]];
      volume += a.dot(b.cross(c)) / 6.0;
      area += 0.5 * (b - a).cross(c - a).norm();
    }
    const double thickness = area > 0.0 ? 3.0 * std::abs(volume) / area : 0.0;
    next = s.points;
    if (!(thickness > 0.0) || !std::isfinite(thickness))
    {
      return true;
    }
    DiffusionFlowOptions flow;
    flow.time = 1.0;
    flow.lengthScale = Options.shapeLength * thickness;
    flow.normalOnly = true;
    flow.factorize = true;
    DiffusionFlowReport flowReport;
    taken = surface_diffusion_step(s, fixed, flow, next, flowReport, why, &Factorisation);
    return taken;
  }

  // One smoothing step of the chosen kind from `s`.
  bool smoothing_step(const TriangleSurface& s, const std::vector<char>& fixed,
    std::vector<Eigen::Vector3d>& next, std::string& why)
  {
    switch (Options.smoothing)
    {
      case FairingSmoothing::None:
        next = s.points;
        return true;
      case FairingSmoothing::SurfaceDiffusion:
      {
        DiffusionFlowOptions flow;
        flow.time = Report.needleCurves ? Options.denseCurvesDiffusionTime : Options.diffusionTime;
        flow.lengthScale = Report.flowLengthScale;
        flow.factorize = flow.time >= Options.factorizeFromTime;
        flow.curvatureSmoothing = Options.curvatureSmoothing *
          (Report.flowLengthScale > 0.0 ? Report.flowLengthScale : Report.targetEdgeLength);
        DiffusionFlowReport flowReport;
        return surface_diffusion_step(s, fixed, flow, next, flowReport, why, &Factorisation);
      }
      case FairingSmoothing::Taubin:
        next = taubin_pair(s, fixed, Options.taubinLambda, Options.taubinMu);
        return true;
      case FairingSmoothing::MeanCurvatureFlow:
      case FairingSmoothing::Fair:
      {
        WorkMesh copy = W;
        set_points(copy, s.points);
        if (Options.smoothing == FairingSmoothing::MeanCurvatureFlow)
        {
          const double time = Options.flowTime * Report.targetEdgeLength * Report.targetEdgeLength;
          PMP::smooth_shape(copy.mesh, time,
            PMP::parameters::number_of_iterations(1).vertex_is_constrained_map(copy.fixed));
        }
        else
        {
          std::vector<VertexIndex> free;
          for (VertexIndex v : copy.mesh.vertices())
          {
            if (!copy.fixed[v])
            {
              free.push_back(v);
            }
          }
          if (!PMP::fair(copy.mesh, free))
          {
            why = "the fairing system could not be solved";
            return false;
          }
        }
        restore_fixed(copy);
        next = to_surface(copy).points;
        return true;
      }
    }
    return false;
  }

  const FairingOptions& Options;
  FairingReport& Report;
  const SurfaceReport& Input;
  // The factorised steps of one mesh (an iteration's shape and flow steps) share their
  // symbolic analysis; a refinement pass changes the pattern, and the next step analyses again.
  DiffusionFactorisation Factorisation;

  // Repairs what the proposal broke, keeps the rest. A vertex the repair sent back is as free
  // as any other in the next step: a lasting penalty kept the raw surface's crumple in place
  // wherever the presmoothing had made an intersection (specks on dense surfaces).
  // Returns the points written (those of W now).
  std::vector<Eigen::Vector3d> apply(const TriangleSurface& surface, std::vector<Eigen::Vector3d> proposal)
  {
    for (VertexIndex v : W.mesh.vertices())
    {
      const std::size_t i = v.idx();
      if (W.fixed[v] || !proposal[i].allFinite())
      {
        proposal[i] = surface.points[i];
      }
    }
    const Clock::time_point start = Clock::now();
    if (Options.checkSelfIntersections)
    {
      IntersectionRepairReport repair;
      repair_step_defects(surface.triangles, surface.points, proposal, Options.repair, repair,
        PairListKnown ? &PairList : nullptr);
      Report.defectsRepaired += repair.defects;
      Report.verticesDamped += repair.verticesDamped;
      Report.verticesReverted += repair.verticesReverted;
      Pairs = repair.pairsAfter;
      PairList = std::move(repair.pairs);
      PairListKnown = repair.checked;
    }
    Report.repairSeconds += seconds_since(start);
    set_points(W, proposal);
    ++Report.steps;
    return proposal;
  }

  void undone(int iteration, const std::string& what)
  {
    ++Report.remeshUndone;
    Report.warnings.push_back("fairing iteration " + std::to_string(iteration + 1) +
      ": the refinement pass was " + what);
  }

  bool stop(int iteration, const std::string& why)
  {
    Report.stopped = true;
    Report.stopReason = "iteration " + std::to_string(iteration + 1) + ": " + why;
    Report.warnings.push_back("fairing stopped after " + std::to_string(iteration) + " of " +
      std::to_string(Options.iterations) + " iterations: " + Report.stopReason);
    return false;
  }
};
} // namespace

bool fair_surface(const GluedSurface& input,
  const FairingOptions& options,
  GluedSurface& output,
  FairingReport& report,
  std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  report = FairingReport();
  report.iterationsRequested = std::max(options.iterations, 0);
  output = GluedSurface();
  error.clear();
  SurfaceCheckOptions checks;
  checks.selfIntersections = options.checkSelfIntersections;
  for (const Eigen::Vector3d& p : input.surface.points)
  {
    if (!p.allFinite())
    {
      error = "fairing needs finite vertex coordinates";
      return false;
    }
  }
  check_and_measure(input, checks, report.input, report.inputQuality);
  const SurfaceReport& in = report.input;
  if (!in.closed() || !in.manifold() || !in.oriented() || in.degenerateTriangles > 0)
  {
    error = "fairing needs a closed, manifold, oriented surface without degenerate triangles: " +
      in.problem(in.genus);
    return false;
  }

  if (options.iterations <= 0)
  {
    output = input;
    report.output = report.input;
    report.outputQuality = report.inputQuality;
    return true;
  }

  // Build the working mesh; tiles are numbered by (cell, contour).
  Fairing fairing(options, report, in);
  fairing.Pairs = std::max(in.selfIntersections, 0);
  WorkMesh& w = fairing.W;
  std::vector<std::pair<int, int>> tiles;
  std::map<std::pair<int, int>, int> tileId;
  std::vector<int> patch;
  for (std::size_t t = 0; t < input.surface.triangles.size(); ++t)
  {
    const std::pair<int, int> key(t < input.triangleCell.size() ? input.triangleCell[t] : -1,
      t < input.triangleContour.size() ? input.triangleContour[t] : -1);
    const auto inserted = tileId.emplace(key, static_cast<int>(tiles.size()));
    if (inserted.second)
    {
      tiles.push_back(key);
    }
    patch.push_back(inserted.first->second);
  }
  int badTriangle = -1;
  if (!fill_work_mesh(w, input.surface, input.curveVertex, patch, &badTriangle))
  {
    error = "fairing could not build a halfedge mesh (triangle " + std::to_string(badTriangle) + ")";
    return false;
  }
  report.targetEdgeLength = options.targetEdgeLength;
  if (!(report.targetEdgeLength > 0.0))
  {
    // The curves' sampling, coarsened towards the requested length where the curves are
    // denser than it (dense segmentation contours), but never beyond maxCoarsening times it:
    // the triangles along the fixed curve edges would become needles.
    const double curves = mean_length(w, true);
    report.targetEdgeLength = curves;
    if (curves > 0.0 && options.preferredEdgeLength > curves)
    {
      report.targetEdgeLength =
        std::min(options.preferredEdgeLength, std::max(1.0, options.maxCoarsening) * curves);
      // The flow keeps smoothing at the curves' scale: on a coarser mesh a step in units of
      // its own edge length would smooth the shape itself away (thin parts became spikes).
      report.flowLengthScale = curves;
      report.needleCurves = has_needle_edges(w, curves);
    }
  }
  if (!(report.targetEdgeLength > 0.0))
  {
    report.targetEdgeLength = mean_length(w, false);
  }
  if (options.remesh)
  {
    report.curveVerticesInserted = split_long_curve_edges(w, 4.0 / 3.0 * report.targetEdgeLength);
  }

  if (options.presmoothingSteps > 0 && options.smoothing != FairingSmoothing::None)
  {
    fairing.presmooth();
  }
  // A cancel is checked between passes: a pass is at most a few seconds on the largest meshes.
  auto carry_on = [&](double done) {
    if (!options.progress || options.progress(done))
    {
      return true;
    }
    report.stopped = true;
    report.stopReason = "cancelled";
    return false;
  };
  const double passes = 2.0 * std::max(1, options.iterations);
  for (int iteration = 0; iteration < options.iterations; ++iteration)
  {
    if (options.remesh)
    {
      fairing.remesh(iteration);
    }
    if (!carry_on((2.0 * iteration + 1.0) / passes) || !fairing.move(iteration))
    {
      break;
    }
    ++report.iterationsReached;
    if (!carry_on((2.0 * iteration + 2.0) / passes))
    {
      break;
    }
  }
  if (report.iterationsReached == options.iterations && !report.stopped && options.unfoldRounds > 0)
  {
    fairing.unfold();
  }
  output = to_glued(w, tiles);
  check_and_measure(output, checks, report.output, report.outputQuality);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace tcr
