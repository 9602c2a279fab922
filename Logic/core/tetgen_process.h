// TetGen behind a process boundary (cell_mesh.h runs every cell's TetGen through this).
//
// Debian's libtet throws on the errors it detects, but it can also fail an assertion,
// segfault or loop forever on a degenerate cell. A separate process turns each of those into
// an error for one cell; the CPU-time limit (RLIMIT_CPU) turns a loop into a timeout that does
// not depend on the machine's load.
//
// The child is the small helper executable `toporecon-helper` (tetgen_helper_main), started
// with posix_spawn and fed through pipes. fork() alone would copy the calling process with
// every other thread's locks as they were at that moment (a VTK or Qt worker, Python, an
// allocator under AddressSanitizer): the child could wait forever on a lock nobody will
// release. A freshly started executable inherits none of that. Where the helper cannot be
// found (a program that links the library but does not ship the helper), the child is a
// fork()ed copy that only computes, writes the pipe and _exit()s, as before.
//
// The helper is looked for, in order: $TOPORECON_HELPER (an empty value forces the
// fork), next to the library, in ../bin from the library's folder (the build tree and an
// install), next to the running executable.
// Kernel header: no VTK, no CGAL.
#ifndef tcr_tetgen_process_h
#define tcr_tetgen_process_h

#include "vtkTopoReconLogicModule.h"

#include <array>
#include <string>
#include <vector>

// 1 in an AddressSanitizer build, where the children get no address-space limit (ASan reserves
// terabytes for its shadow memory). gcc defines __SANITIZE_ADDRESS__; clang 14 does not, it
// only answers __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define TCR_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TCR_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef TCR_ADDRESS_SANITIZER
#define TCR_ADDRESS_SANITIZER 0
#endif

namespace tcr
{

/// The raw TetGen result.
struct TetGenOutput
{
  std::vector<double> points; // 3 per point
  std::vector<int> tets;      // 4 per tetrahedron
};

/// Runs TetGen in this process on the closed triangulated surface (points, triangles) with the
/// command-line `switches`; returns "" or the failure. Not thread safe (TetGen has globals):
/// the caller serialises calls.
VTKTOPORECONLOGIC_EXPORT std::string run_tetgen(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::string& switches,
  TetGenOutput& out);

/// Runs TetGen in a child process limited to `cpuSeconds` of CPU time (and 8 GB of address
/// space), waiting at most `wallSeconds`; returns "" or the failure ("... of CPU time",
/// "TetGen crashed (signal N)", "... of wall time", or TetGen's own error). Thread safe.
/// `useHelper` false forks even where the helper exists (for tests).
VTKTOPORECONLOGIC_EXPORT std::string run_tetgen_isolated(
  const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::string& switches,
  double cpuSeconds, double wallSeconds, TetGenOutput& out, bool useHelper = true);

/// The helper executable's path, or "" when the fork is used (see the header comment).
VTKTOPORECONLOGIC_EXPORT const std::string& helper_path();

/// The helper's main(): reads one request from standard input, runs TetGen under the limits
/// given in the request and writes the result to standard output. Returns the exit code.
VTKTOPORECONLOGIC_EXPORT int tetgen_helper_main();

} // namespace tcr

#endif
