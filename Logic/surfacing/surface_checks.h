// The checks every reconstructed surface must pass (ARCHITECTURE.md, "Checks every output must
// pass"): closed, manifold at every vertex, one connected component, Euler characteristic
// 2 - 2g, no self-intersections, every input curve vertex on the surface.
//
// The topological checks are exact combinatorics on the triangle list. Self-intersection uses
// CGAL's Polygon Mesh Processing (exact predicates, a box-intersection sweep), which is well
// kept and faster than a test we would write; CGAL stays inside the .cxx.
#ifndef tcr_surface_checks_h
#define tcr_surface_checks_h

#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace tcr
{

/// A triangle surface as plain arrays.
struct TriangleSurface
{
  std::vector<Eigen::Vector3d> points;       // #V
  std::vector<std::array<int, 3>> triangles; // #F, indices into points
};

/// SurfaceReport::selfIntersections when the test was asked for but could not run: a failure.
constexpr int kSelfIntersectionsUnchecked = -2;

struct VTKTOPORECONLOGIC_EXPORT SurfaceReport
{
  int vertices = 0;        // vertices used by at least one triangle
  int edges = 0;
  int triangles = 0;
  int boundaryEdges = 0;   // edges in one triangle
  int nonManifoldEdges = 0; // edges in three or more triangles
  int nonManifoldVertices = 0; // vertices whose triangle fan is not one disc or cycle
  int inconsistentEdges = 0; // edges used twice in the same direction (orientation flips)
  int degenerateTriangles = 0; // repeated vertex indices or zero area
  int components = 0;      // connected through shared edges
  int euler = 0;           // V - E + F
  int genus = -1;          // (2 - euler) / 2 when closed, manifold, one component; else -1
  int selfIntersections = -1; // intersecting triangle pairs; -1 when not asked for, and
                              // kSelfIntersectionsUnchecked when asked for but impossible
  int curveVerticesOff = -1;  // input curve vertices not on the surface; -1 when not checked
  double curveDistance = 0.0; // largest distance of an input curve vertex from the surface

  bool closed() const { return boundaryEdges == 0 && triangles > 0; }
  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
  bool oriented() const { return inconsistentEdges == 0; }
  /// Every check that was run passed, and the surface has genus `wantedGenus`.
  bool valid(int wantedGenus) const;
  /// The first failed check as a sentence with the numbers, or "" when valid(wantedGenus).
  std::string problem(int wantedGenus) const;
};

struct SurfaceCheckOptions
{
  bool selfIntersections = true;
  // Input curve vertices that must lie on the surface (empty: not checked), and how far off
  // they may be (absolute).
  std::vector<Eigen::Vector3d> curveVertices;
  double curveTolerance = 1e-9;
};

/// The pairs of triangles of `surface` that intersect (CGAL's exact test: triangles sharing a
/// vertex or an edge count only when they meet elsewhere too), as (smaller, larger) triangle
/// indices in increasing order.
/// @return false when a corner index is out of range or a point is not finite (pairs is then
///   empty)
VTKTOPORECONLOGIC_EXPORT bool self_intersecting_pairs(
  const TriangleSurface& surface, std::vector<std::pair<int, int>>& pairs);

/// Runs the checks on `surface`.
VTKTOPORECONLOGIC_EXPORT SurfaceReport check_surface(
  const TriangleSurface& surface, const SurfaceCheckOptions& options = SurfaceCheckOptions());

} // namespace tcr

#endif
