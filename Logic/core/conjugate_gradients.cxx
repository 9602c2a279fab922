// Blocked multi-column conjugate gradients (see conjugate_gradients.h).
#include "core/conjugate_gradients.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tcr
{

namespace
{
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// The matrix by rows, so that a row of the product is a row of the storage (A p exactly, not
// A^T p: the flow's L M^-1 L^T is symmetric only to rounding).
using RowSparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// Rows are processed in blocks of this many; the block, not the thread, is the unit of every
// partial sum, which is what makes the sums independent of the thread count.
constexpr int kBlockRows = 2048;

struct Blocks
{
  int rows = 0;
  int columns = 0;
  int count = 0;
  // Per block and column partial sums, added in block order by total().
  std::vector<double> partial;

  Blocks(int n, int k)
    : rows(n)
    , columns(k)
    , count((n + kBlockRows - 1) / kBlockRows)
    , partial(static_cast<std::size_t>(count) * k, 0.0)
  {
  }

  template <typename Body>
  void for_each(Body body)
  {
    vtkSMPTools::For(0, count, 1, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType b = first; b < last; ++b)
      {
        const int begin = static_cast<int>(b) * kBlockRows;
        body(static_cast<int>(b), begin, std::min(rows, begin + kBlockRows));
      }
    });
  }

  double* sums(int block) { return partial.data() + static_cast<std::size_t>(block) * columns; }

  double total(int column) const
  {
    double s = 0.0;
    for (int b = 0; b < count; ++b)
    {
      s += partial[static_cast<std::size_t>(b) * columns + column];
    }
    return s;
  }
};

// y = A p over rows [begin, end), with the partial sums of p . y per column into `dots`. K
// columns known at compile time keep the row's sums in registers (through y they would be
// reloaded at every entry).
template <int K>
void multiply_rows_fixed(const RowSparse& A, const RowMatrix& p, RowMatrix& y,
  int begin, int end, double* dots)
{
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const double* pd = p.data();
  double dot[K] = {};
  for (int i = begin; i < end; ++i)
  {
    double sum[K] = {};
    for (int e = outer[i]; e < outer[i + 1]; ++e)
    {
      const double a = value[e];
      const double* pj = pd + static_cast<std::ptrdiff_t>(inner[e]) * K;
      for (int c = 0; c < K; ++c)
      {
        sum[c] += a * pj[c];
      }
    }
    double* yi = y.data() + static_cast<std::ptrdiff_t>(i) * K;
    const double* pi = pd + static_cast<std::ptrdiff_t>(i) * K;
    for (int c = 0; c < K; ++c)
    {
      yi[c] = sum[c];
      dot[c] += pi[c] * sum[c];
    }
  }
  for (int c = 0; c < K; ++c)
  {
    dots[c] = dot[c];
  }
}

// The iteration on K columns at once, the rows K doubles apart (row-major storage).
template <int K>
struct Solver
{
  const RowSparse& A;
  const Eigen::VectorXd& inverseDiagonal;
  int n;
  RowMatrix X, R, P, T; // iterate, residual, search direction, A P
  Blocks blocks;
  double alpha[K] = {}, beta[K] = {};

  Solver(const RowSparse& a, const Eigen::VectorXd& d)
    : A(a)
    , inverseDiagonal(d)
    , n(static_cast<int>(a.rows()))
    , X(RowMatrix::Zero(n, K))
    , R(RowMatrix::Zero(n, K))
    , P(RowMatrix::Zero(n, K))
    , T(RowMatrix::Zero(n, K))
    , blocks(n, 3 * K)
  {
  }

  // T = A P over rows [begin, end), and the partial sums of P . T.
  void multiply(int begin, int end, double* dots)
  {
    multiply_rows_fixed<K>(A, P, T, begin, end, dots);
  }

