// Tangential relaxation (the last pass of Botsch and Kobbelt's isotropic remeshing): each free
// vertex moves towards the area-weighted centroid of its one-ring, with the component along
// its normal removed, so triangles become rounder while the surface keeps its shape. We do this
// pass ourselves instead of CGAL's (isotropic_remeshing's number_of_relaxation_steps): CGAL
// 5.5's version faulted on two reconstructed surfaces (SIGSEGV in tangential_relaxation), and
// this one is a few lines with every division guarded.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_tangential_relaxation_h
#define tcr_tangential_relaxation_h

#include "surfacing/surface_checks.h"
#include "vtkTopoReconLogicModule.h"

#include <vector>

namespace tcr
{

/// One relaxation pass over the free vertices (Jacobi: all moves from the same positions).
/// @param[in] surface  a triangle surface; points #V
/// @param[in] fixed  #V flags: 1 keeps the vertex where it is
/// @param[in] weight  fraction of the tangential move taken, in (0, 1]
/// @return #V new positions (fixed vertices copied bit for bit; a vertex without a usable
///   normal or ring stays where it is)
VTKTOPORECONLOGIC_EXPORT std::vector<Eigen::Vector3d> relax_tangentially(
  const TriangleSurface& surface, const std::vector<char>& fixed, double weight = 1.0);

} // namespace tcr

#endif
