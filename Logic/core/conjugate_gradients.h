// Conjugate gradients on several right-hand sides at once, for the fairing's symmetric positive
// definite systems (one per coordinate). Eigen's ConjugateGradient solves one column at a time
// and its product is sequential; here one pass over the matrix serves every column, and the
// rows are shared out between threads in fixed blocks whose partial sums are added in block
// order, so that the result is the same bytes whatever the number of threads.
// The iteration is Eigen's (Jacobi preconditioner, a column stops when its residual is below
// `tolerance` times its right-hand side), so the two agree to the tolerance. The product is
// A p with A as given (read by rows), not A^T p: a matrix symmetric only to rounding, as the
// flow's L M^-1 L^T is, gets its own system solved.
#ifndef tcr_conjugate_gradients_h
#define tcr_conjugate_gradients_h

#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace tcr
{

struct ConjugateGradientsReport
{
  int iterations = 0;     // matrix products, for the slowest column (Eigen's count + 1)
  bool converged = false; // every column reached the tolerance within the cap
  // The largest relative residual |r| / |b| at the end, r the recursively updated residual
  // (as Eigen's error), not b - A x computed again.
  double error = 0.0;
};

/// Solves A x = b for every column b of `rhs` by preconditioned conjugate gradients.
/// @param[in] A        square, symmetric positive definite, both triangles stored
/// @param[in] rhs      right-hand sides, one a column
/// @param[in,out] x    in: the initial guess (resized to zero when its size does not match);
///                     out: the solution
/// @returns false when A, b or the guess hold a NaN or an infinity, an iterate is not finite,
///          or the sizes do not match (x is then left as the guess); not reaching the tolerance
///          within maxIterations is not a failure (see report.converged).
VTKTOPORECONLOGIC_EXPORT bool solve_conjugate_gradients(const Eigen::SparseMatrix<double>& A,
  const Eigen::MatrixXd& rhs,
  double tolerance,
  int maxIterations,
  Eigen::MatrixXd& x,
  ConjugateGradientsReport& report);

} // namespace tcr

#endif
