// Topology selection by bottom-up dynamic programming (paper Sec. 5, Eq. 6).
//
// Passes.
// 1. Plan: validate the problem, fix the greedy cell order and compile one UnionStep per step
//    (the known volume's boundary loops before and after, the glue pairs, the open runs of
//    shared arcs). None of this depends on the tiles, so it is done once, also when a second
//    search lists the reachable genera.
// 2. Search: layer by layer. A layer maps a state key to its best score; each new state records
//    (parent state in the previous layer, candidate). Eq. 6 is the max over all (state,
//    candidate) pairs giving the same union topology. Only the previous and the current layer
//    hold keys; older layers keep just their back-pointers (8 bytes a state). One step
//    (LayerSearch::add_step) groups the previous states by partition, unites each group with
//    each tile once and extends the group's states with the outcome, cuts the layer to the beam,
//    and keeps its back-pointers (group_states_by_partition, unite_groups_with_tiles,
//    add_member_states, cut_to_beam, finish_layer).
// 3. Read back the winners of each genus by walking the back-pointers.
//
// State. The paper's state is the topology in V: the components (as blocks of V's boundary
// loops) and the genus of each. Eq. 8-9 are linear in the parts' genera: the genus of a merged
// component is its "structural" genus (computed with every part of genus 0) plus the genera of
// its parts. Hence the total genus evolves as total' = total + structural(partition, tile),
// and the partition' depends on the partition and the tile alone; the final surface is one
// component whose genus is the total. So (partition, total genus) is a sufficient state: two
// states that differ only in how the genus is spread over components have the same futures,
// and only the better can be part of an optimum. The selector keys states on that, unless
// SelectionOptions::perComponentGenus asks for the paper's finer states (same optimum, more
// states; kept to test the claim). The union itself is evaluated once per partition and tile.
//
// Key (bytes): [closed 0/1][component of each boundary loop][total genus][genus per component,
// only with perComponentGenus]. Components are numbered in order of their first loop
// (canonical), so equal states have equal keys. A closed component is only kept when it is the
// only component and no boundary is left: any other component could never join it, so the
// state could not end as one component.
//
// Ties between equal scores keep the first state found; states and candidates are visited in
// a fixed order, so the result does not depend on the hash table.
#include "selection/topology_selection.h"

#include "selection/topological_union.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <numeric>
#include <sstream>

