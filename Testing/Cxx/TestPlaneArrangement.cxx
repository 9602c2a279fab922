// Cells of a box cut by planes: counts, volumes, shared faces, degenerate positions.
#include "arrangement/plane_arrangement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace
{

tcr::Plane plane(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal)
{
  tcr::Plane p;
  p.origin = origin;
  p.normal = normal.normalized();
  return p;
}

const Eigen::Vector3d kMin(0, 0, 0), kMax(1, 1, 1), kMid(0.5, 0.5, 0.5);

tcr::PlaneArrangement arrange(const std::vector<tcr::Plane>& planes,
  const Eigen::Vector3d& lo = kMin, const Eigen::Vector3d& hi = kMax)
{
  tcr::PlaneArrangement a;
  std::string error;
  EXPECT_TRUE(tcr::build_plane_arrangement(lo, hi, planes, {}, a, error)) << error;
  return a;
}

// Every invariant of the structure: volumes positive and summing to the box, each cell a closed
// convex polyhedron (every directed edge once, its reverse once), faces on their planes, interior
// faces between two different cells that both list them, neighbours symmetric.
void check_invariants(const tcr::PlaneArrangement& a)
{
  double sum = 0.0;
  for (std::size_t c = 0; c < a.cells.size(); ++c)
  {
    const tcr::ArrangementCell& cell = a.cells[c];
    EXPECT_GT(cell.volume, 0.0) << "cell " << c;
    sum += cell.volume;
    std::map<std::pair<int, int>, int> edges;
    for (int f : cell.faces)
    {
      const tcr::ArrangementFace& face = a.faces[f];
      const int s = a.outward_sign(f, static_cast<int>(c));
      ASSERT_NE(s, 0) << "cell " << c << " lists face " << f << " that is not its own";
      const std::size_t m = face.vertices.size();
      ASSERT_GE(m, 3u);
      for (std::size_t i = 0; i < m; ++i)
      {
        int u = face.vertices[i], v = face.vertices[(i + 1) % m];
        if (s < 0)
        {
          std::swap(u, v); // the cell sees the face from the other side
        }
        edges[{ u, v }]++;
        EXPECT_LE(std::abs(a.signed_distance(face.plane, a.vertices[u])), 1e-12)
          << "vertex " << u << " off plane " << face.plane;
      }
      // Convexity: all vertices of the cell on its inner side of every face plane.
      for (int g : cell.faces)
      {
        for (int v : a.faces[g].vertices)
        {
          EXPECT_LE(s * a.signed_distance(face.plane, a.vertices[v]), 1e-12);
        }
      }
    }
    for (const auto& e : edges)
    {
      EXPECT_EQ(e.second, 1) << "cell " << c << " edge repeated";
      auto it = edges.find({ e.first.second, e.first.first });
      EXPECT_TRUE(it != edges.end() && it->second == 1)
        << "cell " << c << " is not closed at edge " << e.first.first << "-" << e.first.second;
    }
    for (int n : cell.neighbours)
    {
      const auto& nn = a.cells[n].neighbours;
      EXPECT_TRUE(std::binary_search(nn.begin(), nn.end(), static_cast<int>(c)));
    }
  }
  EXPECT_NEAR(sum, a.box_volume(), 1e-12 * a.box_volume());
  for (std::size_t f = 0; f < a.faces.size(); ++f)
  {
    const tcr::ArrangementFace& face = a.faces[f];
    if (face.on_box())
    {
      EXPECT_GE(face.cells[0], 0);
      EXPECT_EQ(face.cells[1], -1);
      continue;
    }
    ASSERT_GE(face.cells[0], 0);
    ASSERT_GE(face.cells[1], 0);
    EXPECT_NE(face.cells[0], face.cells[1]);
    for (int side = 0; side < 2; ++side)
    {
      const auto& fl = a.cells[face.cells[side]].faces;
      EXPECT_NE(std::find(fl.begin(), fl.end(), static_cast<int>(f)), fl.end());
    }
    // The negative-side cell's centroid is below the plane, the positive one's above.
    EXPECT_LT(a.signed_distance(face.plane, a.cells[face.cells[0]].centroid), 0.0);
    EXPECT_GT(a.signed_distance(face.plane, a.cells[face.cells[1]].centroid), 0.0);
  }
}

} // namespace

