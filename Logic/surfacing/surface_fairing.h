// Quality improvement of the glued surface (paper Sec. 6, last paragraph): the paper alternates
// Delaunay-based refinement [Liepa 2003] and surface-diffusion fairing [Xu et al. 2006], both
// constrained by the section curves. Here each iteration is
//  1. refinement: CGAL Polygon Mesh Processing isotropic_remeshing (splits, link-condition
//     guarded collapses and Delaunay-like flips) towards a target edge length, run on each
//     tile (cell, contour) as a mesh of its own and in parallel (tile_remeshing.h), with the
//     curve vertices constrained (never moved or removed) and every tile's border protected
//     (never split or collapsed); then our own tangential relaxation (tangential_relaxation.h)
//     instead of CGAL's, which faulted on degenerate input;
//  2. fairing: steps of surface-diffusion flow (surface_diffusion_flow.h, the default), which
//     also bends the surface smooth across the fixed curves: one long step at the shape's scale
//     (normal moves only), which lifts the tiles' sag between the curves, then short steps at
//     the mesh's scale; or, for comparison, Taubin lambda|mu smoothing, CGAL's mean curvature
//     flow or CGAL's fair();
//  3. after every moving step, local repair (intersection_repair.h): where a step made two
//     triangles intersect, or squashed a triangle to nothing, only the vertices around it go
//     back (first part of the way, then fully). A
//     refinement pass that made an intersection (or an edge that two tiles, each unaware of the
//     other, both made) is run again on the tiles there, with the faces near it left out (and
//     faces with almost no area are never handed to CGAL); only a fault that cannot be placed
//     undoes the pass as a whole (the fairing goes on without it).
// There is no whole-surface rollback: every step keeps what it could do safely.
// Curve vertices keep their coordinates bit for bit. Docs/Surfacing.md has the measurements
// behind the defaults.
// Kernel header: no VTK, no CGAL (CGAL stays in surface_fairing.cxx).
#ifndef tcr_surface_fairing_h
#define tcr_surface_fairing_h

#include "surfacing/delaunay_flips.h"
#include "surfacing/intersection_repair.h"
#include "surfacing/surface_checks.h"
#include "surfacing/surface_quality.h"
#include "surfacing/tile_gluing.h"
#include "vtkTopoReconLogicModule.h"

#include <functional>
#include <string>
#include <vector>

