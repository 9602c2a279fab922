// Refinement and fairing with the curves fixed (surface_fairing.h): a jagged sphere and a
// jagged torus keep their genus, their fixed vertices bit for bit and their tiles, get smoother
// and do not self-intersect; a vertex pushed through the surface is repaired locally while the
// rest keeps its progress; degenerate input is refused or kept away from CGAL's remesher; the
// time per 10k triangles and the volume each smoothing keeps are printed for the docs.
#include "exploration/cell_mesh.h"
#include "surfacing/surface_checks.h"
#include "surfacing/surface_fairing.h"
#include "surface_test_meshes.h"
#include "exploration/tile_candidates.h"
#include "surfacing/tile_extraction.h"
#include "surfacing/tile_gluing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <iostream>
#include <set>

namespace
{
using Vec = Eigen::Vector3d;

// Deterministic noise in [-1, 1].
double noise(int i)
{
  unsigned x = static_cast<unsigned>(i) * 2654435761u + 12345u;
  x ^= x >> 13;
  x *= 0x5bd1e995u;
  x ^= x >> 15;
  return (x % 20001u) / 10000.0 - 1.0;
}

// A latitude-longitude sphere (rings x segments, plus poles), outward. The equator ring is the
// "curve" (fixed); triangles above it belong to cell 0, below to cell 1. Free vertices are
// pushed radially by up to `jag`.
tcr::GluedSurface jagged_sphere(int rings, int segments, double jag)
{
  tcr::GluedSurface g;
  const int equator = rings / 2;
  auto id = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  g.surface.points.emplace_back(0, 0, 1 + jag * noise(0));
  g.curveVertex.push_back(0);
  for (int r = 1; r < rings; ++r)
  {
    const double theta = M_PI * r / rings;
    for (int s = 0; s < segments; ++s)
    {
      const double phi = 2 * M_PI * s / segments;
      const bool fixed = r == equator;
      const double radius = fixed ? 1.0 : 1.0 + jag * noise(id(r, s));
      g.surface.points.emplace_back(radius * std::sin(theta) * std::cos(phi),
        radius * std::sin(theta) * std::sin(phi),
        radius * std::cos(theta));
      g.curveVertex.push_back(fixed ? 1 : 0);
    }
  }
  const int south = static_cast<int>(g.surface.points.size());
  g.surface.points.emplace_back(0, 0, -1 - jag * noise(south));
  g.curveVertex.push_back(0);
  auto add = [&](int a, int b, int c, int ring)
  {
    g.surface.triangles.push_back({ a, b, c });
    g.triangleCell.push_back(ring < equator ? 0 : 1);
    g.triangleContour.push_back(0);
  };
  for (int s = 0; s < segments; ++s)
  {
    add(0, id(1, s), id(1, s + 1), 0);
    add(south, id(rings - 1, s + 1), id(rings - 1, s), rings);
    for (int r = 1; r + 1 < rings; ++r)
    {
      add(id(r, s), id(r + 1, s), id(r + 1, s + 1), r);
      add(id(r, s), id(r + 1, s + 1), id(r, s + 1), r);
    }
  }
  return g;
}

// A torus (major radius 1, minor 0.4), outward; the ring u = 0 is fixed.
tcr::GluedSurface jagged_torus(int nu, int nv, double jag)
{
  tcr::GluedSurface g;
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      const bool fixed = i == 0;
      const double r = 0.4 + (fixed ? 0.0 : jag * noise(id(i, j)));
      g.surface.points.emplace_back(
        (1 + r * std::cos(v)) * std::cos(u), (1 + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      g.curveVertex.push_back(fixed ? 1 : 0);
    }
  }
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      g.surface.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      g.surface.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      g.triangleCell.insert(g.triangleCell.end(), 2, 0);
      g.triangleContour.insert(g.triangleContour.end(), 2, 0);
    }
  }
  return g;
}

