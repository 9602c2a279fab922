// Repeated self-intersection tests on one triangle mesh whose vertices move (the fairing's
// local repair tests the same triangles many times a step). The triangles are stored once;
// after that a test can be limited to a range of triangles, or to what a move of some
// triangles can have changed: the pairs of a moved triangle are tested anew against the
// triangles whose boxes meet its box, the pairs of two unmoved triangles are kept. CGAL's box
// sweep and exact predicates, with the rules of its self_intersections for triangles sharing a
// vertex or an edge; large tests run on slabs of space in parallel (vtkSMPTools), with the
// same result whatever the thread count.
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

  /// Stores the surface; false when a corner index is out of range or a point is not finite.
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
