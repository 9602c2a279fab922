// The band of a surface along its section curves, measured along the surface's edges: the
// fairing's coarse first refinement pass leaves it out (surface_fairing.h,
// FairingOptions::firstPassCurveBand). A pass at twice the target edge next to dense curves,
// whose fixed edges are a fraction of that, collapsed the free triangles there into fans that
// folded over the curve and that no later pass or flow step could unfold (a torus cut by 3
// planes per axis: 64 folded edges left against 0 with the band kept, Docs/Surfacing.md).
// Kernel header: no VTK, no CGAL.
#ifndef tcr_curve_band_h
#define tcr_curve_band_h

#include "surfacing/surface_checks.h"
#include "vtkTopoReconLogicModule.h"

#include <vector>

namespace tcr
{

/// Length of the shortest path along the edges from every vertex to a fixed vertex, found only
/// up to `reach`: a vertex farther away (or on a component without a fixed vertex) gets
/// +infinity. Fixed vertices get 0. The lengths do not depend on the order of the triangles'
/// edges (each is the minimum over all paths).
/// @param[in] surface  a triangle surface; points #V
/// @param[in] fixed  #V flags: 1 on a section curve
/// @param[in] reach  the largest length searched, >= 0
VTKTOPORECONLOGIC_EXPORT std::vector<double> distance_to_fixed(
  const TriangleSurface& surface, const std::vector<char>& fixed, double reach);

/// Sets excluded[f] = 1 for every triangle whose three vertices are closer than `reach` to a
/// fixed vertex along the edges (distance_to_fixed), and returns how many it set that were 0.
/// @param[in,out] excluded  #F flags; other entries are kept
VTKTOPORECONLOGIC_EXPORT int mark_curve_band(const TriangleSurface& surface,
  const std::vector<char>& fixed, double reach, std::vector<char>& excluded);

} // namespace tcr

#endif
