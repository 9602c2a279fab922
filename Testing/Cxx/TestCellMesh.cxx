// Meshing a cell: a box whose faces are grid-triangulated with a disc drawn on two opposite
// faces. The boundary must come back unchanged, the volume must be the box's, inconsistent edges
// must be gone, and bad input must be refused with a message naming the cell before TetGen sees
// it; a runaway TetGen must be stopped by the time limit, and a cell TetGen crashes on in
// every point order is meshed in a rotated frame.
#include "core/tetgen_process.h"
#include "exploration/cell_mesh.h"
#include "exploration/tet_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using tcr::CellBoundary;
using tcr::CellMeshOptions;
using tcr::CellMeshReport;
using tcr::TetMesh;

namespace
{
CellBoundary two_disc_box(int n = 8)
{
  CellBoundary b = tcr::box_cell_boundary({ 0, 0, 0 }, { 1, 1, 1 }, n,
    { { 4, 0.5, 0.5, 0.3 }, { 5, 0.5, 0.5, 0.3 } });
  b.cellId = 3;
  return b;
}
}

TEST(CellMesh, BoxFixtureIsValid)
{
  const CellBoundary b = two_disc_box();
  std::string error;
  EXPECT_TRUE(tcr::validate_cell_boundary(b, CellMeshOptions(), error)) << error;
  EXPECT_EQ(b.loopCount, 2);
  std::map<int, int> curveDegree;
  for (const auto& e : b.curveEdges)
  {
    ++curveDegree[e[0]];
    ++curveDegree[e[1]];
  }
  EXPECT_GT(curveDegree.size(), 8u);
  for (const auto& [v, d] : curveDegree)
  {
    EXPECT_EQ(d, 2) << "curve vertex " << v << " is not on a simple loop";
  }
}

TEST(CellMesh, TetrahedralizesAndKeepsTheBoundary)
{
  const CellBoundary b = two_disc_box();
  TetMesh mesh;
  CellMeshReport report;
  std::string error;
  ASSERT_TRUE(tcr::tetrahedralize_cell(b, CellMeshOptions(), mesh, report, error)) << error;
  EXPECT_NE(report.switches.find("pYzQ"), std::string::npos);
  ASSERT_GE(mesh.points.size(), b.points.size());
  EXPECT_EQ(mesh.boundaryVertexCount, static_cast<int>(b.points.size()));
  for (std::size_t i = 0; i < b.points.size(); ++i)
  {
    EXPECT_EQ(mesh.points[i], b.points[i]);
    EXPECT_EQ(mesh.seed[i], b.seed[i]);
  }
  double volume = 0.0;
  for (const auto& t : mesh.tets)
  {
    const double v =
      tcr::tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    EXPECT_GT(v, 0.0);
    volume += v;
  }
  EXPECT_NEAR(volume, 1.0, 1e-9);
  // Boundary faces of the tetrahedra are the given triangles.
  std::map<std::array<int, 3>, int> faces;
  for (const auto& t : mesh.tets)
  {
    const int o[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
    for (const auto& f : o)
    {
      std::array<int, 3> k = { t[f[0]], t[f[1]], t[f[2]] };
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  }
  std::set<std::array<int, 3>> hull, given;
  for (const auto& [f, c] : faces)
  {
    if (c == 1)
    {
      hull.insert(f);
    }
  }
  for (auto t : b.triangles)
  {
    std::sort(t.begin(), t.end());
    given.insert(t);
  }
  EXPECT_EQ(hull, given);
  // No inconsistent edge left: interior edges never join two seeds of one label.
  std::set<std::pair<int, int>> boundaryEdges;
  for (const auto& t : b.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      boundaryEdges.insert({ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) });
    }
  }
  std::vector<std::array<int, 2>> edges;
  tcr::tet_mesh_edges(mesh.tets, edges);
  for (const auto& e : edges)
  {
    if (!boundaryEdges.count({ e[0], e[1] }))
    {
      EXPECT_FALSE(mesh.seed[e[0]] >= 0 && mesh.seed[e[0]] == mesh.seed[e[1]])
        << "inconsistent edge " << e[0] << " " << e[1];
    }
  }
  // Denser with a smaller volume limit.
  CellMeshOptions dense;
  dense.maxVolumeFraction = 1e-4;
  TetMesh fine;
  ASSERT_TRUE(tcr::tetrahedralize_cell(b, dense, fine, report, error)) << error;
  EXPECT_GT(fine.tets.size(), mesh.tets.size());
  // In-process gives the same mesh as the isolated child.
  CellMeshOptions inProcess;
  inProcess.isolate = false;
  TetMesh same;
  ASSERT_TRUE(tcr::tetrahedralize_cell(b, inProcess, same, report, error)) << error;
  EXPECT_EQ(same.tets, mesh.tets);
  EXPECT_EQ(same.points, mesh.points);
}

