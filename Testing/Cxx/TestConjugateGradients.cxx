// The fairing's conjugate gradients (core/conjugate_gradients.h): the solution of a system
// whose answer is known (a factorisation's), each column on its own, a zero right-hand side, a
// guess that is already the answer, the same bytes on one thread as on two and whatever the
// allocator hands back, A's own system when A is symmetric only to rounding, an uncompressed
// matrix, and refusals of what cannot be solved (NaN, infinity).
#include "core/conjugate_gradients.h"

#include <Eigen/SparseCholesky>
#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace
{
// M + t L^2 on an m x m grid (L the 5-point Laplacian with a small shift): symmetric positive
// definite, with the bi-Laplacian's two-ring stencil, as the flow's systems are.
Eigen::SparseMatrix<double> grid_bilaplacian(int m, double t)
{
  const int n = m * m;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int v = i * m + j;
      double degree = 0.0;
      for (const auto& [di, dj] : { std::pair<int, int>(-1, 0), { 1, 0 }, { 0, -1 }, { 0, 1 } })
      {
        if (i + di >= 0 && i + di < m && j + dj >= 0 && j + dj < m)
        {
          entries.emplace_back(v, (i + di) * m + j + dj, -1.0);
          degree += 1.0;
        }
      }
      entries.emplace_back(v, v, degree + 1e-3);
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseMatrix<double> A = t * (L * L);
  for (int v = 0; v < n; ++v)
  {
    A.coeffRef(v, v) += 1.0;
  }
  A.makeCompressed();
  return A;
}

Eigen::MatrixXd random_columns(int n, int k, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd b(n, k);
  for (int i = 0; i < n; ++i)
  {
    for (int c = 0; c < k; ++c)
    {
      b(i, c) = normal(random);
    }
  }
  return b;
}

Eigen::MatrixXd solve(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& b,
  double tolerance, tcr::ConjugateGradientsReport& report, Eigen::MatrixXd guess = Eigen::MatrixXd())
{
  Eigen::MatrixXd x = guess;
  EXPECT_TRUE(tcr::solve_conjugate_gradients(A, b, tolerance, 5000, x, report));
  return x;
}
} // namespace

TEST(ConjugateGradients, ThreeColumnsAgreeWithAFactorisation)
{
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(40, 5.0);
  const Eigen::MatrixXd b = random_columns(static_cast<int>(A.rows()), 3, 1);
  tcr::ConjugateGradientsReport report;
  const Eigen::MatrixXd x = solve(A, b, 1e-10, report);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  const Eigen::MatrixXd exact = ldlt.solve(b);
  EXPECT_TRUE(report.converged);
  EXPECT_GT(report.iterations, 10); // it iterated: the system is not trivial
  EXPECT_LT(report.error, 1e-10);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_LT((x.col(c) - exact.col(c)).norm(), 1e-8 * exact.col(c).norm()) << "column " << c;
    EXPECT_LT((A * x.col(c) - b.col(c)).norm(), 1e-10 * b.col(c).norm() * 1.0001);
  }
}

TEST(ConjugateGradients, EachColumnIsItsOwnSystem)
{
  // Solved together or alone (one column, and two, which go column by column), a column gets
  // the same answer to the tolerance; a zero column gets zero, and does not hold the others.
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(30, 2.0);
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd b = random_columns(n, 3, 2);
  b.col(1).setZero();
  tcr::ConjugateGradientsReport together, alone, pair;
  // A guess that is not zero for the zero column too: its answer is 0 all the same.
  const Eigen::MatrixXd x = solve(A, b, 1e-9, together, random_columns(n, 3, 12));
  const Eigen::MatrixXd x0 = solve(A, b.col(0), 1e-9, alone);
  const Eigen::MatrixXd x02 = solve(A, Eigen::MatrixXd(b.leftCols(1)).replicate(1, 2), 1e-9, pair);
  EXPECT_TRUE(together.converged && alone.converged && pair.converged);
  EXPECT_LT((x.col(0) - x0.col(0)).norm(), 1e-6 * x0.norm()); // another guess: to the tolerance
  EXPECT_LT((x02.col(1) - x0.col(0)).norm(), 1e-12 * x0.norm());
  EXPECT_EQ(x.col(1).norm(), 0.0);
  EXPECT_GT(x.col(2).norm(), 0.0);
}

TEST(ConjugateGradients, AGuessThatIsTheAnswerNeedsNoIteration)
{
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(20, 1.0);
  const Eigen::MatrixXd x = random_columns(static_cast<int>(A.rows()), 3, 3);
  const Eigen::MatrixXd b = A * x;
  tcr::ConjugateGradientsReport report;
  const Eigen::MatrixXd solved = solve(A, b, 1e-6, report, x);
  EXPECT_EQ(report.iterations, 0);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(solved, x);
}

TEST(ConjugateGradients, TheSameBytesOnOneThreadAsOnTwo)
{
  // Several blocks of rows (the partial sums are per block, added in block order).
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(110, 20.0); // 12,100 rows
  const Eigen::MatrixXd b = random_columns(static_cast<int>(A.rows()), 3, 4);
  tcr::ConjugateGradientsReport one, two;
  vtkSMPTools::Initialize(1);
  const Eigen::MatrixXd x1 = solve(A, b, 1e-8, one);
  vtkSMPTools::Initialize(2);
  const Eigen::MatrixXd x2 = solve(A, b, 1e-8, two);
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(one.iterations, two.iterations);
  ASSERT_EQ(x1.size(), x2.size());
  EXPECT_EQ(0, std::memcmp(x1.data(), x2.data(), sizeof(double) * x1.size()));
}

