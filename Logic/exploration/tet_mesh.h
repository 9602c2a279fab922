// The tetrahedral mesh of one cell, as the exploration kernels see it (paper Sec. 4.1), and the
// two derived quantities every kernel needs: the edge graph and the per-vertex volume weights.
#ifndef tcr_tet_mesh_h
#define tcr_tet_mesh_h

#include "vtkTopoReconLogicModule.h"

#include <array>
#include <vector>

namespace tcr
{

/// A cell's tetrahedral mesh. Vertices 0..boundaryVertexCount-1 are the cell-boundary vertices,
/// in the order of the input boundary triangulation (TetGen -Y keeps them); the rest are
/// interior Steiner points and inconsistent-edge midpoints.
struct TetMesh
{
  std::vector<std::array<double, 3>> points; // #V
  std::vector<std::array<int, 4>> tets;      // #T, positively oriented
  std::vector<std::array<int, 3>> boundaryTriangles; // the cell boundary, outward
  int boundaryVertexCount = 0;
  // #V: seed label, 1 (inside region or on a section curve), 0 (outside), -1 (interior vertex).
  std::vector<int> seed;
  // #V: the cell loop (section curve) a boundary vertex lies on, -1 if none.
  std::vector<int> curveLoop;
  int loopCount = 0; // loops of the cell: curveLoop values are in [0, loopCount)
};

/// The edges of a tetrahedral mesh, each once as (a, b) with a < b, sorted.
/// @param[in] tets  #T x 4 vertex indices
/// @param[out] edges  #E x 2
VTKTOPORECONLOGIC_EXPORT void tet_mesh_edges(
  const std::vector<std::array<int, 4>>& tets, std::vector<std::array<int, 2>>& edges);

/// Signed volume of tetrahedron (a, b, c, d): positive when d is on the side of abc where
/// (b - a) x (c - a) points.
VTKTOPORECONLOGIC_EXPORT double tet_volume(const std::array<double, 3>& a,
  const std::array<double, 3>& b, const std::array<double, 3>& c, const std::array<double, 3>& d);

/// Paper Eq. 5 weights: w(v) = sum of the (absolute) volumes of the tetrahedra incident to v.
/// @param[in] points  #V x 3
/// @param[in] tets  #T x 4
/// @param[out] weights  #V
VTKTOPORECONLOGIC_EXPORT void tet_vertex_weights(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 4>>& tets, std::vector<double>& weights);

} // namespace tcr

#endif