// A unit sphere with a fixed latitude circle every `every` rings (cells numbered by band from
// north to south), whose bands between two circles sag inwards by up to `sag` of the radius
// midway, as the random walk's tiles sag between the curves of closely spaced planes; the polar
// caps are exact.
tcr::GluedSurface sagging_sphere(int rings, int segments, int every, double sag)
{
  tcr::GluedSurface g;
  std::vector<int> ring;
  g.surface = tcr_test::uv_sphere(rings, segments, 1.0, &ring);
  const int last = (rings - 1) / every * every; // the southernmost circle
  for (std::size_t v = 0; v < g.surface.points.size(); ++v)
  {
    const int r = ring[v];
    g.curveVertex.push_back(r > 0 && r < rings && r % every == 0 ? 1 : 0);
    if (r > every && r < last && r % every != 0)
    {
      const double u = static_cast<double>(r % every) / every;
      g.surface.points[v] *= 1.0 - sag * std::sin(M_PI * u) * std::sin(M_PI * u);
    }
  }
  for (const std::array<int, 3>& t : g.surface.triangles)
  {
    const int r = std::max({ ring[t[0]], ring[t[1]], ring[t[2]] });
    g.triangleCell.push_back((r - 1) / every);
    g.triangleContour.push_back(0);
  }
  return g;
}

// The largest distance of a vertex from the unit sphere.
double largest_radius_error(const tcr::TriangleSurface& s)
{
  double e = 0.0;
  for (const Vec& p : s.points)
  {
    e = std::max(e, std::abs(p.norm() - 1.0));
  }
  return e;
}

// Area-weighted mean angle (radians) between the normals of edge-adjacent triangles.
double mean_dihedral_deviation(const tcr::TriangleSurface& s)
{
  std::map<std::pair<int, int>, std::vector<int>> faces;
  std::vector<Vec> normal;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const auto& tri = s.triangles[t];
    normal.push_back(
      (s.points[tri[1]] - s.points[tri[0]]).cross(s.points[tri[2]] - s.points[tri[0]]));
    for (int k = 0; k < 3; ++k)
    {
      faces[{ std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]) }].push_back(
        static_cast<int>(t));
    }
  }
  double sum = 0.0, weight = 0.0;
  for (const auto& [e, f] : faces)
  {
    if (f.size() != 2)
    {
      continue;
    }
    const double w = normal[f[0]].norm() + normal[f[1]].norm();
    const double c = normal[f[0]].normalized().dot(normal[f[1]].normalized());
    sum += w * std::acos(std::max(-1.0, std::min(1.0, c)));
    weight += w;
  }
  return sum / weight;
}

std::set<std::array<double, 3>> fixed_points(const tcr::GluedSurface& g)
{
  std::set<std::array<double, 3>> s;
  for (std::size_t v = 0; v < g.surface.points.size(); ++v)
  {
    if (g.curveVertex[v])
    {
      const Vec& p = g.surface.points[v];
      s.insert({ p.x(), p.y(), p.z() });
    }
  }
  return s;
}

// The curves after fairing: every input curve vertex bit for bit, and the vertices the
// fairing inserted on long curve edges (report.curveVerticesInserted) on an input curve edge.
void expect_curves_kept(const tcr::GluedSurface& in, const tcr::GluedSurface& out, int inserted)
{
  const std::set<std::array<double, 3>> before = fixed_points(in);
  const std::set<std::array<double, 3>> after = fixed_points(out);
  int added = 0;
  for (const std::array<double, 3>& p : before)
  {
    EXPECT_EQ(after.count(p), 1u) << "curve vertex " << p[0] << " " << p[1] << " " << p[2];
  }
  std::vector<std::pair<Vec, Vec>> segments;
  for (const std::array<int, 3>& t : in.surface.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (in.curveVertex[a] && in.curveVertex[b] && a < b)
      {
        segments.emplace_back(in.surface.points[a], in.surface.points[b]);
      }
    }
  }
  for (const std::array<double, 3>& q : after)
  {
    if (before.count(q))
    {
      continue;
    }
    ++added;
    const Vec p(q[0], q[1], q[2]);
    double nearest = 1e300;
    for (const auto& [a, b] : segments)
    {
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (a + t * (b - a) - p).norm());
    }
    EXPECT_LT(nearest, 1e-12) << "an inserted curve vertex is off the input curves";
  }
  EXPECT_EQ(added, inserted);
}

