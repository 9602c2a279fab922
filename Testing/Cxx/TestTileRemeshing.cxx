// Tile-by-tile remeshing (tile_remeshing.h) on a UV sphere whose tiles are known by hand:
// two hemispheres on the equator's curve (every curve vertex and edge kept, no triangle
// crossing the curve, closed and of genus 0, the same bytes on one thread and on two); two
// tiles of two opposite lunes each, so that each tile touches itself at the poles (one vertex
// a pole after assembly, still manifold); remeshing one tile with faces left out leaves the
// other tile and those faces exactly as they were.
#include "surfacing/tile_remeshing.h"
#include "surfacing/surface_checks.h"
#include "surface_test_meshes.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
const int Rings = 8;
const int Segments = 16;

struct TiledSphere
{
  tcr::TriangleSurface surface;
  std::vector<char> fixed;
  std::vector<int> tile;
};

// Hemispheres: the equator (ring Rings / 2) is the curve.
TiledSphere hemispheres()
{
  TiledSphere s;
  std::vector<int> ring;
  s.surface = tcr_test::uv_sphere(Rings, Segments, 1.0, &ring);
  for (const int r : ring)
  {
    s.fixed.push_back(r == Rings / 2 ? 1 : 0);
  }
  for (const auto& t : s.surface.triangles)
  {
    const double z = s.surface.points[t[0]].z() + s.surface.points[t[1]].z() + s.surface.points[t[2]].z();
    s.tile.push_back(z > 0.0 ? 0 : 1);
  }
  return s;
}

// Four lunes between the meridians at multiples of 90 degrees (the curves, poles included);
// opposite lunes form one tile.
TiledSphere lunes()
{
  TiledSphere s;
  s.surface = tcr_test::uv_sphere(Rings, Segments, 1.0);
  for (const Eigen::Vector3d& p : s.surface.points)
  {
    const double phi = std::atan2(p.y(), p.x());
    const double quarter = phi / (M_PI / 2.0);
    const bool onMeridian = std::abs(quarter - std::round(quarter)) < 1e-9;
    const bool pole = std::abs(std::abs(p.z()) - 1.0) < 1e-12;
    s.fixed.push_back(onMeridian || pole ? 1 : 0);
  }
  for (const auto& t : s.surface.triangles)
  {
    const Eigen::Vector3d c = (s.surface.points[t[0]] + s.surface.points[t[1]] + s.surface.points[t[2]]) / 3.0;
    double phi = std::atan2(c.y(), c.x());
    phi += phi < 0.0 ? 2.0 * M_PI : 0.0;
    s.tile.push_back(static_cast<int>(std::floor(phi / (M_PI / 2.0))) % 2);
  }
  return s;
}

double mean_edge(const tcr::TriangleSurface& s)
{
  double sum = 0.0;
  for (const auto& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += (s.points[t[k]] - s.points[t[(k + 1) % 3]]).norm();
    }
  }
  return sum / (3.0 * s.triangles.size());
}

struct Result
{
  tcr::TriangleSurface surface;
  std::vector<char> fixed;
  std::vector<int> tile;
};

Result remesh_all(const TiledSphere& s, double target, int iterations = 2)
{
  tcr::TileRemesher remesher;
  EXPECT_TRUE(remesher.build(s.surface, s.fixed, s.tile));
  std::vector<int> tiles(remesher.tile_count());
  for (int t = 0; t < remesher.tile_count(); ++t)
  {
    tiles[t] = t;
  }
  tcr::TileRemeshReport report;
  remesher.remesh(tiles, std::vector<char>(s.surface.triangles.size(), 0), target, iterations, report);
  EXPECT_EQ(report.tilesRemeshed, remesher.tile_count());
  EXPECT_EQ(report.tilesFailed, 0);
  Result r;
  remesher.assemble(r.surface, r.fixed, r.tile);
  return r;
}

