// The semi-implicit surface-diffusion step (see surface_diffusion_flow.h). Assembly is serial
// and in triangle order, and the conjugate gradients sum in fixed blocks of rows
// (core/conjugate_gradients.h), so the same surface gives the same matrix and the same
// solution bit for bit, whatever the thread count.
//
// surface_diffusion_step runs the passes: number_free_vertices, assemble_stiffness_and_mass,
// build_free_system, solve_for_displacement, move_free_vertices.
#include "surfacing/surface_diffusion_flow.h"
#include "core/conjugate_gradients.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace tcr
{

struct DiffusionFactorisation::Impl
{
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  std::vector<int> outer, inner; // the analysed pattern (compressed storage)

  bool has_pattern_of(const Eigen::SparseMatrix<double>& A) const
  {
    return analysed && A.isCompressed() && A.cols() + 1 == static_cast<Eigen::Index>(outer.size()) &&
      A.nonZeros() == static_cast<Eigen::Index>(inner.size()) &&
      std::equal(outer.begin(), outer.end(), A.outerIndexPtr()) &&
      std::equal(inner.begin(), inner.end(), A.innerIndexPtr());
  }

  void remember_pattern(const Eigen::SparseMatrix<double>& A)
  {
    analysed = A.isCompressed();
    outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + (analysed ? A.cols() + 1 : 0));
    inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + (analysed ? A.nonZeros() : 0));
  }

  void forget_pattern()
  {
    analysed = false;
    outer.clear();
    inner.clear();
  }
};

DiffusionFactorisation::DiffusionFactorisation()
  : impl(std::make_unique<Impl>())
{
}

DiffusionFactorisation::~DiffusionFactorisation() = default;