void expect_improved(const tcr::GluedSurface& in,
  const tcr::GluedSurface& out,
  const tcr::FairingReport& report,
  int genus)
{
  EXPECT_FALSE(report.stopped) << report.stopReason;
  EXPECT_EQ(report.output.problem(genus), "");
  EXPECT_EQ(report.output.selfIntersections, 0);
  EXPECT_EQ(fixed_points(out), fixed_points(in)) << "fixed vertices must stay bit-identical";
  // Every input fixed point is still a vertex, and only those are flagged.
  EXPECT_EQ(std::count(out.curveVertex.begin(), out.curveVertex.end(), 1),
    std::count(in.curveVertex.begin(), in.curveVertex.end(), 1));
  const double before = mean_dihedral_deviation(in.surface);
  const double after = mean_dihedral_deviation(out.surface);
  EXPECT_LT(after, 0.7 * before) << "smoother: mean normal deviation " << before << " -> " << after;
  ASSERT_EQ(out.triangleCell.size(), out.surface.triangles.size());
}
} // namespace

TEST(SurfaceFairing, JaggedSphereGetsSmootherKeepingItsCurveAndTiles)
{
  const tcr::GluedSurface in = jagged_sphere(16, 32, 0.08);
  ASSERT_EQ(tcr::check_surface(in.surface).problem(0), "");
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, tcr::FairingOptions(), out, report, error)) << error;
  EXPECT_EQ(report.iterationsReached, 3);
  expect_improved(in, out, report, 0);
  // Tiles follow the faces: the equator is a patch border, so every face stays on its side.
  for (std::size_t t = 0; t < out.surface.triangles.size(); ++t)
  {
    const auto& tri = out.surface.triangles[t];
    const double z =
      (out.surface.points[tri[0]] + out.surface.points[tri[1]] + out.surface.points[tri[2]]).z() /
      3.0;
    EXPECT_EQ(out.triangleCell[t], z > 0 ? 0 : 1) << "triangle " << t << " at z " << z;
  }
}

TEST(SurfaceFairing, JaggedTorusKeepsItsGenus)
{
  const tcr::GluedSurface in = jagged_torus(48, 16, 0.04);
  ASSERT_EQ(tcr::check_surface(in.surface).problem(1), "");
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, tcr::FairingOptions(), out, report, error)) << error;
  expect_improved(in, out, report, 1);
}

// CGAL's fair() makes the free vertices one C1 patch through the fixed curve; with only the
// equator fixed that patch flattens both caps towards the equator's disc, so the local repair
// must keep the caps apart: the result stays a valid sphere through the fixed curve.
TEST(SurfaceFairing, CGALFairingStaysAValidSurface)
{
  const tcr::GluedSurface in = jagged_sphere(16, 32, 0.08);
  tcr::FairingOptions options;
  options.smoothing = tcr::FairingSmoothing::Fair;
  options.iterations = 1;
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
  EXPECT_EQ(report.iterationsReached, 1) << report.stopReason;
  EXPECT_EQ(report.output.problem(0), "");
  EXPECT_EQ(report.output.selfIntersections, 0);
  EXPECT_EQ(fixed_points(out), fixed_points(in));
}

