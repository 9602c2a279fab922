// How smooth a surface is, and whether it creases along the section curves: the dihedral
// angles between adjacent triangles (0 degrees where two triangles are coplanar), over all
// interior edges and over the curve edges alone. A crease along the curves shows as a
// curve-edge mean well above the overall mean; a faceted (unfaired) surface as a high overall
// mean. These are the figures `toporecon reconstruct --report` gives under "quality".
//
// The curve-edge mean also grows where the surface is curved more across the curves than
// along them, with no crease at all: a torus cut by planes normal to its axis, with every
// vertex moved exactly onto it, has 1.8 times the mean across its curve edges, as its tube
// bends most across them. The local crease ratio compares each curve edge with the edges
// near it that run the same way (within 20 degrees, midpoints within 3 mean edge lengths,
// not on a curve): 1 where the curve leaves no mark, above 1 on a crease.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_surface_quality_h
#define tcr_surface_quality_h

#include "surfacing/surface_checks.h"
#include "vtkTopoReconLogicModule.h"

#include <vector>

namespace tcr
{

struct SurfaceQuality
{
  int edges = 0;      // edges shared by exactly two non-degenerate triangles
  int curveEdges = 0; // of those, edges whose two ends are curve vertices
  double dihedralMean = 0.0;  // degrees, over `edges`
  double dihedralP95 = 0.0;   // degrees, 95th percentile over `edges`
  double dihedralMax = 0.0;   // degrees
  double curveDihedralMean = 0.0; // degrees, over `curveEdges` (0 when there are none)
  double otherDihedralMean = 0.0; // degrees, over the edges that are not curve edges
  // Curve edges against the parallel edges near them (see above); 0 when no curve edge has any
  // or when all of those are flat (a crease on a faceted surface: see the dihedral mean).
  double curveNeighbourDihedralMean = 0.0; // degrees, of those neighbours (mean of the means)
  double curveLocalRatio = 0.0;            // curve-edge mean / curveNeighbourDihedralMean
  int curveEdgesCompared = 0;              // curve edges with at least one such neighbour
  double minAngle = 0.0;      // degrees, the smallest triangle angle
  double meanEdgeLength = 0.0;
};

/// Dihedral angles and triangle shape of `surface`.
/// @param[in] surface  triangles (an edge is counted when exactly two triangles share it)
/// @param[in] curveVertex  #V flags (1 on a section curve); empty: no curve edges
/// @return the figures above; all zero for a surface without interior edges
VTKTOPORECONLOGIC_EXPORT SurfaceQuality measure_surface_quality(
  const TriangleSurface& surface, const std::vector<char>& curveVertex);

} // namespace tcr

#endif
