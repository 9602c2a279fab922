// The arrangement of a cross-section set: box with margin, cells, arcs, loops; the selection
// input and the checks the tests and the CLI share.
#include "arrangement/cross_section_arrangement.h"

#include <nlohmann/json.hpp>

#include <map>

namespace tcr
{

bool build_arrangement(const CrossSectionSet& set, const ArrangementOptions& options,
  Arrangement& arrangement, std::string& error)
{
  arrangement = Arrangement();
  const Bounds b = set.bounds();
  if (!b.valid || !(b.diagonal() > 0.0))
  {
    error = "the set has no curves to arrange";
    return false;
  }
  // The box is labelled outside everywhere, so it must leave room around every curve.
  const double margin = std::max(options.margin, 1e-3) * b.diagonal();
  const Eigen::Vector3d lo = b.min.array() - margin, hi = b.max.array() + margin;
  PlaneArrangementOptions po;
  po.tolerance = options.tolerance;
  if (!build_plane_arrangement(lo, hi, set.planes, po, arrangement.cells, error))
  {
    return false;
  }
  return build_curve_arrangement(set, arrangement.cells, arrangement.curves, error);
}

void to_selection_problem(const Arrangement& arrangement, SelectionProblem& problem)
{
  problem = SelectionProblem();
  const CurveArrangement& ca = arrangement.curves;
  problem.vertexCount = static_cast<int>(ca.vertices.size());
  for (const Arc& a : ca.arcs)
  {
    SelectionArc s;
    s.vertex0 = a.vertex0;
    s.vertex1 = a.vertex1;
    problem.arcs.push_back(s);
  }
  problem.cells.resize(arrangement.cells.cells.size());
  for (std::size_t c = 0; c < problem.cells.size(); ++c)
  {
    SelectionCell& sc = problem.cells[c];
    for (const Loop& l : ca.cells[c].loops)
    {
      SelectionLoop sl;
      sl.arcs = l.arcs;
      sl.reversed = l.reversed;
      sc.loops.push_back(std::move(sl));
    }
    sc.neighbours = arrangement.cells.cells[c].neighbours;
  }
}

std::string check_arrangement(const CrossSectionSet& set, const Arrangement& arrangement)
{
  const PlaneArrangement& pa = arrangement.cells;
  const CurveArrangement& ca = arrangement.curves;
  const std::string pre = "arrangement of " + (set.source.empty() ? "the set" : set.source) + ": ";
  // Where each arc was seen: (cell, reversed).
  std::vector<std::vector<std::pair<int, bool>>> seen(ca.arcs.size());
  for (std::size_t c = 0; c < ca.cells.size(); ++c)
  {
    for (const Loop& l : ca.cells[c].loops)
    {
      if (l.arcs.empty() || l.arcs.size() != l.reversed.size())
      {
        return pre + "cell " + std::to_string(c) + " has an empty or malformed loop";
      }
      for (std::size_t i = 0; i < l.arcs.size(); ++i)
      {
        const Arc& a = ca.arcs[l.arcs[i]];
        const Arc& b = ca.arcs[l.arcs[(i + 1) % l.arcs.size()]];
        seen[l.arcs[i]].emplace_back(static_cast<int>(c), l.reversed[i]);
        if (a.closed() != (l.arcs.size() == 1 && a.closed()) || (a.closed() && l.arcs.size() != 1))
        {
          return pre + "cell " + std::to_string(c) + ": a closed arc shares a loop";
        }
        if (a.closed())
        {
          continue;
        }
        const int end = l.reversed[i] ? a.vertex0 : a.vertex1;
        const bool rb = l.reversed[(i + 1) % l.arcs.size()];
        const int start = rb ? b.vertex1 : b.vertex0;
        if (end != start)
        {
          return pre + "cell " + std::to_string(c) + ": a loop is not closed at arc " +
            std::to_string(l.arcs[i]);
        }
      }
    }
  }
  for (std::size_t a = 0; a < ca.arcs.size(); ++a)
  {
    const ArrangementFace& f = pa.faces[ca.arcs[a].face];
    if (seen[a].size() != 2 || seen[a][0].second == seen[a][1].second ||
      std::min(seen[a][0].first, seen[a][1].first) != std::min(f.cells[0], f.cells[1]) ||
      std::max(seen[a][0].first, seen[a][1].first) != std::max(f.cells[0], f.cells[1]))
    {
      return pre + "arc " + std::to_string(a) + " is not in exactly the two loops of its face's "
        "cells with opposite orientations";
    }
  }
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    const int n = static_cast<int>(set.curves[c].points.size());
    const std::vector<int>& arcs = ca.curveArcs[c];
    int segments = 0;
    for (std::size_t i = 0; i < arcs.size(); ++i)
    {
      const Arc& a = ca.arcs[arcs[i]];
      if (a.closed())
      {
        segments += static_cast<int>(a.points.size());
        continue;
      }
      segments += static_cast<int>(a.points.size()) - 1;
      const Arc& next = ca.arcs[arcs[(i + 1) % arcs.size()]];
      if (a.curveIndices.back() != next.curveIndices.front() || a.vertex1 != next.vertex0)
      {
        return pre + "the arcs of curve " + std::to_string(c + 1) + " do not follow each other";
      }
    }
    if (segments != n)
    {
      return pre + "the arcs of curve " + std::to_string(c + 1) + " cover " +
        std::to_string(segments) + " of its " + std::to_string(n) + " segments";
    }
  }
  return "";
}

std::string arrangement_summary_json(const Arrangement& arrangement)
{
  const PlaneArrangement& pa = arrangement.cells;
  const CurveArrangement& ca = arrangement.curves;
  nlohmann::json j;
  j["cells"] = pa.cells.size();
  j["faces"] = pa.faces.size();
  j["arcs"] = ca.arcs.size();
  j["vertices"] = ca.vertices.size();
  j["boxVolume"] = pa.box_volume();
  j["boxMin"] = { pa.boxMin.x(), pa.boxMin.y(), pa.boxMin.z() };
  j["boxMax"] = { pa.boxMax.x(), pa.boxMax.y(), pa.boxMax.z() };
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t c = 0; c < pa.cells.size(); ++c)
  {
    nlohmann::json cell;
    cell["id"] = c;
    cell["volume"] = pa.cells[c].volume;
    cell["faces"] = pa.cells[c].faces.size();
    cell["loops"] = ca.cells[c].loops.size();
    nlohmann::json perLoop = nlohmann::json::array();
    for (const Loop& l : ca.cells[c].loops)
    {
      perLoop.push_back(l.arcs.size());
    }
    cell["arcsPerLoop"] = perLoop;
    cells.push_back(std::move(cell));
  }
  j["cell"] = std::move(cells);
  return j.dump(2);
}

} // namespace tcr