TEST(SurfaceFairing, AVertexPushedThroughTheSurfaceIsRepairedLocally)
{
  const tcr::GluedSurface in = jagged_sphere(12, 24, 0.05);
  tcr::FairingOptions options;
  options.iterations = 4;
  // In the second iteration, push the topmost free vertex through the sphere.
  Vec pushedFrom(0, 0, 0);
  options.iterationHook = [&](int iteration, tcr::TriangleSurface& s)
  {
    if (iteration == 1)
    {
      int top = 0;
      for (std::size_t v = 0; v < s.points.size(); ++v)
      {
        top = s.points[v].z() > s.points[top].z() ? static_cast<int>(v) : top;
      }
      pushedFrom = s.points[top];
      s.points[top] = -1.5 * s.points[top];
    }
  };
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
  // Every iteration ran: nothing was rolled back as a whole.
  EXPECT_FALSE(report.stopped) << report.stopReason;
  EXPECT_EQ(report.iterationsReached, 4);
  EXPECT_GE(report.defectsRepaired, 1);
  // Only the neighbourhood of the pushed vertex went back.
  EXPECT_GE(report.verticesDamped, 1);
  // (the topmost vertex is a pole, whose fan has 24 triangles: its two rings are ~20 %)
  EXPECT_LT(report.verticesDamped, static_cast<int>(out.surface.points.size()) / 4);
  EXPECT_EQ(report.output.problem(0), "");
  EXPECT_EQ(report.output.selfIntersections, 0);
  EXPECT_EQ(fixed_points(out), fixed_points(in));
  // The rest kept its progress: the surface is as smooth as an undisturbed run's, nearly.
  const double before = mean_dihedral_deviation(in.surface);
  EXPECT_LT(mean_dihedral_deviation(out.surface), 0.7 * before);
  // No vertex stayed on the far side.
  double lowest = 0.0;
  for (const Vec& p : out.surface.points)
  {
    lowest = std::min(lowest, p.z());
  }
  EXPECT_GT(lowest, -1.2) << "the pushed vertex (from " << pushedFrom.transpose() << ") came back";
}

TEST(SurfaceFairing, RefusesNonFiniteCoordinates)
{
  tcr::GluedSurface in = jagged_sphere(8, 16, 0.05);
  in.surface.points[3].x() = std::nan("");
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  EXPECT_FALSE(tcr::fair_surface(in, tcr::FairingOptions(), out, report, error));
  EXPECT_NE(error.find("finite"), std::string::npos) << error;
}

// Regression for the CGAL remeshing fault: a surface with needle triangles of almost no area
// (two vertices of a triangle nearly on top of each other) must not reach CGAL's remesher.
// Their neighbourhood is left out of the pass (undone locally), the rest of the surface is
// refined, and the fairing still runs and gives a valid surface.
TEST(SurfaceFairing, ANearlyDegenerateSurfaceIsRemeshedAroundTheBadTriangles)
{
  tcr::GluedSurface in = jagged_sphere(10, 20, 0.05);
  // Move a free vertex almost onto its neighbour in the same ring.
  const int v = 1 + 2 * 20 + 3;
  in.surface.points[v] = in.surface.points[v + 1] + Vec(1e-13, 0, 0); // below the remesh guard
  ASSERT_EQ(tcr::check_surface(in.surface).degenerateTriangles, 0);
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  tcr::FairingOptions options;
  options.presmoothingSteps = 0; // the first refinement pass sees the flat triangles
  ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
  EXPECT_EQ(report.iterationsReached, 3) << report.stopReason;
  EXPECT_EQ(report.output.problem(0), "");
  EXPECT_EQ(fixed_points(out), fixed_points(in));
  EXPECT_EQ(report.remeshUndone, 0);
  EXPECT_GE(report.remeshLocallyUndone, 1);
}