namespace tcr
{

namespace
{

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct BackPointer
{
  int parent;
  int candidate; // index into the step's tile list
};

// One step's tiles: the compiled candidates and their index in the cell's candidate list
// (-1: the implicit empty tile of a loop-less cell).
struct StepTiles
{
  std::vector<CompiledTile> tiles;
  std::vector<int> candidateIndex;
  std::vector<double> scores;
};

struct Plan
{
  ArcIncidence incidence;
  std::vector<int> order;
  std::vector<UnionStep> steps;
  std::vector<StepTiles> tiles;
};

bool adjacent_cells(const SelectionProblem& problem, const ArcIncidence& incidence,
  std::vector<std::vector<int>>& adjacency)
{
  const int n = static_cast<int>(problem.cells.size());
  adjacency.assign(n, {});
  for (int c = 0; c < n; ++c)
  {
    for (int d : problem.cells[c].neighbours)
    {
      adjacency[c].push_back(d);
      adjacency[d].push_back(c);
    }
  }
  for (const auto& cells : incidence.cells)
  {
    adjacency[cells[0]].push_back(cells[1]);
    adjacency[cells[1]].push_back(cells[0]);
  }
  for (auto& list : adjacency)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return true;
}

bool plan_order(const SelectionProblem& problem, Plan& plan, std::string& message)
{
  const int n = static_cast<int>(problem.cells.size());
  std::vector<std::vector<int>> adjacency;
  adjacent_cells(problem, plan.incidence, adjacency);
  std::vector<char> inVolume(n, 0), frontier(n, 0);
  BoundaryLoops boundary;
  boundary.loopOfArc.assign(problem.arcs.size(), -1);
  plan.order.clear();
  plan.steps.clear();
  plan.steps.reserve(n);
  BoundaryLoops trial;
  for (int s = 0; s < n; ++s)
  {
    std::vector<int> candidates;
    for (int c = 0; c < n; ++c)
    {
      if (!inVolume[c] && (s == 0 || frontier[c]))
      {
        candidates.push_back(c);
      }
    }
    if (candidates.empty())
    {
      // The cells are not face-connected: continue with any remaining cell.
      for (int c = 0; c < n; ++c)
      {
        if (!inVolume[c])
        {
          candidates.push_back(c);
        }
      }
    }
    int best = -1;
    std::size_t bestLoops = 0, bestArcs = 0;
    for (int c : candidates)
    {
      inVolume[c] = 1;
      const bool ok = trace_boundary_loops(problem, plan.incidence, inVolume, trial);
      inVolume[c] = 0;
      if (!ok)
      {
        message = "the boundary of a known volume cannot be traced (inconsistent arc order "
                  "around a vertex of cell " + std::to_string(c) + ")";
        return false;
      }
      std::size_t arcs = 0;
      for (const auto& loop : trial.loops)
      {
        arcs += loop.size();
      }
      if (best < 0 || trial.loops.size() < bestLoops ||
        (trial.loops.size() == bestLoops && arcs < bestArcs))
      {
        best = c;
        bestLoops = trial.loops.size();
        bestArcs = arcs;
      }
    }
    UnionStep step;
    if (!compile_union_step(problem, plan.incidence, inVolume, boundary, best, step, message))
    {
      return false;
    }
    inVolume[best] = 1;
    for (int d : adjacency[best])
    {
      frontier[d] = 1;
    }
    boundary = step.newBoundary;
    plan.order.push_back(best);
    plan.steps.push_back(std::move(step));
  }
  return true;
}

void plan_tiles(const SelectionProblem& problem, Plan& plan)
{
  plan.tiles.assign(plan.order.size(), {});
  for (std::size_t s = 0; s < plan.order.size(); ++s)
  {
    const SelectionCell& cell = problem.cells[plan.order[s]];
    StepTiles& st = plan.tiles[s];
    const int k = static_cast<int>(cell.loops.size());
    if (cell.candidates.empty())
    {
      st.tiles.emplace_back();
      compile_tile(TileCandidate(), 0, st.tiles.back());
      st.candidateIndex.push_back(-1);
      st.scores.push_back(0.0);
      continue;
    }
    for (std::size_t t = 0; t < cell.candidates.size(); ++t)
    {
      st.tiles.emplace_back();
      compile_tile(cell.candidates[t], k, st.tiles.back());
      st.candidateIndex.push_back(static_cast<int>(t));
      st.scores.push_back(cell.candidates[t].score);
    }
  }
}

// One layer of states. Keys have a fixed length per step, so they live in one byte arena and are
// found through an open-addressing table of indices: no allocation per state, and the memory
// of a layer is known exactly (bytes()).
class StateTable
{
public:
  std::vector<double> scores;
  std::vector<BackPointer> backs;

  void reset(int stride)
  {
    stride_ = stride;
    keys_.clear();
    scores.clear();
    backs.clear();
    slots_.assign(64, -1);
  }
  int size() const { return static_cast<int>(scores.size()); }
  int stride() const { return stride_; }
  const std::uint8_t* key(int i) const { return keys_.data() + static_cast<std::size_t>(i) * stride_; }
  std::size_t bytes() const
  {
    return keys_.capacity() + scores.capacity() * sizeof(double) +
      backs.capacity() * sizeof(BackPointer) + slots_.capacity() * sizeof(int);
  }

  // Index of `key`, inserting it (with the given score and back-pointer) when new.
  int find_or_insert(const std::uint8_t* key, double score, BackPointer back, bool& inserted)
  {
    if (2 * (size() + 1) > static_cast<int>(slots_.size()))
    {
      grow();
    }
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t h = hash(key) & mask;; h = (h + 1) & mask)
    {
      const int id = slots_[h];
      if (id < 0)
      {
        slots_[h] = size();
        keys_.insert(keys_.end(), key, key + stride_);
        scores.push_back(score);
        backs.push_back(back);
        inserted = true;
        return size() - 1;
      }
      if (std::memcmp(this->key(id), key, stride_) == 0)
      {
        inserted = false;
        return id;
      }
    }
  }

private:
  std::uint64_t hash(const std::uint8_t* key) const
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(stride_);
    for (int i = 0; i < stride_; i += 8)
    {
      std::uint64_t w = 0;
      std::memcpy(&w, key + i, std::min(8, stride_ - i));
      h = (h ^ w) * 0xFF51AFD7ED558CCDull;
      h ^= h >> 32;
    }
    return h;
  }

