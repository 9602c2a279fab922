// The curve points a simplified arc left out of the meshing (face_triangulation.h, pass 2) put
// back into the glued surface, so that it interpolates every curve point again.
//
// Each simplified segment (a, b) is a curve edge of the glued surface: its two triangles, one
// per side of the plane, come from the two cells the face separates. The left-out points, which
// lie in the plane within curveSimplification x h of the segment, are inserted along it in
// order, as curve vertices (fixed by the fairing) at their exact coordinates. A triangle with one
// split side becomes a fan from its opposite corner; one with two or three split sides (a corner
// between two simplified segments) a fan from a new free vertex at the polygon's centroid.
// Orientation, cell and contour tags carry over; the topology does not change.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_curve_point_reinsertion_h
#define tcr_curve_point_reinsertion_h

#include "exploration/face_triangulation.h"
#include "surfacing/tile_gluing.h"
#include "vtkTopoReconLogicModule.h"

#include <string>
#include <vector>

namespace tcr
{

struct CurveReinsertionReport
{
  int segments = 0;       // simplified segments split
  int pointsInserted = 0; // curve points put back
  int centroidFans = 0;   // triangles with more than one split side
};

/// Puts the left-out curve points back along their segments.
/// @param[in] segments  ArrangementTriangulation::simplified
/// @param[in,out] glued  the glued surface; on failure unchanged
/// @param[out] report  what was inserted
/// @param[out] error  a segment whose ends are not surface vertices or that is not an edge of
///   two triangles, or a fan triangle on three curve vertices (which the fairing cannot move)
///   that would face the other way than the triangle it is cut from (the caller then meshes
///   the exact curves)
/// @return false on such a segment or triangle
VTKTOPORECONLOGIC_EXPORT bool reinsert_curve_points(const std::vector<SimplifiedCurveSegment>& segments,
  GluedSurface& glued,
  CurveReinsertionReport& report,
  std::string& error);

} // namespace tcr

#endif
