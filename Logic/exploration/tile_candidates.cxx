// Exploration of one cell: mesh (cell_mesh), indicator (random_walk), contour topologies
// (contour_topology), tiling sets (exact_cover) and scores (Eq. 5). See tile_candidates.h for
// the choices; Docs/Exploration.md for the measured costs.
#include "exploration/tile_candidates.h"
#include "core/union_find.h"

#include "exploration/exact_cover.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>

namespace tcr
{
namespace
{


double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

bool tiling_node_labels(
  const CellContourTree& cell, const std::vector<int>& topologies, std::vector<int>& nodeLabel)
{
  std::vector<int> arcs;
  for (int t : topologies)
  {
    arcs.push_back(cell.topologies[t].arc);
  }
  const ContourTree& tree = cell.tree;
  const int N = static_cast<int>(tree.nodes.size());
  const int A = static_cast<int>(tree.arcs.size());
  // Pieces: critical node i -> i; arc a -> N + 2a (below its cut) and N + 2a + 1 (above).
  std::vector<int> parent(N + 2 * A);
  std::iota(parent.begin(), parent.end(), 0);
  auto unite = [&parent](int a, int b) { parent[find_root(parent, a)] = find_root(parent, b); };
  std::vector<char> cut(A, 0);
  for (int a : arcs)
  {
    cut[a] = 1;
  }
  for (int a = 0; a < A; ++a)
  {
    unite(N + 2 * a, tree.nodeOfVertex[tree.arcs[a].lower]);
    unite(N + 2 * a + 1, tree.nodeOfVertex[tree.arcs[a].upper]);
    if (!cut[a])
    {
      unite(N + 2 * a, N + 2 * a + 1);
    }
  }
  std::vector<int> label(N + 2 * A, -1);
  for (int i = 0; i < N; ++i)
  {
    const int n = tree.nodes[i];
    if (n < cell.regionCount)
    {
      int& l = label[find_root(parent, i)];
      const int mine = cell.nodeValue[n] > 0.5 ? 1 : 0;
      if (l >= 0 && l != mine)
      {
        return false;
      }
      l = mine;
    }
  }
  const int nodes = static_cast<int>(cell.nodeValue.size());
  nodeLabel.assign(nodes, 0);
  std::vector<SymbolicLevel> levelOfArc(A);
  for (int t : topologies)
  {
    levelOfArc[cell.topologies[t].arc] = cell.topologies[t].level;
  }
  for (int n = 0; n < nodes; ++n)
  {
    int piece;
    if (tree.nodeOfVertex[n] >= 0)
    {
      piece = tree.nodeOfVertex[n];
    }
    else
    {
      const int a = tree.arcOfVertex[n];
      const SymbolicLevel& level = levelOfArc[a];
      const double x = cell.nodeValue[n];
      const bool above = x > level.value || (x == level.value && n > level.tieBreak);
      piece = N + 2 * a + ((cut[a] && above) || !cut[a] ? 1 : 0);
    }
    const int l = label[find_root(parent, piece)];
    if (l < 0)
    {
      return false; // a component without boundary regions: cannot happen for a tiling set
    }
    nodeLabel[n] = l;
  }
  return true;
}

double tiling_score(const std::vector<double>& f, const std::vector<double>& weights,
  const std::vector<int>& vertexLabel, double floor)
{
  double score = 0.0;
  for (std::size_t v = 0; v < f.size(); ++v)
  {
    const double p = std::min(1.0 - floor, std::max(floor, f[v]));
    score += weights[v] * std::log(vertexLabel[v] ? p : 1.0 - p);
  }
  return score;
}

void tiling_candidates(const TetMesh& mesh, const std::vector<double>& f,
  const CellContourTree& tree, const ExplorationOptions& options,
  std::vector<CellCandidate>& candidates, bool& capped, std::vector<std::string>& warnings)
{
  candidates.clear();
  capped = false;
  // Distinct topologies (loops, genus), each represented by its arc closest to 0.5.
  std::map<std::pair<std::vector<int>, int>, int> best;
  for (std::size_t index = 0; index < tree.topologies.size(); ++index)
  {
    const ContourTopology& t = tree.topologies[index];
    if (t.genus < 0 || t.loops.empty())
    {
      continue; // already reported by cell_contour_tree
    }
    if (options.maxGenus >= 0 && t.genus > options.maxGenus)
    {
      continue;
    }
    auto [it, inserted] = best.insert({ { t.loops, t.genus }, static_cast<int>(index) });
    if (!inserted)
    {
      const auto& other = tree.topologies[it->second];
      if (std::abs(t.level.value - 0.5) < std::abs(other.level.value - 0.5))
      {
        it->second = static_cast<int>(index);
      }
    }
  }
  std::vector<int> rowTopology;
  std::vector<std::vector<int>> rows;
  for (const auto& [key, arc] : best)
  {
    rowTopology.push_back(arc);
    rows.push_back(key.first);
  }
  std::vector<double> weights;
  tet_vertex_weights(mesh.points, mesh.tets, weights);

  ExactCoverOptions coverOptions;
  coverOptions.maxSolutions = options.maxTilingSets;
  ExactCoverReport report;
  std::vector<int> nodeLabel, vertexLabel(mesh.points.size());
  exact_cover(mesh.loopCount, rows, coverOptions,
    [&](const std::vector<int>& solution)
    {
      std::vector<int> chosen;
      for (int r : solution)
      {
        chosen.push_back(rowTopology[r]);
      }
      if (!tiling_node_labels(tree, chosen, nodeLabel))
      {
        warnings.push_back("an exact cover does not label the cell consistently; dropped");
        return true;
      }
      for (std::size_t v = 0; v < vertexLabel.size(); ++v)
      {
        vertexLabel[v] = nodeLabel[tree.nodeOfVertex[v]];
      }
      CellCandidate c;
      for (int i : chosen)
      {
        const ContourTopology& t = tree.topologies[i];
        c.tile.groups.push_back(t.loops);
        c.tile.genus.push_back(t.genus);
        c.contours.push_back({ i, t.arc, t.loops, t.genus, t.level });
      }
      c.tile.score = tiling_score(f, weights, vertexLabel, options.probabilityFloor);
      candidates.push_back(std::move(c));
      return true;
    },
    report);
  capped = report.capped;
  if (capped)
  {
    warnings.push_back("the tiling-set cap (" + std::to_string(options.maxTilingSets) +
      ") cut the enumeration: more tiling sets exist");
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const CellCandidate& a, const CellCandidate& b)
    {
      if (a.tile.score != b.tile.score)
      {
        return a.tile.score > b.tile.score;
      }
      return a.tile.groups < b.tile.groups;
    });
}

void explore_cell(const CellBoundary& boundary, const ExplorationOptions& options,
  const IntensitySampler& intensity, CellExploration& result)
{
  result = CellExploration();
  auto start = std::chrono::steady_clock::now();
  if (!tetrahedralize_cell(boundary, options.mesh, result.mesh, result.meshReport, result.error))
  {
    return;
  }
  result.meshSeconds = seconds_since(start);
  const std::string cell =
    boundary.cellId >= 0 ? "cell " + std::to_string(boundary.cellId) : std::string("cell");

  start = std::chrono::steady_clock::now();
  // The mesh's edges and faces, once: the random walk's graph, the contour tree's and the
  // tile extraction's incidences (kept in the result for the last).
  tet_topology(result.mesh.tets, result.topology);
  const std::vector<std::array<int, 2>>& edges = result.topology.edges;
  std::vector<double> sampled;
  if (intensity && options.randomWalk.beta > 0.0)
  {
    sampled.resize(result.mesh.points.size());
    for (std::size_t v = 0; v < sampled.size(); ++v)
    {
      sampled[v] = intensity(result.mesh.points[v]);
    }
  }
  if (!random_walk(static_cast<int>(result.mesh.points.size()), edges, result.mesh.seed, sampled,
        options.randomWalk, result.probability, result.randomWalkReport))
  {
    result.error = cell + ": random walk: " + result.randomWalkReport.message;
    return;
  }
  result.solveSeconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::string message;
  if (!cell_contour_tree(result.mesh, result.topology, result.probability, result.contourTree, message))
  {
    result.error = cell + ": " + message;
    return;
  }
  for (const auto& w : result.contourTree.warnings)
  {
    result.warnings.push_back(cell + ": " + w);
  }
  result.treeSeconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  tiling_candidates(result.mesh, result.probability, result.contourTree, options,
    result.candidates, result.capped, warnings);
  for (const auto& w : warnings)
  {
    result.warnings.push_back(cell + ": " + w);
  }
  result.coverSeconds = seconds_since(start);
  if (result.candidates.empty() && result.mesh.loopCount > 0)
  {
    result.error = cell + ": no tiling set of contour topologies with genus <= " +
      std::to_string(options.maxGenus);
    return;
  }
  result.ok = true;
}

void explore_cells(const std::vector<CellBoundary>& cells, const ExplorationOptions& options,
  const IntensitySampler& intensity, std::vector<CellExploration>& results)
{
  results.clear();
  results.resize(cells.size());
  // One slot per cell and no shared mutable state: the output is the same for any thread count.
  vtkSMPTools::For(0, static_cast<vtkIdType>(cells.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        explore_cell(cells[i], options, intensity, results[i]);
      }
    });
}

} // namespace tcr
