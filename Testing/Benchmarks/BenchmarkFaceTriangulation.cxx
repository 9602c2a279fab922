// Speed of the face triangulations (edge subdivisions, one constrained Delaunay triangulation
// per face) and of assembling every cell boundary, on chick_dense and vertebrae, serial and with
// vtkSMPTools. Reading, validation and the arrangement happen once, outside the timing.
//   bin/BenchmarkFaceTriangulation --benchmark_repetitions=3 --benchmark_report_aggregates_only
#include "exploration/cell_boundary.h"
#include "io/contour_format.h"
#include "arrangement/cross_section_arrangement.h"
#include "exploration/face_triangulation.h"
#include "validation/validate_cross_sections.h"

#include <benchmark/benchmark.h>

#include <cstdlib>

namespace
{

const char* kExamples[] = { "chick_dense", "vertebrae" };

bool load(const std::string& name, tcr::Arrangement& a, std::string& error)
{
  const char* env = std::getenv("TOPORECON_DATA_DIR");
  const std::string dir = env ? env : TOPORECON_PAPER_DATA_DIR;
  tcr::CrossSectionSet set;
  if (!tcr::read_contour(dir + "/" + name + ".contour", set, &error))
  {
    return false;
  }
  if (!tcr::validate_cross_sections(set).ok())
  {
    error = "validation failed";
    return false;
  }
  return tcr::build_arrangement(set, tcr::ArrangementOptions(), a, error);
}

// range(0): example, range(1): 1 = parallel, range(2): density in thousandths.
void BM_TriangulateFaces(benchmark::State& state)
{
  const std::string name = kExamples[state.range(0)];
  state.SetLabel(name);
  tcr::Arrangement a;
  std::string error;
  if (!load(name, a, error))
  {
    state.SkipWithError(error.c_str());
    return;
  }
  tcr::TriangulationOptions options;
  options.parallel = state.range(1) != 0;
  options.density = state.range(2) / 1000.0;
  tcr::ArrangementTriangulation tri;
  for (auto _ : state)
  {
    if (!tcr::triangulate_arrangement(a, options, tri, error))
    {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(tri.points.data());
  }
  state.counters["faces"] = static_cast<double>(tri.faces.size());
  state.counters["points"] = static_cast<double>(tri.points.size());
}
BENCHMARK(BM_TriangulateFaces)
  ->ArgsProduct({ { 0, 1 }, { 0, 1 }, { 20, 10 } })
  ->Unit(benchmark::kMillisecond);

void BM_CellBoundaries(benchmark::State& state)
{
  const std::string name = kExamples[state.range(0)];
  state.SetLabel(name);
  tcr::Arrangement a;
  std::string error;
  tcr::ArrangementTriangulation tri;
  if (!load(name, a, error) ||
      !tcr::triangulate_arrangement(a, tcr::TriangulationOptions(), tri, error))
  {
    state.SkipWithError(error.c_str());
    return;
  }
  tcr::CellBoundary b;
  for (auto _ : state)
  {
    for (std::size_t c = 0; c < a.cells.cells.size(); ++c)
    {
      if (!tcr::cell_boundary(a, tri, static_cast<int>(c), b, error))
      {
        state.SkipWithError(error.c_str());
        return;
      }
      benchmark::DoNotOptimize(b.triangles.data());
    }
  }
  state.counters["cells"] = static_cast<double>(a.cells.cells.size());
}
BENCHMARK(BM_CellBoundaries)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
