// The whole pipeline end to end on synthetic shapes of known genus, with parallel, orthogonal
// and oblique planes: every output must be closed, manifold, one component, of the requested
// genus, free of self-intersections and through every input curve vertex.
#include "pipeline/reconstruction.h"
#include "io/cross_section_io.h"
#include "fixtures/curve_noise.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"

#include "pipeline_test_inputs.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <set>

namespace
{

void expect_valid(const tcr::ReconstructionResult& r, int genus)
{
  ASSERT_EQ(r.status, tcr::ReconstructionStatus::Success) << r.message;
  EXPECT_TRUE(r.check.closed());
  EXPECT_TRUE(r.check.manifold());
  EXPECT_TRUE(r.check.oriented());
  EXPECT_EQ(r.check.components, 1);
  EXPECT_EQ(r.check.genus, genus);
  EXPECT_EQ(r.check.euler, 2 - 2 * genus);
  EXPECT_EQ(r.check.selfIntersections, 0);
  EXPECT_EQ(r.check.curveVerticesOff, 0);
  EXPECT_FALSE(r.surface.surface.triangles.empty());
}

struct Case
{
  const char* shape;
  const char* planes;
  int genus;
};

class SyntheticReconstruction : public ::testing::TestWithParam<Case>
{
};
}

TEST_P(SyntheticReconstruction, HasTheRequestedGenusAndPassesEveryCheck)
{
  const Case c = GetParam();
  tcr::ReconstructionOptions options;
  options.genus = c.genus;
  tcr::ReconstructionResult r;
  tcr::reconstruct(tcr_test::generated_sections(c.shape, c.planes), options, tcr::IntensitySampler(), r);
  expect_valid(r, c.genus);
}

INSTANTIATE_TEST_SUITE_P(Shapes, SyntheticReconstruction,
  ::testing::Values(Case{ "sphere", "parallel:4:z", 0 }, Case{ "sphere", "orthogonal", 0 },
    Case{ "sphere", "parallel:3:z+oblique:2:5", 0 }, Case{ "torus", "orthogonal", 1 },
    Case{ "torus", "parallel:4:x", 1 }, Case{ "torus", "parallel:4:x", 0 },
    Case{ "torus", "parallel:3:z+oblique:2:11", 1 }, Case{ "double-torus", "parallel:5:x", 2 },
    Case{ "genus3", "parallel:4:y", 3 }, Case{ "genus3", "orthogonal", 3 },
    Case{ "trefoil", "parallel:6:z", 1 }, Case{ "cup", "parallel:4:z+oblique:2:3", 1 }),
  [](const auto& info) {
    std::string name = std::string(info.param.shape) + "_" + info.param.planes + "_g" +
      std::to_string(info.param.genus);
    for (char& ch : name)
    {
      ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    }
    return name;
  });

TEST(Reconstruction, UnreachableGenusNamesTheReachableOnes)
{
  tcr::ReconstructionOptions options;
  options.genus = 0; // three orthogonal planes through a torus leave one tile per cell: genus 1
  tcr::ReconstructionResult r;
  EXPECT_FALSE(tcr::reconstruct(tcr_test::generated_sections("torus", "orthogonal"), options, tcr::IntensitySampler(), r));
  EXPECT_EQ(r.status, tcr::ReconstructionStatus::Unreachable);
  EXPECT_NE(r.message.find("1"), std::string::npos) << r.message;
  EXPECT_TRUE(r.surface.surface.triangles.empty());
}

TEST(Reconstruction, InvalidInputIsRefusedBeforeAnythingIsBuilt)
{
  tcr::CrossSectionSet set = tcr_test::generated_sections("sphere", "orthogonal");
  set.curves[0].points[3].x() = std::nan("");
  tcr::ReconstructionResult r;
  EXPECT_FALSE(tcr::reconstruct(set, tcr::ReconstructionOptions(), tcr::IntensitySampler(), r));
  EXPECT_EQ(r.status, tcr::ReconstructionStatus::InvalidInput);
  EXPECT_NE(r.message.find("not a finite number"), std::string::npos) << r.message;
  EXPECT_EQ(r.times.size(), 1u); // only validation ran
}

