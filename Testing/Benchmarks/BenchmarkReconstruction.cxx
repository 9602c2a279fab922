// The whole reconstruction on the paper's eight examples with their authors' genus, per stage
// (validate, arrange, explore, select, surface, fair, check) as counters, and in total.
//   bin/BenchmarkReconstruction --benchmark_counters_tabular=true
// A run that does not succeed is reported with SkipWithError and its message.
#include "io/contour_format.h"
#include "pipeline/reconstruction.h"

#include <benchmark/benchmark.h>

#include <cstdlib>

namespace
{
struct Example
{
  const char* name;
  int genus;
};

const Example kExamples[] = { { "chick_dense", 1 }, { "chick_sparse", 1 }, { "hand_dense", 1 },
  { "hand_sparse", 1 }, { "hip", 2 }, { "knot", 1 }, { "mug", 1 }, { "vertebrae", 3 } };

std::string data_dir()
{
  const char* env = std::getenv("TOPORECON_DATA_DIR");
  return env ? env : TOPORECON_PAPER_DATA_DIR;
}

void BM_PaperExample(benchmark::State& state)
{
  const Example& e = kExamples[state.range(0)];
  state.SetLabel(e.name);
  tcr::CrossSectionSet set;
  std::string error;
  if (!tcr::read_contour(data_dir() + "/" + e.name + ".contour", set, &error))
  {
    state.SkipWithError(error.c_str());
    return;
  }
  tcr::ReconstructionOptions options;
  options.genus = e.genus;
  tcr::ReconstructionResult result;
  for (auto _ : state)
  {
    tcr::reconstruct(set, options, tcr::IntensitySampler(), result);
    if (result.status != tcr::ReconstructionStatus::Success)
    {
      state.SkipWithError(result.message.c_str());
      return;
    }
  }
  for (const tcr::StageTime& t : result.times)
  {
    state.counters[t.stage] = t.seconds;
  }
  state.counters["tets"] = static_cast<double>(result.tetrahedra);
  state.counters["triangles"] = result.check.triangles;
}
BENCHMARK(BM_PaperExample)->DenseRange(0, 7)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}

BENCHMARK_MAIN();
