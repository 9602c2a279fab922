// Refinement and fairing with the curves fixed (see surface_fairing.h for the iteration).
//
// The working mesh is a CGAL::Surface_mesh with three properties: "v:fixed" (curve vertices),
// "e:constrained" (edges between two fixed vertices, recomputed before each remeshing pass since
// flips can create new ones) and "f:patch" (index of the face's (cell, contour) tile). CGAL
// gives faces made by splits the patch of the face they were cut from, so the per-triangle
// origin survives refinement. Patch borders are curve edges (a tile meets another tile only
// along the curves), so the patch map adds no constraint of its own.
//
// Why these CGAL functions: isotropic_remeshing is CGAL's well-tested refinement with exactly the
// constraints we need (constrained vertices untouched, protected edges neither split nor
// collapsed, collapses guarded by the link condition so the topology cannot change). CGAL has no
// surface-diffusion flow; its smooth_shape is mean curvature flow, whose steady state with the
// curves fixed is the minimal surface they span (two caps of a sphere glued along one curve
// flatten onto the curve's disc), so it loses volume every step. Taubin's lambda|mu filter is
// the usual volume-friendly low-pass stand-in for the fourth-order flow; it is a few lines and
// is the default (Docs/Surfacing.md has the measured volumes).
//
// Rollback: the mesh is copied before each iteration; after it, the result is converted to a
// TriangleSurface and checked. Topology is compared with the input, self-intersections with the
// last kept mesh (so fairing may remove intersections that snapping made, never add one).
#include "surface_fairing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#if !defined(CGAL_EIGEN3_ENABLED)
#define CGAL_EIGEN3_ENABLED // Eigen is a public dependency of the module; smooth_shape needs it
#endif
#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <chrono>
#include <map>
#include <utility>

namespace tcr
{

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
  Mesh::Property_map<VertexIndex, Point3> fixedPoint; // the input coordinates of fixed vertices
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

void mark_constraints(WorkMesh& w)
{
  for (Mesh::Edge_index e : w.mesh.edges())
  {
    w.constrained[e] = w.fixed[w.mesh.vertex(e, 0)] && w.fixed[w.mesh.vertex(e, 1)];
  }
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

// The working mesh as plain arrays; patches map back through `tiles`.
void to_glued(const WorkMesh& w, const std::vector<std::pair<int, int>>& tiles, GluedSurface& out)
{
  out = GluedSurface();
  std::map<VertexIndex, int> id;
  for (VertexIndex v : w.mesh.vertices())
  {
    const Point3& p = w.mesh.point(v);
    id[v] = static_cast<int>(out.surface.points.size());
    out.surface.points.emplace_back(p.x(), p.y(), p.z());
    out.curveVertex.push_back(w.fixed[v] ? 1 : 0);
  }
  for (Mesh::Face_index f : w.mesh.faces())
  {
    std::array<int, 3> tri;
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(w.mesh.halfedge(f), w.mesh))
    {
      tri[k++] = id[v];
    }
    out.surface.triangles.push_back(tri);
    const int p = w.patch[f];
    out.triangleCell.push_back(p >= 0 ? tiles[p].first : -1);
    out.triangleContour.push_back(p >= 0 ? tiles[p].second : -1);
  }
}

void taubin(WorkMesh& w, int steps, double lambda, double mu)
{
  Mesh& m = w.mesh;
  std::vector<VertexIndex> free;
  for (VertexIndex v : m.vertices())
  {
    if (!w.fixed[v])
    {
      free.push_back(v);
    }
  }
  std::vector<Kernel::Vector_3> move(free.size());
  for (int s = 0; s < 2 * steps; ++s)
  {
    const double factor = s % 2 == 0 ? lambda : mu;
    for (std::size_t i = 0; i < free.size(); ++i)
    {
      Kernel::Vector_3 sum(0, 0, 0);
      int n = 0;
      for (VertexIndex u : CGAL::vertices_around_target(m.halfedge(free[i]), m))
      {
        sum = sum + (m.point(u) - m.point(free[i]));
        ++n;
      }
      move[i] = n > 0 ? sum * (factor / n) : Kernel::Vector_3(0, 0, 0);
    }
    for (std::size_t i = 0; i < free.size(); ++i)
    {
      m.point(free[i]) = m.point(free[i]) + move[i];
    }
  }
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

// "" when `r` keeps the input's topology and has no more intersections than `allowed`.
std::string iteration_fault(const SurfaceReport& r,
  const SurfaceReport& input,
  int allowed,
  bool checkIntersections)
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
  if (checkIntersections && (r.selfIntersections < 0 || r.selfIntersections > allowed))
  {
    return std::to_string(r.selfIntersections) + " pairs of triangles intersect (" +
           std::to_string(allowed) + " before the iteration)";
  }
  return std::string();
}
} // namespace

