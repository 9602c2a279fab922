// How close a reconstructed surface is to the synthetic shape its curves were cut from
// (test fixture, like synthetic_shapes.h): distances both ways, volume overlap and normal
// deviation, the figures of Docs/Accuracy.md.
//  - surface -> shape: every vertex and triangle centroid is projected onto {f = 0} by Newton
//    steps along grad f (f is close to a signed distance, so a few steps converge);
//  - shape -> surface: points of {f = 0} (one per grid cube that f changes sign in, projected
//    the same way), their distance to the nearest triangle (CGAL AABB tree);
//  - volume overlap: |A and B| / |A or B| on a grid, inside the surface by ray parity along z;
//  - normals: the angle between each triangle's normal and grad f at its centroid's projection,
//    weighted by area.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_shape_accuracy_h
#define tcr_shape_accuracy_h

#include "surface_checks.h"
#include "synthetic_shapes.h"
#include "vtkTopoReconLogicModule.h"

namespace tcr
{

struct ShapeAccuracy
{
  double meanDistance = 0.0;     // area-weighted mean over the surface (surface -> shape)
  double surfaceToShapeMax = 0.0;
  double shapeToSurfaceMean = 0.0;
  double shapeToSurfaceMax = 0.0;
  double hausdorff = 0.0;        // max of the two maxima
  double volumeOverlap = 0.0;    // intersection over union, 0..1
  double volume = 0.0;           // of the surface (divergence theorem)
  double shapeVolume = 0.0;      // of the shape, on the grid
  double normalDeviationDegrees = 0.0; // area-weighted mean
  int shapeSamples = 0;
};

/// Compares `surface` (closed, outward) with `shape`, sampling on a grid of `spacing` mm.
VTKTOPORECONLOGIC_EXPORT ShapeAccuracy compare_with_shape(
  const TriangleSurface& surface, const ImplicitShape& shape, double spacing);

} // namespace tcr

#endif
