// Hand-made and random selection problems (selection_problem.h) for the topology selection
// tests and benchmark, and a brute-force reference that tries every choice of tiles.
//
// Generators:
// - slab_stack: parallel planes, each with some closed curves; cell i lies between planes i-1
//   and i (cells 0 and #planes are the outer slabs). Every curve is one closed arc.
// - crossing_grid: the planes x = X_1..X_nx and z = Z_1..Z_nz, extruded along y, so every
//   crossing line is parallel to y. Each line carries 2k vertices (k random), each face a random
//   non-crossing perfect matching of the vertices on its boundary (its arcs) plus, sometimes, a
//   closed arc. Four arcs meet at every vertex and each cell's loops turn from face to face at
//   its corners: the combinatorics of real curves on crossing planes.
// - trefoil_slabs: a trefoil-knot tube cut by parallel planes (the paper's Fig. 10), with a
//   few candidates per slab built from the true pieces of tube.
#ifndef toporecon_selection_test_problems_h
#define toporecon_selection_test_problems_h

#include "core/selection_problem.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace tcr_test
{

/// Loop index in a slab_stack cell of curve `curve` on plane `plane` (the cell's lower plane's
/// curves come first).
struct SlabStack
{
  tcr::SelectionProblem problem;
  std::vector<int> curvesPerPlane;
  // arcOf[plane][curve]
  std::vector<std::vector<int>> arcOf;
  int loop(int cell, int plane, int curve) const
  {
    return plane == cell - 1 ? curve : (cell >= 1 ? curvesPerPlane[cell - 1] : 0) + curve;
  }
};

inline SlabStack slab_stack(const std::vector<int>& curvesPerPlane)
{
  SlabStack s;
  s.curvesPerPlane = curvesPerPlane;
  const int planes = static_cast<int>(curvesPerPlane.size());
  s.arcOf.resize(planes);
  for (int p = 0; p < planes; ++p)
  {
    for (int c = 0; c < curvesPerPlane[p]; ++c)
    {
      s.arcOf[p].push_back(static_cast<int>(s.problem.arcs.size()));
      s.problem.arcs.push_back(tcr::SelectionArc());
    }
  }
  s.problem.cells.resize(planes + 1);
  for (int cell = 0; cell <= planes; ++cell)
  {
    tcr::SelectionCell& c = s.problem.cells[cell];
    for (int p : { cell - 1, cell })
    {
      if (p < 0 || p >= planes)
      {
        continue;
      }
      for (int a : s.arcOf[p])
      {
        c.loops.push_back({ { a }, {} });
      }
    }
    if (cell > 0)
    {
      c.neighbours.push_back(cell - 1);
    }
    if (cell < planes)
    {
      c.neighbours.push_back(cell + 1);
    }
  }
  return s;
}

inline tcr::TileCandidate tile(
  std::vector<std::vector<int>> groups, double score, std::vector<int> genus = {})
{
  tcr::TileCandidate t;
  t.groups = std::move(groups);
  t.score = score;
  t.genus = std::move(genus);
  return t;
}

// Random non-crossing perfect matching of points[lo, hi) taken in circular order.
inline void random_noncrossing_matching(const std::vector<int>& points, int lo, int hi,
  std::mt19937& rng, std::vector<std::pair<int, int>>& chords)
{
  if (hi - lo < 2)
  {
    return;
  }
  const int options = (hi - lo) / 2;
  const int pick = std::uniform_int_distribution<int>(0, options - 1)(rng);
  const int partner = lo + 1 + 2 * pick;
  chords.emplace_back(points[lo], points[partner]);
  random_noncrossing_matching(points, lo + 1, partner, rng, chords);
  random_noncrossing_matching(points, partner + 1, hi, rng, chords);
}

struct CrossingGrid
{
  tcr::SelectionProblem problem;
  int nx = 0, nz = 0;
  int cell(int i, int j) const { return j * (nx + 1) + i; }
};

/// Builds the loops of each cell from the arcs on its boundary: at each vertex the cell holds
/// exactly two arcs (one per face meeting at the line), and the loop turns from one to the other.
inline void loops_from_cell_arcs(tcr::SelectionProblem& problem,
  const std::vector<std::vector<int>>& cellArcs)
{
  for (std::size_t c = 0; c < cellArcs.size(); ++c)
  {
    std::map<int, std::vector<int>> arcsAtVertex;
    for (int a : cellArcs[c])
    {
      const tcr::SelectionArc& arc = problem.arcs[a];
      if (!arc.closed())
      {
        arcsAtVertex[arc.vertex0].push_back(a);
        arcsAtVertex[arc.vertex1].push_back(a);
      }
    }
    std::vector<char> used(problem.arcs.size(), 0);
    for (int a : cellArcs[c])
    {
      if (used[a])
      {
        continue;
      }
      tcr::SelectionLoop loop;
      if (problem.arcs[a].closed())
      {
        loop.arcs.push_back(a);
        used[a] = 1;
        problem.cells[c].loops.push_back(loop);
        continue;
      }
      int cur = a;
      int vertex = problem.arcs[a].vertex1;
      while (!used[cur])
      {
        used[cur] = 1;
        loop.arcs.push_back(cur);
        const std::vector<int>& at = arcsAtVertex[vertex];
        const int next = at[0] == cur ? at[1] : at[0];
        const tcr::SelectionArc& na = problem.arcs[next];
        vertex = na.vertex0 == vertex ? na.vertex1 : na.vertex0;
        cur = next;
      }
      problem.cells[c].loops.push_back(loop);
    }
  }
}

inline CrossingGrid crossing_grid(
  int nx, int nz, std::mt19937& rng, int maxPairsPerLine, double closedArcProbability)
{
  CrossingGrid g;
  g.nx = nx;
  g.nz = nz;
  tcr::SelectionProblem& p = g.problem;
  const int cols = nx + 1, rows = nz + 1;
  p.cells.resize(cols * rows);
  // Vertices of line (i, j), 1 <= i <= nx, 1 <= j <= nz, in increasing y.
  std::vector<std::vector<std::vector<int>>> line(
    nx + 2, std::vector<std::vector<int>>(nz + 2));
  std::uniform_int_distribution<int> pairs(0, maxPairsPerLine);
  for (int i = 1; i <= nx; ++i)
  {
    for (int j = 1; j <= nz; ++j)
    {
      const int k = pairs(rng);
      for (int v = 0; v < 2 * k; ++v)
      {
        line[i][j].push_back(p.vertexCount++);
      }
    }
  }
  std::vector<std::vector<int>> cellArcs(p.cells.size());
  std::bernoulli_distribution closedArc(closedArcProbability);
  auto add_face = [&](const std::vector<int>& a, const std::vector<int>& b, int c0, int c1) {
    // Around the face: line a with y increasing, then line b with y decreasing.
    std::vector<int> circle = a;
    circle.insert(circle.end(), b.rbegin(), b.rend());
    std::vector<std::pair<int, int>> chords;
    random_noncrossing_matching(circle, 0, static_cast<int>(circle.size()), rng, chords);
    for (const auto& chord : chords)
    {
      cellArcs[c0].push_back(static_cast<int>(p.arcs.size()));
      cellArcs[c1].push_back(static_cast<int>(p.arcs.size()));
      p.arcs.push_back({ chord.first, chord.second });
    }
    if (closedArc(rng))
    {
      cellArcs[c0].push_back(static_cast<int>(p.arcs.size()));
      cellArcs[c1].push_back(static_cast<int>(p.arcs.size()));
      p.arcs.push_back(tcr::SelectionArc());
    }
    p.cells[c0].neighbours.push_back(c1);
    p.cells[c1].neighbours.push_back(c0);
  };
  const std::vector<int> none;
  for (int i = 1; i <= nx; ++i)
  {
    for (int j = 0; j <= nz; ++j) // face of plane X_i in row j
    {
      add_face(j >= 1 ? line[i][j] : none, j + 1 <= nz ? line[i][j + 1] : none,
        g.cell(i - 1, j), g.cell(i, j));
    }
  }
  for (int j = 1; j <= nz; ++j)
  {
    for (int i = 0; i <= nx; ++i) // face of plane Z_j in column i
    {
      add_face(i >= 1 ? line[i][j] : none, i + 1 <= nx ? line[i + 1][j] : none,
        g.cell(i, j - 1), g.cell(i, j));
    }
  }
  loops_from_cell_arcs(p, cellArcs);
  return g;
}

/// Gives each cell with loops `count` random candidates: random partitions of its loops, each
/// group of genus 1 with probability `handleProbability`, scores uniform in [-5, 0].
inline void random_candidates(
  tcr::SelectionProblem& p, std::mt19937& rng, int maxCount, double handleProbability)
{
  std::uniform_real_distribution<double> score(-5.0, 0.0);
  std::bernoulli_distribution handle(handleProbability);
  for (tcr::SelectionCell& cell : p.cells)
  {
    const int k = static_cast<int>(cell.loops.size());
    cell.candidates.clear();
    if (k == 0)
    {
      continue;
    }
    const int count = std::uniform_int_distribution<int>(1, maxCount)(rng);
    for (int t = 0; t < count; ++t)
    {
      std::vector<int> label(k);
      std::uniform_int_distribution<int> pick(0, k - 1);
      std::map<int, int> compact;
      tcr::TileCandidate cand;
      for (int l = 0; l < k; ++l)
      {
        const int raw = pick(rng);
        auto it = compact.emplace(raw, static_cast<int>(compact.size())).first;
        if (it->second == static_cast<int>(cand.groups.size()))
        {
          cand.groups.emplace_back();
          cand.genus.push_back(handle(rng) ? 1 : 0);
        }
        cand.groups[it->second].push_back(l);
      }
      cand.score = score(rng);
      cell.candidates.push_back(cand);
    }
  }
}

struct BruteForceBest
{
  double score = -std::numeric_limits<double>::infinity();
  std::vector<int> chosen;
};

/// Best one-component selection of every genus, by trying every choice (evaluate_tiling).
inline std::map<int, BruteForceBest> brute_force_best_per_genus(const tcr::SelectionProblem& p)
{
  std::map<int, BruteForceBest> best;
  const int n = static_cast<int>(p.cells.size());
  std::vector<int> chosen(n), radix(n);
  for (int c = 0; c < n; ++c)
  {
    radix[c] = std::max<int>(1, static_cast<int>(p.cells[c].candidates.size()));
    chosen[c] = p.cells[c].candidates.empty() ? -1 : 0;
  }
  std::vector<int> genus;
  std::string message;
  for (;;)
  {
    if (tcr::evaluate_tiling(p, chosen, genus, message) && genus.size() == 1)
    {
      double score = 0.0;
      for (int c = 0; c < n; ++c)
      {
        score += chosen[c] >= 0 ? p.cells[c].candidates[chosen[c]].score : 0.0;
      }
      BruteForceBest& b = best[genus[0]];
      if (score > b.score)
      {
        b.score = score;
        b.chosen = chosen;
      }
    }
    int c = 0;
    for (; c < n; ++c)
    {
      if (chosen[c] < 0)
      {
        continue;
      }
      if (++chosen[c] < radix[c])
      {
        break;
      }
      chosen[c] = 0;
    }
    if (c == n)
    {
      break;
    }
  }
  return best;
}

inline double selection_score(const tcr::SelectionProblem& p, const std::vector<int>& chosen)
{
  double s = 0.0;
  for (std::size_t c = 0; c < chosen.size(); ++c)
  {
    s += chosen[c] >= 0 ? p.cells[c].candidates[chosen[c]].score : 0.0;
  }
  return s;
}

/// A trefoil-knot tube cut by `planes` parallel planes, modelled combinatorially: the (2,3)
/// torus knot (2 + cos 3t)(cos 2t, sin 2t) + (0, 0, sin 3t) with height x + 0.3 z (two maxima,
/// so up to 4 circles a plane and 8 loops a slab, as in the paper's Fig. 10). A thin tube
/// crosses each plane in one circle per crossing; in each slab the knot's pieces between
/// consecutive crossings connect pairs of circles. Candidates per slab: the true pieces (best),
/// every circle capped, each piece cut into two caps, each pair of pieces merged, and all
/// pieces merged, with deterministic pseudo-random score offsets.
/// The true pieces are candidate 0 of every cell.
inline tcr::SelectionProblem trefoil_slabs(int planes, int* maxLoopsPerCell = nullptr)
{
  const int samples = 4000;
  std::vector<double> h(samples);
  for (int i = 0; i < samples; ++i)
  {
    const double t = 2.0 * M_PI * i / samples;
    h[i] = (2.0 + std::cos(3 * t)) * std::cos(2 * t) + 0.3 * std::sin(3 * t);
  }
  const double lo = *std::min_element(h.begin(), h.end());
  const double hi = *std::max_element(h.begin(), h.end());
  std::vector<double> level(planes);
  for (int k = 0; k < planes; ++k)
  {
    level[k] = lo + (k + 0.5) * (hi - lo) / planes;
  }
  // Crossings in curve order (within one sample segment, in the order the curve meets the
  // planes), each with its plane and the slab the curve enters after it.
  std::vector<int> crossingPlane, slabAfter;
  for (int i = 0; i < samples; ++i)
  {
    const double a = h[i], b = h[(i + 1) % samples];
    for (int j = 0; j < planes; ++j)
    {
      const int k = b > a ? j : planes - 1 - j;
      if ((a - level[k]) * (b - level[k]) < 0)
      {
        crossingPlane.push_back(k);
        slabAfter.push_back(b > a ? k + 1 : k);
      }
    }
  }
  tcr::SelectionProblem p;
  p.cells.resize(planes + 1);
  const int nc = static_cast<int>(crossingPlane.size());
  // One closed arc per crossing circle, a loop in both slabs around its plane.
  std::vector<std::vector<int>> loopInCell(nc, std::vector<int>(2, -1));
  for (int x = 0; x < nc; ++x)
  {
    p.arcs.push_back(tcr::SelectionArc());
    for (int side = 0; side < 2; ++side)
    {
      tcr::SelectionCell& cell = p.cells[crossingPlane[x] + side];
      loopInCell[x][side] = static_cast<int>(cell.loops.size());
      cell.loops.push_back({ { x }, {} });
    }
  }
  // Pieces: between crossing x and the next one the curve stays in slab slabAfter[x].
  std::vector<std::vector<std::vector<int>>> pieces(planes + 1);
  for (int x = 0; x < nc; ++x)
  {
    const int y = (x + 1) % nc;
    const int slab = slabAfter[x];
    auto loop_of = [&](int crossing) {
      return loopInCell[crossing][crossingPlane[crossing] == slab ? 0 : 1];
    };
    pieces[slab].push_back({ loop_of(x), loop_of(y) });
  }
  std::mt19937 rng(1234 + planes);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int maxLoops = 0;
  for (int c = 0; c <= planes; ++c)
  {
    tcr::SelectionCell& cell = p.cells[c];
    maxLoops = std::max(maxLoops, static_cast<int>(cell.loops.size()));
    if (c > 0)
    {
      cell.neighbours.push_back(c - 1);
    }
    if (c < planes)
    {
      cell.neighbours.push_back(c + 1);
    }
    const auto& pc = pieces[c];
    const int np = static_cast<int>(pc.size());
    cell.candidates.push_back({ pc, {}, -1.0 - 0.1 * u(rng) });
    std::vector<std::vector<int>> caps;
    for (std::size_t l = 0; l < cell.loops.size(); ++l)
    {
      caps.push_back({ static_cast<int>(l) });
    }
    if (np > 1)
    {
      cell.candidates.push_back({ caps, {}, -1.0 - 0.5 * caps.size() - 0.3 * u(rng) });
    }
    for (int a = 0; a < np; ++a)
    {
      std::vector<std::vector<int>> g;
      for (int b = 0; b < np; ++b)
      {
        if (b == a)
        {
          g.push_back({ pc[b][0] });
          g.push_back({ pc[b][1] });
        }
        else
        {
          g.push_back(pc[b]);
        }
      }
      cell.candidates.push_back({ g, {}, -2.0 - 0.3 * u(rng) });
    }
    for (int a = 0; a < np; ++a)
    {
      for (int b = a + 1; b < np; ++b)
      {
        std::vector<std::vector<int>> g;
        g.push_back({ pc[a][0], pc[a][1], pc[b][0], pc[b][1] });
        for (int d = 0; d < np; ++d)
        {
          if (d != a && d != b)
          {
            g.push_back(pc[d]);
          }
        }
        cell.candidates.push_back({ g, {}, -2.5 - 0.3 * u(rng) });
      }
    }
    if (np > 2)
    {
      std::vector<int> all;
      for (const auto& piece : pc)
      {
        all.insert(all.end(), piece.begin(), piece.end());
      }
      cell.candidates.push_back({ { all }, {}, -3.5 - 0.3 * u(rng) });
    }
  }
  if (maxLoopsPerCell)
  {
    *maxLoopsPerCell = maxLoops;
  }
  return p;
}

} // namespace tcr_test

#endif