TEST(PlaneArrangement, EmptyBoxIsOneCell)
{
  const tcr::PlaneArrangement a = arrange({});
  ASSERT_EQ(a.cells.size(), 1u);
  EXPECT_EQ(a.faces.size(), 6u);
  EXPECT_NEAR(a.cells[0].volume, 1.0, 1e-15);
  check_invariants(a);
}

TEST(PlaneArrangement, ParallelPlanesGiveNPlusOneCells)
{
  for (int n : { 1, 2, 5, 17 })
  {
    std::vector<tcr::Plane> planes;
    for (int k = 1; k <= n; ++k)
    {
      planes.push_back(plane(Eigen::Vector3d(0, 0, double(k) / (n + 1)), Eigen::Vector3d::UnitZ()));
    }
    const tcr::PlaneArrangement a = arrange(planes);
    EXPECT_EQ(a.cells.size(), static_cast<std::size_t>(n + 1)) << n << " parallel planes";
    check_invariants(a);
    for (const tcr::ArrangementCell& c : a.cells)
    {
      EXPECT_NEAR(c.volume, 1.0 / (n + 1), 1e-12);
      EXPECT_EQ(c.faces.size(), 6u);
    }
  }
}

TEST(PlaneArrangement, ThreeOrthogonalPlanesGiveEightOctants)
{
  const tcr::PlaneArrangement a = arrange({ plane(kMid, Eigen::Vector3d::UnitX()),
    plane(kMid, Eigen::Vector3d::UnitY()), plane(kMid, Eigen::Vector3d::UnitZ()) });
  ASSERT_EQ(a.cells.size(), 8u);
  check_invariants(a);
  for (const tcr::ArrangementCell& c : a.cells)
  {
    EXPECT_NEAR(c.volume, 0.125, 1e-12);
    EXPECT_EQ(c.faces.size(), 6u);
    EXPECT_EQ(c.neighbours.size(), 3u);
  }
  // 12 interior quarter faces, 24 box faces.
  EXPECT_EQ(a.faces.size(), 36u);
}

// Cells of planes in general position inside a convex box: 1 + (planes meeting it) + (lines
// meeting it) + (triple points inside it), counted here from the geometry independently.
std::size_t expected_cells(const std::vector<tcr::Plane>& planes)
{
  const int n = static_cast<int>(planes.size());
  auto crosses_box = [](const tcr::Plane& p)
  {
    int neg = 0, pos = 0;
    for (int i = 0; i < 8; ++i)
    {
      const Eigen::Vector3d c((i & 1) ? 1 : 0, (i & 2) ? 1 : 0, (i & 4) ? 1 : 0);
      (p.normal.dot(c - p.origin) < 0 ? neg : pos)++;
    }
    return neg > 0 && pos > 0;
  };
  std::size_t count = 1;
  for (int i = 0; i < n; ++i)
  {
    count += crosses_box(planes[i]) ? 1 : 0;
    for (int j = i + 1; j < n; ++j)
    {
      // The line of planes i and j, clipped against the box slabs.
      const Eigen::Vector3d d = planes[i].normal.cross(planes[j].normal);
      Eigen::Matrix3d m;
      m << planes[i].normal.transpose(), planes[j].normal.transpose(), d.transpose();
      const Eigen::Vector3d p0 = m.fullPivLu().solve(Eigen::Vector3d(
        planes[i].normal.dot(planes[i].origin), planes[j].normal.dot(planes[j].origin), 0.0));
      double lo = -1e300, hi = 1e300;
      for (int a = 0; a < 3; ++a)
      {
        if (std::abs(d[a]) < 1e-15)
        {
          if (p0[a] <= 0 || p0[a] >= 1)
          {
            hi = lo - 1;
          }
          continue;
        }
        const double t0 = (0 - p0[a]) / d[a], t1 = (1 - p0[a]) / d[a];
        lo = std::max(lo, std::min(t0, t1));
        hi = std::min(hi, std::max(t0, t1));
      }
      count += hi > lo ? 1 : 0;
      for (int k = j + 1; k < n; ++k)
      {
        Eigen::Matrix3d t;
        t << planes[i].normal.transpose(), planes[j].normal.transpose(),
          planes[k].normal.transpose();
        const Eigen::Vector3d q = t.fullPivLu().solve(Eigen::Vector3d(
          planes[i].normal.dot(planes[i].origin), planes[j].normal.dot(planes[j].origin),
          planes[k].normal.dot(planes[k].origin)));
        count += ((q.array() > 0).all() && (q.array() < 1).all()) ? 1 : 0;
      }
    }
  }
  return count;
}

