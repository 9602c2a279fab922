// Exploration of all cells. Cells without loops are not meshed: their boundary is all outside
// (or all inside), the indicator is constant, and the only tile is the empty one, which the
// selection takes for a cell without candidates. That skips most of the box's margin cells.
// The rest run in batches of a few cells per thread so that progress and cancel are seen from
// the calling thread between batches (STYLE.md: no VTK events from workers); a thread-safe
// cancel flag, when given, is also read by the workers before each cell.
#include "exploration/arrangement_exploration.h"

#include "exploration/cell_boundary.h"

#include <vtkSMPTools.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace tcr
{

namespace
{
double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

bool explore_arrangement(const Arrangement& arrangement,
  const ArrangementExplorationOptions& options, const IntensitySampler& intensity,
  ArrangementExploration& result, std::string& error, const std::function<bool(double)>& progress)
{
  result = ArrangementExploration();
  auto start = std::chrono::steady_clock::now();
  if (!triangulate_arrangement(arrangement, options.triangulation, result.triangulation, error))
  {
    return false;
  }
  result.triangulationSeconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const int nCells = static_cast<int>(arrangement.cells.cells.size());
  result.boundaries.resize(nCells);
  result.boundaryPoints.resize(nCells);
  for (int c = 0; c < nCells; ++c)
  {
    if (!cell_boundary(arrangement, result.triangulation, c, result.boundaries[c],
          result.boundaryPoints[c], error))
    {
      return false;
    }
  }
  result.boundarySeconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::vector<int> work;
  for (int c = 0; c < nCells; ++c)
  {
    if (result.boundaries[c].loopCount > 0)
    {
      work.push_back(c);
    }
  }
  // Largest boundaries first, so the slowest cells do not end a batch alone.
  std::stable_sort(work.begin(), work.end(), [&](int a, int b) {
    return result.boundaries[a].triangles.size() > result.boundaries[b].triangles.size();
  });
  result.cells.resize(nCells);
  const std::size_t batch =
    std::max<std::size_t>(1, 2 * static_cast<std::size_t>(vtkSMPTools::GetEstimatedNumberOfThreads()));
  std::atomic<bool> stop{ false };
  for (std::size_t first = 0; first < work.size(); first += batch)
  {
    const std::size_t last = std::min(work.size(), first + batch);
    vtkSMPTools::For(static_cast<vtkIdType>(first), static_cast<vtkIdType>(last), 1,
      [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          const int c = work[i];
          if (stop.load() || (options.cancelRequested && options.cancelRequested()))
          {
            stop = true; // the cells left in this batch are not explored
            continue;
          }
          // An exception must not leave a worker thread (it would end the host program): it
          // becomes this cell's error, reported by the calling thread below.
          try
          {
            explore_cell(result.boundaries[c], options.exploration, intensity, result.cells[c]);
          }
          catch (const std::exception& e)
          {
            result.cells[c].ok = false;
            result.cells[c].error = "cell " + std::to_string(c) + ": " + e.what();
          }
          catch (...)
          {
            result.cells[c].ok = false;
            result.cells[c].error = "cell " + std::to_string(c) + ": unknown exception";
          }
        }
      });
    if (stop.load() || (progress && !progress(static_cast<double>(last) / work.size())))
    {
      error = "cancelled";
      return false;
    }
  }
  result.explorationSeconds = seconds_since(start);

  // Report the first failure in cell order, whatever order the cells ran in.
  for (int c = 0; c < nCells; ++c)
  {
    const CellExploration& e = result.cells[c];
    if (result.boundaries[c].loopCount > 0 && !e.ok)
    {
      error = e.error.empty() ? "cell " + std::to_string(c) + ": exploration failed" : e.error;
      return false;
    }
    for (const std::string& w : e.warnings)
    {
      result.warnings.push_back(w);
    }
  }

  to_selection_problem(arrangement, result.problem);
  for (int c = 0; c < nCells; ++c)
  {
    for (const CellCandidate& candidate : result.cells[c].candidates)
    {
      result.problem.cells[c].candidates.push_back(candidate.tile);
    }
  }
  std::string fault;
  if (!validate_selection_problem(result.problem, fault))
  {
    error = "the explored cells do not form a valid selection problem: " + fault;
    return false;
  }
  return true;
}

std::string exploration_summary_json(const ArrangementExploration& e)
{
  nlohmann::ordered_json out;
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < e.cells.size(); ++c)
  {
    const CellExploration& x = e.cells[c];
    nlohmann::ordered_json jc;
    jc["id"] = c;
    jc["loops"] = e.boundaries[c].loopCount;
    jc["boundaryTriangles"] = e.boundaries[c].triangles.size();
    jc["tets"] = x.mesh.tets.size();
    nlohmann::ordered_json candidates = nlohmann::ordered_json::array();
    for (const CellCandidate& k : x.candidates)
    {
      nlohmann::ordered_json jk;
      jk["groups"] = k.tile.groups;
      jk["genus"] = k.tile.genus;
      jk["score"] = k.tile.score;
      candidates.push_back(jk);
    }
    jc["candidates"] = candidates;
    jc["capped"] = x.capped;
    cells.push_back(jc);
  }
  out["cells"] = cells;
  out["seconds"] = { { "triangulation", e.triangulationSeconds },
    { "boundaries", e.boundarySeconds }, { "exploration", e.explorationSeconds } };
  return out.dump();
}

} // namespace tcr
