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

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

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
  // The cotangent stiffness L (#V x #V, by rows, diagonal stored) and where each row's
  // diagonal is in its storage.
  Eigen::SparseMatrix<double, Eigen::RowMajor> stiffness;
  std::vector<int> diagonal;
  Eigen::VectorXd mass;
  Eigen::MatrixXd fixedLaplacian; // L xc
  Eigen::MatrixXd laplacian; // with a curvature target: L x of every vertex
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

/// The pattern of L: every vertex's neighbours and itself, each row increasing, in compressed
/// row storage; `diagonal` gets each row's own entry.
void stiffness_pattern(const TriangleSurface& surface, Eigen::SparseMatrix<double, Eigen::RowMajor>& L,
  std::vector<int>& diagonal)
{
  const int nv = static_cast<int>(surface.points.size());
  std::vector<int> start(nv + 1, 0); // at most two neighbours a corner, and the vertex itself
  for (const std::array<int, 3>& tri : surface.triangles)
  {
    for (const int v : tri)
    {
      start[v + 1] += 2;
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    start[v + 1] += start[v] + 1;
  }
  std::vector<int> column(start[nv]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int v = 0; v < nv; ++v)
  {
    column[fill[v]++] = v;
  }
  for (const std::array<int, 3>& tri : surface.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      column[fill[tri[k]]++] = tri[(k + 1) % 3];
      column[fill[tri[k]]++] = tri[(k + 2) % 3];
    }
  }
  std::vector<int> outer(nv + 1, 0);
  std::vector<int> inner;
  inner.reserve(column.size());
  diagonal.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
  {
    std::sort(column.begin() + start[v], column.begin() + start[v + 1]);
    const auto last = std::unique(column.begin() + start[v], column.begin() + start[v + 1]);
    for (auto it = column.begin() + start[v]; it != last; ++it)
    {
      diagonal[v] = *it == v ? static_cast<int>(inner.size()) : diagonal[v];
      inner.push_back(*it);
    }
    outer[v + 1] = static_cast<int>(inner.size());
  }
  L = Eigen::SparseMatrix<double, Eigen::RowMajor>(nv, nv);
  L.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), L.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), L.innerIndexPtr());
  std::fill(L.valuePtr(), L.valuePtr() + inner.size(), 0.0);
}

/// Where column `j` is in row `i` of L (the row is short: a vertex's neighbours).
int entry_of(const Eigen::SparseMatrix<double, Eigen::RowMajor>& L, int i, int j)
{
  const int* inner = L.innerIndexPtr();
  const int* found = std::lower_bound(inner + L.outerIndexPtr()[i], inner + L.outerIndexPtr()[i + 1], j);
  return static_cast<int>(found - inner);
}

