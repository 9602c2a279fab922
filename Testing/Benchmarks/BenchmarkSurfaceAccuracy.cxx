// Surface quality and accuracy against the truth: the synthetic shapes (torus, double torus,
// trefoil, genus 3, cup, sphere) cut by parallel, orthogonal and oblique plane sets, rebuilt at
// their own genus with each fairing mode, and compared with the analytic shape they were cut
// from (shape_accuracy.h). One run per case; the figures are counters:
//   bin/BenchmarkSurfaceAccuracy --benchmark_counters_tabular=true
//   bin/BenchmarkSurfaceAccuracy --benchmark_filter='BM_SurfaceAccuracy/[0-9]+/[0-9]+/0/'
//     (arguments: shape, plane set, fairing mode, levels, walk; mode 0 diffusion, 1 Taubin,
//     2 none; levels 0 blended (the default), 1 the paper's, just inside a stretch's end: the
//     comparison of TileExtractionOptions::blendInset, diffusion only; walk 0 weighted by the
//     shape prior (the default, curve_implicit.h), 1 uniform (the paper's), 2 weighted by the
//     analytic shape as a noise-free scan (an upper bound for an image term); diffusion and
//     blended levels only)
// Docs/Accuracy.md has the table. A case that does not reconstruct is reported with
// SkipWithError and its message.
#include "pipeline/reconstruction.h"
#include "fixtures/shape_accuracy.h"
#include "fixtures/slice_shape.h"
#include "surfacing/surface_quality.h"
#include "fixtures/synthetic_shapes.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>

namespace
{
const char* const kShapes[] = { "torus", "double-torus", "trefoil", "genus3", "cup", "sphere" };
const char* const kPlanes[] = { "parallel:8", "orthogonal:3", "oblique:8:1", "oblique:10:7",
  "oblique:12:3" };
const int kPlaneSets = sizeof(kPlanes) / sizeof(kPlanes[0]);
const tcr::FairingSmoothing kModes[] = { tcr::FairingSmoothing::SurfaceDiffusion,
  tcr::FairingSmoothing::Taubin, tcr::FairingSmoothing::None };

void BM_SurfaceAccuracy(benchmark::State& state)
{
  const std::string shapeName = kShapes[state.range(0)];
  const std::string planes = kPlanes[state.range(1)];
  const tcr::FairingSmoothing mode = kModes[state.range(2)];
  const bool paperLevels = state.range(3) == 1;
  const char* const walks[] = { "", " uniform-walk", " truth-guided" };
  state.SetLabel(shapeName + " " + planes + " " + tcr::to_string(mode) +
    (paperLevels ? " paper-levels" : "") + walks[state.range(4)]);
  std::string error;
  const tcr::ImplicitShape shape = tcr::make_shape(shapeName, &error);
  tcr::SliceOptions slicing;
  slicing.relativeResolution = 0.01;
  const tcr::CrossSectionSet set = tcr::generate_cross_sections(shape, planes, slicing, &error);
  if (!error.empty())
  {
    state.SkipWithError(error.c_str());
    return;
  }
  tcr::ReconstructionOptions options;
  options.genus = shape.genus;
  options.fairing.smoothing = mode;
  if (paperLevels)
  {
    options.extraction.blendInset = 0.0;
  }
  if (mode == tcr::FairingSmoothing::None)
  {
    options.fairing.iterations = 0;
  }
  tcr::ReconstructionResult result;
  tcr::IntensitySampler sampler;
  const int walk = static_cast<int>(state.range(4));
  if (walk == 1)
  {
    options.priorBeta = 0.0; // the paper's uniform weights
  }
  if (walk == 2)
  {
    // The analytic shape as a scan (the logistic edge of synthetic_volume.h without noise): the
    // most an image term can give on these curves.
    const double w = 0.01 * shape.bounds.diagonal();
    sampler = [shape, w](const std::array<double, 3>& p) {
      return 1.0 / (1.0 + std::exp(shape.f(Eigen::Vector3d(p[0], p[1], p[2])) / w));
    };
    options.beta = 100;
  }
  for (auto _ : state)
  {
    tcr::reconstruct(set, options, sampler, result);
  }
  if (result.status != tcr::ReconstructionStatus::Success)
  {
    state.SkipWithError(result.message.c_str());
    return;
  }
  const tcr::SurfaceQuality& q = result.fairing.outputQuality;
  const tcr::ShapeAccuracy a =
    tcr::compare_with_shape(result.surface.surface, shape, 0.005 * shape.bounds.diagonal());
  state.counters["triangles"] = static_cast<double>(result.check.triangles);
  state.counters["dihedral"] = q.dihedralMean;
  state.counters["curveDihedral"] = q.curveDihedralMean;
  state.counters["p95"] = q.dihedralP95;
  state.counters["meanDist"] = a.meanDistance / shape.bounds.diagonal();
  state.counters["hausdorff"] = a.hausdorff / shape.bounds.diagonal();
  state.counters["IoU"] = a.volumeOverlap;
  state.counters["normalDeg"] = a.normalDeviationDegrees;
  state.counters["iterations"] = result.fairing.iterationsReached;
  state.counters["fairSeconds"] = result.fairing.seconds;
}

void cases(benchmark::internal::Benchmark* b)
{
  for (int m = 0; m < 3; ++m)
  {
    for (int s = 0; s < 6; ++s)
    {
      for (int p = 0; p < kPlaneSets; ++p)
      {
        for (int levels = 0; levels < (m == 0 ? 2 : 1); ++levels)
        {
          for (int walk = 0; walk < (m == 0 && levels == 0 ? 3 : 1); ++walk)
          {
            b->Args({ s, p, m, levels, walk });
          }
        }
      }
    }
  }
}
} // namespace

BENCHMARK(BM_SurfaceAccuracy)->Apply(cases)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
