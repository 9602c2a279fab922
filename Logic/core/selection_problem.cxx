// Validation of the selection contract, the arc incidence it implies, and the direct (non-DP)
// evaluation of a complete tiling.
//
// The incidence records, for every arc and each of its two cells, which arc follows it at each
// endpoint in that cell's loop. That "partner" table is all the union needs to trace the loops
// of a known volume's boundary through a point where four arcs meet: walking around the point,
// each cell hands the walk from one of its arcs to the other.
#include "core/selection_problem.h"
#include "core/union_find.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace tcr
{

namespace
{


// Genus values are stored in bytes by the selector (Docs/TopologySelection.md).
constexpr int kMaxGenus = 250;

bool validate_candidates(const SelectionProblem& problem, std::ostringstream& err)
{
  for (std::size_t c = 0; c < problem.cells.size(); ++c)
  {
    const SelectionCell& cell = problem.cells[c];
    const int k = static_cast<int>(cell.loops.size());
    if (k > 0 && cell.candidates.empty())
    {
      err << "cell " << c << " has " << k << " loops but no candidate tile";
      return false;
    }
    for (std::size_t t = 0; t < cell.candidates.size(); ++t)
    {
      const TileCandidate& tile = cell.candidates[t];
      if (!std::isfinite(tile.score))
      {
        err << "cell " << c << " candidate " << t << " has a non-finite score";
        return false;
      }
      if (!tile.genus.empty() && tile.genus.size() != tile.groups.size())
      {
        err << "cell " << c << " candidate " << t << " has " << tile.groups.size()
            << " groups but " << tile.genus.size() << " genus values";
        return false;
      }
      std::vector<int> seen(k, 0);
      for (std::size_t g = 0; g < tile.groups.size(); ++g)
      {
        if (tile.groups[g].empty())
        {
          err << "cell " << c << " candidate " << t << " group " << g
              << " is bounded by no loop (a closed surface inside a cell is not a tile)";
          return false;
        }
        const int genus = tile.genus.empty() ? 0 : tile.genus[g];
        if (genus < 0 || genus > kMaxGenus)
        {
          err << "cell " << c << " candidate " << t << " group " << g << " has genus " << genus
              << " (allowed 0.." << kMaxGenus << ")";
          return false;
        }
        for (int l : tile.groups[g])
        {
          if (l < 0 || l >= k)
          {
            err << "cell " << c << " candidate " << t << " names loop " << l << " but the cell has "
                << k << " loops";
            return false;
          }
          ++seen[l];
        }
      }
      for (int l = 0; l < k; ++l)
      {
        if (seen[l] != 1)
        {
          err << "cell " << c << " candidate " << t << " uses loop " << l << " " << seen[l]
              << " times; a tile must use every loop exactly once";
          return false;
        }
      }
    }
  }
  return true;
}

} // namespace

bool validate_selection_problem(
  const SelectionProblem& problem, ArcIncidence& incidence, std::string& message)
{
  std::ostringstream err;
  message.clear();
  const int arcCount = static_cast<int>(problem.arcs.size());
  const int cellCount = static_cast<int>(problem.cells.size());
  if (problem.vertexCount < 0)
  {
    message = "vertexCount is negative";
    return false;
  }
  for (int a = 0; a < arcCount; ++a)
  {
    const SelectionArc& arc = problem.arcs[a];
    const bool closed = arc.vertex0 < 0 && arc.vertex1 < 0;
    const bool open = arc.vertex0 >= 0 && arc.vertex0 < problem.vertexCount &&
      arc.vertex1 >= 0 && arc.vertex1 < problem.vertexCount && arc.vertex0 != arc.vertex1;
    if (!closed && !open)
    {
      err << "arc " << a << " has endpoints (" << arc.vertex0 << ", " << arc.vertex1
          << "): an open arc needs two distinct vertices in 0.." << problem.vertexCount - 1
          << ", a closed arc -1, -1";
      message = err.str();
      return false;
    }
  }

  incidence.cells.assign(arcCount, { -1, -1 });
  incidence.loops.assign(arcCount, { -1, -1 });
  incidence.partner.assign(arcCount, { { { -1, -1 }, { -1, -1 } } });
  // Orientation per occurrence: -1 unknown, 0 forward, 1 reversed.
  std::vector<std::array<int, 2>> direction(arcCount, { -1, -1 });
  std::vector<int> occurrences(arcCount, 0);
  std::vector<int> vertexSeenInCell(problem.vertexCount, -1);

  for (int c = 0; c < cellCount; ++c)
  {
    const SelectionCell& cell = problem.cells[c];
    for (int n : cell.neighbours)
    {
      if (n < 0 || n >= cellCount || n == c)
      {
        err << "cell " << c << " lists neighbour " << n << " (there are " << cellCount
            << " cells)";
        message = err.str();
        return false;
      }
    }
    for (std::size_t l = 0; l < cell.loops.size(); ++l)
    {
      const SelectionLoop& loop = cell.loops[l];
      const int n = static_cast<int>(loop.arcs.size());
      if (n == 0)
      {
        err << "cell " << c << " loop " << l << " has no arc";
        message = err.str();
        return false;
      }
      if (!loop.reversed.empty() && static_cast<int>(loop.reversed.size()) != n)
      {
        err << "cell " << c << " loop " << l << " has " << n << " arcs but "
            << loop.reversed.size() << " orientation flags";
        message = err.str();
        return false;
      }
      for (int i = 0; i < n; ++i)
      {
        const int a = loop.arcs[i];
        if (a < 0 || a >= arcCount)
        {
          err << "cell " << c << " loop " << l << " names arc " << a << " (there are "
              << arcCount << " arcs)";
          message = err.str();
          return false;
        }
        if (occurrences[a] == 2 || (occurrences[a] == 1 && incidence.cells[a][0] == c))
        {
          err << "arc " << a << " appears more than twice, or twice in cell " << c
              << "; every arc is shared by exactly two cells";
          message = err.str();
          return false;
        }
        const int slot = occurrences[a]++;
        incidence.cells[a][slot] = c;
        incidence.loops[a][slot] = static_cast<int>(l);
        if (problem.arcs[a].closed() && n != 1)
        {
          err << "cell " << c << " loop " << l << " holds closed arc " << a
              << " with other arcs; a closed arc is a loop by itself";
          message = err.str();
          return false;
        }
      }
      if (problem.arcs[loop.arcs[0]].closed())
      {
        if (!loop.reversed.empty())
        {
          direction[loop.arcs[0]][incidence.slot(loop.arcs[0], c)] = loop.reversed[0] ? 1 : 0;
        }
        continue;
      }
      if (n == 1)
      {
        err << "cell " << c << " loop " << l << " is the single open arc " << loop.arcs[0]
            << ", which does not close";
        message = err.str();
        return false;
      }
      // Walk the loop: the exit vertex of arc i is the entry vertex of arc i+1.
      auto other_end = [&](int a, int v) {
        return problem.arcs[a].vertex0 == v ? problem.arcs[a].vertex1 : problem.arcs[a].vertex0;
      };
      const SelectionArc& first = problem.arcs[loop.arcs[0]];
      const SelectionArc& second = problem.arcs[loop.arcs[1]];
      int exit = first.vertex1;
      if (!loop.reversed.empty())
      {
        exit = loop.reversed[0] ? first.vertex0 : first.vertex1;
      }
      else if (n > 2 && (first.vertex0 == second.vertex0 || first.vertex0 == second.vertex1))
      {
        exit = first.vertex0;
      }
      const int start = other_end(loop.arcs[0], exit);
      for (int i = 0; i < n; ++i)
      {
        const int a = loop.arcs[i];
        const int entry = i == 0 ? start : exit;
        const SelectionArc& arc = problem.arcs[a];
        if (arc.closed() || (arc.vertex0 != entry && arc.vertex1 != entry))
        {
          err << "cell " << c << " loop " << l << ": arc " << a << " at position " << i
              << " does not continue from vertex " << entry
              << " (consecutive arcs must share an endpoint)";
          message = err.str();
          return false;
        }
        if (i > 0)
        {
          exit = other_end(a, entry);
        }
        const int slot = incidence.slot(a, c);
        const int dir = arc.vertex0 == entry ? 0 : 1;
        if (!loop.reversed.empty() && (loop.reversed[i] ? 1 : 0) != dir)
        {
          err << "cell " << c << " loop " << l << ": orientation flag of arc " << a
              << " contradicts the order of the loop";
          message = err.str();
          return false;
        }
        if (!loop.reversed.empty())
        {
          direction[a][slot] = dir;
        }
        // Corner at `exit` between arc i and arc i+1.
        const int next = loop.arcs[(i + 1) % n];
        if (vertexSeenInCell[exit] == c)
        {
          err << "cell " << c << " visits vertex " << exit
              << " twice; a cell's loops pass a vertex at most once";
          message = err.str();
          return false;
        }
        vertexSeenInCell[exit] = c;
        // Every arc of this loop already has its slot in cell c (registered above).
        const int nextSlot = incidence.slot(next, c);
        const SelectionArc& na = problem.arcs[next];
        incidence.partner[a][slot][arc.vertex0 == exit ? 0 : 1] = next;
        incidence.partner[next][nextSlot][na.vertex0 == exit ? 0 : 1] = a;
      }
      if (exit != start)
      {
        err << "cell " << c << " loop " << l << " does not close: it ends at vertex " << exit
            << " but started at vertex " << start;
        message = err.str();
        return false;
      }
    }
  }
  for (int a = 0; a < arcCount; ++a)
  {
    if (occurrences[a] != 2)
    {
      err << "arc " << a << " lies on the boundary of " << occurrences[a]
          << " cell(s); every arc is shared by exactly two cells";
      message = err.str();
      return false;
    }
    if (direction[a][0] >= 0 && direction[a][1] >= 0 && direction[a][0] == direction[a][1])
    {
      err << "arc " << a << " is run in the same direction by cells " << incidence.cells[a][0]
          << " and " << incidence.cells[a][1] << "; neighbouring cells run it oppositely";
      message = err.str();
      return false;
    }
  }
  if (!validate_candidates(problem, err))
  {
    message = err.str();
    return false;
  }
  return true;
}

bool validate_selection_problem(const SelectionProblem& problem, std::string& message)
{
  ArcIncidence incidence;
  return validate_selection_problem(problem, incidence, message);
}

bool evaluate_tiling(const SelectionProblem& problem, const std::vector<int>& chosen,
  std::vector<int>& componentGenus, std::string& message)
{
  componentGenus.clear();
  message.clear();
  const int cellCount = static_cast<int>(problem.cells.size());
  if (static_cast<int>(chosen.size()) != cellCount)
  {
    message = "one chosen candidate per cell is needed";
    return false;
  }
  // Node per (cell, group); groupOfLoop maps each loop occurrence to its node.
  std::vector<int> nodeBase(cellCount + 1, 0);
  std::vector<std::vector<int>> groupOfLoop(cellCount);
  for (int c = 0; c < cellCount; ++c)
  {
    const SelectionCell& cell = problem.cells[c];
    const int t = chosen[c];
    const int k = static_cast<int>(cell.loops.size());
    groupOfLoop[c].assign(k, -1);
    int groups = 0;
    if (t >= 0 && t < static_cast<int>(cell.candidates.size()))
    {
      const TileCandidate& tile = cell.candidates[t];
      groups = static_cast<int>(tile.groups.size());
      for (int g = 0; g < groups; ++g)
      {
        for (int l : tile.groups[g])
        {
          groupOfLoop[c][l] = g;
        }
      }
    }
    else if (!(t == -1 && k == 0))
    {
      std::ostringstream err;
      err << "cell " << c << ": candidate " << t << " does not exist";
      message = err.str();
      return false;
    }
    nodeBase[c + 1] = nodeBase[c] + groups;
  }
  const int nodes = nodeBase[cellCount];
  std::vector<int> parent(nodes);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::array<int, 2>> arcNodes(problem.arcs.size(), { -1, -1 });
  std::vector<int> arcSlots(problem.arcs.size(), 0);
  for (int c = 0; c < cellCount; ++c)
  {
    for (std::size_t l = 0; l < problem.cells[c].loops.size(); ++l)
    {
      for (int a : problem.cells[c].loops[l].arcs)
      {
        arcNodes[a][arcSlots[a]++] = nodeBase[c] + groupOfLoop[c][l];
      }
    }
  }
  for (const auto& n : arcNodes)
  {
    parent[find_root(parent, n[0])] = find_root(parent, n[1]);
  }
  // chi per component: groups' chi, plus vertices, minus open arcs (closed arcs add 0).
  std::vector<long> chi(nodes, 0);
  for (int c = 0; c < cellCount; ++c)
  {
    if (chosen[c] < 0)
    {
      continue;
    }
    const TileCandidate& tile = problem.cells[c].candidates[chosen[c]];
    for (std::size_t g = 0; g < tile.groups.size(); ++g)
    {
      const int genus = tile.genus.empty() ? 0 : tile.genus[g];
      chi[find_root(parent, nodeBase[c] + static_cast<int>(g))] +=
        2 - 2 * genus - static_cast<long>(tile.groups[g].size());
    }
  }
  std::vector<int> vertexComponent(problem.vertexCount, -1);
  std::vector<std::vector<int>> extraVertexComponents(problem.vertexCount);
  for (std::size_t a = 0; a < problem.arcs.size(); ++a)
  {
    const SelectionArc& arc = problem.arcs[a];
    if (arc.closed())
    {
      continue;
    }
    const int root = find_root(parent, arcNodes[a][0]);
    chi[root] -= 1;
    for (int v : { arc.vertex0, arc.vertex1 })
    {
      // A vertex is one point per component that reaches it.
      if (vertexComponent[v] == root)
      {
        continue;
      }
      if (vertexComponent[v] < 0)
      {
        vertexComponent[v] = root;
        chi[root] += 1;
        continue;
      }
      auto& extra = extraVertexComponents[v];
      if (std::find(extra.begin(), extra.end(), root) == extra.end())
      {
        extra.push_back(root);
        chi[root] += 1;
      }
    }
  }
  for (int n = 0; n < nodes; ++n)
  {
    if (find_root(parent, n) != n)
    {
      continue;
    }
    const long twiceGenus = 2 - chi[n];
    if (twiceGenus < 0 || twiceGenus % 2 != 0)
    {
      std::ostringstream err;
      err << "a component has Euler characteristic " << chi[n]
          << ", which no closed orientable surface has";
      message = err.str();
      return false;
    }
    componentGenus.push_back(static_cast<int>(twiceGenus / 2));
  }
  return true;
}

int selection_genus_upper_bound(const SelectionProblem& problem)
{
  long chi = 0;
  std::vector<char> usedVertex(problem.vertexCount, 0);
  for (const SelectionArc& arc : problem.arcs)
  {
    if (!arc.closed())
    {
      chi -= 1;
      usedVertex[arc.vertex0] = usedVertex[arc.vertex1] = 1;
    }
  }
  chi += std::accumulate(usedVertex.begin(), usedVertex.end(), 0L);
  for (const SelectionCell& cell : problem.cells)
  {
    long best = 0;
    bool first = true;
    for (const TileCandidate& tile : cell.candidates)
    {
      long tileChi = 0;
      for (std::size_t g = 0; g < tile.groups.size(); ++g)
      {
        const int genus = tile.genus.empty() ? 0 : tile.genus[g];
        tileChi += 2 - 2 * genus - static_cast<long>(tile.groups[g].size());
      }
      best = first ? tileChi : std::min(best, tileChi);
      first = false;
    }
    chi += best;
  }
  return static_cast<int>((2 - chi) / 2);
}

} // namespace tcr