TEST(PlaneArrangement, GeneralPositionCountsAllRegions)
{
  // Planes at distance 0.1 from the centre with random normals; a draw is kept only when every
  // triple point lies inside the box, so that the count is the whole arrangement's.
  std::mt19937 rng(12345);
  std::normal_distribution<double> g;
  for (int n : { 3, 4, 5, 6 })
  {
    std::vector<tcr::Plane> planes;
    bool found = false;
    for (int attempt = 0; attempt < 10000 && !found; ++attempt)
    {
      planes.clear();
      for (int k = 0; k < n; ++k)
      {
        const Eigen::Vector3d nrm = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        planes.push_back(plane(kMid + 0.1 * nrm, nrm));
      }
      found = expected_cells(planes) == 1 + n + n * (n - 1) / 2 + n * (n - 1) * (n - 2) / 6;
    }
    ASSERT_TRUE(found) << "no draw of " << n << " planes with all triple points inside";
    const tcr::PlaneArrangement a = arrange(planes);
    const std::size_t expected = 1 + n + n * (n - 1) / 2 + n * (n - 1) * (n - 2) / 6;
    EXPECT_EQ(a.cells.size(), expected) << n << " planes in general position";
    check_invariants(a);
  }
}

TEST(PlaneArrangement, RandomPlanesCountMatchesTheGeometry)
{
  // Planes anywhere, some meeting only a corner of the box or missing it.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-0.3, 1.3);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<tcr::Plane> planes;
    for (int k = 0; k < 12; ++k)
    {
      planes.push_back(plane(Eigen::Vector3d(u(rng), u(rng), u(rng)),
        Eigen::Vector3d(g(rng), g(rng), g(rng))));
    }
    const tcr::PlaneArrangement a = arrange(planes);
    EXPECT_EQ(a.cells.size(), expected_cells(planes)) << "trial " << trial;
    check_invariants(a);
  }
}

TEST(PlaneArrangement, PlaneCrossingPartOfTheBoxSplitsOnlyWhatItMeets)
{
  // x + z = 1.7 meets only the corner x, z > 0.7, i.e. only the upper half of z = 0.5.
  const tcr::PlaneArrangement a = arrange({ plane(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d::UnitZ()),
    plane(Eigen::Vector3d(0.85, 0, 0.85), Eigen::Vector3d(1, 0, 1)) });
  ASSERT_EQ(a.cells.size(), 3u);
  check_invariants(a);
  int untouched = 0;
  for (const tcr::ArrangementCell& c : a.cells)
  {
    if (c.centroid.z() < 0.5)
    {
      ++untouched;
      EXPECT_NEAR(c.volume, 0.5, 1e-12);
      EXPECT_EQ(c.faces.size(), 6u);
    }
  }
  EXPECT_EQ(untouched, 1);
  // The corner prism: 0.3 x 0.3 / 2 x 1.
  double smallest = 1.0;
  for (const tcr::ArrangementCell& c : a.cells)
  {
    smallest = std::min(smallest, c.volume);
  }
  EXPECT_NEAR(smallest, 0.045, 1e-12);
}

