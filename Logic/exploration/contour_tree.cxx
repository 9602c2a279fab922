// Join tree: visit vertices from the highest down; each vertex v starts a superlevel component
// and merges with the components of its higher neighbours, recording for each merged component
// the edge (its lowest vertex -> v). The split tree is the same sweep upwards. Both are kept
// augmented (all vertices are nodes) so that the merge can peel one vertex at a time:
// an upper leaf of the join tree that is regular in the split tree is a leaf of the contour tree
// whose neighbour is its join-tree neighbour (and symmetrically for lower leaves); removing it
// from both trees (splicing it out of the one where it is regular) exposes the next leaves.
// Leaves are peeled in first-in first-out order from a queue filled in (value, index) order, so
// the result does not depend on anything but the input.
//
// Passes: build_adjacency, sweep_join_and_split_trees (the two sweeps), peel_contour_tree_leaves
// (the merge) and reduce_to_critical_arcs (the unaugmented tree of critical vertices).
#include "exploration/contour_tree.h"
#include "core/union_find.h"

#include <algorithm>
#include <deque>
#include <numeric>

namespace tcr
{
namespace
{


void erase_value(std::vector<int>& list, int value)
{
  auto it = std::find(list.begin(), list.end(), value);
  if (it != list.end())
  {
    list.erase(it);
  }
}

// One sweep: `order` from the first vertex visited to the last, rank[v] = position of v in it.
// Returns, per vertex, the vertex
// where its component (as last extended by it) merges into a later one (-1 for the last).
std::vector<int> sweep(const std::vector<int>& order, const std::vector<int>& rank,
  const std::vector<int>& offsets, const std::vector<int>& adjacency)
{
  const int n = static_cast<int>(order.size());
  std::vector<int> parent(n), last(n), merge(n, -1);
  std::iota(parent.begin(), parent.end(), 0);
  std::iota(last.begin(), last.end(), 0);
  for (int v : order)
  {
    for (int k = offsets[v]; k < offsets[v + 1]; ++k)
    {
      const int u = adjacency[k];
      if (rank[u] < rank[v]) // visited before v in this sweep
      {
        const int ru = find_root(parent, u);
        const int rv = find_root(parent, v);
        if (ru != rv)
        {
          merge[last[ru]] = v;
          parent[ru] = rv;
          last[rv] = v;
        }
      }
    }
  }
  return merge;
}

// Builds the compressed adjacency (offsets, adjacency) of the edge graph, rejecting edges that
// are not pairs of distinct vertices.
bool build_adjacency(int n, const std::vector<std::array<int, 2>>& edges,
  std::vector<int>& offsets, std::vector<int>& adjacency, std::string& message)
{
  offsets.assign(n + 1, 0);
  for (const auto& e : edges)
  {
    if (e[0] < 0 || e[1] < 0 || e[0] >= n || e[1] >= n || e[0] == e[1])
    {
      message = "edge (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
        ") is not a pair of distinct vertices";
      return false;
    }
    ++offsets[e[0] + 1];
    ++offsets[e[1] + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  adjacency.assign(offsets[n], 0);
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& e : edges)
    {
      adjacency[fill[e[0]]++] = e[1];
      adjacency[fill[e[1]]++] = e[0];
    }
  }
  return true;
}

// Orders the vertices by (value, index) and computes the augmented join and split trees; a
// graph with more than one component is rejected here, where it shows as several join roots.
bool sweep_join_and_split_trees(int n, const std::vector<double>& values,
  const std::vector<int>& offsets, const std::vector<int>& adjacency,
  std::vector<int>& ascending, ContourTree& tree, std::string& message)
{
  ascending.resize(n);
  std::iota(ascending.begin(), ascending.end(), 0);
  std::sort(ascending.begin(), ascending.end(),
    [&values](int a, int b) { return sos_below(values, a, b); });
  std::vector<int> rankUp(n), rankDown(n);
  for (int i = 0; i < n; ++i)
  {
    rankUp[ascending[i]] = i;
    rankDown[ascending[i]] = n - 1 - i;
  }
  std::vector<int> descending(ascending.rbegin(), ascending.rend());
  // Join tree: sweep down (rankDown = position from the top); split tree: sweep up.
  tree.joinDown = sweep(descending, rankDown, offsets, adjacency);
  tree.splitUp = sweep(ascending, rankUp, offsets, adjacency);
  int roots = 0;
  for (int v = 0; v < n; ++v)
  {
    roots += tree.joinDown[v] < 0 ? 1 : 0;
  }
  if (roots != 1)
  {
    message = "the graph has " + std::to_string(roots) + " connected components, not 1";
    return false;
  }
  return true;
}

// Merges the join and split trees into the augmented contour tree (tree.augmentedArcs) by
// peeling leaves in first-in first-out order.
bool peel_contour_tree_leaves(int n, const std::vector<int>& ascending, ContourTree& tree,
  std::string& message)
{
  // Merge. joinUp/splitDown are the children lists; joinDown/splitUp the parents (copies).
  std::vector<int> jDown = tree.joinDown, sUp = tree.splitUp;
  std::vector<std::vector<int>> jUp(n), sDown(n);
  for (int v : ascending)
  {
    if (jDown[v] >= 0)
    {
      jUp[jDown[v]].push_back(v);
    }
    if (sUp[v] >= 0)
    {
      sDown[sUp[v]].push_back(v);
    }
  }
  auto is_leaf = [&](int v)
  {
    return (jUp[v].empty() && sDown[v].size() == 1) || (sDown[v].empty() && jUp[v].size() == 1);
  };
  std::deque<int> queue;
  std::vector<char> queued(n, 0);
  for (int v : ascending)
  {
    if (is_leaf(v))
    {
      queue.push_back(v);
      queued[v] = 1;
    }
  }
  int remaining = n;
  tree.augmentedArcs.reserve(n > 0 ? n - 1 : 0);
  while (remaining > 1 && !queue.empty())
  {
    const int x = queue.front();
    queue.pop_front();
    int y;
    if (jUp[x].empty() && sDown[x].size() == 1)
    {
      y = jDown[x];
      tree.augmentedArcs.push_back({ y, x });
    }
    else
    {
      y = sUp[x];
      tree.augmentedArcs.push_back({ x, y });
    }
    // Remove x from the join tree (splicing its children onto its parent).
    if (jDown[x] >= 0)
    {
      erase_value(jUp[jDown[x]], x);
    }
    for (int c : jUp[x])
    {
      jDown[c] = jDown[x];
      if (jDown[x] >= 0)
      {
        jUp[jDown[x]].push_back(c);
      }
    }
    jUp[x].clear();
    // And from the split tree.
    if (sUp[x] >= 0)
    {
      erase_value(sDown[sUp[x]], x);
    }
    for (int c : sDown[x])
    {
      sUp[c] = sUp[x];
      if (sUp[x] >= 0)
      {
        sDown[sUp[x]].push_back(c);
      }
    }
    sDown[x].clear();
    --remaining;
    if (y >= 0 && !queued[y] && is_leaf(y))
    {
      queue.push_back(y);
      queued[y] = 1;
    }
  }
  if (remaining > 1)
  {
    message = "contour tree merge stalled with " + std::to_string(remaining) + " vertices left";
    return false;
  }
  return true;
}

// Reduces the augmented contour tree to its critical vertices (tree.nodes) and the arcs between
// them, recording which node or arc each vertex belongs to.
void reduce_to_critical_arcs(int n, const std::vector<double>& values,
  const std::vector<int>& ascending, ContourTree& tree)
{
  // Reduce: critical vertices are those not with exactly one arc up and one down.
  std::vector<std::vector<int>> up(n);
  std::vector<int> downCount(n, 0);
  for (const auto& a : tree.augmentedArcs)
  {
    up[a[0]].push_back(a[1]);
    ++downCount[a[1]];
  }
  tree.nodeOfVertex.assign(n, -1);
  tree.arcOfVertex.assign(n, -1);
  for (int v : ascending)
  {
    if (!(up[v].size() == 1 && downCount[v] == 1))
    {
      tree.nodeOfVertex[v] = static_cast<int>(tree.nodes.size());
      tree.nodes.push_back(v);
    }
  }
  for (int s : tree.nodes)
  {
    std::vector<int> ups = up[s];
    std::sort(ups.begin(), ups.end(), [&values](int a, int b) { return sos_below(values, a, b); });
    for (int next : ups)
    {
      ContourTreeArc arc;
      arc.lower = s;
      while (tree.nodeOfVertex[next] < 0)
      {
        arc.vertices.push_back(next);
        next = up[next][0];
      }
      arc.upper = next;
      const int id = static_cast<int>(tree.arcs.size());
      for (int v : arc.vertices)
      {
        tree.arcOfVertex[v] = id;
      }
      tree.arcs.push_back(std::move(arc));
    }
  }
}

} // namespace

bool contour_tree(int pointCount, const std::vector<std::array<int, 2>>& edges,
  const std::vector<double>& values, ContourTree& tree, std::string& message)
{
  tree = ContourTree();
  message.clear();
  const int n = pointCount;
  if (n <= 0 || static_cast<int>(values.size()) != n)
  {
    message = "need one value per vertex and at least one vertex";
    return false;
  }
  std::vector<int> offsets, adjacency;
  if (!build_adjacency(n, edges, offsets, adjacency, message))
  {
    return false;
  }
  std::vector<int> ascending;
  if (!sweep_join_and_split_trees(n, values, offsets, adjacency, ascending, tree, message))
  {
    return false;
  }
  if (!peel_contour_tree_leaves(n, ascending, tree, message))
  {
    return false;
  }
  reduce_to_critical_arcs(n, values, ascending, tree);
  return true;
}

} // namespace tcr
