// Edge flips towards a Delaunay triangulation of a surface mesh (Lawson's algorithm), run on
// every tile after the refinement's isotropic remeshing (tile_remeshing.h).
//
// Why: CGAL's remeshing flips edges to even out valences, not to make triangles well shaped,
// and next to a held border it makes caps: a chord between two border vertices that skips the
// one between them, whose triangle then lies flat along the curve (angles 0.4, 1.2 and 178
// degrees). The section curves are held, so no later step removes such a triangle, and the
// two sides of the curve then meet at 80-90 degrees there; on a torus cut by 8 oblique planes
// these caps were most of the crease at the planes' crossings. An edge whose opposite angles
// sum to more than 180 degrees is not Delaunay; flipping it removes the cap, and, on the rest
// of the tile, gives the cotangent Laplacian of the fairing non-negative weights.
//
// A flip changes the shape where the two triangles are not coplanar, so quads bent by more
// than maxBend keep their diagonal, unless one of their triangles is a cap (its normal is
// noise). Borders (edges of one triangle), edges of frozen triangles, held edges and edges of
// more than two triangles are never flipped, nor is an edge whose flip would leave an interior
// vertex fewer than three neighbours (a border vertex may be left in a single triangle) or make
// an edge twice. Passes go over the edges in the order of their
// vertex indices, so the result does not depend on anything but the input.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_delaunay_flips_h
#define tcr_delaunay_flips_h

#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace tcr
{

struct DelaunayFlipOptions
{
  double maxBend = 20.0;   // degrees between the two triangles' normals
  double capAngle = 150.0; // a triangle with an angle above this (degrees) is a cap
  int maxPasses = 8;       // over all edges; a pass that flips nothing ends the loop
};

struct DelaunayFlipReport
{
  int flips = 0;
  int capsFlipped = 0; // flips of an edge facing a cap's wide angle
  int passes = 0;
};

/// Flips non-Delaunay edges of a triangle mesh in place.
/// @param[in] points  #V positions
/// @param[in,out] triangles  #F oriented triangles; flipped triangles keep their index and
///   their orientation (the pair's two indices get the two new triangles)
/// @param[in] frozen  #F or empty: 1 for triangles that must stay as they are
/// @param[in] held  edge_key()s of edges that must not be flipped (sorted or not)
/// @param[in] options  bend limit, cap angle, passes
/// @param[out] report  flips made
VTKTOPORECONLOGIC_EXPORT void flip_to_delaunay(const std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<int, 3>>& triangles,
  const std::vector<char>& frozen,
  const std::vector<std::uint64_t>& held,
  const DelaunayFlipOptions& options,
  DelaunayFlipReport& report);

} // namespace tcr

#endif
