// Distance from a point to a closed segment, in 2D or 3D (Eigen vectors): the validation's
// curve checks and the shape prior's thin-wall offsets.
#ifndef tcr_segment_distance_h
#define tcr_segment_distance_h

#include <algorithm>

namespace tcr
{

template <typename Vector>
double point_segment_distance(const Vector& p, const Vector& a, const Vector& b)
{
  const Vector ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = std::clamp(len2 > 0 ? (p - a).dot(ab) / len2 : 0.0, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

} // namespace tcr

#endif