TEST(Reconstruction, ProgressRisesToOneAndCancelStops)
{
  std::vector<double> seen;
  tcr::ReconstructionResult r;
  tcr::reconstruct(tcr_test::generated_sections("sphere", "parallel:3:z"), tcr::ReconstructionOptions(),
    tcr::IntensitySampler(), r, [&](double f) {
      seen.push_back(f);
      return true;
    });
  ASSERT_EQ(r.status, tcr::ReconstructionStatus::Success) << r.message;
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  for (std::size_t i = 1; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i], seen[i - 1]);
  }
  tcr::ReconstructionResult cancelled;
  tcr::reconstruct(tcr_test::generated_sections("sphere", "parallel:3:z"), tcr::ReconstructionOptions(),
    tcr::IntensitySampler(), cancelled, [](double f) { return f < 0.3; });
  EXPECT_EQ(cancelled.status, tcr::ReconstructionStatus::Cancelled);
  EXPECT_TRUE(cancelled.surface.surface.triangles.empty());
}

TEST(Reconstruction, RawTilesWithoutSmoothingAlsoPass)
{
  tcr::ReconstructionOptions options;
  options.genus = 1;
  options.fairing.iterations = 0;
  tcr::ReconstructionResult r;
  tcr::reconstruct(tcr_test::generated_sections("torus", "orthogonal"), options, tcr::IntensitySampler(), r);
  expect_valid(r, 1);
}

TEST(Reconstruction, DenseCurvesAreMeshedSimplifiedAndEveryPointIsOnTheOutput)
{
  // A torus cut by three orthogonal planes at 0.4 % of its diagonal (about 250 points per
  // curve, as a segmentation gives): the cells follow --mesh-density, not the curves, and the
  // output still runs through every input point.
  const tcr::CrossSectionSet set = tcr_test::generated_sections("torus", "orthogonal:1", 0.004);
  long long exactTetrahedra = 0;
  for (const bool simplify : { false, true })
  {
    tcr::ReconstructionOptions options;
    options.genus = 1;
    if (!simplify)
    {
      options.exploration.triangulation.curveSimplification = 0.0;
    }
    tcr::ReconstructionResult r;
    tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
    expect_valid(r, 1);
    EXPECT_TRUE(r.simplificationFallback.empty()) << r.simplificationFallback;
    EXPECT_EQ(r.reinsertion.pointsInserted, r.curvePointsSimplified);
    EXPECT_EQ(r.fairing.iterationsReached, r.fairing.iterationsRequested);
    EXPECT_LT(r.fairing.outputQuality.dihedralMean, 10.0);
    EXPECT_LT(r.fairing.outputQuality.curveLocalRatio, 1.5);
    if (!simplify)
    {
      EXPECT_EQ(r.curvePointsSimplified, 0);
      exactTetrahedra = r.tetrahedra;
      continue;
    }
    EXPECT_GT(r.curvePointsSimplified, 1000);
    EXPECT_LT(2 * r.tetrahedra, exactTetrahedra);
    // Every input point is a vertex of the output, bit for bit.
    std::set<std::array<double, 3>> vertices;
    for (const Eigen::Vector3d& p : r.surface.surface.points)
    {
      vertices.insert({ p.x(), p.y(), p.z() });
    }
    int missing = 0;
    for (const tcr::Curve& c : set.curves)
    {
      for (const Eigen::Vector3d& p : c.points)
      {
        missing += vertices.count({ p.x(), p.y(), p.z() }) ? 0 : 1;
      }
    }
    EXPECT_EQ(missing, 0);
  }
}

