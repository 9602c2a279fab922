// Local repair of a fairing step, see intersection_repair.h.
#include "surfacing/intersection_repair.h"
#include "surfacing/intersection_tester.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace tcr
{

namespace
{
struct Defects
{
  std::vector<int> squashed;                // triangles squashed (or non-finite) by the step
  std::vector<std::pair<int, int>> pairList; // every intersecting pair of `after`, sorted
  bool checked = true;                      // false when the intersection test could not run
  // From classify(): the triangles taking part in a defect (increasing, unique), and how many
  // defects (squashed triangles and pairs `before` did not have).
  std::vector<int> triangles;
  int count = 0;
  int pairs = 0; // all intersecting pairs, allowed ones included
};

Eigen::Vector3d triangle_normal(const std::array<int, 3>& t, const std::vector<Eigen::Vector3d>& p)
{
  return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
}

// The squashed triangles and the intersecting pairs of `after`: all of them on the first test,
// then only what the round's moved triangles can have changed.
Defects test_step(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<Eigen::Vector3d>& before,
  const std::vector<Eigen::Vector3d>& after,
  double meanArea,
  const IntersectionRepairOptions& options,
  IntersectionTester& tester,
  const std::vector<int>* moved,
  const TrianglePairs& previous)
{
  Defects d;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Eigen::Vector3d n0 = triangle_normal(triangles[t], before);
    const Eigen::Vector3d n1 = triangle_normal(triangles[t], after);
    const double a0 = n0.norm();
    const double a1 = n1.norm();
    const bool squashed = a1 < options.minAreaFraction * std::min(a0, 2.0 * meanArea) &&
      !(a0 < options.minAreaFraction * 2.0 * meanArea);
    if (squashed || !n1.allFinite())
    {
      d.squashed.push_back(static_cast<int>(t));
    }
  }
  d.checked = moved ? tester.set_points(after) : tester.build(after, triangles);
  if (d.checked)
  {
    if (moved)
    {
      tester.pairs_after_move(*moved, previous, d.pairList);
    }
    else
    {
      tester.all_pairs(d.pairList);
    }
  }
  d.pairs = static_cast<int>(d.pairList.size());
  return d;
}

// Fills d.triangles and d.count with the defects `before` did not have: a pair is allowed when
// its two triangles intersected before the step too (tested on `before`, among the pairs'
// triangles only).
void classify(Defects& d, const IntersectionTester* before)
{
  TrianglePairs allowed;
  if (before && !d.pairList.empty())
  {
    std::vector<int> range;
    for (const std::pair<int, int>& pair : d.pairList)
    {
      range.push_back(pair.first);
      range.push_back(pair.second);
    }
    before->pairs_within(range, allowed);
  }
  std::vector<int> found = d.squashed;
  d.count = static_cast<int>(d.squashed.size());
  for (const std::pair<int, int>& pair : d.pairList)
  {
    if (!std::binary_search(allowed.begin(), allowed.end(), pair))
    {
      found.push_back(pair.first);
      found.push_back(pair.second);
      ++d.count;
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  d.triangles = std::move(found);
}
} // namespace

void repair_step_defects(const std::vector<std::array<int, 3>>& triangles,
  const std::vector<Eigen::Vector3d>& before,
  std::vector<Eigen::Vector3d>& after,
  const IntersectionRepairOptions& options,
  IntersectionRepairReport& report,
  const std::vector<std::pair<int, int>>* beforePairs)
{
  report = IntersectionRepairReport();
  const std::size_t nv = after.size();
  double areaSum = 0.0;
  for (const std::array<int, 3>& t : triangles)
  {
    areaSum += 0.5 * triangle_normal(t, before).norm();
  }
  const double meanArea = triangles.empty() ? 0.0 : areaSum / static_cast<double>(triangles.size());

  // Cheap exit first: most steps make no defect at all, and then before's pairs are not needed.
  // With before's pairs known, a step that moved under a quarter of the triangles is tested
  // where it moved only.
  IntersectionTester tester;
  std::vector<int> stepMoved;
  for (std::size_t t = 0; beforePairs && t < triangles.size(); ++t)
  {
    const std::array<int, 3>& tri = triangles[t];
    if (after[tri[0]] != before[tri[0]] || after[tri[1]] != before[tri[1]] || after[tri[2]] != before[tri[2]])
    {
      stepMoved.push_back(static_cast<int>(t));
    }
  }
  const bool local = beforePairs && 4 * stepMoved.size() < triangles.size() && tester.build(after, triangles);
  Defects defects = local
    ? test_step(triangles, before, after, meanArea, options, tester, &stepMoved, *beforePairs)
    : test_step(triangles, before, after, meanArea, options, tester, nullptr, {});
  classify(defects, nullptr);
  report.checked = defects.checked;
  report.pairsAfter = defects.pairs;
  report.pairs = defects.pairList;
  if (defects.triangles.empty())
  {
    return;
  }
  IntersectionTester old;
  const IntersectionTester* allowed = old.build(before, triangles) ? &old : nullptr;
  classify(defects, allowed); // `after` is unchanged: its pairs are known already
  report.defects = defects.count;
  report.pairsAfter = defects.pairs;
  report.pairs = defects.pairList;
  if (defects.triangles.empty())
  {
    return;
  }

  // Vertex rings, for growing a neighbourhood.
  std::vector<std::vector<int>> neighbours(nv);
  for (const std::array<int, 3>& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  std::vector<std::vector<int>> trianglesOf(nv);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (const int v : triangles[t])
    {
      trianglesOf[v].push_back(static_cast<int>(t));
    }
  }
  const std::vector<Eigen::Vector3d> stepped = after;
  std::vector<double> keep(nv, 1.0); // fraction of the step each vertex keeps
  int round = 0;
  bool undoneAll = false;
  while (!defects.triangles.empty())
  {
    std::set<int> region;
    for (int t : defects.triangles)
    {
      region.insert(triangles[t].begin(), triangles[t].end());
    }
    for (int r = 0; r < options.ring; ++r)
    {
      const std::vector<int> current(region.begin(), region.end());
      for (int v : current)
      {
        region.insert(neighbours[v].begin(), neighbours[v].end());
      }
    }
    // Damping rounds halve the region's moves; after them, the region goes back fully. A vertex
    // that already went back stays back, so every full round adds a vertex or ends the defects.
    const bool full = round >= options.dampingRounds;
    std::vector<int> moved;
    for (int v : region)
    {
      keep[v] = full ? 0.0 : std::min(keep[v], std::ldexp(1.0, -(round + 1)));
      const Eigen::Vector3d p = before[v] + keep[v] * (stepped[v] - before[v]);
      if (p != after[v])
      {
        after[v] = p;
        moved.insert(moved.end(), trianglesOf[v].begin(), trianglesOf[v].end());
      }
    }
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    ++round;
    const TrianglePairs previous = std::move(defects.pairList);
    defects = test_step(triangles, before, after, meanArea, options, tester, &moved, previous);
    classify(defects, allowed);
    if (!defects.checked)
    {
      // Without the exact test nothing can be trusted: undo the whole step.
      after = before;
      std::fill(keep.begin(), keep.end(), 0.0);
      undoneAll = true;
      break;
    }
    if (round > 64 + options.dampingRounds && !defects.triangles.empty())
    {
      // Unreachable in exact arithmetic (see the header); a guard against a loop all the same.
      after = before;
      std::fill(keep.begin(), keep.end(), 0.0);
      undoneAll = true;
      break;
    }
  }
  report.rounds = round;
  report.pairs.clear();
  if (undoneAll && allowed)
  {
    allowed->all_pairs(report.pairs);
  }
  else if (undoneAll)
  {
    report.checked = false; // `before` could not be tested: its pairs are not known
  }
  else if (!undoneAll)
  {
    report.pairs = defects.pairList;
  }
  report.pairsAfter = static_cast<int>(report.pairs.size());
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (keep[v] < 1.0 && stepped[v] != before[v])
    {
      ++report.verticesDamped;
      report.verticesReverted += keep[v] == 0.0 ? 1 : 0;
    }
  }
}

} // namespace tcr