TEST(ConjugateGradients, ASystemThatBlowsUpIsRefused)
{
  // A right-hand side with an infinite entry: no finite iterate, so false and x as it was.
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(10, 1.0);
  Eigen::MatrixXd b = random_columns(static_cast<int>(A.rows()), 3, 5);
  b(7, 2) = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(A.rows(), 3);
  tcr::ConjugateGradientsReport report;
  EXPECT_FALSE(tcr::solve_conjugate_gradients(A, b, 1e-6, 100, x, report));
  EXPECT_EQ(x.norm(), 0.0);
}

TEST(ConjugateGradients, ANaNInTheMatrixOrTheRightHandSideIsRefused)
{
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(10, 1.0);
  const int n = static_cast<int>(A.rows());
  for (const int k : { 1, 3 })
  {
    Eigen::MatrixXd b = random_columns(n, k, 8);
    b.col(k - 1).setConstant(std::numeric_limits<double>::quiet_NaN()); // every column's NaN
    Eigen::MatrixXd x;
    tcr::ConjugateGradientsReport report;
    EXPECT_FALSE(tcr::solve_conjugate_gradients(A, b, 1e-6, 100, x, report)) << k;
    Eigen::SparseMatrix<double> bad = A;
    bad.coeffRef(3, 3) = std::numeric_limits<double>::quiet_NaN();
    x.resize(0, 0);
    EXPECT_FALSE(tcr::solve_conjugate_gradients(bad, random_columns(n, k, 9), 1e-6, 100, x, report)) << k;
  }
}

TEST(ConjugateGradients, AMatrixSymmetricOnlyToRoundingGetsItsOwnSystemSolved)
{
  // The flow's L M^-1 L^T differs from its transpose in the last bits; here by far more, so
  // that solving the transpose's system would show: the answer must be A's own.
  Eigen::SparseMatrix<double> A = grid_bilaplacian(20, 1.0);
  for (int k = 0; k < A.outerSize(); ++k)
  {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
    {
      if (it.row() < it.col())
      {
        it.valueRef() *= 1.0 + 1e-4;
      }
    }
  }
  const Eigen::MatrixXd b = random_columns(static_cast<int>(A.rows()), 3, 10);
  tcr::ConjugateGradientsReport report;
  const Eigen::MatrixXd x = solve(A, b, 1e-12, report);
  EXPECT_LT((A * x - b).norm(), 1e-9 * b.norm());
  EXPECT_GT((Eigen::SparseMatrix<double>(A.transpose()) * x - b).norm(), 1e-6 * b.norm());
}

TEST(ConjugateGradients, AnUncompressedMatrixIsSolvedAsItsCompressedCopy)
{
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(15, 2.0);
  Eigen::SparseMatrix<double> loose = A;
  loose.uncompress();
  loose.reserve(Eigen::VectorXi::Constant(loose.cols(), 2)); // room left in every column
  ASSERT_FALSE(loose.isCompressed());
  const Eigen::MatrixXd b = random_columns(static_cast<int>(A.rows()), 3, 11);
  tcr::ConjugateGradientsReport r1, r2;
  const Eigen::MatrixXd x1 = solve(A, b, 1e-8, r1);
  const Eigen::MatrixXd x2 = solve(loose, b, 1e-8, r2);
  EXPECT_EQ(x1, x2);
}

TEST(ConjugateGradients, AnIterationCapIsNotAFailure)
{
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(40, 50.0);
  const Eigen::MatrixXd b = random_columns(static_cast<int>(A.rows()), 3, 6);
  Eigen::MatrixXd x;
  tcr::ConjugateGradientsReport report;
  EXPECT_TRUE(tcr::solve_conjugate_gradients(A, b, 1e-12, 3, x, report));
  EXPECT_EQ(report.iterations, 3);
  EXPECT_FALSE(report.converged);
  EXPECT_GT(report.error, 1e-12);
  EXPECT_LT(report.error, 1.0); // three steps still reduce the residual
}

TEST(ConjugateGradients, StorageThatHeldNaNsBeforeDoesNotLeakIn)
{
  // The solver's work arrays are fresh allocations; the allocator hands back what a caller
  // just freed. A first direction made as D^-1 r + 0 p from such storage turned its NaNs into
  // a failed solve, now and then, under load (the fairing then fell back to a zero curvature
  // target: the same input gave another surface). Blocks freed full of NaNs first, then solves.
  const Eigen::SparseMatrix<double> A = grid_bilaplacian(60, 3.0);
  const int n = static_cast<int>(A.rows());
  const Eigen::MatrixXd b = random_columns(n, 3, 7);
  Eigen::MatrixXd reference, reference1;
  tcr::ConjugateGradientsReport first;
  ASSERT_TRUE(tcr::solve_conjugate_gradients(A, b, 1e-6, 2000, reference, first));
  ASSERT_TRUE(tcr::solve_conjugate_gradients(A, b.col(0), 1e-6, 2000, reference1, first));
  for (int round = 0; round < 20; ++round)
  {
    {
      std::vector<std::vector<double>> poisoned;
      for (int k = 0; k < 8; ++k)
      {
        poisoned.emplace_back(static_cast<std::size_t>(n) * 3, std::numeric_limits<double>::quiet_NaN());
      }
    }
    Eigen::MatrixXd x;
    tcr::ConjugateGradientsReport report;
    ASSERT_TRUE(tcr::solve_conjugate_gradients(A, b, 1e-6, 2000, x, report)) << "round " << round;
    ASSERT_EQ(x, reference) << "round " << round; // the same bytes, not merely finite ones
    Eigen::MatrixXd x1;
    ASSERT_TRUE(tcr::solve_conjugate_gradients(A, b.col(0), 1e-6, 2000, x1, report)) << "round " << round;
    ASSERT_EQ(x1, reference1) << "round " << round;
  }
}