TEST(Reconstruction, ARunOnSimplifiedCurvesThatFailsIsRunAgainOnTheExactCurves)
{
  // Soak case 224 of seed 2030 (Docs/Robustness.md), sliced again to the last bit (the soak's
  // --list prints its resolution so) and passed through a .contour file as the soak did (read
  // from memory, its cells differ in the last bits and mesh at once): a sphere on 7 tilted
  // parallel and 4 oblique planes at ~560 points a curve. On the simplified curves TetGen's
  // first run on cell 39 ends with no tetrahedra ("an open face" in its exterior removal, on a
  // clean convex boundary); another point order meshes it.
  const std::string path = tcr_test::temporary_folder() + "/case224.contour";
  std::string error;
  ASSERT_TRUE(tcr::write_cross_sections(tcr_test::generated_sections("sphere",
    "parallel:7:0.068,0.967,-0.244+oblique:4:50195", 0.002930827813939729), path, &error)) << error;
  tcr::CrossSectionSet set;
  ASSERT_TRUE(tcr::read_cross_sections({ path }, set, &error)) << error;
  tcr::ReconstructionOptions options;
  options.genus = 0;
  {
    // As the command line runs it: the empty mesh is retried in another order, and the
    // simplified run succeeds.
    tcr::ReconstructionResult r;
    tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
    expect_valid(r, 0);
    EXPECT_TRUE(r.simplificationFallback.empty()) << r.simplificationFallback;
    EXPECT_GE(r.tetgenRetries, 1);
    EXPECT_GT(r.curvePointsSimplified, 1000);
  }
  // In-process TetGen makes one attempt, so the simplified run fails there: the pipeline runs
  // the exact curves instead, says so, and the surface is as valid as any.
  options.exploration.exploration.mesh.isolate = false;
  tcr::ReconstructionResult r;
  std::vector<double> seen;
  tcr::reconstruct(set, options, tcr::IntensitySampler(), r, [&](double f) {
    seen.push_back(f);
    return true;
  });
  expect_valid(r, 0);
  // The second run's stages do not send the progress bar back.
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  ASSERT_FALSE(r.simplificationFallback.empty()) << "the case no longer fails simplified: keep "
                                                    "the fallback tested with another one";
  EXPECT_NE(r.simplificationFallback.find("TetGen returned no tetrahedra"), std::string::npos)
    << r.simplificationFallback;
  EXPECT_EQ(r.curvePointsSimplified, 0); // the run that counts is the exact one
  EXPECT_EQ(r.reinsertion.pointsInserted, 0);
  EXPECT_GT(r.priorSamples, 0); // the exact run reuses the first run's shape prior (reported)
  bool told = false;
  for (const std::string& w : r.warnings)
  {
    told = told || w.find("the exact curves were meshed instead") != std::string::npos;
  }
  EXPECT_TRUE(told);
  EXPECT_EQ(r.fairing.iterationsReached, r.fairing.iterationsRequested);
  const std::string report = tcr::reconstruction_report_json(r, options);
  EXPECT_NE(report.find("\"fallback\": \"exploration: cell"), std::string::npos);
}

TEST(Reconstruction, JitteredCurvesOnObliquePlanesReconstructAtTheirGenus)
{
  // A torus on 8 oblique planes with every curve vertex moved in its plane by Gaussian noise
  // of 0.3-0.4 mm each way (the shape is 110 mm across, its curves sampled every 0.4 mm or
  // so), as a segmentation's curves shake. Validation repairs where the planes' curves
  // disagree on their lines. The first set was refused (a snapped crossing folded a curve
  // running along the line just off it: it is now rerouted); in the others the repairs left
  // a vertex touching a line, or laid a segment along one, and a cell saw an inside point
  // bounded by none of its loops ("exploration: cell N: no tiling set of contour topologies").
  // The surfaces are valid; how near the truth is the fairing's part.
  struct Noise
  {
    double sigma;
    unsigned seed;
  };
  for (const Noise& n : { Noise{ 0.3, 1 }, Noise{ 0.3, 4 }, Noise{ 0.4, 1 } })
  {
    SCOPED_TRACE("sigma " + std::to_string(n.sigma) + " seed " + std::to_string(n.seed));
    std::string error;
    tcr::CrossSectionSet set = tcr::generate_cross_sections(
      tcr::make_shape("torus"), "oblique:8:1", tcr::SliceOptions(), &error);
    ASSERT_TRUE(error.empty()) << error;
    tcr_test::add_gaussian_curve_noise(set, n.sigma, n.seed);
    tcr::ReconstructionOptions options;
    options.genus = 1;
    tcr::ReconstructionResult r;
    tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
    expect_valid(r, 1);
    EXPECT_GT(r.validation.warnings(), 0);
    // Near the shape the curves were cut from: the fairing bent the surface beside jagged
    // curves into fins and pillows, 1.8-3.2 mm from the truth on average (1.3-2.3 % of the
    // 141 mm diagonal); 1.0-1.8 mm now, 0.3 mm on the clean curves.
    const tcr::ImplicitShape truth = tcr::make_shape("torus");
    double sum = 0.0;
    for (const Eigen::Vector3d& p : r.surface.surface.points)
    {
      sum += std::abs(truth.f(p));
    }
    EXPECT_LT(sum / r.surface.surface.points.size(), 0.0135 * truth.bounds.diagonal());
  }
}

