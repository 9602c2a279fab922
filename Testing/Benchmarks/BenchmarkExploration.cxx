// The topology exploration of one box cell (mesh + random walk + contour tree + candidates) at
// the default density and a denser one, and of eight cells in parallel. Per-stage seconds are
// reported as counters. Run: bin/BenchmarkExploration
#include "exploration/tile_candidates.h"

#include <benchmark/benchmark.h>

namespace
{
tcr::CellBoundary box(int n)
{
  // Three disc pairs on the bottom and top faces (the Figure-5-like cell of the tests).
  return tcr::box_cell_boundary({ 0, 0, 0 }, { 3, 1, 0.35 }, n,
    { { 4, 0.55, 0.5, 0.3 }, { 4, 1.3, 0.5, 0.3 }, { 4, 2.55, 0.5, 0.16 }, { 5, 0.55, 0.5, 0.3 },
      { 5, 1.3, 0.5, 0.3 }, { 5, 2.55, 0.5, 0.16 } });
}

void BM_ExploreCell(benchmark::State& state)
{
  const tcr::CellBoundary b = box(static_cast<int>(state.range(0)));
  tcr::ExplorationOptions options;
  options.mesh.maxVolumeFraction = 1.0 / static_cast<double>(state.range(1));
  tcr::CellExploration e;
  double mesh = 0, solve = 0, tree = 0, cover = 0;
  for (auto _ : state)
  {
    tcr::explore_cell(b, options, {}, e);
    if (!e.ok)
    {
      state.SkipWithError(e.error.c_str());
      break;
    }
    mesh += e.meshSeconds;
    solve += e.solveSeconds;
    tree += e.treeSeconds;
    cover += e.coverSeconds;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["tets"] = static_cast<double>(e.mesh.tets.size());
  state.counters["candidates"] = static_cast<double>(e.candidates.size());
  state.counters["mesh_s"] = mesh / n;
  state.counters["solve_s"] = solve / n;
  state.counters["tree_s"] = tree / n;
  state.counters["cover_s"] = cover / n;
}
// Arguments: grid per face, 1 / maxVolumeFraction.
BENCHMARK(BM_ExploreCell)->Args({ 24, 2000 })->Args({ 24, 20000 })->Unit(benchmark::kMillisecond);

void BM_ExploreEightCells(benchmark::State& state)
{
  const std::vector<tcr::CellBoundary> cells(8, box(24));
  tcr::ExplorationOptions options;
  std::vector<tcr::CellExploration> results;
  for (auto _ : state)
  {
    tcr::explore_cells(cells, options, {}, results);
  }
}
BENCHMARK(BM_ExploreEightCells)->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_MAIN();