tcr::SurfaceReport topology(const tcr::TriangleSurface& s)
{
  tcr::SurfaceCheckOptions options;
  options.selfIntersections = false;
  return tcr::check_surface(s, options);
}

// The triangles of `tile` as sorted triples of sorted corner coordinates.
std::multiset<std::array<double, 9>> triangles_of(const tcr::TriangleSurface& s,
  const std::vector<int>& tile, int which, const std::vector<char>* only = nullptr)
{
  std::multiset<std::array<double, 9>> out;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    if (tile[t] != which || (only && !(*only)[t]))
    {
      continue;
    }
    std::array<std::array<double, 3>, 3> corners;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d& p = s.points[s.triangles[t][k]];
      corners[k] = { p.x(), p.y(), p.z() };
    }
    std::sort(corners.begin(), corners.end());
    out.insert({ corners[0][0], corners[0][1], corners[0][2], corners[1][0], corners[1][1],
      corners[1][2], corners[2][0], corners[2][1], corners[2][2] });
  }
  return out;
}
} // namespace

TEST(TileRemeshing, HemispheresKeepTheirCurveAndStayOnTheirSide)
{
  const TiledSphere s = hemispheres();
  const double target = 0.4 * mean_edge(s.surface);
  const Result r = remesh_all(s, target);
  EXPECT_GT(r.surface.triangles.size(), 2 * s.surface.triangles.size()); // refined
  const tcr::SurfaceReport check = topology(r.surface);
  EXPECT_TRUE(check.closed() && check.manifold() && check.oriented());
  EXPECT_EQ(check.components, 1);
  EXPECT_EQ(check.genus, 0);
  // Every curve vertex once, where it was, and every curve edge still an edge.
  std::vector<int> curve; // input curve vertex -> output vertex
  for (std::size_t v = 0; v < s.surface.points.size(); ++v)
  {
    if (!s.fixed[v])
    {
      continue;
    }
    int found = -1, count = 0;
    for (std::size_t w = 0; w < r.surface.points.size(); ++w)
    {
      if (r.surface.points[w] == s.surface.points[v])
      {
        found = static_cast<int>(w);
        ++count;
      }
    }
    ASSERT_EQ(count, 1) << "curve vertex " << v;
    EXPECT_TRUE(r.fixed[found]);
    curve.push_back(found);
  }
  EXPECT_EQ(static_cast<int>(std::count(r.fixed.begin(), r.fixed.end(), 1)), Segments);
  std::set<std::pair<int, int>> edges;
  for (const auto& t : r.surface.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.insert({ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) });
    }
  }
  for (int k = 0; k < Segments; ++k)
  {
    const int a = curve[k], b = curve[(k + 1) % Segments];
    EXPECT_TRUE(edges.count({ std::min(a, b), std::max(a, b) })) << "curve edge " << k;
  }
  // No projection and no relaxation: splits stay on the old edges, so each tile stays on its
  // side of the equator's plane.
  for (std::size_t t = 0; t < r.surface.triangles.size(); ++t)
  {
    for (const int v : r.surface.triangles[t])
    {
      const double z = r.surface.points[v].z();
      EXPECT_TRUE(r.tile[t] == 0 ? z >= -1e-12 : z <= 1e-12) << "triangle " << t; // cos(pi / 2)
    }
  }
}

TEST(TileRemeshing, TheSameBytesOnOneThreadAndOnTwo)
{
  const TiledSphere s = lunes();
  const double target = 0.4 * mean_edge(s.surface);
  vtkSMPTools::Initialize(1);
  const Result one = remesh_all(s, target);
  vtkSMPTools::Initialize(2);
  ASSERT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 2);
  const Result two = remesh_all(s, target);
  vtkSMPTools::Initialize(0);
  EXPECT_TRUE(one.surface.points == two.surface.points);
  EXPECT_TRUE(one.surface.triangles == two.surface.triangles);
  EXPECT_TRUE(one.tile == two.tile);
}

