// Self-intersection tests on a mesh built once (see intersection_tester.h).
#include "surfacing/intersection_tester.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <vtkSMPTools.h>

#include <algorithm>

namespace tcr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using FaceIndex = SurfaceMesh::Face_index;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
using FaceBox = CGAL::Box_intersection_d::Box_with_info_d<double, 3, FaceIndex,
  CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
} // namespace

struct IntersectionTester::Mesh
{
  SurfaceMesh mesh;
  std::vector<SurfaceMesh::Vertex_index> vertex;

  // Faces are numbered in the order they were added, so a face index is a triangle index.
  // CGAL's self_intersections, run on slabs of space in parallel: the faces' boxes are shared
  // out into slabs across the longest axis (a box into every slab it meets), and each slab's
  // box sweep and exact tests run on their own. A pair of boxes that meet contains the larger
  // of their two lower ends, so both boxes are in that point's slab and the pair is found
  // there; a pair found in two slabs is reported once. The result, sorted, is the same
  // whatever the number of slabs or threads. A degenerate face is reported as the pair (f, f),
  // as CGAL does.
  void run(const std::vector<FaceIndex>& range, TrianglePairs& pairs) const
  {
    pairs.clear();
    std::vector<FaceBox> boxes;
    boxes.reserve(range.size());
    CGAL::Bbox_3 all;
    for (const FaceIndex f : range)
    {
      const SurfaceMesh::Halfedge_index h = mesh.halfedge(f);
      const Point3& p = mesh.point(mesh.target(h));
      const Point3& q = mesh.point(mesh.target(mesh.next(h)));
      const Point3& r = mesh.point(mesh.target(mesh.prev(h)));
      if (CGAL::collinear(p, q, r))
      {
        pairs.emplace_back(static_cast<int>(f.idx()), static_cast<int>(f.idx()));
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
        const Kernel kernel;
        const auto segment = kernel.construct_segment_3_object();
        const auto triangle = kernel.construct_triangle_3_object();
        const auto intersect = kernel.do_intersect_3_object();
        const auto points = get(CGAL::vertex_point, mesh);
        CGAL::box_self_intersection_d<CGAL::Sequential_tag>(slab.begin(), slab.end(),
          [&](const FaceBox* a, const FaceBox* b) {
            // CGAL's own test for two faces (its rules for a shared vertex or edge included);
            // internal, so pinned to Debian's CGAL 5.5.
            if (CGAL::Polygon_mesh_processing::internal::do_faces_intersect<Kernel>(
                  mesh.halfedge(a->info()), mesh.halfedge(b->info()), mesh, points, segment,
                  triangle, intersect))
            {
              const int i = static_cast<int>(a->info().idx());
              const int j = static_cast<int>(b->info().idx());
              out.emplace_back(std::min(i, j), std::max(i, j));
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

  Box box(FaceIndex f) const
  {
    CGAL::Bbox_3 b;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      b += mesh.point(v).bbox();
    }
    return Box(b, static_cast<int>(f.idx()));
  }
};

IntersectionTester::IntersectionTester() = default;
IntersectionTester::~IntersectionTester() = default;

bool IntersectionTester::build(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
{
  M = std::make_unique<Mesh>();
  const int nv = static_cast<int>(points.size());
  M->vertex.resize(nv);
  for (int v = 0; v < nv; ++v)
  {
    const Eigen::Vector3d& p = points[v];
    if (!p.allFinite())
    {
      M.reset();
      return false;
    }
    M->vertex[v] = M->mesh.add_vertex(Point3(p.x(), p.y(), p.z()));
  }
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
    if (M->mesh.add_face(M->vertex[tri[0]], M->vertex[tri[1]], M->vertex[tri[2]]) ==
      SurfaceMesh::null_face())
    {
      M.reset();
      return false;
    }
  }
  return true;
}

bool IntersectionTester::set_points(const std::vector<Eigen::Vector3d>& points)
{
  if (!M || points.size() != M->vertex.size())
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
    M->mesh.point(M->vertex[v]) = Point3(p.x(), p.y(), p.z());
  }
  return true;
}

void IntersectionTester::all_pairs(TrianglePairs& pairs) const
{
  pairs.clear();
  if (M)
  {
    const std::vector<FaceIndex> range(M->mesh.faces().begin(), M->mesh.faces().end());
    M->run(range, pairs);
  }
}

void IntersectionTester::pairs_within(const std::vector<int>& range, TrianglePairs& pairs) const
{
  pairs.clear();
  if (M)
  {
    std::vector<FaceIndex> faces;
    faces.reserve(range.size());
    for (const int t : range)
    {
      faces.emplace_back(static_cast<SurfaceMesh::size_type>(t));
    }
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
  const std::size_t nf = M->mesh.number_of_faces();
  std::vector<char> isMoved(nf, 0);
  std::vector<Box> movedBoxes, allBoxes;
  for (const int t : moved)
  {
    if (!isMoved[t])
    {
      isMoved[t] = 1;
      movedBoxes.push_back(M->box(FaceIndex(static_cast<SurfaceMesh::size_type>(t))));
    }
  }
  allBoxes.reserve(nf);
  for (const FaceIndex f : M->mesh.faces())
  {
    allBoxes.push_back(M->box(f));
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
