// The combinatorial Dirichlet problem of Grady 2006. The Laplacian restricted to the unknowns,
// L_II, is symmetric positive definite exactly when every connected component of unknowns
// touches a seed; that is checked first (by union-find) so that the failure names the cause
// instead of surfacing as a zero pivot. Eigen's SimplicialLDLT with its default AMD ordering
// factors the tetrahedral-mesh Laplacians of a cell (10^4-10^5 unknowns) in well under a
// second; see Docs/Exploration.md for the figures against CHOLMOD.
//
// Passes: index_unknowns, compute_edge_weights, check_unknowns_reach_seeds,
// assemble_dirichlet_system, solve_dirichlet_system.
#include "exploration/random_walk.h"
#include "core/union_find.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tcr
{
namespace
{

// Numbers the non-seed vertices 0..n-1 (unknownIndex, -1 for seeds) so that the system has one
// row per unknown; rejects seed labels other than -1, 0 and 1.
bool index_unknowns(int pointCount, const std::vector<int>& seed, std::vector<int>& unknownIndex,
  int& n, RandomWalkReport& report)
{
  unknownIndex.assign(pointCount, -1);
  n = 0;
  for (int v = 0; v < pointCount; ++v)
  {
    if (seed[v] < 0)
    {
      unknownIndex[v] = n++;
    }
    else if (seed[v] > 1)
    {
      report.message = "seed label " + std::to_string(seed[v]) + " at vertex " +
        std::to_string(v) + " is not -1, 0 or 1";
      return false;
    }
  }
  return true;
}

// Eq. 2 edge weights (1 when unbiased), after checking that every edge joins two distinct
// vertices of the graph.
bool compute_edge_weights(int pointCount, const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& intensity, const RandomWalkOptions& options,
  std::vector<double>& weight, RandomWalkReport& report)
{
  const bool biased = !intensity.empty() && options.beta > 0.0;
  weight.assign(edges.size(), 1.0);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    const int a = edges[e][0];
    const int b = edges[e][1];
    if (a < 0 || b < 0 || a >= pointCount || b >= pointCount || a == b)
    {
      report.message = "edge " + std::to_string(e) + " is not a pair of distinct vertices";
      return false;
    }
    if (biased)
    {
      const double d = intensity[a] - intensity[b];
      weight[e] = std::max(options.minimumWeight, std::exp(-options.beta * d * d));
    }
  }
  return true;
}

// Checks that every connected component of unknowns touches a seed, so that a singular L_II is
// reported by the vertex that causes it rather than as a failed factorisation.
bool check_unknowns_reach_seeds(int pointCount, const std::vector<std::array<int, 2>>& edges,
  const std::vector<int>& unknownIndex, int n, RandomWalkReport& report)
{
  // Every component of unknowns must reach a seed, else L_II is singular.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> touchesSeed(n, 0);
  for (const auto& e : edges)
  {
    const int ia = unknownIndex[e[0]];
    const int ib = unknownIndex[e[1]];
    if (ia >= 0 && ib >= 0)
    {
      parent[find_root(parent, ia)] = find_root(parent, ib);
    }
  }
  for (const auto& e : edges)
  {
    const int ia = unknownIndex[e[0]];
    const int ib = unknownIndex[e[1]];
    if (ia >= 0 && ib < 0)
    {
      touchesSeed[find_root(parent, ia)] = 1;
    }
    if (ib >= 0 && ia < 0)
    {
      touchesSeed[find_root(parent, ib)] = 1;
    }
  }
  for (int v = 0; v < pointCount; ++v)
  {
    if (unknownIndex[v] >= 0 && !touchesSeed[find_root(parent, unknownIndex[v])])
    {
      report.message = "vertex " + std::to_string(v) + " is not connected to any seed";
      return false;
    }
  }
  return true;
}

// Fills the n x n matrix L with L_II and rhs with -L_IB x_B of Grady's Dirichlet problem, the seed
// values in probability being the boundary x_B.
void assemble_dirichlet_system(const std::vector<std::array<int, 2>>& edges,
  const std::vector<int>& unknownIndex, int n, const std::vector<double>& weight,
  const std::vector<double>& probability, Eigen::SparseMatrix<double>& L, Eigen::VectorXd& rhs)
{
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(edges.size() * 2 + n);
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  rhs = Eigen::VectorXd::Zero(n);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    const int ia = unknownIndex[edges[e][0]];
    const int ib = unknownIndex[edges[e][1]];
    const double w = weight[e];
    if (ia >= 0)
    {
      diagonal[ia] += w;
    }
    if (ib >= 0)
    {
      diagonal[ib] += w;
    }
    if (ia >= 0 && ib >= 0)
    {
      triplets.emplace_back(ia, ib, -w);
      triplets.emplace_back(ib, ia, -w);
    }
    else if (ia >= 0)
    {
      rhs[ia] += w * probability[edges[e][1]];
    }
    else if (ib >= 0)
    {
      rhs[ib] += w * probability[edges[e][0]];
    }
  }
  for (int i = 0; i < n; ++i)
  {
    triplets.emplace_back(i, i, diagonal[i]);
  }
  L.setFromTriplets(triplets.begin(), triplets.end());
}

