// Dancing links, as in Knuth's paper: a toroidal doubly linked list of the 1s of the 0/1 matrix,
// one header per item. Covering an item unlinks it from the header list and unlinks every row
// through it from the other items' columns; uncovering undoes this in exact reverse order, which
// is what makes the links "dance" without any allocation during the search.
//
// Secondary items have headers that are not in the header list, so they are never chosen but
// are still covered when a row using them is taken (at most once). The recursion is written with
// an explicit stack so that deep searches cannot overflow the call stack.
//
// Passes: check_rows, build_links, search_exact_covers.
#include "exploration/exact_cover.h"

#include <algorithm>
#include <limits>

namespace tcr
{
namespace
{

struct Links
{
  // Node 0 is the root; nodes 1..itemCount are item headers; then one node per 1 in the matrix.
  std::vector<int> left, right, up, down, column, row, size;
  std::size_t updates = 0;

  void cover(int c)
  {
    right[left[c]] = right[c];
    left[right[c]] = left[c];
    for (int i = down[c]; i != c; i = down[i])
    {
      for (int j = right[i]; j != i; j = right[j])
      {
        up[down[j]] = up[j];
        down[up[j]] = down[j];
        --size[column[j]];
        ++updates;
      }
    }
  }

  void uncover(int c)
  {
    for (int i = up[c]; i != c; i = up[i])
    {
      for (int j = left[i]; j != i; j = left[j])
      {
        ++size[column[j]];
        up[down[j]] = j;
        down[up[j]] = j;
      }
    }
    right[left[c]] = c;
    left[right[c]] = c;
  }
};

// Checks that every row lists items in range without repeats, and counts the 1s of the matrix
// (ones) so that the links can be allocated once.
bool check_rows(const std::vector<std::vector<int>>& rows, int itemCount, std::size_t& ones,
  ExactCoverReport& report)
{
  ones = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    std::vector<int> sorted = rows[r];
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k)
    {
      if (sorted[k] < 0 || sorted[k] >= itemCount)
      {
        report.message = "row " + std::to_string(r) + " has item " + std::to_string(sorted[k]) +
          " outside [0, " + std::to_string(itemCount) + ")";
        return false;
      }
      if (k > 0 && sorted[k] == sorted[k - 1])
      {
        report.message =
          "row " + std::to_string(r) + " repeats item " + std::to_string(sorted[k]);
        return false;
      }
    }
    ones += sorted.size();
  }
  return true;
}

// Builds the toroidal lists of the matrix: item headers (only primary ones in the root's list)
// and one node per 1, rows linked left-right in their given order, columns top-down by row.
void build_links(int primaryCount, int itemCount, std::size_t ones,
  const std::vector<std::vector<int>>& rows, Links& L)
{
  const std::size_t nodes = 1 + itemCount + ones;
  L.left.resize(nodes);
  L.right.resize(nodes);
  L.up.resize(nodes);
  L.down.resize(nodes);
  L.column.resize(nodes);
  L.row.assign(nodes, -1);
  L.size.assign(itemCount + 1, 0);
  for (int c = 0; c <= itemCount; ++c)
  {
    L.up[c] = L.down[c] = c;
    L.column[c] = c;
    L.left[c] = L.right[c] = c;
  }
  // Only primary headers join the root's list.
  for (int c = 1; c <= primaryCount; ++c)
  {
    L.left[c] = c - 1;
    L.right[c - 1] = c;
  }
  L.right[primaryCount] = 0;
  L.left[0] = primaryCount;
  int next = itemCount + 1;
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    int first = -1;
    for (int item : rows[r])
    {
      const int c = item + 1;
      const int n = next++;
      L.column[n] = c;
      L.row[n] = static_cast<int>(r);
      L.up[n] = L.up[c];
      L.down[n] = c;
      L.down[L.up[c]] = n;
      L.up[c] = n;
      ++L.size[c];
      if (first < 0)
      {
        first = n;
        L.left[n] = L.right[n] = n;
      }
      else
      {
        L.left[n] = L.left[first];
        L.right[n] = first;
        L.right[L.left[first]] = n;
        L.left[first] = n;
      }
    }
  }
}

