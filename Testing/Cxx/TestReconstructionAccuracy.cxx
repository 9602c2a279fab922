// End to end against the truth: synthetic shapes of known genus cut by parallel, orthogonal
// and oblique planes, reconstructed at their genus, and compared with the analytic shape the
// curves were cut from (shape_accuracy.h). The bounds are generous (the measured figures are in
// Docs/Accuracy.md, from BenchmarkSurfaceAccuracy); what must hold everywhere: fairing runs to
// its iteration count, the surface is smooth (no facets: mean dihedral angle small, and far
// below the raw glued tiles'), no crease along the curves, close to the truth.
#include "pipeline_test_inputs.h"
#include "pipeline/reconstruction.h"
#include "fixtures/shape_accuracy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
struct Case
{
  const char* shape;
  const char* planes;
};

class ReconstructionAccuracy : public ::testing::TestWithParam<Case>
{
};

TEST_P(ReconstructionAccuracy, SmoothAndCloseToTheShape)
{
  const Case c = GetParam();
  std::string error;
  const tcr::ImplicitShape shape = tcr::make_shape(c.shape, &error);
  const tcr::CrossSectionSet set = tcr_test::generated_sections(c.shape, c.planes);
  tcr::ReconstructionOptions options;
  options.genus = shape.genus;
  tcr::ReconstructionResult result;
  ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), result)) << result.message;
  EXPECT_EQ(result.check.genus, shape.genus);
  const tcr::FairingReport& f = result.fairing;
  EXPECT_TRUE(result.fairingRan);
  EXPECT_EQ(f.iterationsReached, f.iterationsRequested) << f.stopReason;
  // Every refinement pass kept: an intersection or an edge two tiles both made (the oblique
  // torus has one) is placed and its tiles remeshed again.
  EXPECT_EQ(f.remeshUndone, 0);
  const tcr::SurfaceQuality& q = f.outputQuality;
  EXPECT_LT(q.dihedralMean, 12.0);
  EXPECT_LT(q.dihedralMean, 0.5 * f.inputQuality.dihedralMean) << "faired against raw";
  EXPECT_LT(q.curveDihedralMean, 2.5 * q.dihedralMean) << "a crease along the curves";
  EXPECT_LT(q.curveDihedralMean, 0.4 * f.inputQuality.curveDihedralMean);
  const double diagonal = shape.bounds.diagonal();
  const tcr::ShapeAccuracy a =
    tcr::compare_with_shape(result.surface.surface, shape, 0.008 * diagonal);
  EXPECT_LT(a.meanDistance, 0.02 * diagonal);
  EXPECT_LT(a.hausdorff, 0.2 * diagonal);
  EXPECT_GT(a.volumeOverlap, 0.6);
  EXPECT_LT(a.normalDeviationDegrees, 25.0);
  std::printf("[figures] %s %s: dihedral %.2f (raw %.2f), curve edges %.2f (raw %.2f), local "
              "ratio %.2f (raw %.2f), mean distance %.4f, Hausdorff %.4f of the diagonal, IoU "
              "%.3f, normals %.1f deg\n",
    c.shape, c.planes, q.dihedralMean, f.inputQuality.dihedralMean, q.curveDihedralMean,
    f.inputQuality.curveDihedralMean, q.curveLocalRatio, f.inputQuality.curveLocalRatio,
    a.meanDistance / diagonal, a.hausdorff / diagonal, a.volumeOverlap, a.normalDeviationDegrees);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ReconstructionAccuracy,
  ::testing::Values(Case{ "torus", "parallel:8" }, Case{ "torus", "oblique:8:1" },
    Case{ "double-torus", "orthogonal:3" }, Case{ "trefoil", "parallel:8" },
    Case{ "genus3", "parallel:8" }, Case{ "cup", "orthogonal:3" },
    Case{ "sphere", "oblique:8:1" }),
  [](const ::testing::TestParamInfo<Case>& info) {
    std::string name = std::string(info.param.shape) + "_" + info.param.planes;
    for (char& ch : name)
    {
      ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    }
    return name;
  });
} // namespace

namespace
{
// Edges whose two triangles face more than 90 degrees apart (a fold), and all edges.
std::pair<int, int> folded_edges(const tcr::TriangleSurface& s)
{
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> normals;
  for (const std::array<int, 3>& t : s.triangles)
  {
    const Eigen::Vector3d n =
      (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]);
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      normals[{ std::min(a, b), std::max(a, b) }].push_back(n);
    }
  }
  int folded = 0;
  for (const auto& [edge, n] : normals)
  {
    folded += n.size() == 2 && n[0].dot(n[1]) < 0.0 ? 1 : 0;
  }
  return { folded, static_cast<int>(normals.size()) };
}
} // namespace

