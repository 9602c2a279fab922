// The contour tree of a piecewise-linear scalar field given on the vertices of a graph (the edge
// graph of a tetrahedral mesh), by van Kreveld et al. 1997 as streamlined by Carr, Snoeyink and
// Axen 2003: a join tree (sweep from the top), a split tree (sweep from the bottom), and their
// merge by peeling leaves. Ties are broken by simulation of simplicity: vertex a is above b iff
// (value[a], a) > (value[b], b), so every vertex is a distinct level.
#ifndef tcr_contour_tree_h
#define tcr_contour_tree_h

#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

/// One arc of the (unaugmented) contour tree: a family of contours with one topology, from the
/// critical vertex `lower` up to the critical vertex `upper`.
struct ContourTreeArc
{
  int lower = -1;
  int upper = -1;
  std::vector<int> vertices; // regular vertices on the arc, in increasing (value, index) order
};

struct ContourTree
{
  // Augmented join and split trees: joinDown[v] is the vertex below v where v's superlevel
  // component merges (-1 for the global minimum); splitUp[v] likewise for sublevel components
  // (-1 for the global maximum).
  std::vector<int> joinDown;
  std::vector<int> splitUp;
  // The augmented contour tree: every vertex is a node; each pair is (lower, upper).
  std::vector<std::array<int, 2>> augmentedArcs;
  // Critical vertices (up- or down-degree != 1), increasing in (value, index).
  std::vector<int> nodes;
  std::vector<ContourTreeArc> arcs; // ordered by (lower, upper) in (value, index) order
  std::vector<int> arcOfVertex;     // #V: arc of a regular vertex, -1 for a critical vertex
  std::vector<int> nodeOfVertex;    // #V: index into `nodes`, -1 for a regular vertex
};

/// (value, index) order used throughout: true when vertex a is below vertex b.
inline bool sos_below(const std::vector<double>& values, int a, int b)
{
  return values[a] < values[b] || (values[a] == values[b] && a < b);
}

/// Computes the join, split and contour trees.
/// @param[in] pointCount  #V (> 0)
/// @param[in] edges  #E x 2 vertex pairs of a connected graph
/// @param[in] values  #V scalar values
/// @param[out] tree  the trees
/// @param[out] message  empty on success, else the fault (disconnected graph, bad index)
/// @return false on malformed input
VTKTOPORECONLOGIC_EXPORT bool contour_tree(int pointCount,
  const std::vector<std::array<int, 2>>& edges, const std::vector<double>& values,
  ContourTree& tree, std::string& message);

} // namespace tcr

#endif
