// Self-intersection tests on a mesh built once (see intersection_tester.h).
#include "surfacing/intersection_tester.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <vtkSMPTools.h>

#include <algorithm>

namespace tcr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
using FaceBox =
  CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
} // namespace

struct IntersectionTester::Mesh
{
  std::vector<Point3> points;
  std::vector<std::array<int, 3>> triangles;

  // CGAL's rule for two faces of a mesh (Polygon_mesh_processing::self_intersections), on the
  // arrays: faces sharing an edge intersect when they fold onto each other (coplanar, the
  // third corners on the same side of the edge), faces sharing one corner when an opposite
  // side meets the other face, other faces when they meet at all. Exact predicates.
  bool intersect(int f, int g) const
  {
    const std::array<int, 3>& a = triangles[f];
    const std::array<int, 3>& b = triangles[g];
    int shared = 0, i = -1, j = -1;
    for (int k = 0; k < 3; ++k)
    {
      for (int l = 0; l < 3; ++l)
      {
        if (a[k] == b[l])
        {
          ++shared;
          i = k;
          j = l;
        }
      }
    }
    const Point3* p[3] = { &points[a[0]], &points[a[1]], &points[a[2]] };
    const Point3* q[3] = { &points[b[0]], &points[b[1]], &points[b[2]] };
    if (shared >= 3)
    {
      return true; // the same triangle twice
    }
    if (shared == 2)
    {
      int c = 0, d = 0; // the corners off the shared edge
      while (c < 3 && (a[c] == b[0] || a[c] == b[1] || a[c] == b[2]))
      {
        ++c;
      }
      while (d < 3 && (b[d] == a[0] || b[d] == a[1] || b[d] == a[2]))
      {
        ++d;
      }
      const Point3& e0 = *p[(c + 1) % 3];
      const Point3& e1 = *p[(c + 2) % 3];
      return CGAL::coplanar(e0, e1, *p[c], *q[d]) &&
        CGAL::coplanar_orientation(e0, e1, *p[c], *q[d]) == CGAL::POSITIVE;
    }
    const Kernel::Triangle_3 s(*p[0], *p[1], *p[2]);
    const Kernel::Triangle_3 t(*q[0], *q[1], *q[2]);
    if (shared == 1)
    {
      return CGAL::do_intersect(s, Kernel::Segment_3(*q[(j + 1) % 3], *q[(j + 2) % 3])) ||
        CGAL::do_intersect(t, Kernel::Segment_3(*p[(i + 1) % 3], *p[(i + 2) % 3]));
    }
    return CGAL::do_intersect(s, t);
  }

  // Faces are numbered in the order they were added, so a face index is a triangle index.
  // CGAL's self_intersections, run on slabs of space in parallel: the faces' boxes are shared
  // out into slabs across the longest axis (a box into every slab it meets), and each slab's
  // box sweep and exact tests run on their own. A pair of boxes that meet contains the larger
  // of their two lower ends, so both boxes are in that point's slab and the pair is found
  // there; a pair found in two slabs is reported once. The result, sorted, is the same
  // whatever the number of slabs or threads. A degenerate face is reported as the pair (f, f),
  // as CGAL does.
  void run(const std::vector<int>& range, TrianglePairs& pairs) const
  {
    pairs.clear();
    std::vector<FaceBox> boxes;
    boxes.reserve(range.size());
    CGAL::Bbox_3 all;
    for (const int f : range)
    {
      const Point3& p = points[triangles[f][0]];
      const Point3& q = points[triangles[f][1]];
      const Point3& r = points[triangles[f][2]];
      if (CGAL::collinear(p, q, r))
      {
        pairs.emplace_back(f, f);
      }
      else
      {
        boxes.emplace_back(p.bbox() + q.bbox() + r.bbox(), f);
        all += boxes.back().bbox();
      }
    }
    const std::vector<std::vector<const FaceBox*>> slabs = slabs_of(boxes, all);
    std::vector<TrianglePairs> found(slabs.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(slabs.size()), 1, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType k = first; k < last; ++k)
      {
        std::vector<const FaceBox*> slab = slabs[k]; // the sweep reorders its input
        TrianglePairs& out = found[k];
        CGAL::box_self_intersection_d<CGAL::Sequential_tag>(slab.begin(), slab.end(),
          [&](const FaceBox* a, const FaceBox* b) {
            if (intersect(a->info(), b->info()))
            {
              out.emplace_back(std::min(a->info(), b->info()), std::max(a->info(), b->info()));
            }
          },
          std::ptrdiff_t(2000));
      }
    });
    for (const TrianglePairs& f : found)
    {
      pairs.insert(pairs.end(), f.begin(), f.end());
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  }

  // The boxes shared out into slabs across the longest axis of `all`, split at quantiles of
  // the boxes' centres: two slabs a thread, one for a small range.
  static std::vector<std::vector<const FaceBox*>> slabs_of(
    const std::vector<FaceBox>& boxes, const CGAL::Bbox_3& all)
  {
    const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    const int count = boxes.size() < 20000 ? 1 : std::min(16, 2 * threads);
    int axis = 0;
    for (int d = 1; d < 3; ++d)
    {
      axis = all.max(d) - all.min(d) > all.max(axis) - all.min(axis) ? d : axis;
    }
    std::vector<double> centres;
    centres.reserve(boxes.size());
    for (const FaceBox& b : boxes)
    {
      centres.push_back(0.5 * (b.min_coord(axis) + b.max_coord(axis)));
    }
    std::vector<double> cut; // count - 1 increasing split values
    for (int k = 1; k < count; ++k)
    {
      auto at = centres.begin() + static_cast<std::ptrdiff_t>(centres.size() * k / count);
      std::nth_element(centres.begin(), at, centres.end());
      cut.push_back(*at);
    }
    std::sort(cut.begin(), cut.end());
    std::vector<std::vector<const FaceBox*>> slabs(count);
    for (const FaceBox& b : boxes)
    {
      // Slab k spans [cut[k-1], cut[k]] (closed), the first and last open outwards.
      const int from = static_cast<int>(std::lower_bound(cut.begin(), cut.end(), b.min_coord(axis)) - cut.begin());
      const int to = static_cast<int>(std::upper_bound(cut.begin(), cut.end(), b.max_coord(axis)) - cut.begin());
      for (int k = from; k <= std::min(to, count - 1); ++k)
      {
        slabs[k].push_back(&b);
      }
    }
    return slabs;
  }

  Box box(int f) const
  {
    const std::array<int, 3>& t = triangles[f];
    return Box(points[t[0]].bbox() + points[t[1]].bbox() + points[t[2]].bbox(), f);
  }
};

