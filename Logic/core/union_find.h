// Disjoint sets over 0..n-1 stored as a parent array: the one helper every kernel that groups
// things (components, contours, loops) shares.
#ifndef tcr_union_find_h
#define tcr_union_find_h

#include <vector>

namespace tcr
{

/// The representative of x's set, halving the path on the way (amortised near-constant time).
inline int find_root(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

} // namespace tcr

#endif