// Curves sampled much more finely than the requested length: the refinement coarsens towards
// it by at most maxCoarsening, the flow keeps the curves' length scale, the curve stays exact.
TEST(SurfaceFairing, DenseCurvesAreCoarsenedTowardsThePreferredLength)
{
  const tcr::GluedSurface in = jagged_sphere(12, 96, 0.02); // equator edges ~1/4 of the rings'
  tcr::FairingOptions fine;
  tcr::GluedSurface fineOut, out;
  tcr::FairingReport fineReport, report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, fine, fineOut, fineReport, error)) << error;
  tcr::FairingOptions coarse;
  coarse.preferredEdgeLength = 1.0; // far coarser than the curve
  ASSERT_TRUE(tcr::fair_surface(in, coarse, out, report, error)) << error;
  const double curve = 2.0 * std::sin(M_PI / 96); // the equator's edge length
  EXPECT_NEAR(fineReport.targetEdgeLength, curve, 1e-9);
  EXPECT_EQ(fineReport.flowLengthScale, 0.0);
  EXPECT_NEAR(report.targetEdgeLength, 2.0 * curve, 1e-9);
  EXPECT_NEAR(report.flowLengthScale, curve, 1e-9);
  EXPECT_LT(out.surface.triangles.size(), 0.6 * fineOut.surface.triangles.size());
  EXPECT_EQ(report.output.problem(0), "");
  EXPECT_EQ(report.iterationsReached, 3);
  EXPECT_EQ(fixed_points(out), fixed_points(in));
}

TEST(SurfaceFairing, RefusesAnOpenInput)
{
  tcr::GluedSurface in = jagged_sphere(8, 16, 0.0);
  in.surface.triangles.pop_back();
  in.triangleCell.pop_back();
  in.triangleContour.pop_back();
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  EXPECT_FALSE(tcr::fair_surface(in, tcr::FairingOptions(), out, report, error));
  EXPECT_NE(error.find("not closed"), std::string::npos) << error;
}

TEST(SurfaceFairing, ZeroIterationsReturnTheInput)
{
  const tcr::GluedSurface in = jagged_sphere(8, 16, 0.05);
  tcr::FairingOptions options;
  options.iterations = 0;
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
  EXPECT_EQ(out.surface.points, in.surface.points);
  EXPECT_EQ(out.surface.triangles, in.surface.triangles);
  EXPECT_EQ(out.triangleCell, in.triangleCell);
}

// Figures for Docs/Surfacing.md: time per 10k triangles, and the volume each smoothing keeps
// (the sphere's two hemispheres are fixed along the equator; the smooth volume is 4/3 pi).
TEST(SurfaceFairing, FiguresForTheDocs)
{
  const tcr::GluedSurface in = jagged_sphere(70, 140, 0.03); // ~19.5k triangles
  for (const auto smoothing : { tcr::FairingSmoothing::SurfaceDiffusion,
         tcr::FairingSmoothing::Taubin, tcr::FairingSmoothing::MeanCurvatureFlow })
  {
    tcr::FairingOptions options;
    options.smoothing = smoothing;
    tcr::GluedSurface out;
    tcr::FairingReport report;
    std::string error;
    ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
    EXPECT_FALSE(report.stopped) << report.stopReason;
    EXPECT_EQ(report.output.problem(0), "");
    const double perTenK = report.seconds * 1e4 / static_cast<double>(in.surface.triangles.size());
    std::printf("[figures] %s: %zu -> %zu triangles, %.3f s (%.3f s per 10k input triangles, "
                "3 iterations with checks), volume %.4f (input %.4f, sphere %.4f), mean normal "
                "deviation %.4f -> %.4f rad\n",
      tcr::to_string(smoothing),
      in.surface.triangles.size(),
      out.surface.triangles.size(),
      report.seconds,
      perTenK,
      tcr_test::enclosed_volume(out.surface),
      tcr_test::enclosed_volume(in.surface),
      4.0 / 3.0 * M_PI,
      mean_dihedral_deviation(in.surface),
      mean_dihedral_deviation(out.surface));
  }
  // The share of the per-iteration checks (CGAL self-intersection test) in that time.
  tcr::FairingOptions unchecked;
  unchecked.checkSelfIntersections = false;
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, unchecked, out, report, error)) << error;
  std::printf("[figures] surface diffusion without self-intersection checks: %.3f s\n",
    report.seconds);
}