TEST(PlaneArrangement, ThreePlanesThroughOneLineGiveSixCells)
{
  std::vector<tcr::Plane> planes;
  for (int k = 0; k < 3; ++k)
  {
    const double t = k * M_PI / 3.0;
    planes.push_back(plane(kMid, Eigen::Vector3d(std::cos(t), std::sin(t), 0)));
  }
  const tcr::PlaneArrangement a = arrange(planes);
  EXPECT_EQ(a.cells.size(), 6u);
  check_invariants(a);
  // A fourth page and a crossing plane: 8 wedges, each halved.
  planes.push_back(plane(kMid, Eigen::Vector3d(1, -1, 0)));
  planes.push_back(plane(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d::UnitZ()));
  const tcr::PlaneArrangement b = arrange(planes);
  EXPECT_EQ(b.cells.size(), 16u);
  check_invariants(b);
}

TEST(PlaneArrangement, FourPlanesThroughOnePoint)
{
  // A central arrangement of 4 planes in general position has 4 * 3 + 2 = 14 regions.
  const tcr::PlaneArrangement a = arrange({ plane(kMid, Eigen::Vector3d::UnitX()),
    plane(kMid, Eigen::Vector3d::UnitY()), plane(kMid, Eigen::Vector3d::UnitZ()),
    plane(kMid, Eigen::Vector3d(1, 1, 1)) });
  EXPECT_EQ(a.cells.size(), 14u);
  check_invariants(a);
}

TEST(PlaneArrangement, NearlyParallelPlanes)
{
  // Crossing inside the box at x = 0.5 at an angle of 1e-6: four cells, two of them slivers.
  const tcr::PlaneArrangement a = arrange({ plane(kMid, Eigen::Vector3d::UnitZ()),
    plane(kMid, Eigen::Vector3d(1e-6, 0, 1)) });
  EXPECT_EQ(a.cells.size(), 4u);
  check_invariants(a);
  double smallest = 1.0;
  for (const tcr::ArrangementCell& c : a.cells)
  {
    smallest = std::min(smallest, c.volume);
  }
  // Each sliver is a wedge 0.5 long with opening 1e-6: 0.5 * 0.5 * 1e-6 / 2.
  EXPECT_NEAR(smallest, 1.25e-7, 1e-12);

  // Nearly parallel, meeting outside the box: three cells.
  const tcr::PlaneArrangement b = arrange({ plane(kMid, Eigen::Vector3d::UnitZ()),
    plane(kMid + Eigen::Vector3d(0, 0, 1e-4), Eigen::Vector3d(1e-6, 0, 1)) });
  EXPECT_EQ(b.cells.size(), 3u);
  check_invariants(b);

  // Closer than the tolerance: the second plane is ON every vertex of the first cut and adds
  // no zero-volume cell.
  const tcr::PlaneArrangement c = arrange({ plane(kMid, Eigen::Vector3d::UnitZ()),
    plane(kMid + Eigen::Vector3d(0, 0, 1e-13), Eigen::Vector3d::UnitZ()) });
  EXPECT_EQ(c.cells.size(), 2u);
  check_invariants(c);
}

TEST(PlaneArrangement, PlanesMissingTheBoxAndRepeatsCutNothing)
{
  const tcr::PlaneArrangement a = arrange({ plane(Eigen::Vector3d(0, 0, 3), Eigen::Vector3d::UnitZ()),
    plane(kMid, Eigen::Vector3d::UnitX()), plane(kMid, Eigen::Vector3d::UnitX()),
    plane(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 1)) }); // touches a corner only
  EXPECT_EQ(a.cells.size(), 2u);
  check_invariants(a);
}

TEST(PlaneArrangement, RandomObliquePlanesKeepTheInvariants)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  std::normal_distribution<double> g;
  std::vector<tcr::Plane> planes;
  for (int k = 0; k < 20; ++k)
  {
    planes.push_back(plane(Eigen::Vector3d(u(rng), u(rng), u(rng)),
      Eigen::Vector3d(g(rng), g(rng), g(rng))));
  }
  const tcr::PlaneArrangement a = arrange(planes);
  EXPECT_GT(a.cells.size(), 100u);
  check_invariants(a);
}

TEST(PlaneArrangement, RefusesAnEmptyBox)
{
  tcr::PlaneArrangement a;
  std::string error;
  EXPECT_FALSE(tcr::build_plane_arrangement(kMin, kMin, {}, {}, a, error));
  EXPECT_NE(error.find("empty"), std::string::npos);
}