TEST(CellMesh, SplitsInconsistentEdgesWithTheirTetrahedra)
{
  // Three tetrahedra around the interior edge 3-4, whose ends are both labelled 1.
  TetMesh mesh;
  mesh.points = { { 1, 0, 0 }, { -0.5, 0.8, 0 }, { -0.5, -0.8, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  mesh.tets = { { 0, 1, 3, 4 }, { 1, 2, 3, 4 }, { 2, 0, 3, 4 } };
  for (auto& t : mesh.tets)
  {
    if (tcr::tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
          mesh.points[t[3]]) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
  mesh.boundaryTriangles = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 1, 0, 4 }, { 2, 1, 4 },
    { 0, 2, 4 } };
  mesh.seed = { 0, 0, 0, 1, 1 };
  mesh.curveLoop = { -1, -1, -1, -1, -1 };
  EXPECT_EQ(tcr::split_inconsistent_edges(mesh), 1);
  EXPECT_EQ(mesh.tets.size(), 6u);
  ASSERT_EQ(mesh.points.size(), 6u);
  EXPECT_EQ(mesh.points[5], (std::array<double, 3>{ 0, 0, 0 }));
  EXPECT_EQ(mesh.seed[5], -1);
  double volume = 0.0;
  for (const auto& t : mesh.tets)
  {
    const double v =
      tcr::tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    EXPECT_GT(v, 0.0);
    volume += v;
  }
  EXPECT_NEAR(volume, 2.0 * (0.5 * 1.5 * 1.6) / 3.0, 1e-12);
  EXPECT_EQ(tcr::split_inconsistent_edges(mesh), 0);
}

TEST(CellMesh, RefusesBadBoundariesNamingTheCell)
{
  std::string error;
  TetMesh mesh;
  CellMeshReport report;
  {
    CellBoundary b = two_disc_box();
    // Move a vertex in the middle of the x = 0 face off its plane.
    for (std::size_t v = 0; v < b.points.size(); ++v)
    {
      if (b.points[v][0] == 0.0 && b.points[v][1] == 0.5 && b.points[v][2] == 0.5)
      {
        b.points[v][0] = -1e-4;
      }
    }
    EXPECT_FALSE(tcr::tetrahedralize_cell(b, CellMeshOptions(), mesh, report, error));
    EXPECT_NE(error.find("cell 3"), std::string::npos) << error;
    EXPECT_NE(error.find("not planar"), std::string::npos) << error;
  }
  {
    CellBoundary b = two_disc_box();
    std::swap(b.triangles[5][1], b.triangles[5][2]);
    EXPECT_FALSE(tcr::tetrahedralize_cell(b, CellMeshOptions(), mesh, report, error));
    EXPECT_NE(error.find("same direction"), std::string::npos) << error;
  }
  {
    CellBoundary b = two_disc_box();
    b.triangles.pop_back();
    b.faceId.pop_back();
    b.triangleInside.pop_back();
    EXPECT_FALSE(tcr::tetrahedralize_cell(b, CellMeshOptions(), mesh, report, error));
    EXPECT_NE(error.find("not closed"), std::string::npos) << error;
  }
  {
    CellBoundary b = two_disc_box();
    b.seed[0] = 2;
    EXPECT_FALSE(tcr::tetrahedralize_cell(b, CellMeshOptions(), mesh, report, error));
    EXPECT_NE(error.find("seed label"), std::string::npos) << error;
  }
}

TEST(CellMesh, TimeLimitStopsARunawayTetGen)
{
  CellMeshOptions options;
  options.maxVolumeFraction = 1e-8; // ~10^8 tetrahedra: far beyond the limit below
  options.maxSteinerPoints = 0;     // no cap
  options.timeoutSeconds = 0.3;
  TetMesh mesh;
  CellMeshReport report;
  std::string error;
  EXPECT_FALSE(tcr::tetrahedralize_cell(two_disc_box(), options, mesh, report, error));
  EXPECT_NE(error.find("did not finish within 1 s of CPU time"), std::string::npos) << error;
  EXPECT_NE(error.find("cell 3"), std::string::npos) << error;
  EXPECT_EQ(report.attempts, 3); // a run out of CPU time is retried in other point orders
}

TEST(CellMesh, ACellTetGenCrashesOnInEveryOrderIsMeshedInARotatedFrame)
{
  // Cell 91 of a soak case (seed 2029, case 15: a trefoil cut by 9 oblique planes), after the
  // boundary refinement, curves left out: a thin wedge of 16 points on 5 planes. TetGen 1.5.0
  // aborts on it ("finddirection: Assertion `nonconvex' failed") in every point order and
  // with every switch, plain -p included, and meshes it once the points are rotated.
  CellBoundary b;
  b.cellId = 91;
  b.points = { { 3.8785743281245164, -4.5369126664416068, -5.5907279350854822 },
    { 0.94947802168726336, -2.7052866338375807, -4.7934926952293635 },
    { 4.9366498250907078, -5.1237321176503414, -3.2967353521133824 },
    { 6.8076706345617675, -6.3685386990456365, -6.3879631749415999 },
    { 0.49716136898599644, -2.4019290207892352, -3.9624234383549606 },
    { 0.39855471575884949, -2.3351454955400097, -3.7587991995522394 },
    { -1.967092239514316, -0.8814934029372008, -3.9996667678823501 },
    { -0.97403658263009252, -2.6562715569407316, -3.4321105955758466 },
    { -1.0033736853393722, -3.0485775382078946, -3.9928087389849476 },
    { -2.4721384948575862, -1.401963050936252, -3.7183228734435652 },
    { 2.6789813816815311, -5.7148161511535065, -2.7342017389595776 },
    { 2.5557082441609751, -7.038621300506577, -4.6579374768337605 },
    { -0.51419004207284058, -2.5409979274758712, -3.5446380397061321 },
    { -0.57493145762186371, -2.5549963094881929, -3.5302661466262166 },
    { -0.77181253810644956, -3.0055664146892855, -4.0881471467137063 },
    { 0.12158812671818019, -2.8518704501242951, -4.4538710295947954 } };
  b.triangles = { { 0, 1, 2 }, { 3, 0, 2 }, { 1, 4, 2 }, { 4, 5, 2 }, { 6, 4, 1 }, { 6, 5, 4 }, { 7, 9, 8 }, { 10, 8, 11 }, { 7, 8, 10 }, { 12, 5, 6 }, { 9, 7, 6 }, { 10, 5, 12 }, { 2, 5, 10 }, { 13, 12, 6 }, { 13, 10, 12 }, { 7, 13, 6 }, { 7, 10, 13 }, { 14, 11, 8 }, { 15, 11, 14 }, { 6, 8, 9 }, { 1, 0, 11 }, { 11, 0, 3 }, { 1, 11, 15 }, { 1, 15, 6 }, { 6, 15, 14 }, { 6, 14, 8 }, { 2, 11, 3 }, { 10, 11, 2 } };
  b.faceId = { 0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4 };
  b.triangleInside.assign(b.triangles.size(), 0);
  b.seed.assign(b.points.size(), 0);
  b.curveLoop.assign(b.points.size(), -1);
  TetMesh mesh;
  CellMeshReport report;
  std::string error;
  ASSERT_TRUE(tcr::tetrahedralize_cell(b, CellMeshOptions(), mesh, report, error)) << error;
  EXPECT_EQ(report.rotatedFrames, 1);
  EXPECT_EQ(report.attempts, 4); // three orders crashed, then the first rotated frame
  ASSERT_GE(mesh.points.size(), b.points.size());
  for (std::size_t i = 0; i < b.points.size(); ++i)
  {
    EXPECT_EQ(mesh.points[i], b.points[i]) << "boundary point " << i << " moved";
  }
  double volume = 0.0;
  for (const auto& t : mesh.tets)
  {
    const auto& p = mesh.points;
    const std::array<double, 3> u = { p[t[1]][0] - p[t[0]][0], p[t[1]][1] - p[t[0]][1], p[t[1]][2] - p[t[0]][2] };
    const std::array<double, 3> v = { p[t[2]][0] - p[t[0]][0], p[t[2]][1] - p[t[0]][1], p[t[2]][2] - p[t[0]][2] };
    const std::array<double, 3> w = { p[t[3]][0] - p[t[0]][0], p[t[3]][1] - p[t[0]][1], p[t[3]][2] - p[t[0]][2] };
    // Tetrahedra come back oriented positively, so a wrong rotation back would show in the sum.
    const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
    volume += det / 6.0;
  }
  EXPECT_NEAR(volume, report.cellVolume, 1e-9 * report.cellVolume);
  // In its own frame, the failure names TetGen's assertion (what the helper printed is kept
  // for the message, not shown on the terminal, as a later attempt may mesh the cell).
  tcr::TetGenOutput out;
  const std::string failure = tcr::run_tetgen_isolated(b.points, b.triangles, "pYzQ", 10, 60, out);
  EXPECT_EQ(failure.rfind("TetGen crashed (signal 6: tetgen.cxx:", 0), 0u) << failure;
  EXPECT_NE(failure.find("Assertion `nonconvex' failed"), std::string::npos) << failure;
}
