// Plane sets for slicing a box: parallel stacks, orthogonal triples, random oblique planes.
//
// A spec is one or more terms joined by '+':
//   parallel:N[:AXIS]   N planes evenly spaced strictly inside the box along AXIS, which is
//                       x, y, z (default z) or a direction "dx,dy,dz"; the normal is AXIS.
//   orthogonal[:K]      K planes per coordinate axis (3K in all), evenly spaced strictly inside
//                       the box; K = 1 (default) gives the three planes through the box centre.
//   oblique:N[:SEED]    N planes with random normals through random points of the box's middle
//                       half (each coordinate in its central 50%), from std::mt19937_64 seeded
//                       with SEED (default 1) and our own mapping to [0, 1), so that a spec
//                       gives the same planes with every standard library.
// Planes come out in the order of the terms. Degenerate sets are avoided: an oblique candidate
// within 10 degrees of being parallel to a plane already in the set is redrawn, and two planes
// of fixed terms that coincide are an error. Example: "parallel:5:z+oblique:2:7".
#ifndef tcr_plane_sets_h
#define tcr_plane_sets_h

#include "cross_section_set.h"

#include <functional>
#include <string>
#include <vector>

namespace tcr
{

/// Decides whether `candidate` may join `accepted` (the planes kept so far). Returning false
/// redraws an oblique candidate; for a plane of a parallel or orthogonal term it is an error,
/// with `reason` (when the filter fills it) in the message.
using PlaneFilter = std::function<bool(
  const std::vector<Plane>& accepted, const Plane& candidate, std::string* reason)>;

/// Smallest angle, in degrees, between an oblique plane and any other plane of the set.
constexpr double kMinObliqueAngleDegrees = 10.0;

/// How many candidates one oblique plane may draw before the spec is refused.
constexpr int kMaxObliqueAttempts = 400;

/// The planes of `spec` over `box` (see the grammar above). Returns an empty list and sets
/// `error` on a malformed spec, an invalid box, or a set that cannot avoid degeneracy.
VTKTOPORECONLOGIC_EXPORT std::vector<Plane> make_planes(
  const std::string& spec, const Bounds& box, std::string* error = nullptr);

/// \overload As above, with an extra filter consulted for every plane after the built-in
/// checks, so that a caller who knows the sliced object can reject planes tangent to it.
/// Planes of the parallel and orthogonal terms are decided first (in spec order), then the
/// oblique terms draw their planes (in spec order), each seeing every plane kept before it.
VTKTOPORECONLOGIC_EXPORT std::vector<Plane> make_planes(const std::string& spec,
  const Bounds& box, const PlaneFilter& accept, std::string* error = nullptr);

} // namespace tcr

#endif