/// The operator of the current surface: the cotangent stiffness L, the lumped mass, the fixed
/// vertices' part of L x, and the edge lengths (for h); with a curvature target also L x.
void assemble_stiffness_and_mass(const TriangleSurface& surface,
  const DiffusionFlowOptions& options,
  DiffusionSystem& system)
{
  const int nv = static_cast<int>(surface.points.size());
  // Cotangent stiffness L (off-diagonal w_ij = (cot a + cot b) / 2, diagonal -sum) and lumped
  // (barycentric) mass. With the fixed positions xc (free ones zero), the system for the free
  // vertices (Lf: L's rows of the free vertices) is
  //   (Mf + t Lf M^-1 Lf^T) xf = Mf xf_old - t Lf M^-1 L xc.
  Eigen::SparseMatrix<double, Eigen::RowMajor>& L = system.stiffness;
  stiffness_pattern(surface, L, system.diagonal);
  double* value = L.valuePtr();
  system.mass = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd& mass = system.mass;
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
      value[entry_of(L, i, j)] += w;
      value[entry_of(L, j, i)] += w;
      value[system.diagonal[i]] -= w;
      value[system.diagonal[j]] -= w;
      system.lengthSum += u.norm();
      ++system.lengths;
    }
  }
  Eigen::MatrixXd positions(nv, 3), fixedPositions = Eigen::MatrixXd::Zero(nv, 3);
  for (int v = 0; v < nv; ++v)
  {
    positions.row(v) = surface.points[v].transpose();
    if (system.unknown[v] < 0)
    {
      fixedPositions.row(v) = positions.row(v);
    }
  }
  system.fixedLaplacian = L * fixedPositions;
  if (options.curvatureSmoothing > 0.0)
  {
    system.laplacian = L * positions;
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
  // (M - s^2 L), on L's pattern.
  const double s2 = options.curvatureSmoothing * options.curvatureSmoothing;
  Eigen::SparseMatrix<double, Eigen::RowMajor> heat = system.stiffness * -s2;
  for (int v = 0; v < nv; ++v)
  {
    heat.valuePtr()[system.diagonal[v]] += mass[v];
  }
  const Eigen::SparseMatrix<double> A = heat;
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

/// The jitter of the section curves is theirs, not the surface's to cancel. The Laplacian at a
/// fixed vertex sums its fixed neighbours along the curve too, and the step fits the free
/// vertices beside the curve to that whole Laplacian: on a jittered curve (a segmentation's, or
/// any drawn by hand) the curve's own second differences zigzag, and the flow bent the surface
/// beside it into fins and pillows to balance them (a torus on 8 oblique planes jittered by
/// 0.3-0.4 mm: 2-3 mm from the true surface on average, against 1-1.8 with this). The target of
/// each fixed row is relieved of the part of the curve's second difference that two passes of
/// (1/4, 1/2, 1/4) along the curve take out, which is the zigzag; a smooth curve's curvature
/// stays in the target, and with it what makes the two sides meet without a crease.
void exempt_curve_jitter(const DiffusionSystem& system, const TriangleSurface& surface,
  Eigen::MatrixXd& target)
{
  const int nv = static_cast<int>(surface.points.size());
  const std::vector<int>& unknown = system.unknown;
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& L = system.stiffness;
  // D: each fixed vertex's second difference along its fixed neighbours (the curve's own).
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(nv, 3);
  std::vector<std::vector<int>> along(nv);
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v] >= 0)
    {
      continue;
    }
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(L, v); it; ++it)
    {
      const int k = static_cast<int>(it.col());
      if (k != v && unknown[k] < 0)
      {
        D.row(v) += it.value() * (surface.points[k] - surface.points[v]).transpose();
        along[v].push_back(k);
      }
    }
  }
  // Its smooth part, where a vertex has two curve neighbours (not at crossings).
  Eigen::MatrixXd smooth = D;
  for (int pass = 0; pass < 2; ++pass)
  {
    Eigen::MatrixXd next = smooth;
    for (int v = 0; v < nv; ++v)
    {
      if (unknown[v] < 0 && along[v].size() == 2)
      {
        next.row(v) = 0.5 * smooth.row(v) + 0.25 * (smooth.row(along[v][0]) + smooth.row(along[v][1]));
      }
    }
    smooth.swap(next);
  }
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v] < 0)
    {
      target.row(v) -= D.row(v) - smooth.row(v);
    }
  }
}

