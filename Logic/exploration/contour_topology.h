// Contour topologies of a cell's indicator function (paper Sec. 4.2): the contour tree of f on
// the cell's tetrahedral mesh, and for every arc of it the loops bounding its contours and their
// genus, measured on a representative contour at the level closest to 0.5 (Sec. 4.3).
//
// Boundary regions are contracted first: every connected set of boundary seeds with one label
// (joined by boundary edges) becomes one vertex of value 0 or 1. The contour tree of the
// contracted graph then has exactly one leaf per boundary region (maxima: inside regions,
// minima: outside regions) when f has no interior extrema, and its arcs are the contour
// topologies over the open range (0, 1). Each loop L separates one inside region R(L) from one
// outside region O(L) on the cell boundary; at every level u in (0, 1) exactly one contour runs
// next to L, and it is the point at height u on the tree path O(L) -> R(L). So the loops of an
// arc are the loops whose path crosses it.
//
// Levels are symbolic, as the tree's vertex order: a level (u, t) puts vertex v (contracted
// node n) above it iff (value[n] > u) or (value[n] == u and n > t), with t a half-integer.
#ifndef tcr_contour_topology_h
#define tcr_contour_topology_h

#include "exploration/contour_tree.h"
#include "exploration/tet_mesh.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

/// A symbolic level: vertex n is above iff (value[n], n) > (value, tieBreak) lexicographically.
struct SymbolicLevel
{
  double value = 0.5;
  double tieBreak = -0.5; // a half-integer, so never equal to a node index
};

/// The incidence structure of a tetrahedral mesh needed to extract level sets combinatorially.
struct TetTopology
{
  std::vector<std::array<int, 2>> edges;      // sorted (a < b)
  std::vector<std::array<int, 3>> faces;      // sorted vertex triples
  std::vector<std::array<int, 6>> tetEdges;   // #T: edge ids
  std::vector<std::array<int, 4>> tetFaces;   // #T: face ids
  std::vector<std::array<int, 3>> faceEdges;  // #F: edge ids
  std::vector<char> boundaryFace;             // #F: face of exactly one tetrahedron
  std::vector<char> boundaryEdge;             // #E: edge of a boundary face
};

/// Builds the edges, faces and their incidences (deterministic, by sorting).
VTKTOPORECONLOGIC_EXPORT void tet_topology(
  const std::vector<std::array<int, 4>>& tets, TetTopology& topology);

/// One connected component of a level set extracted by marching tetrahedra, counted
/// combinatorially: vertices = crossed mesh edges, edges = crossed mesh faces, faces = crossed
/// tetrahedra (a quadrilateral counts once).
struct LevelSetComponent
{
  std::vector<int> loops; // loops whose boundary strip it crosses, sorted
  int vertices = 0;
  int edges = 0;
  int faces = 0;
  int boundaryCurves = 0; // cycles of its intersection with the cell boundary
  int euler() const { return vertices - edges + faces; }
  /// g = (2 - b - chi) / 2, or -1 when that is not a non-negative integer.
  int genus() const
  {
    const int twice = 2 - boundaryCurves - euler();
    return (twice < 0 || twice % 2 != 0) ? -1 : twice / 2;
  }
};

struct LevelSet
{
  std::vector<int> componentOfEdge; // #E: component through a crossed edge, -1 if not crossed
  std::vector<LevelSetComponent> components;
};

/// Extracts the level set of the PL function at a symbolic level and splits it into components.
/// @param[in] mesh  the cell mesh (seed, curveLoop used for the loops of each component)
/// @param[in] topology  tet_topology(mesh.tets)
/// @param[in] nodeOfVertex  #V: node whose (value, index) key orders the vertex
/// @param[in] nodeValue  #nodes values
/// @param[in] level  the symbolic level
/// @param[out] levelSet  components
VTKTOPORECONLOGIC_EXPORT void extract_level_set(const TetMesh& mesh, const TetTopology& topology,
  const std::vector<int>& nodeOfVertex, const std::vector<double>& nodeValue,
  const SymbolicLevel& level, LevelSet& levelSet);

/// One contour topology: a stretch of one contour-tree arc on which the genus is constant. The
/// tree only sees changes in the number of contours; a contour can also gain or lose a handle
/// at an interior saddle on an arc, so arcs are cut at every vertex where the Euler
/// characteristic of the contour changes (chi(upper link) - chi(lower link) != 0).
struct ContourTopology
{
  int arc = -1;            // index into CellContourTree::tree.arcs
  int segmentLower = -1;   // node where this stretch starts (the arc's lower node or a vertex)
  int segmentUpper = -1;   // node where it ends (a vertex or the arc's upper node)
  std::vector<int> loops;  // loops bounding its contours, sorted
  int genus = -1;          // -1: could not be measured (see warnings)
  double low = 0.0;        // value range of the stretch
  double high = 0.0;
  SymbolicLevel level;     // representative level, closest to 0.5 within the stretch
  int euler = 0;           // of the representative contour
  int boundaryCurves = 0;
};

struct CellContourTree
{
  std::vector<int> nodeOfVertex; // #V: contracted node (regions first, then interior vertices)
  std::vector<double> nodeValue; // #nodes
  int regionCount = 0;           // nodes 0..regionCount-1 are boundary regions
  std::vector<int> loopInside;   // #loops: region node of the inside region next to the loop
  std::vector<int> loopOutside;  // #loops: region node of the outside region next to the loop
  ContourTree tree;              // of the contracted graph (vertex = node id)
  std::vector<ContourTopology> topologies; // by arc, then by level along the arc
  int interiorExtrema = 0;       // leaves that are not regions (should be 0)
  std::vector<std::string> warnings;
};

/// Builds the contracted contour tree and measures every arc's contour topology.
/// @param[in] mesh  a cell mesh with inconsistent edges split (cell_mesh.h)
/// @param[in] f  #V indicator values (random_walk.h)
/// @param[out] result  the tree and the topologies
/// @param[out] message  empty on success, else the fault
/// @return false when the mesh breaks the contract (a loop without an inside or outside
///   region next to it, an unsplit inconsistent edge, a disconnected mesh)
VTKTOPORECONLOGIC_EXPORT bool cell_contour_tree(const TetMesh& mesh, const std::vector<double>& f,
  CellContourTree& result, std::string& message);

/// \overload reusing a TetTopology already built
VTKTOPORECONLOGIC_EXPORT bool cell_contour_tree(const TetMesh& mesh, const TetTopology& topology,
  const std::vector<double>& f, CellContourTree& result, std::string& message);

} // namespace tcr

#endif
