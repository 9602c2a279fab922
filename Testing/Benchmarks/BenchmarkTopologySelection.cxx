// Speed of topology selection (paper Fig. 10): a trefoil-knot tube cut by 6 to 55 parallel
// planes, target genus 0 to 3. The problem is built combinatorially (selection_test_problems.h:
// up to 4 circles a plane, 8 loops a slab, 1 to 10 candidates a slab), so only the dynamic
// programme is timed, with the greedy order and step compilation included.
//
//   bin/BenchmarkTopologySelection --benchmark_counters_tabular=true
//
// Counters: planes, genus, states (peak per step), unions (evaluated), candidates (total).
#include "../Cxx/selection_test_problems.h"
#include "selection/topology_selection.h"

#include <benchmark/benchmark.h>

namespace
{

void BM_TrefoilSelection(benchmark::State& state)
{
  const int planes = static_cast<int>(state.range(0));
  const int genus = static_cast<int>(state.range(1));
  const tcr::SelectionProblem problem = tcr_test::trefoil_slabs(planes);
  tcr::SelectionOptions options;
  options.genus = genus;
  tcr::SelectionResult result;
  for (auto _ : state)
  {
    tcr::select_topology(problem, options, result);
    benchmark::DoNotOptimize(result.score);
  }
  if (result.status != tcr::SelectionStatus::Success)
  {
    state.SkipWithError(result.message.c_str());
    return;
  }
  std::size_t candidates = 0;
  for (const auto& c : problem.cells)
  {
    candidates += c.candidates.size();
  }
  state.counters["planes"] = planes;
  state.counters["genus"] = genus;
  state.counters["states"] = static_cast<double>(result.report.peakStates);
  state.counters["unions"] = static_cast<double>(result.report.unions);
  state.counters["candidates"] = static_cast<double>(candidates);
}

void trefoil_arguments(benchmark::internal::Benchmark* b)
{
  for (int genus = 0; genus <= 3; ++genus)
  {
    for (int planes : { 6, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55 })
    {
      b->Args({ planes, genus });
    }
  }
}

BENCHMARK(BM_TrefoilSelection)->Apply(trefoil_arguments)->Unit(benchmark::kMillisecond);

// The paper's finer states (genus of every component) on the largest input, to show what the
// total-genus state saves (same optimum: TestTopologySelection checks it).
void BM_TrefoilPerComponentGenus(benchmark::State& state)
{
  const tcr::SelectionProblem problem = tcr_test::trefoil_slabs(static_cast<int>(state.range(0)));
  tcr::SelectionOptions options;
  options.genus = static_cast<int>(state.range(1));
  options.perComponentGenus = true;
  tcr::SelectionResult result;
  for (auto _ : state)
  {
    tcr::select_topology(problem, options, result);
    benchmark::DoNotOptimize(result.score);
  }
  state.counters["genus"] = options.genus;
  state.counters["states"] = static_cast<double>(result.report.peakStates);
  state.counters["unions"] = static_cast<double>(result.report.unions);
}

BENCHMARK(BM_TrefoilPerComponentGenus)
  ->Args({ 55, 0 })
  ->Args({ 55, 1 })
  ->Args({ 55, 2 })
  ->Args({ 55, 3 })
  ->Unit(benchmark::kMillisecond);

// The "any genus up to 3" request on the largest input.
void BM_TrefoilAllGenusUpTo3(benchmark::State& state)
{
  const tcr::SelectionProblem problem = tcr_test::trefoil_slabs(55);
  tcr::SelectionOptions options;
  options.genus = 3;
  options.mode = tcr::SelectionMode::AllGenusUpTo;
  tcr::SelectionResult result;
  for (auto _ : state)
  {
    tcr::select_topology(problem, options, result);
    benchmark::DoNotOptimize(result.score);
  }
  state.counters["states"] = static_cast<double>(result.report.peakStates);
}

BENCHMARK(BM_TrefoilAllGenusUpTo3)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
