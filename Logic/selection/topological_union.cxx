// Topological union (paper Sec. 5.2, Eq. 7-10) and the tracing of a known volume's boundary.
//
// Model. The surface inside a known volume V is treated as the abstract surface obtained by
// gluing the chosen tiles along the arcs interior to V (and nowhere else). Where four arcs meet
// at a vertex, the tiles of the cells around it form a fan: each cell's tile passes the vertex
// between its two arcs there, and the fan is glued through the interior arcs. Until all four
// cells are in V the fan is open, and two different fans of V may touch the same vertex (cells
// diagonal to each other across the crossing line); they stay different points of the abstract
// surface until a cell joining them is added. Once every cell is in, each fan has closed around
// its vertex and the abstract surface is the real one.
//
// Consequences used below:
// - Loops of V's boundary are traced through the fans: leaving boundary arc a at vertex w in
//   cell c, the walk goes to c's other arc at w; while that arc is interior to V it crosses into
//   the arc's other cell and continues there. This is the "arc order of the cells" the issue
//   asks for; a geometric guess would pair the wrong arcs when all four arcs are on V's
//   boundary (cells on the diagonal).
// - The shared graph L of Eq. 10 is taken on V's side (inclusion-exclusion for a gluing needs L
//   as a subcomplex of one side; C's side may identify points that are apart on V's side). On
//   V's side L is a union of whole boundary loops (circles, e - v = 0) and of paths along loops
//   (e - v = -1 each), hence e(L) - v(L) = -(number of open runs of shared arcs).
// - The number of boundary loops of a merged component is the number of loops of V u C (traced
//   as above) whose arcs it owns; Eq. 8 then gives its genus.
// Why this is sound: chi is additive under gluing along subcomplexes, the abstract gluing is a
// compact orientable surface at every step, and genus never decreases under gluing, so the
// pruning of the selector (closed components, genus above the target) stays exact.
#include "selection/topological_union.h"

#include <algorithm>
#include <sstream>

