// Shared by the tests that write surfaces and read them back (TestSurfaceFiles with VTK's
// readers, Testing/Slicer's with Slicer's model storage node): a small surface with no symmetry
// about the LPS/RAS flip, and how far a read-back vertex moved.
#ifndef toporecon_surface_file_test_support_h
#define toporecon_surface_file_test_support_h

#include "surfacing/tile_gluing.h"

#include <vtkPolyData.h>

#include <algorithm>

namespace tcr_test
{
/// A tetrahedron well off every symmetry plane: a file read as LPS would come back with x and y
/// negated.
inline tcr::GluedSurface off_centre_tetrahedron()
{
  tcr::GluedSurface t;
  t.surface.points = { { 10, 20, 30 }, { 14, 20, 30 }, { 10, 25, 30 }, { 10, 20, 37 } };
  t.surface.triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  t.curveVertex = { 1, 0, 0, 0 };
  t.triangleCell = { 0, 0, 0, 0 };
  t.triangleContour = { 0, 0, 0, 0 };
  return t;
}

/// The distance from `p` to the nearest point of `polydata` (STL and OBJ may store a vertex once
/// per triangle, so points are looked up, not matched by index).
inline double distance_to_nearest_point(vtkPolyData* polydata, const Eigen::Vector3d& p)
{
  double best = 1e300;
  for (vtkIdType i = 0; i < polydata->GetNumberOfPoints(); ++i)
  {
    double q[3];
    polydata->GetPoint(i, q);
    best = std::min(best, (p - Eigen::Vector3d(q[0], q[1], q[2])).norm());
  }
  return best;
}
} // namespace tcr_test

#endif
