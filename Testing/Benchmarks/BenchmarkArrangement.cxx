// Speed of the arrangement (cells, arcs, loops, face regions) on the paper's examples and on 20
// oblique planes cutting a sphere. Reading and validation happen once, outside the timing.
//   bin/BenchmarkArrangement --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "io/contour_format.h"
#include "arrangement/cross_section_arrangement.h"
#include "validation/validate_cross_sections.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace
{

const char* kExamples[] = { "chick_dense", "chick_sparse", "hand_dense", "hand_sparse", "hip",
  "knot", "mug", "vertebrae" };

std::string data_dir()
{
  const char* env = std::getenv("TOPORECON_DATA_DIR");
  return env ? env : TOPORECON_PAPER_DATA_DIR;
}

// `planes` circles of the unit sphere on random oblique planes, `points` vertices each; the
// seed is advanced until the set validates (a plane nearly tangent to another's circle can
// make the polygons disagree on the common line).
tcr::CrossSectionSet oblique_sphere(int planes, int points)
{
  tcr::CrossSectionSet set;
  for (unsigned seed = 1; seed < 1000; ++seed)
  {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    set = tcr::CrossSectionSet();
    set.labelsExplicit = true;
    for (int k = 0; k < planes; ++k)
    {
      tcr::Plane p;
      p.normal = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const double d = u(rng);
      p.origin = d * p.normal;
      set.planes.push_back(p);
      Eigen::Vector3d a, b;
      tcr::plane_basis(p.normal, a, b);
      tcr::Curve c;
      c.plane = k;
      const double r = std::sqrt(1 - d * d);
      for (int i = 0; i < points; ++i)
      {
        const double t = 2 * M_PI * (i + 0.5) / points;
        c.points.push_back(p.origin + r * (std::cos(t) * a + std::sin(t) * b));
      }
      set.curves.push_back(c);
    }
    if (tcr::validate_cross_sections(set).ok())
    {
      return set;
    }
  }
  return set; // run() reports the failure
}

void run(benchmark::State& state, const tcr::CrossSectionSet& set)
{
  tcr::Arrangement a;
  std::string error;
  for (auto _ : state)
  {
    if (!tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error))
    {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(a.cells.cells.data());
  }
  state.counters["cells"] = static_cast<double>(a.cells.cells.size());
  state.counters["arcs"] = static_cast<double>(a.curves.arcs.size());
  state.counters["vertices"] = static_cast<double>(set.vertex_count());
}

void BM_PaperExample(benchmark::State& state)
{
  const std::string name = kExamples[state.range(0)];
  state.SetLabel(name);
  tcr::CrossSectionSet set;
  std::string error;
  if (!tcr::read_contour(data_dir() + "/" + name + ".contour", set, &error))
  {
    state.SkipWithError(("paper example not found: " + error).c_str());
    return;
  }
  if (!tcr::validate_cross_sections(set).ok())
  {
    state.SkipWithError("validation failed");
    return;
  }
  run(state, set);
}
BENCHMARK(BM_PaperExample)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

void BM_ObliqueSphere(benchmark::State& state)
{
  const tcr::CrossSectionSet set =
    oblique_sphere(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  run(state, set);
}
BENCHMARK(BM_ObliqueSphere)->Args({ 20, 128 })->Args({ 10, 128 })->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
