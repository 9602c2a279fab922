// One 64-bit key per undirected edge of a mesh whose vertices are numbered 0..2^32-1: the
// smaller index in the high half, so that sorting keys sorts edges by (smaller, larger).
#ifndef tcr_edge_key_h
#define tcr_edge_key_h

#include <algorithm>
#include <cstdint>

namespace tcr
{

inline std::uint64_t edge_key(int a, int b)
{
  const std::uint32_t lo = static_cast<std::uint32_t>(std::min(a, b));
  const std::uint32_t hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

} // namespace tcr

#endif