TEST(ReconstructionAccuracy, DenseCurvesAreFairedWithoutFolds)
{
  // The generator's default grid (0.5 % of the shape) gives marching-squares curves with edges
  // down to a thousandth of their mean, as segmentation contours have; the mesh is coarsened
  // and the triangles on those edges are needles. Long flow steps folded the surface there
  // (0.9 % of the edges; 0.12 % with the short steps the fairing takes on such meshes).
  const tcr::CrossSectionSet set = tcr_test::generated_sections("torus", "parallel:8", 0.005);
  tcr::ReconstructionOptions options;
  options.genus = 1;
  tcr::ReconstructionResult result;
  ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), result)) << result.message;
  EXPECT_EQ(result.check.genus, 1);
  EXPECT_GT(result.fairing.flowLengthScale, 0.0) << "the mesh should be coarsened here";
  EXPECT_EQ(result.fairing.iterationsReached, result.fairing.iterationsRequested);
  const auto [folded, edges] = folded_edges(result.surface.surface);
  std::printf("[figures] dense torus parallel:8: %d folded edges of %d, dihedral %.2f, curve "
              "edges %.2f\n", folded, edges, result.fairing.outputQuality.dihedralMean,
    result.fairing.outputQuality.curveDihedralMean);
  EXPECT_LT(folded, 0.004 * edges);
}

// The fairing's coarse first pass (twice the target edge, on the raw tiles of simplified dense
// curves) next to dense curves: its collapses folded the torus cut by 3 planes an axis at the
// generator's default grid over the curves of the planes that graze the tube (64 folded edges
// left, crumpled patches on the inner ring). Keeping the pass off the band along the curves
// (curve_band.h) was the first cure; the Delaunay flips after every remeshing pass
// (delaunay_flips.h) are the second, and either alone leaves no fold there.
TEST(ReconstructionAccuracy, TheCoarseFirstPassDoesNotFoldOverDenseCurves)
{
  const tcr::CrossSectionSet set = tcr_test::generated_sections("torus", "orthogonal:3", 0.005);
  struct Setting
  {
    const char* name;
    double band;
    bool flips;
  };
  int folds[3] = { 0, 0, 0 };
  const Setting settings[3] = { { "neither band nor flips", 0.0, false },
    { "the band alone", 1.0, false }, { "the flips alone", 0.0, true } };
  for (int i = 0; i < 3; ++i)
  {
    SCOPED_TRACE(settings[i].name);
    tcr::ReconstructionOptions options;
    options.genus = 1;
    options.fairing.firstPassCurveBand = settings[i].band;
    if (!settings[i].flips)
    {
      options.fairing.flips.maxPasses = 0;
    }
    tcr::ReconstructionResult result;
    ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), result)) << result.message;
    EXPECT_EQ(result.check.genus, 1);
    EXPECT_GT(result.reinsertion.pointsInserted, 0) << "the curves should be meshed simplified";
    EXPECT_EQ(result.fairing.iterationsReached, result.fairing.iterationsRequested);
    EXPECT_EQ(result.fairing.firstPassBandTriangles > 0, settings[i].band > 0.0);
    folds[i] = result.fairing.foldsAfterUnfolding;
    const tcr::SurfaceQuality& q = result.fairing.outputQuality;
    std::printf("[figures] torus orthogonal:3, %s: %d folds left, dihedral %.2f, curve edges "
                "%.2f, local crease ratio %.2f, %d band triangles, %d flips\n", settings[i].name,
      folds[i], q.dihedralMean, q.curveDihedralMean, q.curveLocalRatio,
      result.fairing.firstPassBandTriangles, result.fairing.remeshFlips);
    if (i > 0)
    {
      EXPECT_LE(folds[i], 8);
      EXPECT_LT(q.curveLocalRatio, 1.6);
    }
  }
  EXPECT_GT(folds[0], folds[1] + 20);
  EXPECT_GT(folds[0], folds[2] + 20);
}

// The shape prior (curve_implicit.h) against the paper's uniform walk where planes leave large
// cells: the torus on 8 oblique planes (a nearly pinched neck with uniform weights) and the
// genus-3 shape on 10. The prior must bring the volume overlap to the 0.85 and gain on
// the uniform walk's.
TEST(ReconstructionAccuracy, TheShapePriorKeepsTubesThroughLargeCellsOpen)
{
  for (const Case c : { Case{ "torus", "oblique:8:1" }, Case{ "genus3", "oblique:10:7" } })
  {
    SCOPED_TRACE(std::string(c.shape) + " " + c.planes);
    std::string error;
    const tcr::ImplicitShape shape = tcr::make_shape(c.shape, &error);
    const tcr::CrossSectionSet set = tcr_test::generated_sections(c.shape, c.planes);
    double overlap[2] = { 0, 0 };
    for (const int prior : { 0, 1 })
    {
      tcr::ReconstructionOptions options;
      options.genus = shape.genus;
      if (prior == 0)
      {
        options.priorBeta = 0.0;
      }
      tcr::ReconstructionResult result;
      ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), result)) << result.message;
      EXPECT_EQ(result.check.genus, shape.genus);
      overlap[prior] = tcr::compare_with_shape(
        result.surface.surface, shape, 0.008 * shape.bounds.diagonal()).volumeOverlap;
    }
    EXPECT_GE(overlap[1], 0.85);
    EXPECT_GT(overlap[1], overlap[0] + 0.05);
    std::printf("[figures] %s %s: IoU uniform %.3f, shape prior %.3f\n", c.shape, c.planes,
      overlap[0], overlap[1]);
  }
}

