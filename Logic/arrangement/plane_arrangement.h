// The arrangement of the cross-section planes inside a bounding box (paper Sec. 3): the box is
// cut by every plane into convex cells, each bounded by convex polygonal faces.
//
// Conventions:
// - Vertices are global: two cells sharing a face use the same vertex ids (and so the same
//   coordinates), which is what lets the face triangulation be shared later.
// - Planes are numbered like CrossSectionSet::planes (0..n-1); box sides are -1..-6 in the order
//   x min, x max, y min, y max, z min, z max, each with its outward normal.
// - Every face is stored once. Its vertices run counter-clockwise seen from the tip of its
//   plane's normal; cells[0] is the cell on the negative side of the plane (its outward normal is
//   the plane normal), cells[1] the cell on the positive side, or -1 on a box side.
// - Sign tests use a tolerance eps = tolerance x box diagonal: a vertex within eps of a plane is
//   ON it and is never split off, so no cell of zero volume appears (Docs/Arrangement.md).
#ifndef tcr_plane_arrangement_h
#define tcr_plane_arrangement_h

#include "core/cross_section_set.h"
#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace tcr
{

/// Box sides as plane ids.
enum BoxSide
{
  BoxXMin = -1,
  BoxXMax = -2,
  BoxYMin = -3,
  BoxYMax = -4,
  BoxZMin = -5,
  BoxZMax = -6
};

struct ArrangementFace
{
  int plane = 0;                // input plane (>= 0) or box side (-1..-6)
  std::vector<int> vertices;    // CCW seen from the plane normal's tip
  std::array<int, 2> cells { { -1, -1 } }; // negative-side cell, positive-side cell (-1: none)
  bool on_box() const { return plane < 0; }
};

struct ArrangementCell
{
  std::vector<int> faces;      // indices into PlaneArrangement::faces
  std::vector<int> neighbours; // cells sharing a face, ascending
  double volume = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

struct PlaneArrangementOptions
{
  double tolerance = 1e-9; // ON-plane tolerance, relative to the box diagonal
};

struct VTKTOPORECONLOGIC_EXPORT PlaneArrangement
{
  Eigen::Vector3d boxMin = Eigen::Vector3d::Zero();
  Eigen::Vector3d boxMax = Eigen::Vector3d::Zero();
  std::vector<Plane> planes;            // the input planes, unit normals
  double eps = 0.0;                     // absolute ON tolerance used
  std::vector<Eigen::Vector3d> vertices;
  std::vector<ArrangementFace> faces;
  std::vector<ArrangementCell> cells;

  /// Unit normal and offset (normal . x = offset) of an input plane or box side.
  void plane_equation(int plane, Eigen::Vector3d& normal, double& offset) const;
  /// Signed distance of x from an input plane or box side.
  double signed_distance(int plane, const Eigen::Vector3d& x) const;
  /// +1 when `cell` lies on the negative side of face f (its outward normal is the plane's
  /// normal), -1 when on the positive side, 0 when the face is not the cell's.
  int outward_sign(int face, int cell) const;
  double box_volume() const { return (boxMax - boxMin).prod(); }
};

/// Cuts the box [boxMin, boxMax] by every plane, one plane at a time; a cell is split only when
/// it has vertices strictly on both sides of the plane (beyond eps), so planes crossing only part
/// of the box split only the cells they meet. Faces are matched between cells at the end.
/// @param[in] boxMin, boxMax  the box (non-empty)
/// @param[in] planes  #planes, unit normals (coincident planes are allowed: a repeat cuts nothing)
/// @param[out] arrangement  cells, faces, vertices
/// @param[out] error  why it failed (degenerate box, a face not shared), empty on success
/// @return true on success
VTKTOPORECONLOGIC_EXPORT bool build_plane_arrangement(const Eigen::Vector3d& boxMin,
  const Eigen::Vector3d& boxMax, const std::vector<Plane>& planes,
  const PlaneArrangementOptions& options, PlaneArrangement& arrangement, std::string& error);

} // namespace tcr

#endif
