// Section curves on the faces of a plane arrangement (paper Sec. 3 and 5): arcs, face regions
// and the loops of every cell.
//
// Terms (the same as selection_problem.h):
// - *Vertex*: a curve vertex where the curve crosses the line on which its plane meets another
//   plane. After validation (repair on) it is an exact shared vertex of both planes' curves.
//   Four arcs meet at it (six at a point where three planes meet).
// - *Arc*: a maximal run of a curve between such vertices; it lies on exactly one face and so
//   belongs to the two cells of that face. A curve without such vertex is one closed arc.
//   Arcs run in their curve's direction: seen from the tip of the plane normal, inside on the
//   left.
// - *Loop*: a closed cycle of arcs on a cell's boundary. Seen from outside the cell a loop runs
//   with the inside region of the boundary on its left, so an arc on a face whose outward normal
//   (for this cell) is opposite to its plane normal is run reversed. Every arc is then in exactly
//   two loops, with opposite orientations.
// - *Face region*: a connected piece of a face cut by its arcs, labelled inside or outside.
//
// Degenerate positions (ARCHITECTURE.md): a vertex within eps of another plane counts as lying
// on its positive side, like the validation's symbolic rule. A curve touching a line from the
// positive side is therefore not split there (the arc touches its face's edge); touching from
// the negative side, or crossing a line between two vertices, is refused with a message.
#ifndef tcr_curve_arrangement_h
#define tcr_curve_arrangement_h

#include "arrangement/plane_arrangement.h"

#include <string>
#include <vector>

namespace tcr
{

struct ArrangementVertex
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::vector<int> planes; // the input planes it lies on (>= 2), ascending
};

struct Arc
{
  int curve = -1;
  int plane = -1;
  int face = -1;            // index into PlaneArrangement::faces
  int first = 0;            // index of the first point in the curve
  int vertex0 = -1;         // ArrangementVertex at the start, -1 for a closed arc
  int vertex1 = -1;         // ... at the end
  std::vector<Eigen::Vector3d> points; // in curve order; open arcs include both end points
  std::vector<int> curveIndices;       // index in the curve of each point
  bool closed() const { return vertex0 < 0; }
  double length() const;
};

struct Loop
{
  std::vector<int> arcs;      // cyclic order
  std::vector<bool> reversed; // arc i is run from vertex1 to vertex0
  std::vector<int> turns;     // turns[i]: the vertex between arcs i and i+1 (empty when closed)
};

/// One step of a region boundary: an arc (forward or reversed) or a piece of the face polygon
/// from one arc end point to the next, counter-clockwise seen from the plane normal.
struct RegionStep
{
  int arc = -1;             // >= 0: an arc step
  bool reversed = false;
  std::vector<Eigen::Vector3d> boundary; // a face-boundary step: its points, in order
};

struct FaceRegion
{
  bool inside = false;
  std::vector<RegionStep> outer; // empty: the outer boundary is the whole face polygon
  int closedArc = -1;            // >= 0: the region is the interior of this closed arc
  std::vector<int> holes;        // closed arcs directly inside this region
};

struct FaceCurves
{
  std::vector<int> arcs;            // arcs on the face
  std::vector<FaceRegion> regions;  // only for faces on input planes
};

struct CellLoops
{
  std::vector<Loop> loops;
};

struct VTKTOPORECONLOGIC_EXPORT CurveArrangement
{
  std::vector<ArrangementVertex> vertices;
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> curveArcs; // #curves: its arcs in curve order
  std::vector<FaceCurves> faces;           // #faces of the plane arrangement
  std::vector<CellLoops> cells;            // #cells of the plane arrangement
  int touchingVertices = 0; // vertices touching a line from its positive side (not split)
};

/// Cuts the curves of a validated set into arcs, puts each on its face, builds the face regions
/// and the loops of every cell.
/// @param[in] set  validated (repair on): crossing points are exact shared vertices
/// @param[in] cells  the arrangement of set.planes (same order)
/// @param[out] curves  arcs, vertices, regions, loops
/// @param[out] error  the first problem, naming curve, vertex, planes or cell; empty on success
/// @return true on success
VTKTOPORECONLOGIC_EXPORT bool build_curve_arrangement(const CrossSectionSet& set,
  const PlaneArrangement& cells, CurveArrangement& curves, std::string& error);

} // namespace tcr

#endif