  void grow()
  {
    slots_.assign(slots_.size() * 2, -1);
    const std::size_t mask = slots_.size() - 1;
    for (int id = 0; id < size(); ++id)
    {
      std::size_t h = hash(key(id)) & mask;
      while (slots_[h] >= 0)
      {
        h = (h + 1) & mask;
      }
      slots_[h] = id;
    }
  }

  int stride_ = 1;
  std::vector<std::uint8_t> keys_;
  std::vector<int> slots_;
};

struct SearchOutcome
{
  SelectionStatus status = SelectionStatus::Success;
  std::string message;
  // Per genus 0..maxGenus: final state index in the last layer, or -1.
  std::vector<int> finalState;
  std::vector<double> finalScore;
  std::vector<std::vector<BackPointer>> backs; // per step
};

// The step being added, as every pass of that step reads it.
struct StepFrame
{
  int s;
  const UnionStep& step;
  const StepTiles& st;
  int m;    // loops on the known volume's boundary before the step
  int mNew; // and after it
};

// The state of one search: its settings, the two live layers, and the scratch space every
// union of every step reuses. Each pass returns false where the search stops (out says why,
// unless nothing survived).
struct LayerSearch
{
  LayerSearch(const Plan& plan_, int maxGenus_, int beamWidth_, bool perComponentGenus_,
    std::size_t budget_, const std::function<bool(double)>& progress_, SelectionReport* report_,
    SearchOutcome& out_)
    : plan(plan_)
    , maxGenus(maxGenus_)
    , beamWidth(beamWidth_)
    , perComponentGenus(perComponentGenus_)
    , budget(budget_)
    , progress(progress_)
    , report(report_)
    , out(out_)
  {
  }

  const Plan& plan;
  int maxGenus;
  int beamWidth;
  bool perComponentGenus;
  std::size_t budget;
  const std::function<bool(double)>& progress;
  SelectionReport* report;
  SearchOutcome& out;

  int steps = 0;
  StateTable previous, current;
  std::size_t backBytes = 0;
  UnionScratch scratch;
  CodedState coded;
  StateTable groupOf;
  std::vector<std::vector<int>> members;
  const std::vector<std::uint8_t> zeroGenus = std::vector<std::uint8_t>(256, 0);
  std::vector<std::uint8_t> structGenus = std::vector<std::uint8_t>(256, 0);
  std::vector<std::uint8_t> key;

  // Key layout: [closed 0/1][component of each of the m loops][total genus][genus of each
  // component, padded with 0 to m: only when perComponentGenus].
  int stride_for(int loops) const { return 2 + loops + (perComponentGenus ? loops : 0); }

  void start_with_empty_volume();
  bool add_step(int s);
  void group_states_by_partition(int m);
  bool unite_groups_with_tiles(const StepFrame& frame);
  bool add_member_states(const StepFrame& frame, std::size_t gid, std::size_t t,
    const UnionOutcome& u, int blocks);
  void cut_to_beam(int stride);
  bool finish_layer(int s);
  void collect_final_states();
};

// Sizes the outcome and the report, and seeds the first layer with the empty volume's one state.
void LayerSearch::start_with_empty_volume()
{
  steps = static_cast<int>(plan.steps.size());
  out.backs.assign(steps, {});
  out.finalState.assign(maxGenus + 1, -1);
  out.finalScore.assign(maxGenus + 1, -std::numeric_limits<double>::infinity());
  if (report)
  {
    report->states.assign(steps, 0);
    report->statesBeforeBeam.assign(steps, 0);
    report->beamUsed = beamWidth > 0;
  }

  previous.reset(stride_for(0));
  {
    const std::uint8_t empty[2] = { 0, 0 }; // the empty volume holds the empty surface
    bool inserted = false;
    previous.find_or_insert(empty, 0.0, { -1, -1 }, inserted);
  }
}

