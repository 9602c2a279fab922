// Repeated self-intersection tests on one triangle mesh whose vertices move (the fairing's
// local repair tests the same triangles many times a step). The CGAL mesh is built once; after
// that a test can be limited to a range of triangles, or to what a move of some triangles can
// have changed: the pairs of a moved triangle are tested anew against the triangles whose boxes
// meet its box, the pairs of two unmoved triangles are kept. Same exact predicates as
// self_intersecting_pairs (CGAL's, with its rules for triangles sharing a vertex or an edge).
// Kernel header: no VTK, no CGAL (CGAL stays in the .cxx).
#ifndef tcr_intersection_tester_h
#define tcr_intersection_tester_h

#include "vtkTopoReconLogicModule.h"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace tcr
{

using TrianglePairs = std::vector<std::pair<int, int>>; // (smaller, larger), increasing

class VTKTOPORECONLOGIC_EXPORT IntersectionTester
{
public:
  IntersectionTester();
  ~IntersectionTester();
  IntersectionTester(const IntersectionTester&) = delete;
  IntersectionTester& operator=(const IntersectionTester&) = delete;

  /// Builds the mesh; false when the triangles do not form one CGAL can build, or a point is
  /// not finite.
  bool build(const std::vector<Eigen::Vector3d>& points,
    const std::vector<std::array<int, 3>>& triangles);
  /// Moves every vertex (same count as built); false when a point is not finite.
  bool set_points(const std::vector<Eigen::Vector3d>& points);

  /// Every intersecting pair.
  void all_pairs(TrianglePairs& pairs) const;
  /// The intersecting pairs with both triangles in `range`.
  void pairs_within(const std::vector<int>& range, TrianglePairs& pairs) const;
  /// The intersecting pairs now, when only the triangles in `moved` changed since `previous`
  /// (the pairs before the move).
  void pairs_after_move(
    const std::vector<int>& moved, const TrianglePairs& previous, TrianglePairs& pairs) const;

private:
  struct Mesh;
  std::unique_ptr<Mesh> M;
};

} // namespace tcr

#endif
