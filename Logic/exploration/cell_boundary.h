// The closed boundary surface of one arrangement cell, assembled from the shared face
// triangulations (face_triangulation.h): the input of the cell's tetrahedral mesh
// (cell_mesh.h's tetrahedralize_cell takes exactly this CellBoundary).
//
// For cell c: the triangles of its faces, each flipped where the cell lies on the positive side
// of the face's plane (PlaneArrangement::outward_sign), so that all face outward; global point
// ids become cell-local ones in order of first use (face by face, in ArrangementCell::faces
// order). Per point: the seed label (1 on a section curve or in an inside region, 0 outside;
// ArrangementTriangulation::seed, so both cells of a face agree) and the loop of the cell
// (index into CurveArrangement::cells[c].loops) of the arc it lies on, -1 off the curves. The
// arc segments become curveEdges, oriented along the cell's loops.
#ifndef tcr_cell_boundary_h
#define tcr_cell_boundary_h

#include "exploration/cell_mesh.h"
#include "exploration/face_triangulation.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

namespace tcr
{

/// Builds the boundary of one cell and checks it: closed, manifold at every vertex, every edge
/// in exactly two triangles with opposite directions, enclosing the cell's volume (positive).
/// @param[in] arrangement  the arrangement the triangulation was built from
/// @param[in] triangulation  triangulate_arrangement's output
/// @param[in] cell  index into arrangement.cells.cells
/// @param[out] boundary  points, outward triangles, faceId (arrangement face), triangleInside,
///   seed, curveLoop, curveEdges, loopCount = the cell's loop count; cellId = cell
/// @param[out] pointIds  #boundary.points: the global point (ArrangementTriangulation::points)
/// @param[out] error  the fault, naming the cell; empty on success
/// @return true on success
VTKTOPORECONLOGIC_EXPORT bool cell_boundary(const Arrangement& arrangement,
  const ArrangementTriangulation& triangulation,
  int cell,
  CellBoundary& boundary,
  std::vector<int>& pointIds,
  std::string& error);

/// \overload without the global point ids
VTKTOPORECONLOGIC_EXPORT bool cell_boundary(const Arrangement& arrangement,
  const ArrangementTriangulation& triangulation,
  int cell,
  CellBoundary& boundary,
  std::string& error);

/// Checks that a triangle mesh is a closed, consistently oriented 2-manifold: every directed edge
/// once and its reverse once, and the triangles around every vertex forming one fan.
/// @param[in] points  #V x 3
/// @param[in] triangles  #T x 3
/// @param[out] volume  when not null: the enclosed signed volume (positive when outward)
/// @return "" when it is, else the first fault (with the vertices involved)
VTKTOPORECONLOGIC_EXPORT std::string closed_surface_fault(
  const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double* volume = nullptr);

} // namespace tcr

#endif