// The whole surfacing chain on hand-built cells: cap | tube | cap, stacked along z with a disc
// curve on each of the two inner planes; extraction, gluing, fairing, and every output check.
TEST(SurfaceFairing, CapTubeCapCellsBecomeAFairedSphereThroughTheCurves)
{
  const std::vector<tcr::CellBoundary> cells = {
    tcr::box_cell_boundary({ 0, 0, 0 }, { 1, 1, 0.5 }, 12, { { 5, 0.5, 0.5, 0.3 } }),
    tcr::box_cell_boundary(
      { 0, 0, 0.5 }, { 1, 1, 0.75 }, 12, { { 4, 0.5, 0.5, 0.3 }, { 5, 0.5, 0.5, 0.25 } }),
    tcr::box_cell_boundary({ 0, 0, 0.75 }, { 1, 1, 1.25 }, 12, { { 4, 0.5, 0.5, 0.25 } })
  };
  const std::vector<std::vector<std::vector<int>>> chosen = { { { 0 } }, { { 0, 1 } }, { { 0 } } };
  std::vector<tcr::Tile> tiles;
  tcr::SurfaceCheckOptions checks;
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    tcr::CellExploration e;
    tcr::explore_cell(cells[c], tcr::ExplorationOptions(), {}, e);
    ASSERT_TRUE(e.ok) << e.error;
    const tcr::CellCandidate* candidate = nullptr;
    for (const auto& k : e.candidates)
    {
      candidate = k.tile.groups == chosen[c] ? &k : candidate;
    }
    ASSERT_NE(candidate, nullptr) << "cell " << c;
    tiles.emplace_back();
    std::string error;
    ASSERT_TRUE(tcr::extract_tile(e, *candidate, static_cast<int>(c), {}, tiles.back(), error))
      << error;
    for (int v = 0; v < e.mesh.boundaryVertexCount; ++v)
    {
      if (e.mesh.curveLoop[v] >= 0)
      {
        const auto& p = e.mesh.points[v];
        checks.curveVertices.emplace_back(p[0], p[1], p[2]);
      }
    }
  }
  tcr::GluedSurface glued;
  tcr::GlueReport glueReport;
  std::string error;
  ASSERT_TRUE(tcr::glue_tiles(tiles, glued, glueReport, error)) << error;
  const tcr::SurfaceReport raw = tcr::check_surface(glued.surface, checks);
  // Radius 0.25 on a 12 x 12 lattice puts lattice points exactly on the circle: sharp turns of
  // the curve, where snapping the boundary crossings alone pinches the top cap.
  EXPECT_GT(glueReport.pinchesSnapped, 0);
  std::printf("[figures] glued: %d triangles, %d degenerate removed, %d folded pairs, %d "
              "zero edges, %d pinches snapped, %d self-intersecting pairs, %d zero-area\n",
    raw.triangles,
    glueReport.degenerateTrianglesRemoved,
    glueReport.foldedPairsRemoved,
    glueReport.zeroLengthEdgesCollapsed,
    glueReport.pinchesSnapped,
    raw.selfIntersections,
    raw.degenerateTriangles);
  tcr::GluedSurface faired;
  tcr::FairingReport report;
  ASSERT_TRUE(tcr::fair_surface(glued, tcr::FairingOptions(), faired, report, error)) << error;
  EXPECT_FALSE(report.stopped) << report.stopReason;
  const tcr::SurfaceReport final = tcr::check_surface(faired.surface, checks);
  EXPECT_EQ(final.problem(0), "");
  EXPECT_EQ(final.curveVerticesOff, 0);
  EXPECT_EQ(final.curveDistance, 0.0) << "curve vertices are surface vertices, exactly";
  EXPECT_LT(mean_dihedral_deviation(faired.surface), mean_dihedral_deviation(glued.surface));
  std::set<int> cellIds(faired.triangleCell.begin(), faired.triangleCell.end());
  EXPECT_EQ(cellIds, (std::set<int> { 0, 1, 2 }));
  std::printf("[figures] faired: %d -> %d triangles in %.3f s, mean normal deviation %.3f -> "
              "%.3f rad\n",
    raw.triangles,
    final.triangles,
    report.seconds,
    mean_dihedral_deviation(glued.surface),
    mean_dihedral_deviation(faired.surface));
}

