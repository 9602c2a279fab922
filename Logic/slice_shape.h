// Cross-sections of an implicit shape: marching squares on each plane, then validation.
//
// For each plane a square grid in the plane's basis (tcr::plane_basis) covers the projection
// of the shape's box; f is sampled at its nodes (a value of exactly 0 counts as outside: a
// symbolic perturbation), every grid edge whose ends differ gets one curve vertex, placed on
// the zero level of f itself by a bracketed secant (Illinois) search rather than by linear
// interpolation, and the cells link those vertices into closed curves, each segment directed so
// that the inside (f < 0) is on its left seen from the normal's tip. Ambiguous cells (two
// inside corners on a diagonal) are resolved by the asymptotic decider (the sign of the
// bilinear interpolant at its saddle). The set is then passed to tcr::validate_cross_sections,
// which inserts the crossing points of every pair of crossing planes into both planes' curves.
//
// Ill-conditioned sets are refused rather than emitted: a plane nearly tangent to the surface
// (a section smaller than a few grid cells, or an ambiguous cell, where the curves' topology
// depends on the grid) and a crossing line nearly tangent to it (where one plane's polygons
// could cross the line where the other's do not). generate_cross_sections redraws random
// planes that fail these checks; fixed planes that fail make it return an error.
#ifndef tcr_slice_shape_h
#define tcr_slice_shape_h

#include "cross_section_set.h"
#include "synthetic_shapes.h"
#include "validate_cross_sections.h"

#include <string>
#include <vector>

namespace tcr
{

struct SliceOptions
{
  // Grid spacing in mm; when <= 0 it is relativeResolution times the box diagonal.
  double resolution = 0.0;
  double relativeResolution = 0.005;
  int label = 1;
  // Refuse planes and crossing lines nearly tangent to the surface (see above).
  bool checkConditioning = true;
  // Smallest section accepted, in grid cells: its bounding box, and twice the depth probed
  // inward and outward from every vertex (thin strips and narrow gaps).
  double minFeatureCells = 3.0;
  // Smallest run of a crossing line inside or outside between two surface crossings, in cells.
  double minRunCells = 1.0;
  // A plane or a crossing line that passes closer than this (in cells) to the surface without
  // crossing it, or that comes this close to leaving it, is refused as nearly tangent.
  double grazeCells = 0.05;
  // Run validate_cross_sections (with repair) on the result; it must report no error.
  bool validate = true;
  ValidationOptions validation;
};

/// The section of a shape by one plane, before validation.
struct VTKTOPORECONLOGIC_EXPORT PlaneSlice
{
  // Closed polygons (no repeated last point), inside on the left seen from the normal.
  std::vector<std::vector<Eigen::Vector3d>> curves;
  double resolution = 0.0; // grid spacing used, mm
  int ambiguousCells = 0;  // cells resolved by the asymptotic decider
  // Why the section is ill-conditioned (a sentence naming the place), or "" when it is fine.
  std::string problem;
};

/// The grid spacing slice_plane uses for `shape` under `options`.
VTKTOPORECONLOGIC_EXPORT double slice_resolution(const ImplicitShape& shape, const SliceOptions& options);

/// Marching squares of shape.f on `plane` over the projection of shape.bounds, grid spacing
/// `resolution` (mm). Curves with fewer than 3 vertices or no area are never returned.
VTKTOPORECONLOGIC_EXPORT PlaneSlice slice_plane(
  const ImplicitShape& shape, const Plane& plane, double resolution, const SliceOptions& options);

/// Whether the line where planes `a` and `b` cross is well placed for the shape: every run of
/// the line inside or outside between two surface crossings is at least options.minRunCells
/// grid cells long, the line passes no closer than options.grazeCells cells to the surface
/// without crossing it, and both slices' polygons cross the line as often as f does, each
/// crossing within a cell of the true one.
/// Parallel planes pass. Fills `reason` when it returns false.
VTKTOPORECONLOGIC_EXPORT bool crossing_line_conditioned(const ImplicitShape& shape, const Plane& a,
  const PlaneSlice& sliceA, const Plane& b, const PlaneSlice& sliceB, const SliceOptions& options,
  std::string* reason = nullptr);

/// Slices `shape` by `planes` and, when options.validate, validates the set with repair on so
/// that crossing points are shared by both planes' curves. Every plane is kept, also those
/// that miss the shape (they hold no curve). On failure (an ill-conditioned plane or line, or a
/// validation error) `error` says which plane and why, and the returned set must not be used.
/// `report`, when given, receives the validation report.
VTKTOPORECONLOGIC_EXPORT CrossSectionSet slice_shape(const ImplicitShape& shape,
  const std::vector<Plane>& planes, const SliceOptions& options = SliceOptions(),
  std::string* error = nullptr, ValidationReport* report = nullptr);

/// The generator: planes from `spec` (plane_sets.h) over shape.bounds, random candidates that
/// would be ill-conditioned for this shape redrawn (deterministically), then slice_shape.
VTKTOPORECONLOGIC_EXPORT CrossSectionSet generate_cross_sections(const ImplicitShape& shape,
  const std::string& spec, const SliceOptions& options = SliceOptions(),
  std::string* error = nullptr, ValidationReport* report = nullptr);

/// Several shapes side by side (side_by_side, `gap` mm apart) cut by the same planes: the
/// curves of shape k get label k + 1. Planes are drawn over the row and conditioned for the
/// union, as generate_cross_sections does for one shape.
VTKTOPORECONLOGIC_EXPORT CrossSectionSet generate_labelled_cross_sections(
  const std::vector<ImplicitShape>& shapes, double gap, const std::string& spec,
  const SliceOptions& options = SliceOptions(), std::string* error = nullptr);

} // namespace tcr

#endif