namespace tcr
{

namespace
{

// The boundary arc that follows boundary arc `a` at its endpoint `end` (0: vertex0, 1: vertex1)
// on the boundary of the volume; `nextEnd` is the endpoint of that arc at the same vertex.
bool follow_boundary(const SelectionProblem& problem, const ArcIncidence& incidence,
  const std::vector<char>& inVolume, int a, int end, int& next, int& nextEnd)
{
  const int w = end == 0 ? problem.arcs[a].vertex0 : problem.arcs[a].vertex1;
  int slot = inVolume[incidence.cells[a][0]] ? 0 : 1;
  int cur = a;
  int curEnd = end;
  // Each step crosses one interior arc at w; a fan has at most every arc of the problem.
  for (std::size_t guard = 0; guard <= problem.arcs.size(); ++guard)
  {
    const int cell = incidence.cells[cur][slot];
    const int x = incidence.partner[cur][slot][curEnd];
    if (x < 0)
    {
      return false;
    }
    const int ex = problem.arcs[x].vertex0 == w ? 0 : 1;
    const int sx = incidence.slot(x, cell);
    const int other = incidence.cells[x][1 - sx];
    if (!inVolume[other])
    {
      next = x;
      nextEnd = ex;
      return true;
    }
    cur = x;
    curEnd = ex;
    slot = 1 - sx;
  }
  return false;
}

} // namespace

bool trace_boundary_loops(const SelectionProblem& problem, const ArcIncidence& incidence,
  const std::vector<char>& inVolume, BoundaryLoops& boundary)
{
  const int arcCount = static_cast<int>(problem.arcs.size());
  boundary.loops.clear();
  boundary.loopOfArc.assign(arcCount, -1);
  for (int a = 0; a < arcCount; ++a)
  {
    const bool in0 = inVolume[incidence.cells[a][0]] != 0;
    const bool in1 = inVolume[incidence.cells[a][1]] != 0;
    if (in0 == in1 || boundary.loopOfArc[a] >= 0)
    {
      continue;
    }
    const int loop = static_cast<int>(boundary.loops.size());
    boundary.loops.emplace_back();
    std::vector<int>& arcs = boundary.loops.back();
    if (problem.arcs[a].closed())
    {
      arcs.push_back(a);
      boundary.loopOfArc[a] = loop;
      continue;
    }
    int cur = a;
    int exitEnd = 1;
    for (;;)
    {
      arcs.push_back(cur);
      boundary.loopOfArc[cur] = loop;
      int next = -1, nextEnd = -1;
      if (!follow_boundary(problem, incidence, inVolume, cur, exitEnd, next, nextEnd))
      {
        return false;
      }
      if (next == a)
      {
        if (nextEnd != 0)
        {
          return false;
        }
        break;
      }
      if (boundary.loopOfArc[next] >= 0)
      {
        return false; // the walk re-entered a loop elsewhere: inconsistent partners
      }
      cur = next;
      exitEnd = 1 - nextEnd;
    }
  }
  return true;
}

bool compile_union_step(const SelectionProblem& problem, const ArcIncidence& incidence,
  const std::vector<char>& inVolume, const BoundaryLoops& volumeBoundary, int cell,
  UnionStep& step, std::string& message)
{
  message.clear();
  std::ostringstream err;
  if (inVolume[cell])
  {
    err << "cell " << cell << " is already in the known volume";
    message = err.str();
    return false;
  }
  const SelectionCell& c = problem.cells[cell];
  step.cell = cell;
  step.volumeLoopCount = static_cast<int>(volumeBoundary.loops.size());
  step.cellLoopCount = static_cast<int>(c.loops.size());
  step.glue.clear();
  step.sharedArcCount = 0;

  const int arcCount = static_cast<int>(problem.arcs.size());
  std::vector<char> shared(arcCount, 0);
  std::vector<int> cellLoopOfArc(arcCount, -1);
  for (int l = 0; l < step.cellLoopCount; ++l)
  {
    for (int a : c.loops[l].arcs)
    {
      cellLoopOfArc[a] = l;
      const int other = incidence.cells[a][1 - incidence.slot(a, cell)];
      if (!inVolume[other])
      {
        continue;
      }
      const int vl = volumeBoundary.loopOfArc[a];
      if (vl < 0)
      {
        err << "arc " << a << " lies between cell " << cell << " and the known volume but on no "
            << "traced loop of the volume's boundary";
        message = err.str();
        return false;
      }
      shared[a] = 1;
      ++step.sharedArcCount;
      const std::array<int, 2> pair { vl, l };
      if (std::find(step.glue.begin(), step.glue.end(), pair) == step.glue.end())
      {
        step.glue.push_back(pair);
      }
    }
  }
  step.openRuns.assign(step.volumeLoopCount, 0);
  for (int vl = 0; vl < step.volumeLoopCount; ++vl)
  {
    const std::vector<int>& arcs = volumeBoundary.loops[vl];
    const int n = static_cast<int>(arcs.size());
    int runs = 0, count = 0;
    for (int i = 0; i < n; ++i)
    {
      count += shared[arcs[i]];
      runs += shared[arcs[i]] && !shared[arcs[(i + n - 1) % n]] ? 1 : 0;
    }
    step.openRuns[vl] = count == n ? 0 : runs; // a wholly shared loop is a circle in L
  }

  std::vector<char> grown = inVolume;
  grown[cell] = 1;
  if (!trace_boundary_loops(problem, incidence, grown, step.newBoundary))
  {
    err << "the boundary loops of the known volume with cell " << cell
        << " cannot be traced: the cells' arc orders disagree around a vertex";
    message = err.str();
    return false;
  }
  step.sourceBegin.assign(1, 0);
  step.sources.clear();
  for (const std::vector<int>& arcs : step.newBoundary.loops)
  {
    const std::size_t begin = step.sources.size();
    for (int a : arcs)
    {
      // An arc on the boundary of V u C is on V's boundary or on one of C's loops.
      if (volumeBoundary.loopOfArc[a] < 0 && cellLoopOfArc[a] < 0)
      {
        err << "arc " << a << " is on the boundary of the grown volume but neither on the "
            << "known volume's boundary nor on cell " << cell;
        message = err.str();
        return false;
      }
      const int code = volumeBoundary.loopOfArc[a] >= 0 ? volumeBoundary.loopOfArc[a]
                                                         : -1 - cellLoopOfArc[a];
      if (std::find(step.sources.begin() + begin, step.sources.end(), code) == step.sources.end())
      {
        step.sources.push_back(code);
      }
    }
    step.sourceBegin.push_back(static_cast<int>(step.sources.size()));
  }
  return true;
}

void compile_tile(const TileCandidate& tile, int loopCount, CompiledTile& compiled)
{
  compiled.groupCount = static_cast<int>(tile.groups.size());
  compiled.groupOfLoop.assign(loopCount, 0);
  compiled.groupGenus.assign(compiled.groupCount, 0);
  compiled.groupLoops.assign(compiled.groupCount, 0);
  compiled.genusSum = 0;
  for (int g = 0; g < compiled.groupCount; ++g)
  {
    const int genus = tile.genus.empty() ? 0 : tile.genus[g];
    compiled.groupGenus[g] = static_cast<std::uint8_t>(genus);
    compiled.genusSum += genus;
    compiled.groupLoops[g] = static_cast<int>(tile.groups[g].size());
    for (int l : tile.groups[g])
    {
      compiled.groupOfLoop[l] = static_cast<std::uint8_t>(g);
    }
  }
}

void prepare_coded_state(const UnionStep& step, const std::uint8_t* labels,
  const std::uint8_t* genus, CodedState& state)
{
  state.labels = labels;
  state.genus = genus;
  int blocks = 0;
  for (int vl = 0; vl < step.volumeLoopCount; ++vl)
  {
    blocks = std::max(blocks, labels[vl] + 1);
  }
  state.blockCount = blocks;
  state.blockLoops.assign(blocks, 0);
  state.blockRuns.assign(blocks, 0);
  for (int vl = 0; vl < step.volumeLoopCount; ++vl)
  {
    state.blockLoops[labels[vl]] += 1;
    state.blockRuns[labels[vl]] += step.openRuns[vl];
  }
}

void unite_coded(const UnionStep& step, const CodedState& state, const CompiledTile& tile,
  UnionScratch& scratch, std::uint8_t* outLabels, std::uint8_t* outGenus, UnionOutcome& outcome)
{
  // Nodes: the volume's components 0..blockCount-1, then the tile's groups. Each starts as its
  // own part; parts, genus, loops and open runs are summed into the roots after the merging.
  const int blockCount = state.blockCount;
  const int nodeCount = blockCount + tile.groupCount;
  if (static_cast<int>(scratch.nodes.size()) < nodeCount)
  {
    scratch.nodes.resize(nodeCount);
  }
  UnionScratch::Node* nodes = scratch.nodes.data();
  for (int b = 0; b < blockCount; ++b)
  {
    nodes[b] = { b, 1, state.genus[b], state.blockLoops[b], state.blockRuns[b], 0, -1 };
  }
  for (int g = 0; g < tile.groupCount; ++g)
  {
    const int n = blockCount + g;
    nodes[n] = { n, 1, tile.groupGenus[g], tile.groupLoops[g], 0, 0, -1 };
  }
  auto root = [nodes](int i) {
    while (nodes[i].parent != i)
    {
      nodes[i].parent = nodes[nodes[i].parent].parent;
      i = nodes[i].parent;
    }
    return i;
  };
  for (const std::array<int, 2>& g : step.glue)
  {
    const int a = root(state.labels[g[0]]);
    const int b = root(blockCount + tile.groupOfLoop[g[1]]);
    if (a != b)
    {
      nodes[std::max(a, b)].parent = std::min(a, b);
    }
  }
  for (int i = 0; i < nodeCount; ++i)
  {
    const int r = root(i);
    if (r != i)
    {
      nodes[r].parts += nodes[i].parts;
      nodes[r].genus += nodes[i].genus;
      nodes[r].loops += nodes[i].loops;
      nodes[r].runs += nodes[i].runs;
    }
  }
  // The boundary of the union (Eq. 7): the loops of V u C, each owned by one merged component.
  outcome = UnionOutcome();
  const int newCount = static_cast<int>(step.newBoundary.loops.size());
  const int* sourceBegin = step.sourceBegin.data();
  const int* sources = step.sources.data();
  int blocks = 0;
  for (int j = 0; j < newCount; ++j)
  {
    int r = -1;
    for (int s = sourceBegin[j]; s < sourceBegin[j + 1]; ++s)
    {
      const int code = sources[s];
      const int node = code >= 0 ? state.labels[code] : blockCount + tile.groupOfLoop[-1 - code];
      const int nr = root(node);
      if (r >= 0 && nr != r)
      {
        outcome.consistent = false; // a traced loop joins parts that share no arc
      }
      r = nr;
    }
    UnionScratch::Node& n = nodes[r];
    n.newLoops += 1;
    if (n.newLabel < 0)
    {
      n.newLabel = blocks++;
    }
    outLabels[j] = static_cast<std::uint8_t>(n.newLabel);
  }
  outcome.blockCount = blocks;
  scratch.closedGenus.clear();
  for (int i = 0; i < nodeCount; ++i)
  {
    UnionScratch::Node& n = nodes[i];
    if (n.parent != i)
    {
      continue;
    }
    // Eq. 9 with chi of each part = 2 - 2g - #loops, then Eq. 8. The genus of a union is at
    // least the sum of its parts' genera (they embed in it).
    const int chi = 2 * n.parts - 2 * n.genus - n.loops - n.runs;
    const int twiceGenus = 2 - n.newLoops - chi;
    if (twiceGenus < 0 || (twiceGenus & 1) || twiceGenus / 2 < n.genus)
    {
      outcome.consistent = false;
      continue;
    }
    const int g = twiceGenus / 2;
    if (n.newLabel >= 0)
    {
      outGenus[n.newLabel] = static_cast<std::uint8_t>(std::min(g, 255));
      outcome.openGenus += g;
    }
    else
    {
      n.newLabel = -2 - outcome.closedCount;
      outcome.closedCount += 1;
      outcome.closedGenus += g;
      scratch.closedGenus.push_back(g);
    }
  }
  scratch.blockTarget.resize(blockCount);
  for (int b = 0; b < blockCount; ++b)
  {
    scratch.blockTarget[b] = nodes[root(b)].newLabel;
  }
}

bool topological_union(const UnionStep& step, const SurfaceTopology& volume,
  const TileCandidate& tile, SurfaceTopology& result, std::string& message)
{
  message.clear();
  std::ostringstream err;
  const int m = step.volumeLoopCount;
  const int blocks = static_cast<int>(volume.genus.size());
  if (static_cast<int>(volume.component.size()) != m || m > 255 || blocks > 255)
  {
    err << "the topology names " << volume.component.size() << " loops; the volume has " << m
        << " (at most 255 are supported)";
    message = err.str();
    return false;
  }
  std::vector<std::uint8_t> labels(m), genus(blocks);
  for (int i = 0; i < m; ++i)
  {
    if (volume.component[i] < 0 || volume.component[i] >= blocks)
    {
      err << "loop " << i << " names component " << volume.component[i] << " of " << blocks;
      message = err.str();
      return false;
    }
    labels[i] = static_cast<std::uint8_t>(volume.component[i]);
  }
  for (int b = 0; b < blocks; ++b)
  {
    genus[b] = static_cast<std::uint8_t>(std::clamp(volume.genus[b], 0, 255));
  }
  CompiledTile compiled;
  compile_tile(tile, step.cellLoopCount, compiled);
  UnionScratch scratch;
  const int newCount = static_cast<int>(step.newBoundary.loops.size());
  std::vector<std::uint8_t> outLabels(std::max(newCount, 1)), outGenus(std::max(newCount, 1));
  CodedState state;
  prepare_coded_state(step, labels.data(), genus.data(), state);
  if (state.blockCount != blocks)
  {
    message = "every component of the topology must bound at least one loop of the volume";
    return false;
  }
  UnionOutcome outcome;
  unite_coded(step, state, compiled, scratch, outLabels.data(), outGenus.data(), outcome);
  if (!outcome.consistent)
  {
    message = "the union is not a surface: a loop of the merged boundary spans parts that share "
              "no arc, or the Euler characteristic gives no genus (inconsistent arc order)";
    return false;
  }
  result.component.assign(outLabels.begin(), outLabels.begin() + newCount);
  result.genus.assign(outGenus.begin(), outGenus.begin() + outcome.blockCount);
  result.closedGenus = volume.closedGenus;
  result.closedGenus.insert(
    result.closedGenus.end(), scratch.closedGenus.begin(), scratch.closedGenus.end());
  return true;
}

} // namespace tcr
