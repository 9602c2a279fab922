// Fairing by surface-diffusion flow with the section curves held fixed (paper Sec. 6, after
// Xu, Pan and Bajaj 2006): one semi-implicit step of the fourth-order flow
//     dx/dt = -Delta(Delta x)
// discretised with the cotangent Laplace-Beltrami operator of the current surface (stiffness L,
// lumped mass M, so Delta ~ M^-1 L), frozen for the step and solved implicitly:
//     (M + t L M^-1 L) x' = M x      for the free vertices, the fixed ones as Dirichlet data.
// Rebuilding L and M from the current positions at every step is what makes the linear solve a
// step of the non-linear flow. The step is unconditionally stable, and, unlike mean-curvature
// flow, whose steady state with the curves fixed is the minimal surface spanning them, the
// fourth-order flow keeps thin parts and volumes: on a sphere of radius R a step of length t
// moves it by about 4 t / R^3 against 2 t / R for the second-order flow.
//
// Why it removes the creases along the curves: the bi-Laplacian row of a free vertex next to a
// curve reads the Laplacian *at* the curve vertex, which sums the neighbours on both sides of
// the curve. So the flow bends the two sides towards one tangent plane through the fixed curve
// (the discrete version of Delta x being continuous there), which no second-order smoothing
// with frozen curve vertices can do. Towards Delta x = 0 that is not enough: a minimal surface
// (zero energy) sags between two curves and meets itself at an angle on them; with a smoothed
// curvature target (curvatureSmoothing) the step fits Delta x to the surface's own mean
// curvature normal instead, and the curvature carries across the curve. A jittered curve's
// own zigzag is left out of the fixed vertices' targets (only its smooth part is the surface's
// to balance): the steps bent the surface beside it into fins.
// Kernel header: no VTK, no CGAL (Eigen's conjugate gradients).
#ifndef tcr_surface_diffusion_flow_h
#define tcr_surface_diffusion_flow_h

#include "surfacing/surface_checks.h"
#include "vtkTopoReconLogicModule.h"

#include <memory>
#include <string>
#include <vector>

namespace tcr
{

struct DiffusionFlowOptions
{
  // Step length in units of h^4, h = the mean edge length: a step damps a wiggle of wavelength
  // w by 1 / (1 + time (2 pi h / w)^4), so 1 removes facets (w ~ 2h) and keeps w > 10h.
  double time = 1.0;
  // The length h of `time`; <= 0: the mean edge length. Fixing it keeps the smoothing scale
  // of the shape independent of how coarse the mesh is.
  double lengthScale = 0.0;
  // Keep only each free vertex's move along its normal. A long step (lengthScale at the
  // shape's scale, not the mesh's) moves vertices far, and its tangential part on an irregular
  // mesh folds triangles; the normal part is the change of shape.
  bool normalOnly = false;
  // Cotangent weights are clamped to [0, maxCotangent]: an obtuse or sliver triangle would
  // otherwise give negative or huge weights (the operator stays symmetric positive either way).
  double maxCotangent = 20.0;
  // The smallest lumped mass a free vertex's row is given, as a fraction of a regular
  // vertex's (an equilateral fan at the mean edge length). The flow's tangential moves crush
  // a few triangles within an iteration (on a dense 128 k-triangle surface the smallest mass
  // fell from 1e-2 to 1e-7 of a regular one in three steps), and through M^-1 their vertices'
  // rows then dominate the bi-Laplacian: the conjugate gradients went from 228 to 1,311 and
  // from 125 to 1,908 iterations. With a floor at 0.1 (under 1 % of the vertices there) the
  // longest solves took 352 and 387, with the same dihedral angles and crease; the paper's
  // examples gave the same bytes (Docs/Surfacing.md).
  double minimumMass = 0.1;
  // Conjugate-gradient stopping rule: residual relative to that of the current positions (the
  // step is solved for as a displacement), and an iteration cap (a step that reaches the cap
  // is still taken: the iterate is a partial step from the current positions).
  double tolerance = 1e-6;
  int maxIterations = 2000;
  // Solve by a sparse Cholesky factorisation (Eigen's SimplicialLDLT) instead: for long steps,
  // whose system conjugate gradients need thousands of iterations for.
  bool factorize = false;
  // > 0: the step pulls the Laplacian towards the surface's own mean-curvature normals,
  // smoothed over this length (heat diffusion of the scalar curvature, across the curves too),
  // instead of towards 0. Towards 0 the long-time limit is a minimal surface: between two
  // section curves it sags into a waist, and the two sides of a curve meet at a rounded crease.
  // With a smooth curvature target the fixed points are surfaces of smoothly varying mean
  // curvature (spheres, cylinders), as for surface-diffusion flow proper.
  double curvatureSmoothing = 0.0;
};

struct DiffusionFlowReport
{
  int freeVertices = 0;
  double meanEdgeLength = 0.0;
  double time = 0.0; // absolute step length (options.time * h^4)
  double largestMove = 0.0;
  int solverIterations = 0;
};

/// What a factorised step can keep for the next one on the same mesh: the symbolic part of the
/// sparse Cholesky factorisation (the fill-reducing ordering and the elimination tree). A step
/// whose matrix has the same sparsity pattern (the same free vertices and triangles: the three
/// flow steps and the shape step of one fairing iteration) then only factors the numbers again,
/// with the same result bit for bit as a fresh factorisation.
class VTKTOPORECONLOGIC_EXPORT DiffusionFactorisation
{
public:
  DiffusionFactorisation();
  ~DiffusionFactorisation();
  DiffusionFactorisation(const DiffusionFactorisation&) = delete;
  DiffusionFactorisation& operator=(const DiffusionFactorisation&) = delete;
  int analyses = 0; // symbolic analyses done (the rest of the factorisations reused one)
  int factorisations = 0;
  struct Impl;
  std::unique_ptr<Impl> impl;
};

/// One implicit step of surface-diffusion flow.
/// @param[in] surface  a triangle surface (closed or with a fixed boundary); points #V
/// @param[in] fixed  #V flags: 1 keeps the vertex where it is (the section curves)
/// @param[in] options  step length and weight clamp
/// @param[out] moved  #V new positions; fixed vertices are copied bit for bit
/// @param[out] report  sizes and the step taken
/// @param[out] error  why the step could not be taken (the system is not positive definite,
///   a coordinate is not finite); `moved` is then the input
/// @param[in,out] reuse  optional: a factorised step keeps its symbolic analysis there, and
///   reuses the one it finds when the pattern matches
/// @return true when the step was taken
VTKTOPORECONLOGIC_EXPORT bool surface_diffusion_step(const TriangleSurface& surface,
  const std::vector<char>& fixed,
  const DiffusionFlowOptions& options,
  std::vector<Eigen::Vector3d>& moved,
  DiffusionFlowReport& report,
  std::string& error,
  DiffusionFactorisation* reuse = nullptr);

} // namespace tcr

#endif