// Step s of Eq. 6: builds the layer after adding cell plan.order[s] from the previous layer.
bool LayerSearch::add_step(int s)
{
  const UnionStep& step = plan.steps[s];
  const StepTiles& st = plan.tiles[s];
  const int m = step.volumeLoopCount;
  const int mNew = static_cast<int>(step.newBoundary.loops.size());
  if (mNew > 255 || m > 255)
  {
    out.status = SelectionStatus::TooLarge;
    out.message = "more than 255 loops on the known volume's boundary at step " +
      std::to_string(s + 1) + "; the selector's states hold at most 255";
    return false;
  }
  const int stride = stride_for(mNew);
  key.assign(stride, 0);
  current.reset(stride);
  group_states_by_partition(m);
  if (!unite_groups_with_tiles({ s, step, st, m, mNew }))
  {
    return false;
  }
  if (report)
  {
    report->statesBeforeBeam[s] = current.size();
  }
  cut_to_beam(stride);
  return finish_layer(s);
}

// States with the same closed flag and partition of the loops share the structural union
// (evaluated with every part of genus 0): group them, in order of first appearance.
void LayerSearch::group_states_by_partition(int m)
{
  groupOf.reset(1 + m);
  members.clear();
  for (int i = 0; i < previous.size(); ++i)
  {
    bool inserted = false;
    const int gid = groupOf.find_or_insert(previous.key(i), 0.0, { -1, -1 }, inserted);
    if (inserted)
    {
      members.emplace_back();
    }
    members[gid].push_back(i);
  }
}

// Unites each group's partition with each tile of the cell once, and hands the outcome to the
// group's states; prunes unions that close a component too early.
bool LayerSearch::unite_groups_with_tiles(const StepFrame& frame)
{
  const int s = frame.s;
  const UnionStep& step = frame.step;
  const StepTiles& st = frame.st;
  std::uint8_t* outLabels = key.data() + 1;
  for (std::size_t gid = 0; gid < members.size(); ++gid)
  {
    // Long steps report (and may be cancelled) part-way.
    if (progress && gid > 0 && gid % 4096 == 0 &&
      !progress((s + static_cast<double>(gid) / members.size()) / steps))
    {
      out.status = SelectionStatus::Cancelled;
      out.message = "topology selection cancelled";
      return false;
    }
    const std::uint8_t* prefix = groupOf.key(static_cast<int>(gid));
    const bool closed = prefix[0] != 0;
    prepare_coded_state(step, prefix + 1, zeroGenus.data(), coded);
    const int blocks = coded.blockCount;
    for (std::size_t t = 0; t < st.tiles.size(); ++t)
    {
      UnionOutcome u;
      unite_coded(step, coded, st.tiles[t], scratch, outLabels, structGenus.data(), u);
      if (report)
      {
        ++report->structuralUnions;
        report->unions += members[gid].size();
      }
      if (!u.consistent)
      {
        out.status = SelectionStatus::InvalidInput;
        out.message = "adding cell " + std::to_string(step.cell) + " with its candidate " +
          std::to_string(st.candidateIndex[t]) +
          " gives no surface: the loops' arc order contradicts itself around the cell";
        return false;
      }
      const int closedCount = (closed ? 1 : 0) + u.closedCount;
      if (closedCount > 1 || (closedCount == 1 && u.blockCount > 0))
      {
        if (report)
        {
          report->prunedClosed += members[gid].size();
        }
        continue;
      }
      key[0] = closedCount ? 1 : 0;
      if (!add_member_states(frame, gid, t, u, blocks))
      {
        return false;
      }
    }
  }
  return true;
}