bool fair_surface(const GluedSurface& input,
  const FairingOptions& options,
  GluedSurface& output,
  FairingReport& report,
  std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  report = FairingReport();
  output = GluedSurface();
  error.clear();
  SurfaceCheckOptions checks;
  checks.selfIntersections = options.checkSelfIntersections;
  report.input = check_surface(input.surface, checks);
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
    return true;
  }

  // Build the working mesh; tiles are numbered by (cell, contour).
  WorkMesh w;
  w.attach();
  std::vector<std::pair<int, int>> tiles;
  std::map<std::pair<int, int>, int> tileId;
  std::vector<VertexIndex> vertex(input.surface.points.size());
  for (std::size_t i = 0; i < vertex.size(); ++i)
  {
    const Eigen::Vector3d& p = input.surface.points[i];
    vertex[i] = w.mesh.add_vertex(Point3(p.x(), p.y(), p.z()));
    const bool isFixed = i < input.curveVertex.size() && input.curveVertex[i];
    w.fixed[vertex[i]] = isFixed;
    w.fixedPoint[vertex[i]] = w.mesh.point(vertex[i]);
  }
  for (std::size_t t = 0; t < input.surface.triangles.size(); ++t)
  {
    const auto& tri = input.surface.triangles[t];
    const Mesh::Face_index f = w.mesh.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]);
    if (f == Mesh::null_face())
    {
      error = "fairing could not build a halfedge mesh (triangle " + std::to_string(t) + ")";
      return false;
    }
    const std::pair<int, int> key(t < input.triangleCell.size() ? input.triangleCell[t] : -1,
      t < input.triangleContour.size() ? input.triangleContour[t] : -1);
    const auto inserted = tileId.emplace(key, static_cast<int>(tiles.size()));
    if (inserted.second)
    {
      tiles.push_back(key);
    }
    w.patch[f] = inserted.first->second;
  }
  mark_constraints(w);
  report.targetEdgeLength =
    options.targetEdgeLength > 0.0 ? options.targetEdgeLength : mean_length(w, true);
  if (!(report.targetEdgeLength > 0.0))
  {
    report.targetEdgeLength = mean_length(w, false);
  }

  int allowed = std::max(in.selfIntersections, 0);
  for (int iteration = 0; iteration < options.iterations; ++iteration)
  {
    const WorkMesh kept = w;
    if (options.remesh)
    {
      mark_constraints(w);
      PMP::isotropic_remeshing(faces(w.mesh),
        report.targetEdgeLength,
        w.mesh,
        PMP::parameters::number_of_iterations(1)
          .vertex_is_constrained_map(w.fixed)
          .edge_is_constrained_map(w.constrained)
          .protect_constraints(true)
          .face_patch_map(w.patch)
          .number_of_relaxation_steps(static_cast<unsigned int>(options.relaxationSteps)));
      w.mesh.collect_garbage();
      restore_fixed(w);
    }
    if (options.smoothing == FairingSmoothing::Taubin)
    {
      taubin(w, options.smoothingSteps, options.taubinLambda, options.taubinMu);
    }
    else if (options.smoothing == FairingSmoothing::MeanCurvatureFlow)
    {
      const double time = options.flowTime * report.targetEdgeLength * report.targetEdgeLength;
      PMP::smooth_shape(w.mesh,
        time,
        PMP::parameters::number_of_iterations(static_cast<unsigned int>(options.smoothingSteps))
          .vertex_is_constrained_map(w.fixed));
      restore_fixed(w);
    }
    else if (options.smoothing == FairingSmoothing::Fair)
    {
      std::vector<VertexIndex> free;
      for (VertexIndex v : w.mesh.vertices())
      {
        if (!w.fixed[v])
        {
          free.push_back(v);
        }
      }
      if (!PMP::fair(w.mesh, free))
      {
        w = kept;
        report.rolledBack = true;
        report.rollbackReason = "iteration " + std::to_string(iteration + 1) +
          ": the fairing system could not be solved";
        break;
      }
      restore_fixed(w);
    }
    GluedSurface current;
    to_glued(w, tiles, current);
    if (options.iterationHook)
    {
      options.iterationHook(iteration, current.surface);
      int i = 0;
      for (VertexIndex v : w.mesh.vertices())
      {
        const Eigen::Vector3d& p = current.surface.points[i++];
        w.mesh.point(v) = Point3(p.x(), p.y(), p.z());
      }
      restore_fixed(w);
      to_glued(w, tiles, current);
    }
    const SurfaceReport r = check_surface(current.surface, checks);
    const std::string fault = iteration_fault(r, in, allowed, options.checkSelfIntersections);
    if (!fault.empty())
    {
      w = kept;
      report.rolledBack = true;
      report.rollbackReason = "iteration " + std::to_string(iteration + 1) + ": " + fault;
      break;
    }
    allowed = std::max(r.selfIntersections, 0);
    ++report.iterationsKept;
  }
  to_glued(w, tiles, output);
  report.output = check_surface(output.surface, checks);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace tcr
