// The triangulation of every face of the arrangement (paper Sec. 4.1, ARCHITECTURE.md "Facts
// that the design rests on"): each face is triangulated once, with the section-curve arcs on it
// as constrained edges, and both cells of the face get the same triangles. Neighbouring faces
// match along their common edge vertex for vertex because every edge of the plane arrangement is
// subdivided once, globally, and every face holding it uses that subdivision.
//
// Passes (face_triangulation.cxx has the details and the reasons):
//  1. Edges: every edge of the plane arrangement (a pair of global vertex ids) is split at the
//     crossing vertices and touching curve points lying on it, between any two such curve
//     points, and evenly so that no piece is longer than h = density x box diagonal.
//  2. Faces (in parallel, one slot per face): a 2D constrained Delaunay triangulation (CGAL) of
//     the subdivided polygon, in the basis tcr::plane_basis of the face plane's normal, with the
//     arcs as constraints (long arc segments split, collinearly, at <= h). It is refined for
//     shape and size h with no point on a constrained edge, so the boundary and the arcs stay as
//     given. Outside edges joining two curve vertices get their midpoint, outside triangles with
//     three curve corners their centroid, so that the random walk's seeds of 1 are joined only
//     through inside regions. Triangles are labelled inside or outside by the side of the arcs
//     they touch, flooded across non-constrained edges.
//     Dense arcs (TriangulationOptions::denseCurveSpacing) are simplified first: their points
//     are thinned to segments within curveSimplification x h of the curve and no longer than
//     simplifiedSegmentLength x h, crossing and edge points kept, so that the face (and the
//     cell meshes behind it) follows h and not the curves' sampling. A simplification that would cross another arc, itself or
//     turn a closed arc round is not made (the arc keeps every point). The points left out are
//     recorded with the segment that stands for them (SimplifiedCurveSegment): the glued surface
//     gets them back as vertices (curve_point_reinsertion.h), so the output still interpolates
//     every curve point.
//  3. Global ids: polygon vertices keep PlaneArrangement's ids; crossing vertices, edge points,
//     arc points and Steiner points follow, in that order, face by face (deterministic for any
//     thread count).
// Kernel header: no VTK, no CGAL (CGAL stays in the .cxx).
#ifndef tcr_face_triangulation_h
#define tcr_face_triangulation_h

#include "arrangement/cross_section_arrangement.h"
#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace tcr
{

struct TriangulationOptions
{
  // Target edge length h, relative to the box diagonal: edges, arc segments and triangles are
  // refined to at most h. Smaller gives finer cell meshes (cost grows like 1 / density^2).
  // 0.04 explores every paper example in under 1.5 s on 2 cores (Docs/Exploration.md); 0.02
  // gives 3-5 times the tetrahedra for little change in the candidates.
  double density = 0.04;
  // CGAL's shape bound B = sin^2 of the smallest angle wanted (0.125: about 20.7 degrees).
  // Only reached away from constraints: no point is ever put on an edge or an arc.
  double shapeBound = 0.125;
  // Split arc segments longer than h (collinear points on the segment: the curve is unchanged).
  bool subdivideArcs = true;
  // Triangulate the faces with vtkSMPTools::For (results are identical either way).
  bool parallel = true;
  // Arcs whose mean segment is shorter than denseCurveSpacing x h are simplified to segments
  // within curveSimplification x h of the curve (0: never). Curves as a segmentation gives them
  // (hundreds of points) otherwise make every face, cell mesh and raw tile as fine as their
  // sampling; the paper's examples (mean segment 0.18-0.43 h) are untouched.
  // Segments no longer than simplifiedSegmentLength x h: the glued surface gets the left-out
  // points back in fans from the far corner of the segment's triangles, and the fairing's crease
  // across the curves is what it is on the exact curves only where those fans are short (a
  // dense trefoil: local crease ratio 1.19 at 0.5 h, 1.29 at h, 1.07 exact).
  double curveSimplification = 0.1;
  double denseCurveSpacing = 0.125;
  double simplifiedSegmentLength = 0.5;
};

/// A segment of a simplified arc and the curve points it stands for, in order from a to b.
/// a and b are the kept points, bit for bit (the tiles' snapped vertices are copies of them).
struct SimplifiedCurveSegment
{
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> dropped;
};

/// One face's triangulation. Local points 0..#P-1: the polygon with its edge subdivisions first
/// (counter-clockwise about the plane normal, from the face's first vertex), then the arcs'
/// points, then Steiner points.
struct FaceTriangulation
{
  int face = -1;
  std::vector<Eigen::Vector3d> points;              // #P, on the face's plane
  std::vector<int> pointIds;                        // #P: ids into ArrangementTriangulation::points
  int boundaryCount = 0;                            // points 0..boundaryCount-1 are the polygon's
  std::vector<std::array<int, 3>> triangles;        // #T local ids, counter-clockwise about normal
  std::vector<char> inside;                         // #T: 1 in an inside face region
  std::vector<std::array<int, 2>> constrainedEdges; // #C arc segments (local ids), arc direction
  std::vector<int> constrainedEdgeArc;              // #C: the arc of each
  std::vector<int> seed;                            // #P: 1 on an arc or in an inside region
  int steinerPoints = 0;                            // points added inside the face
  std::vector<SimplifiedCurveSegment> simplified;   // segments standing for left-out points
  int simplificationsUndone = 0;                    // dense arcs kept whole (a crossing)
};

/// An edge of the plane arrangement and its subdivision (global point ids from v0 to v1).
struct EdgeSubdivision
{
  int v0 = -1, v1 = -1;    // PlaneArrangement vertex ids, v0 < v1
  std::vector<int> points; // v0, ..., v1
};

struct ArrangementTriangulation
{
  double h = 0.0;                          // target edge length used
  std::vector<Eigen::Vector3d> points;     // global points: 0..#vertices-1 = PlaneArrangement's
  std::vector<int> seed;                   // per global point: 1 if 1 on any face holding it
  int seedConflicts = 0;                   // points labelled 1 on one face, 0 on another
  std::vector<int> crossingPoint;          // #CurveArrangement::vertices: its global point
  std::vector<EdgeSubdivision> edges;      // every edge once
  std::vector<std::vector<int>> faceEdges; // #faces: edge index of polygon side j (v[j], v[j+1])
  std::vector<FaceTriangulation> faces;    // #faces of the plane arrangement
  // Every face's simplified segments, in face order, and the curve points they left out.
  std::vector<SimplifiedCurveSegment> simplified;
  int droppedCurvePoints = 0;
  int simplificationsUndone = 0;
};

/// Triangulates every face of an arrangement, sharing edge subdivisions between faces.
/// @param[in] arrangement  built by build_arrangement (validated input)
/// @param[in] options  density, shape bound, arc subdivision, parallelism
/// @param[out] triangulation  global points, edges, one triangulation per face
/// @param[out] error  the first fault, naming the face (or arc, vertex); empty on success
/// @return true on success
VTKTOPORECONLOGIC_EXPORT bool triangulate_arrangement(const Arrangement& arrangement,
  const TriangulationOptions& options,
  ArrangementTriangulation& triangulation,
  std::string& error);

} // namespace tcr

#endif