// Each state of group gid, extended by tile t, gives a state of the new layer (Eq. 6: the
// better score wins, ties keep the first); stops when the layers outgrow the memory budget.
bool LayerSearch::add_member_states(const StepFrame& frame, std::size_t gid, std::size_t t,
  const UnionOutcome& u, int blocks)
{
  const int s = frame.s;
  const StepTiles& st = frame.st;
  const int m = frame.m;
  const int mNew = frame.mNew;
  std::uint8_t* outGenus = key.data() + 2 + mNew;
  // Genus is additive: the union's genus is the structural genus plus the parts' genera.
  const int structural = u.openGenus + u.closedGenus;
  for (int i : members[gid])
  {
    const std::uint8_t* pk = previous.key(i);
    const int total = pk[1 + m] + structural;
    if (total > maxGenus)
    {
      if (report)
      {
        ++report->prunedGenus;
      }
      continue;
    }
    key[1 + mNew] = static_cast<std::uint8_t>(total);
    if (perComponentGenus)
    {
      const std::uint8_t* genus = pk + 2 + m;
      std::fill(outGenus, outGenus + mNew, 0);
      std::copy(structGenus.begin(), structGenus.begin() + u.blockCount, outGenus);
      for (int b = 0; b < blocks; ++b)
      {
        const int target = scratch.blockTarget[b];
        if (target >= 0)
        {
          outGenus[target] = static_cast<std::uint8_t>(outGenus[target] + genus[b]);
        }
      }
    }
    const double score = previous.scores[i] + st.scores[t];
    const BackPointer back { i, static_cast<int>(t) };
    bool inserted = false;
    const int id = current.find_or_insert(key.data(), score, back, inserted);
    if (inserted)
    {
      const std::size_t bytes = backBytes + previous.bytes() + current.bytes();
      if (report)
      {
        report->estimatedBytes = std::max(report->estimatedBytes, bytes);
      }
      if (bytes > budget)
      {
        std::ostringstream msg;
        msg << "the topology selection would need more than " << budget / (1024 * 1024)
            << " MiB (" << current.size() << " states at step " << s + 1 << " of "
            << steps << ", " << mNew << " loops on the known volume's boundary); use a "
            << "beam width (for example 1000) or a larger memory budget";
        out.status = SelectionStatus::MemoryBudgetExceeded;
        out.message = msg.str();
        return false;
      }
    }
    else if (score > current.scores[id])
    {
      current.scores[id] = score;
      current.backs[id] = back;
    }
  }
  return true;
}

// With a beam, keeps only the beamWidth best states of the new layer, bounding time and memory
// at the price of optimality.
void LayerSearch::cut_to_beam(int stride)
{
  if (beamWidth > 0 && current.size() > beamWidth)
  {
    // Keep the k best (ties: first found), in their original order.
    std::vector<int> ids(current.size());
    std::iota(ids.begin(), ids.end(), 0);
    std::nth_element(ids.begin(), ids.begin() + beamWidth, ids.end(), [&](int a, int b) {
      return current.scores[a] > current.scores[b] ||
        (current.scores[a] == current.scores[b] && a < b);
    });
    ids.resize(beamWidth);
    std::sort(ids.begin(), ids.end());
    StateTable kept;
    kept.reset(stride);
    for (int id : ids)
    {
      bool inserted = false;
      kept.find_or_insert(current.key(id), current.scores[id], current.backs[id], inserted);
    }
    std::swap(current, kept);
    if (report)
    {
      report->beamCut = true;
    }
  }
}

// Keeps the new layer's back-pointers, makes it the previous layer, and reports progress;
// false when nothing survives or the caller cancels.
bool LayerSearch::finish_layer(int s)
{
  if (report)
  {
    report->states[s] = current.size();
    report->peakStates = std::max<std::size_t>(report->peakStates, current.size());
  }
  backBytes += current.backs.size() * sizeof(BackPointer);
  out.backs[s] = current.backs;
  std::swap(previous, current);
  if (previous.size() == 0)
  {
    return false; // nothing survives; no genus is reachable within the bound
  }
  if (progress && !progress(static_cast<double>(s + 1) / steps))
  {
    out.status = SelectionStatus::Cancelled;
    out.message = "topology selection cancelled";
    return false;
  }
  return true;
}

// After the last step no boundary is left: every surviving state is one closed component,
// or the empty surface (no curves at all, closed flag 0).
void LayerSearch::collect_final_states()
{
  for (int i = 0; i < previous.size() && steps > 0; ++i)
  {
    const std::uint8_t* k = previous.key(i);
    const int g = k[1];
    if (k[0] != 0 && g <= maxGenus && previous.scores[i] > out.finalScore[g])
    {
      out.finalScore[g] = previous.scores[i];
      out.finalState[g] = i;
    }
  }
}

void search(const Plan& plan, int maxGenus, int beamWidth, bool perComponentGenus,
  std::size_t budget, const std::function<bool(double)>& progress, SelectionReport* report,
  SearchOutcome& out)
{
  LayerSearch layers(
    plan, maxGenus, beamWidth, perComponentGenus, budget, progress, report, out);
  layers.start_with_empty_volume();
  for (int s = 0; s < layers.steps; ++s)
  {
    if (!layers.add_step(s))
    {
      return;
    }
  }
  layers.collect_final_states();
}

