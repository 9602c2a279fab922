// Random-walk probabilities on a weighted graph (paper Sec. 4.1, Eq. 1-2; Grady 2006): the
// probability that a walker starting at a non-seed vertex first reaches a seed labelled 1. The
// exploration runs it on the edge graph of a cell's tetrahedral mesh with every boundary vertex
// a seed; the result, linearly interpolated, is the cell's indicator function f.
#ifndef tcr_random_walk_h
#define tcr_random_walk_h

#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

struct RandomWalkOptions
{
  // Eq. 2: w_ij = exp(-beta (I_i - I_j)^2) with intensities normalised to [0, 1] by the caller;
  // beta = 0 or no intensities gives uniform weights (the discrete harmonic function).
  double beta = 0.0;
  // Weights are floored at this value so that a large beta cannot cut the graph into pieces
  // without seeds (Grady adds the same kind of epsilon).
  double minimumWeight = 1e-10;
  // The solve fails when ||L_II x - b|| / ||b|| exceeds this.
  double residualTolerance = 1e-8;
};

struct RandomWalkReport
{
  int unknowns = 0;              // non-seed vertices
  int edges = 0;
  double relativeResidual = 0.0;
  std::string message;           // empty on success, else the fault
};

/// Solves Eq. 1 for the non-seed vertices: L_II x_I = -L_IB x_B with the weighted graph
/// Laplacian, by sparse Cholesky (Eigen::SimplicialLDLT, AMD ordering).
/// @param[in] pointCount  #V
/// @param[in] edges  #E x 2 vertex pairs (each undirected edge once)
/// @param[in] seed  #V labels: 1 or 0 for seeds, -1 for unknowns
/// @param[in] intensity  #V intensities in [0, 1], or empty for uniform weights
/// @param[in] options  beta, weight floor, residual tolerance
/// @param[out] probability  #V: seeds keep their label, unknowns get x in [0, 1]
/// @param[out] report  sizes, residual, message
/// @return false when the input is malformed, an unknown is not connected to any seed, the
///   factorisation fails or the residual is above tolerance
VTKTOPORECONLOGIC_EXPORT bool random_walk(int pointCount,
  const std::vector<std::array<int, 2>>& edges, const std::vector<int>& seed,
  const std::vector<double>& intensity, const RandomWalkOptions& options,
  std::vector<double>& probability, RandomWalkReport& report);

/// The maximum-principle check: the non-seed vertices that are strict local extrema of
/// `values` over the graph, with ties broken symbolically by (value, vertex index).
/// A harmonic function has none.
/// @return the offending vertices, in increasing order
VTKTOPORECONLOGIC_EXPORT std::vector<int> interior_extrema(int pointCount,
  const std::vector<std::array<int, 2>>& edges, const std::vector<int>& seed,
  const std::vector<double>& values);

} // namespace tcr

#endif