namespace
{
// The linear system of one step, for the free vertices, and what assembling it measures.
struct DiffusionSystem
{
  std::vector<int> unknown; // #V: the free vertex's unknown, -1 for a fixed vertex
  int n = 0; // unknowns
  std::vector<Eigen::Triplet<double>> entries; // of Lf
  Eigen::VectorXd mass;
  Eigen::MatrixXd fixedLaplacian; // L xc
  // With a curvature target: L x of every vertex, and the triplets of s^2 (-L) for its heat step.
  Eigen::MatrixXd laplacian;
  std::vector<Eigen::Triplet<double>> heatEntries;
  Eigen::MatrixXd curvatureTarget; // b (#V x 3) or empty
  double lengthSum = 0.0;
  long long lengths = 0;
  Eigen::SparseMatrix<double> A; // Mf + t Lf M^-1 Lf^T
  Eigen::MatrixXd rhs;
  Eigen::MatrixXd guess; // the current positions of the free vertices
};

/// The cotangent weight (cot a) / 2 of the edge facing the corner whose sides are u and v,
/// clamped to [0, maxCotangent / 2].
double edge_weight(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double maxCotangent)
{
  const double sine = u.cross(v).norm();
  const double cotangent = sine > 0.0 ? u.dot(v) / sine : maxCotangent;
  return 0.5 * std::max(0.0, std::min(maxCotangent, cotangent));
}

/// Area-weighted unit vertex normals (zero where every triangle around is degenerate).
std::vector<Eigen::Vector3d> vertex_normals(const TriangleSurface& surface)
{
  std::vector<Eigen::Vector3d> normals(surface.points.size(), Eigen::Vector3d::Zero());
  for (const std::array<int, 3>& tri : surface.triangles)
  {
    const Eigen::Vector3d n = (surface.points[tri[1]] - surface.points[tri[0]])
                                .cross(surface.points[tri[2]] - surface.points[tri[0]]);
    for (const int v : tri)
    {
      normals[v] += n;
    }
  }
  for (Eigen::Vector3d& n : normals)
  {
    n = n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::Zero();
  }
  return normals;
}

/// Numbers the unknowns, the free vertices, in vertex order; returns how many there are.
int number_free_vertices(int nv, const std::vector<char>& fixed, std::vector<int>& unknown)
{
  unknown.assign(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
  {
    const bool isFixed = v < static_cast<int>(fixed.size()) && fixed[v];
    if (!isFixed)
    {
      unknown[v] = n++;
    }
  }
  return n;
}

/// The operator of the current surface: the free rows of the cotangent stiffness, the lumped
/// mass, the fixed vertices' part of L, and the edge lengths (for h); with a curvature target
/// also L x and the heat step's matrix, from the same weights.
void assemble_stiffness_and_mass(const TriangleSurface& surface,
  const DiffusionFlowOptions& options,
  DiffusionSystem& system)
{
  const int nv = static_cast<int>(surface.points.size());
  // Cotangent stiffness L (off-diagonal w_ij = (cot a + cot b) / 2, diagonal -sum), kept only
  // in the rows of the free vertices (Lf, n x #V), and lumped (barycentric) mass. With the
  // fixed positions xc (free ones zero), the system for the free vertices is
  //   (Mf + t Lf M^-1 Lf^T) xf = Mf xf_old - t Lf M^-1 L xc.
  const std::vector<int>& unknown = system.unknown;
  std::vector<Eigen::Triplet<double>>& entries = system.entries;
  entries.reserve(surface.triangles.size() * 12);
  system.mass = Eigen::VectorXd::Zero(nv);
  system.fixedLaplacian = Eigen::MatrixXd::Zero(nv, 3); // L xc
  Eigen::VectorXd& mass = system.mass;
  Eigen::MatrixXd& fixedLaplacian = system.fixedLaplacian;
  double& lengthSum = system.lengthSum;
  long long& lengths = system.lengths;
  const bool target = options.curvatureSmoothing > 0.0;
  const double s2 = options.curvatureSmoothing * options.curvatureSmoothing;
  if (target)
  {
    system.laplacian = Eigen::MatrixXd::Zero(nv, 3);
    system.heatEntries.reserve(surface.triangles.size() * 12);
  }
  auto fixedPoint = [&](int v) -> Eigen::RowVector3d {
    if (unknown[v] >= 0)
    {
      return Eigen::RowVector3d::Zero();
    }
    return surface.points[v].transpose();
  };
  for (const std::array<int, 3>& tri : surface.triangles)
  {
    const Eigen::Vector3d* p[3] = { &surface.points[tri[0]], &surface.points[tri[1]],
      &surface.points[tri[2]] };
    const double area2 = (*p[1] - *p[0]).cross(*p[2] - *p[0]).norm();
    for (int k = 0; k < 3; ++k)
    {
      mass[tri[k]] += area2 / 6.0;
      // The angle at corner k faces the edge (k+1, k+2).
      const Eigen::Vector3d u = *p[(k + 1) % 3] - *p[k];
      const double w = edge_weight(u, *p[(k + 2) % 3] - *p[k], options.maxCotangent);
      const int i = tri[(k + 1) % 3];
      const int j = tri[(k + 2) % 3];
      for (const auto [a, b] : { std::pair<int, int>(i, j), std::pair<int, int>(j, i) })
      {
        if (unknown[a] >= 0)
        {
          entries.emplace_back(unknown[a], b, w);
          entries.emplace_back(unknown[a], a, -w);
        }
        fixedLaplacian.row(a) += w * (fixedPoint(b) - fixedPoint(a));
        if (target)
        {
          system.laplacian.row(a) += w * (surface.points[b] - surface.points[a]).transpose();
          // (M - s^2 L): L's off-diagonal +w, diagonal -sum w.
          system.heatEntries.emplace_back(a, b, s2 * -w);
          system.heatEntries.emplace_back(a, a, s2 * w);
        }
      }
      lengthSum += u.norm();
      ++lengths;
    }
  }
}

/// The target of the Laplacian at every vertex: the current mean-curvature normal (L x . n)
/// n, its scalar part smoothed by one implicit heat step (M - s^2 L) k' = M k over the whole
/// surface. Returns false (b unchanged) when the smoothing cannot be solved.
bool smoothed_curvature_normals(const TriangleSurface& surface,
  const DiffusionFlowOptions& options,
  const DiffusionSystem& system,
  Eigen::MatrixXd& b)
{
  const int nv = static_cast<int>(surface.points.size());
  const Eigen::VectorXd& mass = system.mass;
  const std::vector<Eigen::Vector3d> normals = vertex_normals(surface);
  Eigen::VectorXd curvature(nv); // (L x . n) / M: twice the mean curvature, signed
  for (int v = 0; v < nv; ++v)
  {
    curvature[v] = system.laplacian.row(v).dot(normals[v].transpose()) / mass[v];
  }
  std::vector<Eigen::Triplet<double>> entries = system.heatEntries;
  for (int v = 0; v < nv; ++v)
  {
    entries.emplace_back(v, v, mass[v]);
  }
  Eigen::SparseMatrix<double> A(nv, nv);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixXd smoothed = curvature; // the guess
  ConjugateGradientsReport cg;
  if (!solve_conjugate_gradients(A, mass.cwiseProduct(curvature), 1e-8, options.maxIterations,
        smoothed, cg))
  {
    return false;
  }
  b.resize(nv, 3);
  for (int v = 0; v < nv; ++v)
  {
    b.row(v) = mass[v] * smoothed(v, 0) * normals[v].transpose();
  }
  return true;
}

/// The system (Mf + t Lf M^-1 Lf^T) xf = Mf xf_old - t Lf M^-1 L xc for a step of length
/// time, and its initial guess, the current positions.
void build_free_system(const TriangleSurface& surface,
  const DiffusionFlowOptions& options,
  double meanEdgeLength,
  double time,
  DiffusionSystem& system)
{
  const int nv = static_cast<int>(surface.points.size());
  const int n = system.n;
  const std::vector<int>& unknown = system.unknown;
  Eigen::VectorXd& mass = system.mass;
  // A vertex of zero mass (only degenerate triangles around it) gets the mass of a regular
  // vertex, so that M^-1 exists; its row then only pulls it towards its neighbours. One of
  // almost no mass gets at least options.minimumMass of it (surface_diffusion_flow.h).
  // Scaled by the mesh's edge length, not the step's (a shape step's is far longer).
  const double regularMass = std::sqrt(3.0) / 4.0 * meanEdgeLength * meanEdgeLength * 2.0;
  for (int v = 0; v < nv; ++v)
  {
    if (!(mass[v] > 1e-12 * regularMass))
    {
      mass[v] = regularMass;
    }
    mass[v] = std::max(mass[v], options.minimumMass * regularMass);
  }
  const Eigen::VectorXd inverseMass = mass.cwiseInverse();
  if (options.curvatureSmoothing > 0.0 &&
    !smoothed_curvature_normals(surface, options, system, system.curvatureTarget))
  {
    system.curvatureTarget.resize(0, 3);
  }

  Eigen::SparseMatrix<double> Lf(n, nv);
  Lf.setFromTriplets(system.entries.begin(), system.entries.end());
  const Eigen::SparseMatrix<double> LfT = Lf.transpose();
  Eigen::SparseMatrix<double> A = Lf * (inverseMass.asDiagonal() * LfT);
  A *= time;
  Eigen::MatrixXd rhs(n, 3);
  Eigen::MatrixXd guess(n, 3);
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v] >= 0)
    {
      A.coeffRef(unknown[v], unknown[v]) += mass[v];
      rhs.row(unknown[v]) = mass[v] * surface.points[v].transpose();
      guess.row(unknown[v]) = surface.points[v].transpose();
    }
  }
  // With a curvature target b the step minimises |L x - b|^2_{M^-1} instead of |L x|^2_{M^-1}.
  const Eigen::MatrixXd target = system.curvatureTarget.rows() == nv
    ? Eigen::MatrixXd(system.fixedLaplacian - system.curvatureTarget)
    : system.fixedLaplacian;
  rhs -= time * (Lf * (inverseMass.asDiagonal() * target));
  system.A.swap(A);
  system.rhs.swap(rhs);
  system.guess.swap(guess);
}

