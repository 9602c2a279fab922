// Synthetic solids of known genus, given as implicit functions: the project's own test fixtures.
//
// Each shape is a solid whose boundary surface has a known genus, sized like an organ
// (60-120 mm across, RAS millimetres) and centred near the origin. Its function is negative
// inside, positive outside, and close to a signed distance (|grad f| ~ 1 near the surface), so
// that cross-sections are well conditioned and |f| reads as millimetres off the surface.
// The formulas, sizes and the reasons for them are in Docs/SyntheticShapes.md.
//
// Slicing the shapes with plane sets is in slice_shape.h; the plane sets are in plane_sets.h.
#ifndef tcr_synthetic_shapes_h
#define tcr_synthetic_shapes_h

#include "cross_section_set.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace tcr
{

struct VTKTOPORECONLOGIC_EXPORT ImplicitShape
{
  std::string name;
  int genus = 0;
  // A box holding the whole solid with a margin of several millimetres on every side: f > 0
  // on and near its faces, so a slice over the box's projection always closes its curves.
  Bounds bounds;
  // Negative inside, positive outside; roughly a signed distance in millimetres.
  std::function<double(const Eigen::Vector3d&)> f;
};

/// The names accepted by make_shape, in a fixed order: sphere, torus, double-torus, trefoil,
/// genus3, cup.
VTKTOPORECONLOGIC_EXPORT std::vector<std::string> shape_names();

/// Builds a named shape. Unknown names return a shape without a function (`!shape.f`) and, when
/// `error` is given, a message listing the known names.
VTKTOPORECONLOGIC_EXPORT ImplicitShape make_shape(const std::string& name, std::string* error = nullptr);

/// Several shapes side by side along x (in the order given, each moved so that consecutive
/// bounding boxes are `gap` mm apart, the row centred on the origin), for multi-label cases:
/// the union is returned (f = the smallest of the moved shapes' f, name "torus+sphere", genus
/// the sum), and the moved shapes in `placed`.
VTKTOPORECONLOGIC_EXPORT ImplicitShape side_by_side(const std::vector<ImplicitShape>& shapes,
  double gap, std::vector<ImplicitShape>* placed = nullptr);

/// Topology of the solid {f < 0} as seen on a cubical grid: the complex whose cells are the grid
/// vertices, edges, squares and cubes with every corner inside. For a solid without cavities
/// genus = components - (V - E + F - C); on a grid finer than the thinnest feature it equals the
/// genus of the smooth surface, which is how the tests check each shape's stated genus.
struct VTKTOPORECONLOGIC_EXPORT VoxelTopology
{
  int components = 0; // 6-connected components of the inside grid vertices
  long long euler = 0; // V - E + F - C of the complex
  int genus = 0;       // components - euler (no cavities assumed)
};

/// Samples `shape.f` on a grid of spacing `spacing` (mm) over shape.bounds and returns the
/// topology of the inside (f < 0; f == 0 counts as outside).
VTKTOPORECONLOGIC_EXPORT VoxelTopology voxel_topology(const ImplicitShape& shape, double spacing);

} // namespace tcr

#endif