// Solves the system by sparse LDL^T, checks the residual against the tolerance and writes the
// clamped solution into the unknown vertices of probability.
bool solve_dirichlet_system(int pointCount, const std::vector<int>& unknownIndex,
  const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& rhs,
  const RandomWalkOptions& options, std::vector<double>& probability, RandomWalkReport& report)
{
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(L);
  if (solver.info() != Eigen::Success)
  {
    report.message = "sparse Cholesky factorisation of the Laplacian failed";
    return false;
  }
  const Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
  {
    report.message = "sparse Cholesky solve failed";
    return false;
  }
  const double rhsNorm = rhs.norm();
  report.relativeResidual = (L * x - rhs).norm() / (rhsNorm > 0.0 ? rhsNorm : 1.0);
  if (!(report.relativeResidual <= options.residualTolerance))
  {
    report.message = "relative residual " + std::to_string(report.relativeResidual) +
      " above tolerance " + std::to_string(options.residualTolerance);
    return false;
  }
  for (int v = 0; v < pointCount; ++v)
  {
    if (unknownIndex[v] >= 0)
    {
      // Round-off can step a hair outside [0, 1]; the maximum principle says it cannot.
      probability[v] = std::min(1.0, std::max(0.0, x[unknownIndex[v]]));
    }
  }
  return true;
}

} // namespace

bool random_walk(int pointCount, const std::vector<std::array<int, 2>>& edges,
  const std::vector<int>& seed, const std::vector<double>& intensity,
  const RandomWalkOptions& options, std::vector<double>& probability, RandomWalkReport& report)
{
  report = RandomWalkReport();
  report.edges = static_cast<int>(edges.size());
  if (static_cast<int>(seed.size()) != pointCount ||
    (!intensity.empty() && static_cast<int>(intensity.size()) != pointCount))
  {
    report.message = "seed or intensity array does not have one value per vertex";
    return false;
  }
  std::vector<int> unknownIndex;
  int n = 0;
  if (!index_unknowns(pointCount, seed, unknownIndex, n, report))
  {
    return false;
  }
  report.unknowns = n;
  probability.assign(pointCount, 0.0);
  for (int v = 0; v < pointCount; ++v)
  {
    probability[v] = seed[v] == 1 ? 1.0 : 0.0;
  }
  if (n == 0)
  {
    return true;
  }

  std::vector<double> weight;
  if (!compute_edge_weights(pointCount, edges, intensity, options, weight, report))
  {
    return false;
  }
  if (!check_unknowns_reach_seeds(pointCount, edges, unknownIndex, n, report))
  {
    return false;
  }
  Eigen::SparseMatrix<double> L(n, n);
  Eigen::VectorXd rhs;
  assemble_dirichlet_system(edges, unknownIndex, n, weight, probability, L, rhs);
  return solve_dirichlet_system(pointCount, unknownIndex, L, rhs, options, probability, report);
}

std::vector<int> interior_extrema(int pointCount, const std::vector<std::array<int, 2>>& edges,
  const std::vector<int>& seed, const std::vector<double>& values)
{
  // higher[v]: v has a neighbour above it in the (value, index) order; lower[v] likewise.
  std::vector<char> higher(pointCount, 0), lower(pointCount, 0);
  auto above = [&values](int a, int b)
  { return values[a] > values[b] || (values[a] == values[b] && a > b); };
  for (const auto& e : edges)
  {
    if (above(e[1], e[0]))
    {
      higher[e[0]] = 1;
      lower[e[1]] = 1;
    }
    else
    {
      higher[e[1]] = 1;
      lower[e[0]] = 1;
    }
  }
  std::vector<int> extrema;
  for (int v = 0; v < pointCount; ++v)
  {
    if (seed[v] < 0 && (!higher[v] || !lower[v]))
    {
      extrema.push_back(v);
    }
  }
  return extrema;
}

} // namespace tcr
