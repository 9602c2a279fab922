// Validation of the selection contract, the arc incidence it implies, and the direct (non-DP)
// evaluation of a complete tiling.
//
// The incidence records, for every arc and each of its two cells, which arc follows it at each
// endpoint in that cell's loop. That "partner" table is all the union needs to trace the loops
// of a known volume's boundary through a point where four arcs meet: walking around the point,
// each cell hands the walk from one of its arcs to the other.
//
// Validation passes: validate_arc_endpoints, then trace_cell_loops (register_loop_arcs and
// walk_open_loop per loop, filling the incidence), validate_arc_sharing and validate_candidates.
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

// Arc endpoints: an open arc has two distinct vertices in range, a closed arc none (-1, -1).
// Checked first, because the loop walk below follows arcs from endpoint to endpoint.
bool validate_arc_endpoints(const SelectionProblem& problem, std::ostringstream& err)
{
  const int arcCount = static_cast<int>(problem.arcs.size());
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
      return false;
    }
  }
  return true;
}

// The state of the incidence derivation: the incidence being filled, the first fault, and what
// the cell-by-cell checks remember between cells.
struct IncidenceTrace
{
  const SelectionProblem& problem;
  ArcIncidence& incidence;
  std::ostringstream& err;
  // Orientation per occurrence: -1 unknown, 0 forward, 1 reversed.
  std::vector<std::array<int, 2>> direction;
  std::vector<int> occurrences;
  std::vector<int> vertexSeenInCell;
};

// Gives every arc of loop l of cell c its slot in that cell, so that the walk can look up the
// slot of any arc of the loop; rejects arcs out of range, arcs used too often and closed arcs
// sharing a loop.
bool register_loop_arcs(IncidenceTrace& trace, int c, std::size_t l)
{
  const SelectionProblem& problem = trace.problem;
  ArcIncidence& incidence = trace.incidence;
  std::ostringstream& err = trace.err;
  std::vector<int>& occurrences = trace.occurrences;
  const int arcCount = static_cast<int>(problem.arcs.size());
  const SelectionLoop& loop = problem.cells[c].loops[l];
  const int n = static_cast<int>(loop.arcs.size());
  if (n == 0)
  {
    err << "cell " << c << " loop " << l << " has no arc";
    return false;
  }
  if (!loop.reversed.empty() && static_cast<int>(loop.reversed.size()) != n)
  {
    err << "cell " << c << " loop " << l << " has " << n << " arcs but "
        << loop.reversed.size() << " orientation flags";
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = loop.arcs[i];
    if (a < 0 || a >= arcCount)
    {
      err << "cell " << c << " loop " << l << " names arc " << a << " (there are "
          << arcCount << " arcs)";
      return false;
    }
    if (occurrences[a] == 2 || (occurrences[a] == 1 && incidence.cells[a][0] == c))
    {
      err << "arc " << a << " appears more than twice, or twice in cell " << c
          << "; every arc is shared by exactly two cells";
      return false;
    }
    const int slot = occurrences[a]++;
    incidence.cells[a][slot] = c;
    incidence.loops[a][slot] = static_cast<int>(l);
    if (problem.arcs[a].closed() && n != 1)
    {
      err << "cell " << c << " loop " << l << " holds closed arc " << a
          << " with other arcs; a closed arc is a loop by itself";
      return false;
    }
  }
  return true;
}

// Walks open loop l of cell c around its vertices, recording at each corner which arc follows
// which (the partner table) and the direction of each arc; rejects loops that do not continue
// from arc to arc, that contradict their orientation flags, pass a vertex twice or do not close.
bool walk_open_loop(IncidenceTrace& trace, int c, std::size_t l)
{
  const SelectionProblem& problem = trace.problem;
  ArcIncidence& incidence = trace.incidence;
  std::ostringstream& err = trace.err;
  std::vector<std::array<int, 2>>& direction = trace.direction;
  std::vector<int>& vertexSeenInCell = trace.vertexSeenInCell;
  const SelectionLoop& loop = problem.cells[c].loops[l];
  const int n = static_cast<int>(loop.arcs.size());
  if (n == 1)
  {
    err << "cell " << c << " loop " << l << " is the single open arc " << loop.arcs[0]
        << ", which does not close";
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
    return false;
  }
  return true;
}

// Derives the incidence cell by cell, loop by loop, in input order, so that the first fault
// reported is the first in that order; checks the neighbour lists on the way.
bool trace_cell_loops(IncidenceTrace& trace)
{
  const SelectionProblem& problem = trace.problem;
  ArcIncidence& incidence = trace.incidence;
  std::ostringstream& err = trace.err;
  std::vector<std::array<int, 2>>& direction = trace.direction;
  const int cellCount = static_cast<int>(problem.cells.size());
  for (int c = 0; c < cellCount; ++c)
  {
    const SelectionCell& cell = problem.cells[c];
    for (int n : cell.neighbours)
    {
      if (n < 0 || n >= cellCount || n == c)
      {
        err << "cell " << c << " lists neighbour " << n << " (there are " << cellCount
            << " cells)";
        return false;
      }
    }
    for (std::size_t l = 0; l < cell.loops.size(); ++l)
    {
      const SelectionLoop& loop = cell.loops[l];
      if (!register_loop_arcs(trace, c, l))
      {
        return false;
      }
      if (problem.arcs[loop.arcs[0]].closed())
      {
        if (!loop.reversed.empty())
        {
          direction[loop.arcs[0]][incidence.slot(loop.arcs[0], c)] = loop.reversed[0] ? 1 : 0;
        }
        continue;
      }
      if (!walk_open_loop(trace, c, l))
      {
        return false;
      }
    }
  }
  return true;
}

// Once every cell is traced: each arc lies in exactly two cells, which run it in opposite
// directions where both give an orientation.
bool validate_arc_sharing(const IncidenceTrace& trace)
{
  const ArcIncidence& incidence = trace.incidence;
  std::ostringstream& err = trace.err;
  const std::vector<std::array<int, 2>>& direction = trace.direction;
  const std::vector<int>& occurrences = trace.occurrences;
  const int arcCount = static_cast<int>(trace.problem.arcs.size());
  for (int a = 0; a < arcCount; ++a)
  {
    if (occurrences[a] != 2)
    {
      err << "arc " << a << " lies on the boundary of " << occurrences[a]
          << " cell(s); every arc is shared by exactly two cells";
      return false;
    }
    if (direction[a][0] >= 0 && direction[a][1] >= 0 && direction[a][0] == direction[a][1])
    {
      err << "arc " << a << " is run in the same direction by cells " << incidence.cells[a][0]
          << " and " << incidence.cells[a][1] << "; neighbouring cells run it oppositely";
      return false;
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
  if (problem.vertexCount < 0)
  {
    message = "vertexCount is negative";
    return false;
  }
  if (!validate_arc_endpoints(problem, err))
  {
    message = err.str();
    return false;
  }

  incidence.cells.assign(arcCount, { -1, -1 });
  incidence.loops.assign(arcCount, { -1, -1 });
  incidence.partner.assign(arcCount, { { { -1, -1 }, { -1, -1 } } });
  IncidenceTrace trace{ problem, incidence, err,
    std::vector<std::array<int, 2>>(arcCount, { -1, -1 }), std::vector<int>(arcCount, 0),
    std::vector<int>(problem.vertexCount, -1) };
  if (!trace_cell_loops(trace) || !validate_arc_sharing(trace) ||
    !validate_candidates(problem, err))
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