std::vector<int> read_back(const Plan& plan, const SearchOutcome& out, int finalState, int cells)
{
  std::vector<int> chosen(cells, -1);
  int state = finalState;
  for (int s = static_cast<int>(plan.steps.size()) - 1; s >= 0; --s)
  {
    const BackPointer& b = out.backs[s][state];
    chosen[plan.order[s]] = plan.tiles[s].candidateIndex[b.candidate];
    state = b.parent;
  }
  return chosen;
}

// The best outcome of every genus 0..bound of a finished search, and the reachable ones.
void collect_per_genus(const Plan& plan, const SearchOutcome& out, int bound, int cells,
  std::vector<GenusOutcome>& perGenus, std::vector<int>& reachable)
{
  perGenus.clear();
  reachable.clear();
  for (int g = 0; g <= bound; ++g)
  {
    GenusOutcome go;
    go.genus = g;
    go.reachable = out.finalState[g] >= 0;
    if (go.reachable)
    {
      go.score = out.finalScore[g];
      go.chosen = read_back(plan, out, out.finalState[g], cells);
      reachable.push_back(g);
    }
    perGenus.push_back(std::move(go));
  }
}

std::string genus_list(const std::vector<int>& genera)
{
  if (genera.empty())
  {
    return "none";
  }
  std::ostringstream s;
  for (std::size_t i = 0; i < genera.size(); ++i)
  {
    s << (i ? ", " : "") << genera[i];
  }
  return s.str();
}

} // namespace

const char* to_string(SelectionStatus status)
{
  switch (status)
  {
    case SelectionStatus::Success:
      return "Success";
    case SelectionStatus::Unreachable:
      return "Unreachable";
    case SelectionStatus::InvalidInput:
      return "InvalidInput";
    case SelectionStatus::MemoryBudgetExceeded:
      return "MemoryBudgetExceeded";
    case SelectionStatus::TooLarge:
      return "TooLarge";
    case SelectionStatus::Cancelled:
      return "Cancelled";
  }
  return "Unknown";
}

bool greedy_cell_order(const SelectionProblem& problem, std::vector<int>& order,
  std::vector<int>& boundaryLoops, std::string& message)
{
  Plan plan;
  if (!validate_selection_problem(problem, plan.incidence, message) ||
    !plan_order(problem, plan, message))
  {
    return false;
  }
  order = plan.order;
  boundaryLoops.clear();
  for (const UnionStep& step : plan.steps)
  {
    boundaryLoops.push_back(static_cast<int>(step.newBoundary.loops.size()));
  }
  return true;
}