/// Mf + t Lf M^-1 Lf^T (Lf: L's rows of the free vertices, `unknown` numbering them), row by
/// row in parallel: entry (i, j) is the sum over the neighbours k of i, in increasing order, of
/// (L_ik L_kj) / m_k. L is symmetric bit for bit, so each product is the same for (i, j) and
/// (j, i) and so is their sum: the matrix is exactly symmetric, and its compressed rows are its
/// compressed columns too. Faster than Eigen's sparse product (which it replaces), and the
/// same whatever the thread count.
Eigen::SparseMatrix<double> free_system_matrix(const Eigen::SparseMatrix<double, Eigen::RowMajor>& L,
  const std::vector<int>& unknown, int n, const Eigen::VectorXd& mass,
  const Eigen::VectorXd& inverseMass, double time)
{
  std::vector<int> vertexOf(n);
  for (std::size_t v = 0; v < unknown.size(); ++v)
  {
    if (unknown[v] >= 0)
    {
      vertexOf[unknown[v]] = static_cast<int>(v);
    }
  }
  const int* outer = L.outerIndexPtr();
  const int* inner = L.innerIndexPtr();
  const double* value = L.valuePtr();
  constexpr int kBlockRows = 1024;
  const int blocks = (n + kBlockRows - 1) / kBlockRows;
  struct Rows
  {
    std::vector<int> count, column;
    std::vector<double> entry;
  };
  std::vector<Rows> parts(blocks);
  // Scratch of n entries per thread, not per block (a block is 1024 rows).
  vtkSMPThreadLocal<std::vector<double>> sums;
  vtkSMPThreadLocal<std::vector<int>> rows;
  vtkSMPTools::For(0, blocks, 1, [&](vtkIdType first, vtkIdType last) {
    std::vector<double>& sum = sums.Local();
    std::vector<int>& row = rows.Local(); // the row that last touched a column
    if (static_cast<int>(sum.size()) != n)
    {
      sum.assign(n, 0.0);
      row.assign(n, -1);
    }
    std::vector<int> touched;
    for (vtkIdType b = first; b < last; ++b)
    {
      Rows& part = parts[b];
      for (int i = static_cast<int>(b) * kBlockRows; i < std::min(n, static_cast<int>(b + 1) * kBlockRows); ++i)
      {
        const int v = vertexOf[i];
        touched.clear();
        for (int e = outer[v]; e < outer[v + 1]; ++e)
        {
          const int k = inner[e];
          for (int f = outer[k]; f < outer[k + 1]; ++f)
          {
            const int j = unknown[inner[f]];
            if (j < 0)
            {
              continue;
            }
            if (row[j] != i)
            {
              row[j] = i;
              sum[j] = 0.0;
              touched.push_back(j);
            }
            sum[j] += value[e] * value[f] * inverseMass[k];
          }
        }
        std::sort(touched.begin(), touched.end());
        part.count.push_back(static_cast<int>(touched.size()));
        for (const int j : touched)
        {
          part.column.push_back(j);
          part.entry.push_back(time * sum[j] + (j == i ? mass[v] : 0.0));
        }
      }
    }
  });
  Eigen::Index entries = 0;
  for (const Rows& part : parts)
  {
    entries += static_cast<Eigen::Index>(part.column.size());
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.resizeNonZeros(entries);
  int r = 0, k = 0;
  A.outerIndexPtr()[0] = 0;
  for (const Rows& part : parts)
  {
    std::copy(part.column.begin(), part.column.end(), A.innerIndexPtr() + k);
    std::copy(part.entry.begin(), part.entry.end(), A.valuePtr() + k);
    for (const int c : part.count)
    {
      k += c;
      A.outerIndexPtr()[++r] = k;
    }
  }
  return A;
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

  Eigen::SparseMatrix<double> A = free_system_matrix(system.stiffness, unknown, n, mass, inverseMass, time);
  Eigen::MatrixXd rhs(n, 3);
  Eigen::MatrixXd guess(n, 3);
  // With a curvature target b the step minimises |L x - b|^2_{M^-1} instead of |L x|^2_{M^-1}.
  Eigen::MatrixXd target = system.curvatureTarget.rows() == nv
    ? Eigen::MatrixXd(system.fixedLaplacian - system.curvatureTarget)
    : system.fixedLaplacian;
  exempt_curve_jitter(system, surface, target);
  const Eigen::MatrixXd pull = system.stiffness * (inverseMass.asDiagonal() * target); // L M^-1 b
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v] >= 0)
    {
      rhs.row(unknown[v]) = mass[v] * surface.points[v].transpose() - time * pull.row(v);
      guess.row(unknown[v]) = surface.points[v].transpose();
    }
  }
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