  // X += alpha P, R -= alpha T over the rows; sums of |R|^2 and R . D^-1 R.
  void update(int begin, int end, double* r2, double* rz)
  {
    double* __restrict x = X.data();
    double* __restrict r = R.data();
    const double* __restrict p = P.data();
    const double* __restrict t = T.data();
    double a[K], s2[K] = {}, sz[K] = {};
    for (int c = 0; c < K; ++c)
    {
      a[c] = alpha[c];
    }
    for (int i = begin; i < end; ++i)
    {
      const double d = inverseDiagonal[i];
      for (int c = 0; c < K; ++c)
      {
        const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) * K + c;
        x[j] += a[c] * p[j];
        r[j] -= a[c] * t[j];
        s2[c] += r[j] * r[j];
        sz[c] += r[j] * d * r[j];
      }
    }
    for (int c = 0; c < K; ++c)
    {
      r2[c] = s2[c];
      rz[c] = sz[c];
    }
  }

  // P = D^-1 R + beta P over the rows.
  void direct(int begin, int end)
  {
    const double* __restrict r = R.data();
    double* __restrict p = P.data();
    double b[K];
    for (int c = 0; c < K; ++c)
    {
      b[c] = beta[c];
    }
    for (int i = begin; i < end; ++i)
    {
      const double d = inverseDiagonal[i];
      for (int c = 0; c < K; ++c)
      {
        const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) * K + c;
        p[j] = d * r[j] + b[c] * p[j];
      }
    }
  }

  // Column `c` of the sums: 0..K-1 the products, K.. the squared residuals, 2K.. r . z.
  double total(int c) const { return blocks.total(c); }

  bool run(const RowMatrix& B, double tolerance, int maxIterations, ConjugateGradientsReport& report)
  {
    // R = B - A X and P = D^-1 R, with the sums |B|^2 (in the products' place), |R|^2 and
    // R . D^-1 R. (P is written from R alone: a direction made as D^-1 R + 0 P would carry a
    // NaN of the uninitialised storage into every iterate.)
    blocks.for_each([&](int block, int begin, int end) {
      double* sums = blocks.sums(block);
      multiply_rows_fixed<K>(A, X, T, begin, end, sums);
      for (int c = 0; c < K; ++c)
      {
        sums[c] = sums[K + c] = sums[2 * K + c] = 0.0;
      }
      for (int i = begin; i < end; ++i)
      {
        for (int c = 0; c < K; ++c)
        {
          const double res = B(i, c) - T(i, c);
          R(i, c) = res;
          P(i, c) = inverseDiagonal[i] * res; // the first direction
          sums[c] += B(i, c) * B(i, c);
          sums[K + c] += res * res;
          sums[2 * K + c] += res * inverseDiagonal[i] * res;
        }
      }
    });
    double threshold[K], rhsNorm2[K], residualNorm2[K], absNew[K];
    bool active[K];
    for (int c = 0; c < K; ++c)
    {
      rhsNorm2[c] = total(c);
      residualNorm2[c] = total(K + c);
      absNew[c] = total(2 * K + c);
      if (!std::isfinite(rhsNorm2[c]) || !std::isfinite(residualNorm2[c]) || !std::isfinite(absNew[c]))
      {
        return false; // a NaN or an infinity in A, b or the guess: nothing to iterate on
      }
      threshold[c] = std::max(tolerance * tolerance * rhsNorm2[c], std::numeric_limits<double>::min());
      if (rhsNorm2[c] == 0.0)
      {
        X.col(c).setZero(); // A x = 0 has the solution 0
        residualNorm2[c] = 0.0;
      }
      active[c] = rhsNorm2[c] > 0.0 && residualNorm2[c] >= threshold[c];
    }

    int iteration = 0;
    while (iteration < maxIterations && std::find(active, active + K, true) != active + K)
    {
      blocks.for_each([&](int block, int begin, int end) { multiply(begin, end, blocks.sums(block)); });
      for (int c = 0; c < K; ++c)
      {
        const double pAp = total(c);
        alpha[c] = active[c] && pAp != 0.0 ? absNew[c] / pAp : 0.0;
      }
      blocks.for_each([&](int block, int begin, int end) {
        double* sums = blocks.sums(block);
        update(begin, end, sums + K, sums + 2 * K);
      });
      ++iteration;
      for (int c = 0; c < K; ++c)
      {
        beta[c] = 0.0;
        if (!active[c])
        {
          continue;
        }
        residualNorm2[c] = total(K + c);
        const double absOld = absNew[c];
        absNew[c] = total(2 * K + c);
        if (!std::isfinite(residualNorm2[c]) || !std::isfinite(absNew[c]) || !std::isfinite(alpha[c]))
        {
          return false;
        }
        active[c] = !(residualNorm2[c] < threshold[c]);
        beta[c] = active[c] && absOld != 0.0 ? absNew[c] / absOld : 0.0;
      }
      if (std::find(active, active + K, true) != active + K)
      {
        // A finished column's direction restarts (its beta is 0) and is never used again: its
        // alpha is 0 from now on.
        blocks.for_each([&](int, int begin, int end) { direct(begin, end); });
      }
    }
    report.iterations = std::max(report.iterations, iteration);
    for (int c = 0; c < K; ++c)
    {
      const double error = rhsNorm2[c] > 0.0 ? std::sqrt(residualNorm2[c] / rhsNorm2[c]) : 0.0;
      report.error = std::max(report.error, error);
      report.converged = report.converged && !active[c];
    }
    return X.allFinite();
  }
};
} // namespace

bool solve_conjugate_gradients(const Eigen::SparseMatrix<double>& matrix,
  const Eigen::MatrixXd& rhs,
  double tolerance,
  int maxIterations,
  Eigen::MatrixXd& x,
  ConjugateGradientsReport& report)
{
  report = ConjugateGradientsReport();
  report.converged = true;
  const int n = static_cast<int>(matrix.rows());
  const int k = static_cast<int>(rhs.cols());
  if (x.rows() != n || x.cols() != k)
  {
    x = Eigen::MatrixXd::Zero(n, k);
  }
  if (n == 0 || k == 0)
  {
    return true;
  }
  if (rhs.rows() != n || matrix.cols() != n)
  {
    return false;
  }
  const RowSparse A = matrix; // compressed, by rows (one O(nnz) copy against hundreds of products)

  // Jacobi preconditioner, 1 where the diagonal is 0 (as Eigen's DiagonalPreconditioner).
  Eigen::VectorXd inverseDiagonal = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i)
  {
    for (RowSparse::InnerIterator it(A, i); it; ++it)
    {
      if (it.col() == i && it.value() != 0.0)
      {
        inverseDiagonal[i] = 1.0 / it.value();
      }
    }
  }

  // Three columns (the coordinates) together; any other count one column at a time (the
  // columns are independent systems either way).
  Eigen::MatrixXd solution = x;
  if (k == 3)
  {
    Solver<3> solver(A, inverseDiagonal);
    solver.X = x;
    if (!solver.run(rhs, tolerance, maxIterations, report))
    {
      return false;
    }
    solution = solver.X;
  }
  else
  {
    for (int c = 0; c < k; ++c)
    {
      Solver<1> solver(A, inverseDiagonal);
      solver.X = x.col(c);
      if (!solver.run(rhs.col(c), tolerance, maxIterations, report))
      {
        return false;
      }
      solution.col(c) = solver.X;
    }
  }
  x = solution;
  return true;
}

} // namespace tcr