/// Solves the system for the new positions x of the free vertices, starting from the guess.
/// Returns whether the solver succeeded.
bool solve_for_displacement(const DiffusionSystem& system,
  const DiffusionFlowOptions& options,
  Eigen::MatrixXd& x,
  DiffusionFlowReport& report,
  DiffusionFactorisation* reuse)
{
  const Eigen::SparseMatrix<double>& A = system.A;
  // Conjugate gradients for the displacement d = x' - x, A d = rhs - A x: the matrix is
  // symmetric positive definite and well conditioned for steps of a few h^4 (4x faster than a
  // sparse Cholesky factorisation of the two-ring stencil), and a residual relative to the
  // step itself, not to the coordinates, stops as soon as the step is known well enough. A long
  // step's matrix is ill conditioned (its condition number grows as t / h^4), so it is factored
  // instead.
  const Eigen::MatrixXd residual = system.rhs - A * system.guess;
  x = system.guess;
  bool solved = true;
  if (options.factorize)
  {
    DiffusionFactorisation local;
    DiffusionFactorisation& kept = reuse ? *reuse : local;
    DiffusionFactorisation::Impl& f = *kept.impl;
    if (!f.has_pattern_of(A))
    {
      f.solver.analyzePattern(A);
      f.remember_pattern(A);
      ++kept.analyses;
    }
    f.solver.factorize(A);
    ++kept.factorisations;
    solved = f.solver.info() == Eigen::Success;
    if (solved && residual.norm() > 0.0)
    {
      x += f.solver.solve(residual);
      solved = f.solver.info() == Eigen::Success;
    }
    if (!solved)
    {
      f.forget_pattern(); // a failed factorisation starts again from its analysis
    }
  }
  else if (residual.norm() > 0.0)
  {
    // The three coordinates side by side: one pass over the matrix serves all three, and the
    // result does not depend on the number of threads (core/conjugate_gradients.h).
    Eigen::MatrixXd d;
    ConjugateGradientsReport cg;
    solved = solve_conjugate_gradients(A, residual, options.tolerance, options.maxIterations, d, cg);
    report.solverIterations = cg.iterations;
    if (solved)
    {
      x += d;
    }
  }
  return solved;
}