void select_topology(
  const SelectionProblem& problem, const SelectionOptions& options, SelectionResult& result)
{
  result = SelectionResult();
  SelectionReport& report = result.report;
  const int cells = static_cast<int>(problem.cells.size());
  if (options.genus < 0 || options.genus > 250 || options.beamWidth < 0)
  {
    result.status = SelectionStatus::InvalidInput;
    result.message = "the genus must be in 0..250 and the beam width non-negative";
    return;
  }
  const Clock::time_point t0 = Clock::now();
  Plan plan;
  if (!validate_selection_problem(problem, plan.incidence, result.message) ||
    !plan_order(problem, plan, result.message))
  {
    result.status = SelectionStatus::InvalidInput;
    return;
  }
  plan_tiles(problem, plan);
  report.cellOrder = plan.order;
  for (const UnionStep& step : plan.steps)
  {
    report.boundaryLoops.push_back(static_cast<int>(step.newBoundary.loops.size()));
  }
  report.genusUpperBound = selection_genus_upper_bound(problem);
  report.searchedGenus = options.genus;
  report.orderSeconds = seconds_since(t0);
  if (cells == 0 || problem.arcs.empty())
  {
    result.status = SelectionStatus::Unreachable;
    result.message = "the input holds no section curve, so there is no surface to select";
    return;
  }

  const bool exact = options.mode == SelectionMode::ExactGenus;
  const bool secondPass = options.listReachableGenera;
  const Clock::time_point t1 = Clock::now();
  SearchOutcome out;
  search(plan, options.genus, options.beamWidth, options.perComponentGenus,
    options.memoryBudgetBytes, options.progress, &report, out);
  report.searchSeconds = seconds_since(t1);
  if (out.status != SelectionStatus::Success)
  {
    result.status = out.status;
    result.message = out.message;
    return;
  }
  collect_per_genus(plan, out, options.genus, cells, result.perGenus, report.reachableGenera);
  report.reachableSearchedUpTo = options.genus;

  const GenusOutcome* winner = nullptr;
  if (exact)
  {
    if (result.perGenus[options.genus].reachable)
    {
      winner = &result.perGenus[options.genus];
    }
  }
  else
  {
    for (const GenusOutcome& go : result.perGenus)
    {
      if (go.reachable && (!winner || go.score > winner->score))
      {
        winner = &go;
      }
    }
  }
  if (winner)
  {
    result.status = SelectionStatus::Success;
    result.score = winner->score;
    result.genus = winner->genus;
    result.chosen = winner->chosen;
    std::ostringstream msg;
    msg << "one component of genus " << result.genus << ", score " << result.score;
    if (report.beamCut)
    {
      msg << " (beam of " << options.beamWidth << " cut states: may not be optimal)";
    }
    result.message = msg.str();
    return;
  }

  // Unreachable: name the genera that can be reached, searching a little higher if allowed.
  int upTo = options.genus;
  if (secondPass)
  {
    const int bound = std::max(options.genus, std::min(report.genusUpperBound, options.genus + 4));
    if (bound > options.genus)
    {
      SearchOutcome wide;
      search(plan, bound, options.beamWidth, options.perComponentGenus,
        options.memoryBudgetBytes, nullptr, nullptr, wide);
      if (wide.status == SelectionStatus::Success)
      {
        // The wider search's bests replace the main search's, so that the user sees the score
        // of every genus the curves can reach.
        upTo = bound;
        collect_per_genus(plan, wide, bound, cells, result.perGenus, report.reachableGenera);
      }
    }
  }
  report.reachableSearchedUpTo = upTo;
  result.status = SelectionStatus::Unreachable;
  std::ostringstream msg;
  if (exact)
  {
    msg << "no choice of tiles gives one closed component of genus " << options.genus;
  }
  else
  {
    msg << "no choice of tiles gives one closed component of genus 0 to " << options.genus;
  }
  msg << "; reachable genera (searched 0 to " << upTo << "): "
      << genus_list(report.reachableGenera);
  if (report.genusUpperBound < options.genus)
  {
    msg << "; no selection can exceed genus " << std::max(report.genusUpperBound, 0);
  }
  if (report.beamCut)
  {
    msg << " (with a beam of " << options.beamWidth << "; the exact search may reach more)";
  }
  result.message = msg.str();
}

std::string format_selection_report(const SelectionResult& result)
{
  const SelectionReport& r = result.report;
  std::ostringstream s;
  s << "Topology selection: " << to_string(result.status) << "\n  " << result.message << "\n";
  if (result.status == SelectionStatus::Success)
  {
    s << "  genus " << result.genus << ", score " << std::setprecision(10) << result.score
      << "\n";
  }
  s << "  cells " << r.cellOrder.size() << ", unions " << r.unions << " (" << r.structuralUnions
    << " structural), pruned (closed) "
    << r.prunedClosed << ", pruned (genus) " << r.prunedGenus << ", peak states "
    << r.peakStates << ", ~" << (r.estimatedBytes + 1023) / 1024 << " KiB\n";
  s << "  beam: " << (r.beamUsed ? (r.beamCut ? "used, cut states (result may not be optimal)"
                                              : "used, cut nothing (result is optimal)")
                                 : "off (exact search)")
    << "\n";
  s << std::fixed << std::setprecision(3) << "  time: order " << 1e3 * r.orderSeconds
    << " ms, search " << 1e3 * r.searchSeconds << " ms\n";
  s << "  step: cell, loops on boundary, states\n";
  for (std::size_t i = 0; i < r.cellOrder.size(); ++i)
  {
    s << "    " << i + 1 << ": " << r.cellOrder[i] << ", "
      << (i < r.boundaryLoops.size() ? r.boundaryLoops[i] : -1) << ", "
      << (i < r.states.size() ? r.states[i] : 0) << "\n";
  }
  s << std::defaultfloat << std::setprecision(10);
  for (const GenusOutcome& g : result.perGenus)
  {
    s << "  genus " << g.genus << ": ";
    if (g.reachable)
    {
      s << "best score " << g.score << "\n";
    }
    else
    {
      s << "unreachable\n";
    }
  }
  s << "  reachable genera (searched 0 to " << r.reachableSearchedUpTo
    << "): " << genus_list(r.reachableGenera) << "\n";
  return s.str();
}

} // namespace tcr