TEST(TileRemeshing, ATileTouchingItselfAtThePolesIsMergedThereAgain)
{
  const TiledSphere s = lunes();
  const Result r = remesh_all(s, 0.4 * mean_edge(s.surface));
  const tcr::SurfaceReport check = topology(r.surface);
  EXPECT_TRUE(check.closed() && check.manifold() && check.oriented()) << check.problem(0);
  EXPECT_EQ(check.components, 1);
  EXPECT_EQ(check.genus, 0);
  for (const double z : { 1.0, -1.0 })
  {
    EXPECT_EQ(std::count_if(r.surface.points.begin(), r.surface.points.end(),
                [z](const Eigen::Vector3d& p) { return p.z() == z; }),
      1);
  }
  // Both tiles touch both poles.
  for (const int tile : { 0, 1 })
  {
    std::set<double> poles;
    for (std::size_t t = 0; t < r.surface.triangles.size(); ++t)
    {
      for (const int v : r.surface.triangles[t])
      {
        if (r.tile[t] == tile && std::abs(r.surface.points[v].z()) == 1.0)
        {
          poles.insert(r.surface.points[v].z());
        }
      }
    }
    EXPECT_EQ(poles.size(), 2u) << "tile " << tile;
  }
}

TEST(TileRemeshing, AnUnlistedTileAndTheFacesLeftOutStayAsTheyWere)
{
  const TiledSphere s = lunes();
  tcr::TileRemesher remesher;
  ASSERT_TRUE(remesher.build(s.surface, s.fixed, s.tile));
  ASSERT_EQ(remesher.tile_count(), 2);
  // Leave out tile 0's triangles of the northern cap (above ring 2).
  std::vector<char> excluded(s.surface.triangles.size(), 0);
  for (std::size_t t = 0; t < s.surface.triangles.size(); ++t)
  {
    bool north = true;
    for (const int v : s.surface.triangles[t])
    {
      north = north && s.surface.points[v].z() > std::cos(2.0 * M_PI / Rings) - 1e-12;
    }
    excluded[t] = s.tile[t] == 0 && north;
  }
  ASSERT_GT(std::count(excluded.begin(), excluded.end(), 1), 4);
  tcr::TileRemeshReport report;
  remesher.remesh({ 0 }, excluded, 0.4 * mean_edge(s.surface), 2, report);
  EXPECT_EQ(report.tilesRemeshed, 1);
  Result r;
  remesher.assemble(r.surface, r.fixed, r.tile);
  EXPECT_TRUE(triangles_of(r.surface, r.tile, 1) == triangles_of(s.surface, s.tile, 1));
  const auto left = triangles_of(s.surface, s.tile, 0, &excluded);
  const auto now = triangles_of(r.surface, r.tile, 0);
  for (const auto& t : left)
  {
    EXPECT_EQ(now.count(t), 1u);
  }
  EXPECT_GT(now.size(), triangles_of(s.surface, s.tile, 0).size()); // the rest was refined
  const tcr::SurfaceReport check = topology(r.surface);
  EXPECT_TRUE(check.closed() && check.manifold() && check.oriented()) << check.problem(0);
  EXPECT_EQ(check.genus, 0);
}

TEST(TileRemeshing, BadInputIsRefused)
{
  TiledSphere s = hemispheres();
  tcr::TileRemesher remesher;
  std::vector<int> shortTiles(s.tile.begin(), s.tile.end() - 1);
  EXPECT_FALSE(remesher.build(s.surface, s.fixed, shortTiles));
  s.tile[3] = -1;
  EXPECT_FALSE(remesher.build(s.surface, s.fixed, s.tile));
  s.tile[3] = 0;
  s.surface.triangles[5][1] = static_cast<int>(s.surface.points.size());
  EXPECT_FALSE(remesher.build(s.surface, s.fixed, s.tile));
}