TEST(Reconstruction, SmoothedJitteredCurvesGiveASmoothSurfaceNearerTheTruth)
{
  // The jittered torus of the test above (0.4 mm, seed 1): the surface must pass through every
  // zigzag of its curves, and creases and bulges along them. Smoothed in their planes first
  // (ValidationOptions::curveSmoothing, 2 mm), the curves are near the torus's own sections,
  // and so is the surface, without creases.
  std::string error;
  tcr::CrossSectionSet set = tcr::generate_cross_sections(
    tcr::make_shape("torus"), "oblique:8:1", tcr::SliceOptions(), &error);
  ASSERT_TRUE(error.empty()) << error;
  tcr_test::add_gaussian_curve_noise(set, 0.4, 1);
  const tcr::ImplicitShape truth = tcr::make_shape("torus");
  auto distance = [&](const tcr::ReconstructionResult& r) {
    double sum = 0.0;
    for (const Eigen::Vector3d& p : r.surface.surface.points)
    {
      sum += std::abs(truth.f(p));
    }
    return sum / r.surface.surface.points.size();
  };
  tcr::ReconstructionOptions options;
  options.genus = 1;
  tcr::ReconstructionResult raw, smoothed;
  tcr::reconstruct(set, options, tcr::IntensitySampler(), raw);
  expect_valid(raw, 1);
  options.validation.curveSmoothing = 2.0;
  tcr::reconstruct(set, options, tcr::IntensitySampler(), smoothed);
  expect_valid(smoothed, 1);
  EXPECT_GT(smoothed.validation.curvesSmoothed, 0);
  const tcr::SurfaceQuality& a = raw.fairing.outputQuality;
  const tcr::SurfaceQuality& b = smoothed.fairing.outputQuality;
  std::printf("[figures] jittered torus 0.4 mm: mean distance to the truth %.3f -> %.3f mm, "
              "dihedral %.2f -> %.2f, curve edges %.2f -> %.2f (smoothed by 2 mm, %d curves, "
              "vertices moved up to %.2f mm)\n",
    distance(raw), distance(smoothed), a.dihedralMean, b.dihedralMean, a.curveDihedralMean,
    b.curveDihedralMean, smoothed.validation.curvesSmoothed, smoothed.validation.largestSmoothingMove);
  EXPECT_LT(distance(smoothed), 0.6 * distance(raw));
  EXPECT_LT(b.dihedralMean, 0.5 * a.dihedralMean);
  EXPECT_LT(b.curveDihedralMean, 0.5 * a.curveDihedralMean);
}

