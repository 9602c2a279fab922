// Segment geometry of one plane's curves, projected into the plane (2D): the tests the curve
// passes and the crossing pass share. Internal to validation/.
#ifndef tcr_plane_polygon_geometry_h
#define tcr_plane_polygon_geometry_h

#include <Eigen/Core>

#include <algorithm>
#include <utility>
#include <vector>

namespace tcr
{
namespace validation
{

// Twice the signed area of triangle (a, b, c).
double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

// Whether closed segments ab and cd meet or come closer than eps.
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
  const Eigen::Vector2d& d, double eps);

struct Segment
{
  int curve; // index into the plane's curve list
  int index; // segment i runs from point i to point i+1 (cyclically)
  Eigen::Vector2d a, b;
  double minX, maxX;
};

// Calls visit(s, t) for every pair of segments whose bounding boxes, grown by eps, overlap
// (a sweep along x; sorts `segs`). visit returns false to stop.
template <class Visit>
void close_segment_pairs(std::vector<Segment>& segs, double eps, Visit visit)
{
  std::sort(segs.begin(), segs.end(),
    [](const Segment& s, const Segment& t) { return s.minX < t.minX; });
  for (std::size_t i = 0; i < segs.size(); ++i)
  {
    const Segment& s = segs[i];
    for (std::size_t j = i + 1; j < segs.size() && segs[j].minX <= s.maxX + eps; ++j)
    {
      const Segment& t = segs[j];
      if (std::min(s.a.y(), s.b.y()) > std::max(t.a.y(), t.b.y()) + eps ||
        std::min(t.a.y(), t.b.y()) > std::max(s.a.y(), s.b.y()) + eps)
      {
        continue;
      }
      if (!visit(s, t))
      {
        return;
      }
    }
  }
}

// The segments of a plane's curves (k indexes `polygons`).
std::vector<Segment> plane_segments(const std::vector<std::vector<Eigen::Vector2d>>& polygons);

// Whether two segments of a plane's curves (`polygons`, which their `curve` indexes) meet where
// they must not: segments of different curves or non-neighbours of one curve that meet or come
// closer than eps, or neighbours of one curve that fold back onto each other.
bool segments_clash(const Segment& s, const Segment& t,
  const std::vector<std::vector<Eigen::Vector2d>>& polygons, double eps);

// Every pair of clashing segments of the plane's curves (segments_clash): none when they are
// simple and apart.
std::vector<std::pair<Segment, Segment>> clashing_segments(
  const std::vector<std::vector<Eigen::Vector2d>>& polygons, double eps);

// Whether segments ab and cd cross at a single interior point of both (no touching).
bool segments_cross_properly(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c, const Eigen::Vector2d& d, double& t);

// Whether replacing vertex v of polygon k by q keeps the plane's curves apart: the two new
// segments must stay more than eps from every other segment (the curve's own neighbouring
// segments only must not fold back onto them).
bool move_keeps_curves_apart(const std::vector<std::vector<Eigen::Vector2d>>& polygons, int k,
  int v, const Eigen::Vector2d& q, double eps);

} // namespace validation
} // namespace tcr

#endif