namespace tcr
{

enum class FairingSmoothing
{
  None,
  SurfaceDiffusion,  // fourth-order flow, smooth across the curves (default)
  Taubin,            // lambda|mu low-pass; keeps creases at the fixed curves
  MeanCurvatureFlow, // CGAL::Polygon_mesh_processing::smooth_shape; shrinks towards the
                     // minimal surface spanning the curves
  Fair,              // CGAL::Polygon_mesh_processing::fair: the free vertices as one
                     // tangent-continuous (C1) patch through the fixed curves
};

/// "none", "diffusion", "taubin", "flow", "fair"
VTKTOPORECONLOGIC_EXPORT const char* to_string(FairingSmoothing smoothing);

struct FairingOptions
{
  int iterations = 3; // refinement + fairing rounds; 0 returns the input
  // The first refinement pass: its remeshing iterations and its edge length as a multiple of
  // the target. Where the raw surface is much coarser than the target (tiles of simplified dense
  // curves, their put-back points in fans), a pass at the target splits every edge and leaves
  // two and a half times the triangles it ends with, slivers among them, whose first flow
  // step then costs most of the fairing; a first pass at twice the target lands near the final
  // count (the pipeline sets 2 and 2 there, Docs/Robustness.md).
  int firstPassRemeshIterations = 1;
  double firstPassTargetScale = 1.0;
  // A first pass coarser than the target leaves out the triangles within this many of its
  // edge lengths of a curve vertex (along the edges, curve_band.h): next to dense curves its
  // collapses folded the surface over the curves for good (dense parallel and orthogonal
  // stacks: 64-146 folded edges left, 0 with the band; Docs/Surfacing.md). 0: no band.
  double firstPassCurveBand = 1.0;
  // Target edge length of the refinement; <= 0: the mean length L of the edges joining two
  // curve vertices (the curves' sampling), or the mean edge length when there are none. Where
  // the curves are denser than preferredEdgeLength (> 0), L is coarsened towards it, by at
  // most maxCoarsening: surface size then follows the requested density rather than the
  // number of vertices the curves happen to have, and the triangles along the fixed curve
  // edges do not become needles (measured: Docs/Surfacing.md).
  double targetEdgeLength = 0.0;
  double preferredEdgeLength = 0.0;
  double maxCoarsening = 2.0;
  bool remesh = true;
  // Edge flips towards Delaunay on every tile after each remeshing pass (delaunay_flips.h):
  // CGAL's valence flips left caps along the curves, flat triangles on three curve vertices
  // that no later step can move, and the surface creased at 80-90 degrees there (most of the
  // crease at the crossings of oblique planes). maxPasses 0 switches them off.
  DelaunayFlipOptions flips;
  int relaxationSteps = 2; // tangential relaxation passes after each remeshing pass
  FairingSmoothing smoothing = FairingSmoothing::SurfaceDiffusion;
  int presmoothingSteps = 5; // Taubin pairs on the raw surface before the first refinement
  int smoothingSteps = 3;    // flow steps (or Taubin pairs) per iteration
  double diffusionTime = 100.0; // surface-diffusion step, in units of h^4 (h: mean edge length,
                                // or the curves' sampling when the mesh is coarsened)
  // The flow steps pull the Laplacian towards the surface's own mean curvature smoothed over
  // this many target lengths (DiffusionFlowOptions::curvatureSmoothing), not towards 0. Towards
  // 0 a longer step only sags the tiles between the curves further (the limit is a minimal
  // surface), so the steps had to stay short (2 h^4) and a rounded crease stayed at every curve
  // (across curve edges 1.6-3.2 times the mean dihedral angle on the paper's examples). With
  // the target, steps of 100 h^4 take it out (1.1-2.5 times) and the shapes come closer to the
  // truth (Docs/Accuracy.md). 0: the flow before 16 December 2026 (then use diffusionTime 2).
  // The shape step keeps the target 0: at its long scale the target inflated the oblique
  // sphere's large cells (IoU 0.964 -> 0.95).
  double curvatureSmoothing = 3.0;
  // The step on a coarsened mesh whose curves have needle edges (FairingReport::needleCurves:
  // marching-squares contours, whose edges run down to a thousandth of their mean): the
  // triangles on them are needles, and steps of 10-100 h^4 folded the surface there (a torus
  // cut by 8 parallel planes at the generator's default resolution: 257-509 folded edges
  // against 72 at 2 h^4). Evenly sampled dense curves (the paper's chicks) take diffusionTime:
  // across their curve edges 3.0 -> 2.2 and 2.6 -> 1.9 times the mean dihedral angle.
  double denseCurvesDiffusionTime = 2.0;
  // Steps of at least this many h^4 are solved by a sparse LDLT factorisation (one for the
  // three coordinates) instead of conjugate gradients, whose iterations grow with the step's
  // condition number (t / h^4): the 100 h^4 steps took 2x as long by CG on the paper's mug and
  // knot, for the same surface within 0.01 degrees of dihedral angle. The short steps keep CG
  // (faster at 2 h^4, Docs/Surfacing.md).
  double factorizeFromTime = 10.0;
  // Shape steps, before each iteration's flow steps (diffusion mode): one long step of the same
  // flow, of time (shapeLength x the surface's mean thickness 3 V / A)^4, moving the vertices
  // along their normals only. The short steps smooth at the mesh's scale; the random walk's
  // tiles sag between the curves at the scale of the cells (grooves along every curve of a
  // dense sphere), which only a step at that scale removes. The thickness, not the bounding
  // box, sets the length: at 6 % of the diagonal the paper's knot, whose tubes are thin, blew
  // up into bulbs. Independent of the sampling and of --mesh-density; 0 switches it off
  // (measured: Docs/Surfacing.md).
  int shapeSteps = 1;
  double shapeLength = 0.2;
  double taubinLambda = 0.5;
  double taubinMu = -0.53; // |mu| > lambda: pass band k_PB = 1/lambda + 1/mu ~ 0.11
  double flowTime = 0.05;  // smooth_shape time step, in units of target length^2
  IntersectionRepairOptions repair;
  // After the iterations: folds (edges whose two triangles meet at more than foldAngle degrees,
  // fins where the raw tiles spiked and the intersection repair sent the flow's moves back)
  // get umbrella steps of their free vertices, repaired like any move, for at most this many
  // rounds and while the number of folds falls. 0 switches it off.
  int unfoldRounds = 8;
  double foldAngle = 120.0;
  bool checkSelfIntersections = true; // the local repair's intersection test and the checks
  // Called after each refinement pass and each iteration's moves with the fraction done; false
  // stops the fairing there (report.stopped, stopReason "cancelled"), the surface as it is
  // then, valid. Empty: never asked.
  std::function<bool(double)> progress;
  // Test hook: called after each iteration's last smoothing step with the moved surface,
  // before the step's repair; it may move points (not change triangles). Empty by default.
  std::function<void(int iteration, TriangleSurface& surface)> iterationHook;
};

struct FairingReport
{
  int iterationsRequested = 0;
  int iterationsReached = 0;    // iterations run to their end
  bool stopped = false;         // a step could not be taken; fairing ended there
  std::string stopReason;       // why (the iteration and the step)
  int steps = 0;                // smoothing and relaxation steps taken
  int shapeSteps = 0;           // of those, long steps at the shape's scale
  int remeshUndone = 0;         // refinement passes undone (they broke a check)
  int remeshLocallyUndone = 0;  // passes kept with the faces near a fault left as they were
  int firstPassBandTriangles = 0; // left out of a coarse first pass (firstPassCurveBand)
  int remeshFlips = 0;          // Delaunay flips after the remeshing passes kept
  int capsFlipped = 0;          // of those, flips that removed a cap
  int defectsRepaired = 0;      // defects made by steps and repaired locally
  int verticesDamped = 0;       // vertex moves shortened or undone by the repair (summed)
  int verticesReverted = 0;     // of those, moves undone fully
  int curveVerticesInserted = 0; // on curve edges longer than 4/3 of the target (fixed)
  double targetEdgeLength = 0.0;
  double flowLengthScale = 0.0; // h of the flow's step (the curves' sampling; 0: mean edge)
  // Coarsened curves with more than 1 % of their edges under a tenth of the mean (marching-squares
  // contours): the flow keeps short steps there (denseCurvesDiffusionTime).
  bool needleCurves = false;
  int foldsBeforeUnfolding = 0; // folded edges (FairingOptions::foldAngle) after the iterations
  int foldsAfterUnfolding = 0;  // and after the unfolding rounds
  int unfoldRounds = 0;         // rounds kept
  SurfaceReport input;          // check of the input
  SurfaceReport output;         // check of the result
  SurfaceQuality inputQuality;  // dihedral angles of the input (curve edges apart)
  SurfaceQuality outputQuality; // and of the result
  std::vector<std::string> warnings; // what the user should know (undone passes, a stop)
  double seconds = 0.0;
  double remeshSeconds = 0.0; // refinement passes and their checks
  double smoothSeconds = 0.0; // relaxation and smoothing proposals
  double repairSeconds = 0.0; // local repair (intersection tests)
  double unfoldSeconds = 0.0; // the unfolding rounds, their repairs included
};

/// Refines and fairs a glued surface with its curve vertices fixed.
/// @param[in] input  a closed, manifold, oriented surface (glue_tiles), curveVertex = fixed
/// @param[in] options  iterations, target length, smoothing
/// @param[out] output  the improved surface; triangleCell / triangleContour follow the faces
///   through refinement, curveVertex marks the fixed vertices
/// @param[out] report  iterations reached, repairs, checks, quality
/// @param[out] error  why the input was refused; empty on success
/// @return false only when the input is not a closed, manifold, oriented, non-degenerate
///   surface with finite coordinates (output is then empty); a step that could not be taken
///   is not a failure (report.stopped, with the surface as far as it got)
VTKTOPORECONLOGIC_EXPORT bool fair_surface(const GluedSurface& input,
  const FairingOptions& options,
  GluedSurface& output,
  FairingReport& report,
  std::string& error);

} // namespace tcr

#endif
