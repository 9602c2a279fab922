// Quality improvement of the glued surface (paper Sec. 6, last paragraph): the paper alternates
// Delaunay-based refinement [Liepa 2003] and surface-diffusion fairing [Xu et al. 2006], both
// constrained by the section curves. Here each iteration is
//  1. refinement: CGAL Polygon Mesh Processing isotropic_remeshing (one pass of splits,
//     collapses, Delaunay-like flips and tangential relaxation with projection onto the current
//     surface) towards a target edge length, with the curve vertices constrained (never moved or
//     removed) and every edge between two curve vertices protected (never split or collapsed),
//     and the tile (cell, contour) of every face kept as its patch id;
//  2. fairing: Taubin lambda|mu smoothing (umbrella weights) of the free vertices (default), or
//     CGAL's smooth_shape (implicit mean curvature flow) as an option;
//  3. check (check_surface): closed, manifold, oriented, no degenerate triangles, the input's
//     component count and genus, and no more self-intersecting pairs than the last kept mesh.
//     An iteration that fails is rolled back: the last kept mesh is the result and fairing
//     stops, with the reason in the report.
// Curve vertices keep their coordinates bit for bit (they are also written back after each
// step, so no solver round-off reaches them). Docs/Surfacing.md has the measurements
// behind the defaults (why Taubin rather than mean curvature flow: the flow with the curves
// fixed converges to the minimal surface spanning them and loses volume every step).
// Kernel header: no VTK, no CGAL (CGAL stays in surface_fairing.cxx).
#ifndef tcr_surface_fairing_h
#define tcr_surface_fairing_h

#include "surface_checks.h"
#include "tile_gluing.h"
#include "vtkTopoReconLogicModule.h"

#include <functional>
#include <string>
#include <vector>

namespace tcr
{

enum class FairingSmoothing
{
  None,
  Taubin,            // lambda|mu low-pass, little shrinkage (default)
  MeanCurvatureFlow, // CGAL::Polygon_mesh_processing::smooth_shape
  Fair,              // CGAL::Polygon_mesh_processing::fair: the free vertices as one
                     // tangent-continuous (C1) patch through the fixed curves
};

struct FairingOptions
{
  int iterations = 3; // refinement + fairing rounds; 0 returns the input
  // Target edge length of the refinement; <= 0: the mean length of the edges joining two curve
  // vertices (the curves' sampling, which protect_constraints needs within a factor of 2), or
  // the mean edge length when there are none.
  double targetEdgeLength = 0.0;
  bool remesh = true;
  int relaxationSteps = 1; // CGAL number_of_relaxation_steps per remeshing pass
  FairingSmoothing smoothing = FairingSmoothing::Taubin;
  int smoothingSteps = 5; // Taubin lambda|mu pairs, or flow steps, per iteration
  double taubinLambda = 0.5;
  double taubinMu = -0.53; // |mu| > lambda: pass band k_PB = 1/lambda + 1/mu ~ 0.11
  double flowTime = 0.05;  // smooth_shape time step, in units of target length^2
  bool checkSelfIntersections = true;
  // Test hook: called after each iteration's smoothing with the current surface; it may move
  // points (not change triangles). Empty by default.
  std::function<void(int iteration, TriangleSurface& surface)> iterationHook;
};

struct FairingReport
{
  int iterationsKept = 0;     // iterations that passed their check
  bool rolledBack = false;    // an iteration failed and was undone
  std::string rollbackReason; // its failed check
  double targetEdgeLength = 0.0;
  SurfaceReport input;  // check of the input
  SurfaceReport output; // check of the result
  double seconds = 0.0;
};

/// Refines and fairs a glued surface with its curve vertices fixed.
/// @param[in] input  a closed, manifold, oriented surface (glue_tiles), curveVertex = fixed
/// @param[in] options  iterations, target length, smoothing
/// @param[out] output  the improved surface; triangleCell / triangleContour follow the faces
///   through refinement, curveVertex marks the fixed vertices
/// @param[out] report  iterations kept, rollback, checks
/// @param[out] error  why the input was refused; empty on success
/// @return false only when the input is not a closed, manifold, oriented, non-degenerate
///   surface (output is then empty); a rolled-back iteration is not a failure
VTKTOPORECONLOGIC_EXPORT bool fair_surface(const GluedSurface& input,
  const FairingOptions& options,
  GluedSurface& output,
  FairingReport& report,
  std::string& error);

} // namespace tcr

#endif