// Knuth's Algorithm X on the links, delivering every exact cover to onSolution until the search
// is exhausted, capped or cancelled (report.solutions, report.capped, report.cancelled).
void search_exact_covers(Links& L, const ExactCoverOptions& options,
  const std::function<bool(const std::vector<int>&)>& onSolution, ExactCoverReport& report)
{
  // Explicit-stack Algorithm X: chosen[k] is the node of the row taken at depth k.
  std::vector<int> chosen;
  std::vector<int> columnAt;
  std::vector<int> solution;
  bool stop = false;
  auto choose_column = [&L]() -> int
  {
    int best = -1;
    int bestSize = std::numeric_limits<int>::max();
    for (int c = L.right[0]; c != 0; c = L.right[c])
    {
      if (L.size[c] < bestSize) // strict: ties keep the lowest index
      {
        best = c;
        bestSize = L.size[c];
      }
    }
    return best;
  };
  auto take_row = [&L](int r)
  {
    for (int j = L.right[r]; j != r; j = L.right[j])
    {
      L.cover(L.column[j]);
    }
  };
  auto drop_row = [&L](int r)
  {
    for (int j = L.left[r]; j != r; j = L.left[j])
    {
      L.uncover(L.column[j]);
    }
  };

  bool descend = true;
  while (!stop)
  {
    if (descend)
    {
      if (L.right[0] == 0)
      {
        if (options.maxSolutions > 0 && report.solutions >= options.maxSolutions)
        {
          // One solution beyond the cap exists, so the cap really cut the enumeration.
          report.capped = true;
          stop = true;
          break;
        }
        solution.clear();
        for (int n : chosen)
        {
          solution.push_back(L.row[n]);
        }
        std::sort(solution.begin(), solution.end());
        ++report.solutions;
        if (!onSolution(solution))
        {
          report.cancelled = true;
          stop = true;
          break;
        }
        descend = false;
        continue;
      }
      const int c = choose_column();
      L.cover(c);
      columnAt.push_back(c);
      const int r = L.down[c];
      if (r == c)
      {
        // Dead end: no row covers c.
        L.uncover(c);
        columnAt.pop_back();
        descend = false;
        continue;
      }
      chosen.push_back(r);
      take_row(r);
      continue;
    }
    // Backtrack: advance the row at the deepest level, or pop it.
    if (chosen.empty())
    {
      break;
    }
    const int r = chosen.back();
    const int c = columnAt.back();
    drop_row(r);
    const int r2 = L.down[r];
    if (r2 != c)
    {
      chosen.back() = r2;
      take_row(r2);
      descend = true;
    }
    else
    {
      chosen.pop_back();
      columnAt.pop_back();
      L.uncover(c);
    }
  }
}

} // namespace

bool exact_cover(int primaryCount, const std::vector<std::vector<int>>& rows,
  const ExactCoverOptions& options,
  const std::function<bool(const std::vector<int>&)>& onSolution, ExactCoverReport& report)
{
  report = ExactCoverReport();
  const int secondaryCount = std::max(0, options.secondaryCount);
  const int itemCount = std::max(0, primaryCount) + secondaryCount;
  if (primaryCount < 0)
  {
    report.message = "negative item count";
    return false;
  }
  std::size_t ones = 0;
  if (!check_rows(rows, itemCount, ones, report))
  {
    return false;
  }

  Links L;
  build_links(primaryCount, itemCount, ones, rows, L);
  search_exact_covers(L, options, onSolution, report);
  report.updates = L.updates;
  return true;
}

bool exact_cover(int primaryCount, const std::vector<std::vector<int>>& rows,
  const ExactCoverOptions& options, std::vector<std::vector<int>>& solutions,
  ExactCoverReport& report)
{
  solutions.clear();
  return exact_cover(primaryCount, rows, options,
    [&solutions](const std::vector<int>& s)
    {
      solutions.push_back(s);
      return true;
    },
    report);
}

} // namespace tcr
