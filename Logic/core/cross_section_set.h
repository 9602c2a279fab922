// The cross-section data model: planes, each holding closed polygonal section curves.
//
// Conventions (used by every reader, writer, validator and filter):
// - World coordinates in millimetres, RAS like 3D Slicer. Readers of LPS data convert.
// - A plane is a point and a unit normal. Curves on it are closed polygons stored without a
//   repeated last point.
// - Orientation carries inside/outside: seen from the tip of the plane normal, every curve runs
//   counter-clockwise around the region that is inside (material), i.e. the inside lies on the
//   left. A hole in an inside region therefore runs clockwise.
// - `label` is the material label of the curve's inside (left) side; 0 is outside. A set may
//   hold several labels (organs); each label is one binary problem on its own (its curves,
//   nested among themselves, say what is inside; label_sets.h splits a set by label). A curve
//   bounds one material against the outside: readers refuse edges between two materials.
// - Planes may hold no curve: such a plane says "all outside here" and still cuts cells.
#ifndef tcr_cross_section_set_h
#define tcr_cross_section_set_h

#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace tcr
{

struct Plane
{
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit length
};

struct Curve
{
  int plane = 0; // index into CrossSectionSet::planes
  int label = 1; // material on the curve's left (inside) side
  std::vector<Eigen::Vector3d> points; // closed polygon, last point != first
};

struct VTKTOPORECONLOGIC_EXPORT Bounds
{
  Eigen::Vector3d min = Eigen::Vector3d::Constant(0.0);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(0.0);
  bool valid = false;
  double diagonal() const { return valid ? (max - min).norm() : 0.0; }
  void add(const Eigen::Vector3d& p);
};

struct VTKTOPORECONLOGIC_EXPORT CrossSectionSet
{
  std::vector<Plane> planes;
  std::vector<Curve> curves;
  // True when the source stated inside/outside explicitly (labels, as in .contour/.csl, or the
  // arrays written by our .vtp writer); false when the orientation was inferred from nesting.
  bool labelsExplicit = false;
  // Where the set came from, for messages ("hip.contour").
  std::string source;

  int curves_on_plane(int plane) const;
  std::size_t vertex_count() const;
  Bounds bounds() const;
};

/// An orthonormal in-plane basis (u, v) with u x v = normal, chosen deterministically from the
/// normal alone so that 2D coordinates of a plane are reproducible.
VTKTOPORECONLOGIC_EXPORT void plane_basis(const Eigen::Vector3d& normal, Eigen::Vector3d& u, Eigen::Vector3d& v);

/// 2D coordinates of the points of a curve in its plane's basis.
VTKTOPORECONLOGIC_EXPORT std::vector<Eigen::Vector2d> project_to_plane(
  const Plane& plane, const std::vector<Eigen::Vector3d>& points);

/// Arc length along the closed polyline through `points` from the first point to each point,
/// then the whole length: points.size() + 1 values, summed segment by segment in order.
VTKTOPORECONLOGIC_EXPORT std::vector<double> closed_arc_lengths(const std::vector<Eigen::Vector3d>& points);

/// Signed area of a closed 2D polygon (positive when counter-clockwise).
VTKTOPORECONLOGIC_EXPORT double signed_area(const std::vector<Eigen::Vector2d>& polygon);

/// Signed area of a curve seen from the tip of its plane's normal (positive = counter-clockwise,
/// i.e. the curve bounds an inside region; negative = a hole).
VTKTOPORECONLOGIC_EXPORT double signed_area(const Plane& plane, const Curve& curve);

/// Least-squares plane through points (centroid + smallest principal direction). The normal's
/// sign is chosen so that its largest component is positive, for reproducibility.
/// Returns the largest absolute residual in `maxResidual`.
VTKTOPORECONLOGIC_EXPORT Plane fit_plane(const std::vector<Eigen::Vector3d>& points, double* maxResidual = nullptr);

/// Whether a 2D point lies strictly inside a closed polygon (even-odd rule).
VTKTOPORECONLOGIC_EXPORT bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

} // namespace tcr

#endif