namespace
{
// Mean dihedral angle (degrees) across the curve edges within `radius` of a vertex on two
// planes (where planes cross) and across the other curve edges, and the triangles on three
// curve vertices with an angle over 150 degrees (caps: flat along a curve).
struct CrossingCrease
{
  double nearCrossings = 0.0;
  double elsewhere = 0.0;
  int caps = 0;
};

CrossingCrease crossing_crease(
  const tcr::GluedSurface& glued, const tcr::CrossSectionSet& set, double radius)
{
  const tcr::TriangleSurface& s = glued.surface;
  const double eps = 1e-9 * set.bounds().diagonal();
  std::vector<Eigen::Vector3d> crossings;
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    int planes = 0;
    for (const tcr::Plane& plane : set.planes)
    {
      planes += std::abs(plane.normal.dot(s.points[v] - plane.origin)) < eps ? 1 : 0;
    }
    if (planes >= 2)
    {
      crossings.push_back(s.points[v]);
    }
  }
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> normals;
  CrossingCrease c;
  for (const std::array<int, 3>& t : s.triangles)
  {
    const Eigen::Vector3d n =
      (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]).normalized();
    double widest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      normals[{ std::min(a, b), std::max(a, b) }].push_back(n);
      const Eigen::Vector3d u = s.points[a] - s.points[t[(k + 2) % 3]];
      const Eigen::Vector3d w = s.points[b] - s.points[t[(k + 2) % 3]];
      widest = std::max(widest, std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / M_PI);
    }
    const bool onCurves = glued.curveVertex[t[0]] && glued.curveVertex[t[1]] && glued.curveVertex[t[2]];
    c.caps += onCurves && widest > 150.0 ? 1 : 0;
  }
  double sum[2] = { 0, 0 };
  int count[2] = { 0, 0 };
  for (const auto& [edge, n] : normals)
  {
    if (n.size() != 2 || !glued.curveVertex[edge.first] || !glued.curveVertex[edge.second])
    {
      continue;
    }
    const Eigen::Vector3d mid = 0.5 * (s.points[edge.first] + s.points[edge.second]);
    bool near = false;
    for (const Eigen::Vector3d& x : crossings)
    {
      near = near || (mid - x).norm() < radius;
    }
    sum[near] += std::acos(std::clamp(n[0].dot(n[1]), -1.0, 1.0)) * 180.0 / M_PI;
    ++count[near];
  }
  c.nearCrossings = count[1] ? sum[1] / count[1] : 0.0;
  c.elsewhere = count[0] ? sum[0] / count[0] : 0.0;
  return c;
}
} // namespace

// Where two oblique planes cross, the curves meet at a vertex of four tiles. CGAL's valence
// flips left caps there (a chord between two curve vertices skipping the one between them, its
// triangle flat along the curve), which no later step can move: on a torus cut by 8 oblique
// planes, with dense curves (the generator's default grid), curve edges within 2 mm of a
// crossing bent 11.4 degrees against 2.4 elsewhere. The Delaunay flips after each remeshing
// pass (delaunay_flips.h) remove the caps and the crease with them (1.6 against 2.1). The test
// measures within two target edge lengths of a crossing (about 2 mm here).
TEST(ReconstructionAccuracy, NoCreaseWhereObliquePlanesCross)
{
  const tcr::CrossSectionSet set = tcr_test::generated_sections("torus", "oblique:8:1", 0.005);
  CrossingCrease measured[2];
  for (const int flips : { 0, 1 })
  {
    SCOPED_TRACE(flips ? "with the flips" : "without the flips");
    tcr::ReconstructionOptions options;
    options.genus = 1;
    if (!flips)
    {
      options.fairing.flips.maxPasses = 0;
    }
    tcr::ReconstructionResult result;
    ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), result)) << result.message;
    EXPECT_EQ(result.check.genus, 1);
    EXPECT_EQ(result.fairing.iterationsReached, result.fairing.iterationsRequested);
    EXPECT_EQ(result.fairing.remeshFlips > 0, flips == 1);
    measured[flips] = crossing_crease(result.surface, set, 2.0 * result.fairing.targetEdgeLength);
    std::printf("[figures] dense torus oblique:8:1, flips %d: curve edges near crossings %.2f deg, "
                "elsewhere %.2f, %d caps on three curve vertices; %d flips (%d caps)\n", flips,
      measured[flips].nearCrossings, measured[flips].elsewhere, measured[flips].caps,
      result.fairing.remeshFlips, result.fairing.capsFlipped);
  }
  EXPECT_GT(measured[0].caps, 10);
  EXPECT_GT(measured[0].nearCrossings, 2.0 * measured[0].elsewhere);
  EXPECT_LE(measured[1].caps, 2);
  EXPECT_LT(measured[1].nearCrossings, 1.5 * measured[1].elsewhere);
}