// The same input gives the same surface bit for bit (serial assembly, serial CG, sorted
// intersection pairs): a second run must not differ in a single coordinate.
TEST(SurfaceFairing, TheSameInputGivesTheSameSurface)
{
  const tcr::GluedSurface in = jagged_torus(48, 16, 0.04);
  tcr::GluedSurface first;
  tcr::GluedSurface second;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, tcr::FairingOptions(), first, report, error)) << error;
  ASSERT_TRUE(tcr::fair_surface(in, tcr::FairingOptions(), second, report, error)) << error;
  EXPECT_EQ(first.surface.triangles, second.surface.triangles);
  EXPECT_EQ(first.surface.points, second.surface.points);
  EXPECT_EQ(first.triangleCell, second.triangleCell);
}

TEST(SurfaceFairing, TheShapeStepLiftsASagBetweenTwoCurves)
{
  // Surface diffusion with only short steps keeps the sag (it moves volume at the mesh's scale);
  // the long step at the shape's scale brings the band back onto the sphere through the curves.
  const tcr::GluedSurface in = sagging_sphere(72, 144, 12, 0.1); // circles 30 degrees apart
  ASSERT_EQ(tcr::check_surface(in.surface).problem(0), "");
  tcr::FairingOptions options;
  std::string error;
  tcr::GluedSurface lifted, kept;
  tcr::FairingReport report;
  ASSERT_TRUE(tcr::fair_surface(in, options, lifted, report, error)) << error;
  EXPECT_EQ(report.shapeSteps, 3);
  EXPECT_EQ(report.output.problem(0), "");
  // The circles' edges shrink towards the poles: the equator's are longer than 4/3 of the
  // target (the curves' mean edge) and are split for the remesher.
  EXPECT_GT(report.curveVerticesInserted, 0);
  expect_curves_kept(in, lifted, report.curveVerticesInserted);
  // The flow before 16 December 2026: short steps towards L x = 0 and no shape step.
  options.shapeLength = 0.0;
  options.curvatureSmoothing = 0.0;
  options.diffusionTime = 2.0;
  tcr::FairingReport without;
  ASSERT_TRUE(tcr::fair_surface(in, options, kept, without, error)) << error;
  EXPECT_EQ(without.shapeSteps, 0);
  const double before = largest_radius_error(in.surface);
  const double shortSteps = largest_radius_error(kept.surface);
  const double withShape = largest_radius_error(lifted.surface);
  std::cout << "[figures] sag " << before << ": short steps towards L x = 0 alone " << shortSteps
            << ", the defaults " << withShape << " (" << report.seconds << " s against "
            << without.seconds << " s, " << lifted.surface.triangles.size() << " triangles)\n";
  EXPECT_GT(shortSteps, 0.5 * before) << "short steps alone keep most of the sag: " << shortSteps;
  EXPECT_LT(withShape, 0.25 * before) << "sag " << before << " -> " << withShape << " (short steps alone: " << shortSteps << ")";
}

// Every edge the remesher protects (curve edges) is at most 4/3 of its target after fairing:
// CGAL's precondition, which Release builds do not check.
TEST(SurfaceFairing, NoCurveEdgeIsLongerThanTheRemeshersBound)
{
  const tcr::GluedSurface in = sagging_sphere(36, 72, 6, 0.05);
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, tcr::FairingOptions(), out, report, error)) << error;
  EXPECT_GT(report.curveVerticesInserted, 0);
  expect_curves_kept(in, out, report.curveVerticesInserted);
  // A curve edge joins two curve vertices and separates two tiles (bands of the sphere here);
  // a chord inside a band is free to flip and is not protected.
  std::map<std::pair<int, int>, std::vector<int>> edgeCells;
  for (std::size_t f = 0; f < out.surface.triangles.size(); ++f)
  {
    const std::array<int, 3>& t = out.surface.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      edgeCells[{ std::min(a, b), std::max(a, b) }].push_back(out.triangleCell[f]);
    }
  }
  int curveEdges = 0;
  for (const auto& [edge, cells] : edgeCells)
  {
    if (out.curveVertex[edge.first] && out.curveVertex[edge.second] && cells.size() == 2 &&
      cells[0] != cells[1])
    {
      ++curveEdges;
      EXPECT_LE((out.surface.points[edge.first] - out.surface.points[edge.second]).norm(),
        4.0 / 3.0 * report.targetEdgeLength * (1.0 + 1e-12));
    }
  }
  EXPECT_GT(curveEdges, 0);
}