/// Moves the free vertices to their solved positions, or along their normal only, and
/// records the largest move.
void move_free_vertices(const TriangleSurface& surface,
  const DiffusionFlowOptions& options,
  const std::vector<int>& unknown,
  const Eigen::MatrixXd& x,
  std::vector<Eigen::Vector3d>& moved,
  DiffusionFlowReport& report)
{
  const int nv = static_cast<int>(surface.points.size());
  // The current surface's normals, for a move along the normal only.
  const std::vector<Eigen::Vector3d> normals =
    options.normalOnly ? vertex_normals(surface) : std::vector<Eigen::Vector3d>();
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v] >= 0)
    {
      moved[v] = x.row(unknown[v]).transpose();
      if (options.normalOnly)
      {
        // A vertex without a normal (only degenerate triangles around it) stays.
        const Eigen::Vector3d& n = normals[v];
        moved[v] = surface.points[v] + n * n.dot(moved[v] - surface.points[v]);
      }
      report.largestMove = std::max(report.largestMove, (moved[v] - surface.points[v]).norm());
    }
  }
}
} // namespace

bool surface_diffusion_step(const TriangleSurface& surface,
  const std::vector<char>& fixed,
  const DiffusionFlowOptions& options,
  std::vector<Eigen::Vector3d>& moved,
  DiffusionFlowReport& report,
  std::string& error,
  DiffusionFactorisation* reuse)
{
  report = DiffusionFlowReport();
  error.clear();
  moved = surface.points;
  const int nv = static_cast<int>(surface.points.size());
  for (const Eigen::Vector3d& p : surface.points)
  {
    if (!p.allFinite())
    {
      error = "a vertex coordinate is not finite";
      return false;
    }
  }

  // Unknowns: the free vertices, numbered in vertex order.
  DiffusionSystem system;
  system.n = number_free_vertices(nv, fixed, system.unknown);
  report.freeVertices = system.n;

  assemble_stiffness_and_mass(surface, options, system);
  if (system.lengths == 0)
  {
    error = "the surface has no triangles";
    return false;
  }
  report.meanEdgeLength = system.lengthSum / static_cast<double>(system.lengths);
  const double h = options.lengthScale > 0.0 ? options.lengthScale : report.meanEdgeLength;
  report.time = options.time * h * h * h * h;
  if (system.n == 0)
  {
    return true;
  }
  build_free_system(surface, options, report.meanEdgeLength, report.time, system);

  Eigen::MatrixXd x;
  const bool solved = solve_for_displacement(system, options, x, report, reuse);
  if (!x.allFinite() || !solved)
  {
    error = "the flow's linear system could not be solved";
    return false;
  }
  move_free_vertices(surface, options, system.unknown, x, moved, report);
  return true;
}

} // namespace tcr