TEST(Reconstruction, TheSoakRunsFailuresNowReconstruct)
{
  // Generated cases of the soak runs (seeds 2026 and 2028, Docs/Robustness.md), through a
  // .contour file as the soak runs them: a genus-3 shape on 7 oblique planes where a curve
  // touched a crossing line at a vertex ("exploration: cell 7: no tiling set of contour
  // topologies"), a cup on 9 oblique planes where one cell's tile folded over a curve edge
  // ("gluing the tiles: ... 1 edges in three or more triangles"), and a genus-3 shape on 9
  // oblique planes where snapping pressed a neck of one cell's contour onto a crossing point
  // ("... 1 vertices whose triangles are not one disc"), and a trefoil on 9 oblique planes
  // with a cell TetGen aborted on in every point order ("cell 91: TetGen crashed (signal 6)").
  struct Soak
  {
    const char* shape;
    const char* planes;
    double resolution;
    int genus;
    int pinches = 0; // the pressed fans the gluing gives their neck or gap back
    int rotated = 0; // the cells meshed in a rotated frame
  };
  for (const Soak& c : { Soak{ "genus3", "oblique:7:62865", 0.0104455, 3 },
         Soak{ "cup", "oblique:9:40472", 0.00858238, 1 },
         Soak{ "genus3", "oblique:9:32286", 0.00454939, 3, 1, 0 },
         Soak{ "trefoil", "oblique:9:97686", 0.00650563, 1, 0, 1 } })
  {
    const std::string path = tcr_test::temporary_folder() + "/case.contour";
    std::string error;
    ASSERT_TRUE(tcr::write_cross_sections(
      tcr_test::generated_sections(c.shape, c.planes, c.resolution), path, &error)) << error;
    tcr::CrossSectionSet set;
    ASSERT_TRUE(tcr::read_cross_sections({ path }, set, &error)) << error;
    tcr::ReconstructionOptions options;
    options.genus = c.genus;
    // On the curves as they are, as the soak met them: simplified dense curves give other cell
    // meshes, which need not meet the fault.
    options.exploration.triangulation.curveSimplification = 0.0;
    SCOPED_TRACE(std::string(c.shape) + " " + c.planes);
    // With uniform weights, as the soak met them (the shape prior gives other fields).
    options.priorBeta = 0.0;
    tcr::ReconstructionResult r;
    tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
    expect_valid(r, c.genus);
    // The case still meets the fault it was kept for (the generator's curves could drift).
    EXPECT_EQ(r.glue.pinchesBridged + r.glue.pinchesSplit, c.pinches);
    EXPECT_EQ(r.cellsInRotatedFrame, c.rotated);
    // And with the default shape prior.
    options.priorBeta = tcr::ReconstructionOptions().priorBeta;
    tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
    expect_valid(r, c.genus);
  }
}

// A noisy case of the soak run (seed 2040, case 2: --jitter 0.3 --smooth-as-suggested): a
// trefoil on 10 oblique planes, its curves jittered by 0.3 of their spacing and smoothed by
// the width the rough-curves warning suggests (1.8). Two planes' lines crossed one curve a
// vertex apart; the second line's crossing point, put into the segment beside the vertex the
// first had placed, lay across the first plane and moved its crossing to a segment without a
// vertex on its line: "arrangement: curve 12 on plane 4 crosses plane 6 between its vertices
// 54 and 55 without a vertex on the planes' common line" (exit 1).
TEST(Reconstruction, TheNoisySoakRunsFailureNowReconstructs)
{
  tcr::CrossSectionSet generated =
    tcr_test::generated_sections("trefoil", "oblique:10:84846", 0.0033611835289100878);
  tcr::add_spacing_noise(generated, 0.3, 2040ULL * 7919ULL + 2ULL);
  const std::string path = tcr_test::temporary_folder() + "/noisy.contour";
  std::string error;
  ASSERT_TRUE(tcr::write_cross_sections(generated, path, &error)) << error;
  tcr::CrossSectionSet set;
  ASSERT_TRUE(tcr::read_cross_sections({ path }, set, &error)) << error;
  tcr::CrossSectionSet checked = set;
  const tcr::ValidationReport suggestion = tcr::validate_cross_sections(checked);
  EXPECT_NEAR(suggestion.suggestedSmoothing, 1.8, 1e-12);
  tcr::ReconstructionOptions options;
  options.genus = 1;
  options.validation.curveSmoothing = suggestion.suggestedSmoothing;
  tcr::ReconstructionResult r;
  tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
  expect_valid(r, 1);
}

TEST(Reconstruction, TheReportSaysWhetherTheShapePriorWeightedTheWalk)
{
  const tcr::CrossSectionSet set = tcr_test::generated_sections("sphere", "parallel:3:z");
  tcr::ReconstructionOptions options;
  tcr::ReconstructionResult r;
  ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), r)) << r.message;
  EXPECT_GT(r.priorSamples, 0);
  std::string report = tcr::reconstruction_report_json(r, options);
  EXPECT_NE(report.find("\"shapePrior\": {\n    \"used\": true"), std::string::npos) << report;
  options.priorBeta = 0.0; // the same result object again: the count is reset
  ASSERT_TRUE(tcr::reconstruct(set, options, tcr::IntensitySampler(), r)) << r.message;
  EXPECT_EQ(r.priorSamples, 0);
  report = tcr::reconstruction_report_json(r, options);
  EXPECT_NE(report.find("\"shapePrior\": {\n    \"used\": false"), std::string::npos) << report;
}