IntersectionTester::IntersectionTester() = default;
IntersectionTester::~IntersectionTester() = default;

bool IntersectionTester::build(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
{
  M = std::make_unique<Mesh>();
  const int nv = static_cast<int>(points.size());
  for (const std::array<int, 3>& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (tri[k] < 0 || tri[k] >= nv)
      {
        M.reset();
        return false;
      }
    }
  }
  M->triangles = triangles;
  M->points.resize(nv);
  if (!set_points(points))
  {
    M.reset();
    return false;
  }
  return true;
}

bool IntersectionTester::set_points(const std::vector<Eigen::Vector3d>& points)
{
  if (!M || points.size() != M->points.size())
  {
    return false;
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    const Eigen::Vector3d& p = points[v];
    if (!p.allFinite())
    {
      return false;
    }
    M->points[v] = Point3(p.x(), p.y(), p.z());
  }
  return true;
}

void IntersectionTester::all_pairs(TrianglePairs& pairs) const
{
  pairs.clear();
  if (M)
  {
    std::vector<int> range(M->triangles.size());
    for (std::size_t t = 0; t < range.size(); ++t)
    {
      range[t] = static_cast<int>(t);
    }
    M->run(range, pairs);
  }
}

void IntersectionTester::pairs_within(const std::vector<int>& range, TrianglePairs& pairs) const
{
  pairs.clear();
  if (M)
  {
    std::vector<int> faces = range;
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    M->run(faces, pairs);
  }
}

void IntersectionTester::pairs_after_move(
  const std::vector<int>& moved, const TrianglePairs& previous, TrianglePairs& pairs) const
{
  pairs.clear();
  if (!M)
  {
    return;
  }
  const std::size_t nf = M->triangles.size();
  std::vector<char> isMoved(nf, 0);
  std::vector<Box> movedBoxes, allBoxes;
  for (const int t : moved)
  {
    if (!isMoved[t])
    {
      isMoved[t] = 1;
      movedBoxes.push_back(M->box(t));
    }
  }
  allBoxes.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    allBoxes.push_back(M->box(static_cast<int>(f)));
  }
  // Every triangle whose box meets a moved one's (closed boxes, as the full test's sweep).
  std::vector<char> near = isMoved;
  CGAL::box_intersection_d(movedBoxes.begin(), movedBoxes.end(), allBoxes.begin(), allBoxes.end(),
    [&near](const Box&, const Box& b) { near[b.info()] = 1; });
  std::vector<int> range;
  for (std::size_t t = 0; t < nf; ++t)
  {
    if (near[t])
    {
      range.push_back(static_cast<int>(t));
    }
  }
  TrianglePairs found;
  pairs_within(range, found);
  for (const auto& pair : found)
  {
    if (isMoved[pair.first] || isMoved[pair.second])
    {
      pairs.push_back(pair);
    }
  }
  for (const auto& pair : previous)
  {
    if (!isMoved[pair.first] && !isMoved[pair.second])
    {
      pairs.push_back(pair);
    }
  }
  std::sort(pairs.begin(), pairs.end());
}

} // namespace tcr