TEST(SurfaceFairing, ACancelBetweenPassesStopsWithAValidSurface)
{
  const tcr::GluedSurface in = jagged_sphere(16, 32, 0.08);
  tcr::FairingOptions options;
  std::vector<double> seen;
  options.progress = [&](double done) {
    seen.push_back(done);
    return seen.size() < 2; // the first refinement pass and moves run, then a cancel
  };
  tcr::GluedSurface out;
  tcr::FairingReport report;
  std::string error;
  ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
  EXPECT_TRUE(report.stopped);
  EXPECT_EQ(report.stopReason, "cancelled");
  EXPECT_EQ(report.iterationsReached, 1);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_LT(seen[0], seen[1]);
  EXPECT_EQ(report.output.problem(0), "") << "a cancelled fairing still returns a valid surface";
  EXPECT_EQ(fixed_points(out), fixed_points(in));
}

TEST(SurfaceFairing, AFinLeftAfterTheIterationsIsUnfolded)
{
  // A smooth sphere with one vertex pushed sideways over its neighbour, a little outwards: the
  // triangles in front of it flip over and meet their neighbours at nearly 180 degrees (a fin,
  // as the raw tiles make them). No smoothing, so that only the unfolding can take it out.
  tcr::GluedSurface in = jagged_sphere(16, 32, 0.0);
  const int tip = 1 + 4 * 32 + 3; // on ring 5, away from the fixed equator
  const Eigen::Vector3d p = in.surface.points[tip];
  const Eigen::Vector3d along = Eigen::Vector3d(-p.y(), p.x(), 0.0).normalized();
  in.surface.points[tip] = 1.03 * p + 0.3 * along; // two segments (0.16 each) along its ring
  ASSERT_EQ(tcr::check_surface(in.surface).problem(0), "");
  tcr::FairingOptions options;
  options.iterations = 1;
  options.remesh = false;
  options.smoothing = tcr::FairingSmoothing::None;
  for (const int rounds : { 0, 8 })
  {
    options.unfoldRounds = rounds;
    tcr::GluedSurface out;
    tcr::FairingReport report;
    std::string error;
    ASSERT_TRUE(tcr::fair_surface(in, options, out, report, error)) << error;
    EXPECT_EQ(report.output.problem(0), "");
    EXPECT_EQ(out.surface.triangles, in.surface.triangles);
    if (rounds == 0)
    {
      EXPECT_EQ(report.foldsBeforeUnfolding, 0); // not measured
      EXPECT_GT(report.outputQuality.dihedralMax, 150.0);
      continue;
    }
    EXPECT_GE(report.foldsBeforeUnfolding, 2); // edges of the flipped triangles
    EXPECT_EQ(report.foldsAfterUnfolding, 0);
    EXPECT_GE(report.unfoldRounds, 1);
    EXPECT_LT(report.outputQuality.dihedralMax, 120.0);
    EXPECT_LT((out.surface.points[tip] - p).norm(), 0.1); // was 0.3 away, across its neighbour
    for (std::size_t v = 0; v < in.curveVertex.size(); ++v)
    {
      if (in.curveVertex[v])
      {
        EXPECT_EQ(out.surface.points[v], in.surface.points[v]) << "curve vertex " << v;
      }
    }
  }
}
