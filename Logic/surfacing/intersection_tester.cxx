// Self-intersection tests on a mesh built once (see intersection_tester.h).
#include "surfacing/intersection_tester.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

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
} // namespace

struct IntersectionTester::Mesh
{
  SurfaceMesh mesh;
  std::vector<SurfaceMesh::Vertex_index> vertex;

  // Faces are numbered in the order they were added, so a face index is a triangle index.
  void run(const std::vector<FaceIndex>& range, TrianglePairs& pairs) const
  {
    std::vector<std::pair<FaceIndex, FaceIndex>> found;
    CGAL::Polygon_mesh_processing::self_intersections<CGAL::Sequential_tag>(
      range, mesh, std::back_inserter(found));
    pairs.clear();
    pairs.reserve(found.size());
    for (const auto& [f, g] : found)
    {
      const int a = static_cast<int>(f.idx());
      const int b = static_cast<int>(g.idx());
      pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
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
