// TetGen behind a process boundary, see tetgen_process.h.
//
// Wire format (native byte order; parent and child are the same build):
//   request  (parent -> helper's stdin):  u64 magic, switches length, points, triangles,
//            CPU seconds; the switches; 3 doubles per point; 3 ints per triangle.
//   response (child -> parent):           u64 failure length, doubles, ints; the failure
//            text; the doubles (3 per point); the ints (4 per tetrahedron).
#include "core/tetgen_process.h"

#include <tetgen.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace tcr
{
namespace
{
constexpr std::uint64_t RequestMagic = 0x746f706f74657431ull; // "topotet1"

// Moves exactly `size` bytes with `io` (a read, write or send of up to n bytes at p), going on
// after an interrupted call; false when the stream ends or fails first.
template <typename IO>
bool transfer_all(char* p, std::size_t size, IO io)
{
  while (size > 0)
  {
    const ssize_t n = io(p, size);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool write_all(int fd, const void* data, std::size_t size)
{
  return transfer_all(const_cast<char*>(static_cast<const char*>(data)), size,
    [fd](char* p, std::size_t n) { return ::write(fd, p, n); });
}

// On a socket: a helper that died before reading must not kill this process with SIGPIPE.
bool send_all(int fd, const void* data, std::size_t size)
{
  return transfer_all(const_cast<char*>(static_cast<const char*>(data)), size,
    [fd](char* p, std::size_t n) { return ::send(fd, p, n, MSG_NOSIGNAL); });
}

bool read_blocking(int fd, void* data, std::size_t size)
{
  return transfer_all(static_cast<char*>(data), size,
    [fd](char* p, std::size_t n) { return ::read(fd, p, n); });
}

using Deadline = std::chrono::steady_clock::time_point;

Deadline deadline_after(double seconds)
{
  return std::chrono::steady_clock::now() +
    std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

// One read() of up to n bytes once `fd` has data, or -1 with `expired` set at the deadline.
ssize_t read_some(int fd, char* p, std::size_t n, Deadline deadline, bool& expired)
{
  for (;;)
  {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0)
    {
      expired = true;
      errno = ETIMEDOUT; // not EINTR: transfer_all stops
      return -1;
    }
    pollfd pfd = { fd, POLLIN, 0 };
    if (::poll(&pfd, 1, static_cast<int>(std::min<long long>(left, 1000000))) > 0)
    {
      return ::read(fd, p, n);
    }
  }
}

// Reads exactly `size` bytes before `deadline`; false on timeout or end of stream.
bool read_all(int fd, void* data, std::size_t size, Deadline deadline, bool& expired)
{
  return transfer_all(static_cast<char*>(data), size,
    [&](char* p, std::size_t n) { return read_some(fd, p, n, deadline, expired); });
}

// The child's exit status, once it has ended.
int wait_for(pid_t pid)
{
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  return status;
}

std::string format_seconds(double seconds)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", seconds);
  return text;
}

// The limits every child runs under. TetGen has been seen to take 8-16 GB on bad input: a
// child over 8 GB fails alone. Not under AddressSanitizer, which reserves terabytes of address
// space for its shadow memory: there every allocation would fail, and the CPU limit alone
// bounds the child.
void limit_this_process(double cpuSeconds)
{
  struct rlimit limit;
#if !TCR_ADDRESS_SANITIZER
  limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(8) << 30;
  ::setrlimit(RLIMIT_AS, &limit);
#endif
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(std::max(1.0, cpuSeconds)));
  limit.rlim_cur = cpu;
  limit.rlim_max = cpu + 5; // SIGKILL after the SIGXCPU grace period
  ::setrlimit(RLIMIT_CPU, &limit);
}

// Runs TetGen and writes the response to `fd`; false when the response could not be written.
bool answer(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::string& switches, int fd)
{
  TetGenOutput result;
  const std::string failure = run_tetgen(points, triangles, switches, result);
  const std::uint64_t sizes[3] = { failure.size(), result.points.size(), result.tets.size() };
  return write_all(fd, sizes, sizeof(sizes)) && write_all(fd, failure.data(), failure.size()) &&
    write_all(fd, result.points.data(), result.points.size() * sizeof(double)) &&
    write_all(fd, result.tets.data(), result.tets.size() * sizeof(int));
}

// The file this code was loaded from: the library's path, or the executable's when it is
// compiled into one (the helper itself).
std::string loaded_from()
{
  Dl_info info;
  if (::dladdr(reinterpret_cast<void*>(&tetgen_helper_main), &info) && info.dli_fname)
  {
    return info.dli_fname;
  }
  return std::string();
}

std::string find_helper()
{
  const char* env = std::getenv("TOPORECON_HELPER");
  if (env)
  {
    return (*env && ::access(env, X_OK) == 0) ? std::string(env) : std::string();
  }
  std::vector<std::string> folders;
  const std::string library = loaded_from();
  if (!library.empty())
  {
    const std::size_t slash = library.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : library.substr(0, slash);
    folders.push_back(folder);
    folders.push_back(folder + "/../bin");
  }
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0)
  {
    std::string path(exe, static_cast<std::size_t>(n));
    folders.push_back(path.substr(0, path.rfind('/')));
  }
  for (const std::string& folder : folders)
  {
    const std::string candidate = folder + "/toporecon-helper";
    if (::access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
  }
  return std::string();
}

// Starts the helper with its standard input on one end of a socket pair (the request) and its
// standard output on a pipe (the response). Returns the pid, or -1.
pid_t spawn_helper(const std::string& helper, int& requestFd, int& responseFd, int errorFd)
{
  int request[2], response[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, request) != 0)
  {
    return -1;
  }
  if (::pipe2(response, O_CLOEXEC) != 0)
  {
    ::close(request[0]);
    ::close(request[1]);
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, request[1], 0);
  posix_spawn_file_actions_adddup2(&actions, response[1], 1);
  if (errorFd >= 0)
  {
    posix_spawn_file_actions_adddup2(&actions, errorFd, 2);
  }
  // Nothing else of this process reaches the helper (descriptors opened without O_CLOEXEC by
  // other libraries included), so a sibling's pipe reports end-of-file as soon as it ends.
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
  std::vector<char*> argv = { const_cast<char*>(helper.c_str()), nullptr };
  pid_t pid = -1;
  const int failed = ::posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(request[1]);
  ::close(response[1]);
  if (failed != 0)
  {
    ::close(request[0]);
    ::close(response[0]);
    return -1;
  }
  requestFd = request[0];
  responseFd = response[0];
  return pid;
}

// The helper's standard error in memory (a memfd), so that what TetGen prints when it fails
// (the assertion of a crash) goes into that attempt's failure message, which the user sees
// only if no later attempt meshes the cell. -1 (the terminal, as before) when the file cannot
// be made or TOPORECON_HELPER_STDERR is set (to see a sanitizer's whole report).
int helper_error_capture()
{
  return std::getenv("TOPORECON_HELPER_STDERR") ? -1
                                                : ::memfd_create("toporecon-helper-stderr", MFD_CLOEXEC);
}

// The most telling line of what the helper printed: an assertion or error line, else the first
// non-empty one, without the program's prefix and the source file's directories; at most 300
// characters. Empty when it printed nothing.
std::string captured_error_line(int fd)
{
  std::string text(65536, '\0');
  const ssize_t n = fd >= 0 ? ::pread(fd, text.data(), text.size(), 0) : -1;
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  std::string chosen;
  for (std::size_t at = 0; at < text.size();)
  {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    const bool telling = line.find("Assertion") != std::string::npos ||
      line.find("rror") != std::string::npos;
    if ((chosen.empty() && line.find_first_not_of(" \t\r") != std::string::npos) || telling)
    {
      chosen = line;
    }
    if (telling)
    {
      break;
    }
  }
  const std::string prefix = "toporecon-helper: ";
  if (chosen.rfind(prefix, 0) == 0)
  {
    chosen.erase(0, prefix.size());
  }
  const std::size_t colon = chosen.find(':');
  const std::size_t slash = colon == std::string::npos ? std::string::npos : chosen.rfind('/', colon);
  if (slash != std::string::npos)
  {
    chosen.erase(0, slash + 1);
  }
  return chosen.substr(0, 300);
}

// A fork()ed copy as the child, for programs without the helper. pipe() + fork() under one
// lock, so that no other worker's pipe is half made when a child is forked; the child closes
// every descriptor it inherited but its own write end.
pid_t fork_child(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::string& switches,
  double cpuSeconds, int& responseFd)
{
  int fds[2];
  pid_t pid = -1;
  {
    static std::mutex forkMutex;
    std::lock_guard<std::mutex> lock(forkMutex);
    if (::pipe(fds) != 0)
    {
      return -1;
    }
    pid = ::fork();
  }
  if (pid < 0)
  {
    ::close(fds[0]);
    ::close(fds[1]);
    return -1;
  }
  if (pid == 0)
  {
    const long maxFd = ::sysconf(_SC_OPEN_MAX);
    for (int fd = 3; fd < (maxFd > 0 ? maxFd : 1024); ++fd)
    {
      if (fd != fds[1])
      {
        ::close(fd);
      }
    }
    limit_this_process(cpuSeconds);
    const bool ok = answer(points, triangles, switches, fds[1]);
    ::close(fds[1]);
    ::_exit(ok ? 0 : 3);
  }
  ::close(fds[1]);
  responseFd = fds[0];
  return pid;
}
} // namespace

std::string run_tetgen(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::string& switches,
  TetGenOutput& out)
{
  tetgenio in, result;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.pointlist[3 * i + k] = points[i][k];
    }
  }
  in.numberoffacets = static_cast<int>(triangles.size());
  in.facetlist = new tetgenio::facet[triangles.size()];
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      facet.polygonlist[0].vertexlist[k] = triangles[f][k];
    }
  }
  std::vector<char> command(switches.begin(), switches.end());
  command.push_back('\0');
  try
  {
    tetrahedralize(command.data(), &in, &result);
  }
  catch (int code)
  {
    static const char* const reasons[] = { "", "out of memory",
      "internal error (please report)", "self-intersecting input facets",
      "a very small input feature size", "", "", "", "", "", "a point set too degenerate" };
    const char* reason = (code >= 0 && code <= 10 && reasons[code][0]) ? reasons[code] : "";
    return "TetGen failed with code " + std::to_string(code) +
      (reason[0] ? std::string(" (") + reason + ")" : std::string());
  }
  catch (...)
  {
    return "TetGen threw an unknown exception";
  }
  if (result.numberofcorners != 4)
  {
    return "TetGen returned elements with " + std::to_string(result.numberofcorners) + " corners";
  }
  out.points.assign(result.pointlist, result.pointlist + 3 * result.numberofpoints);
  out.tets.assign(result.tetrahedronlist, result.tetrahedronlist + 4 * result.numberoftetrahedra);
  return std::string();
}

const std::string& helper_path()
{
  static const std::string path = find_helper();
  return path;
}

std::string run_tetgen_isolated(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::string& switches,
  double cpuSeconds, double wallSeconds, TetGenOutput& out, bool useHelper)
{
  const std::string helper = useHelper ? helper_path() : std::string();
  int requestFd = -1, responseFd = -1;
  pid_t pid = -1;
  bool sent = true;
  struct Capture
  {
    int fd = -1;
    ~Capture()
    {
      if (fd >= 0)
      {
        ::close(fd);
      }
    }
  } capture;
  if (!helper.empty())
  {
    capture.fd = helper_error_capture();
    pid = spawn_helper(helper, requestFd, responseFd, capture.fd);
    if (pid < 0)
    {
      return "could not start the TetGen helper " + helper;
    }
    const std::uint64_t header[5] = { RequestMagic, switches.size(), points.size(),
      triangles.size(), static_cast<std::uint64_t>(std::ceil(std::max(1.0, cpuSeconds))) };
    sent = send_all(requestFd, header, sizeof(header)) &&
      send_all(requestFd, switches.data(), switches.size()) &&
      send_all(requestFd, points.data(), points.size() * sizeof(points[0])) &&
      send_all(requestFd, triangles.data(), triangles.size() * sizeof(triangles[0]));
    ::close(requestFd);
  }
  else
  {
    pid = fork_child(points, triangles, switches, cpuSeconds, responseFd);
    if (pid < 0)
    {
      return "could not fork the TetGen child process";
    }
  }
  const Deadline deadline = deadline_after(wallSeconds);
  std::uint64_t sizes[3] = { 0, 0, 0 };
  std::string failure;
  bool timedOut = false;
  bool ok = sent && read_all(responseFd, sizes, sizeof(sizes), deadline, timedOut);
  // A corrupt size would ask for gigabytes: bounded by what TetGen can return for this input.
  const std::uint64_t bound = std::uint64_t(1) << 34;
  ok = ok && sizes[0] < (1u << 20) && sizes[1] < bound && sizes[2] < bound;
  if (ok)
  {
    failure.resize(sizes[0]);
    out.points.resize(sizes[1]);
    out.tets.resize(sizes[2]);
    ok = read_all(responseFd, failure.data(), failure.size(), deadline, timedOut) &&
      read_all(responseFd, out.points.data(), out.points.size() * sizeof(double), deadline,
        timedOut) &&
      read_all(responseFd, out.tets.data(), out.tets.size() * sizeof(int), deadline, timedOut);
  }
  ::close(responseFd);
  if (!ok)
  {
    ::kill(pid, SIGKILL);
  }
  const int status = wait_for(pid);
  if (!ok)
  {
    out = TetGenOutput();
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
    {
      return "TetGen did not finish within " + format_seconds(cpuSeconds) + " s of CPU time";
    }
    if (WIFSIGNALED(status) && !(timedOut && WTERMSIG(status) == SIGKILL))
    {
      const std::string said = captured_error_line(capture.fd);
      return "TetGen crashed (signal " + std::to_string(WTERMSIG(status)) +
        (said.empty() ? "" : ": " + said) + ")";
    }
    if (timedOut)
    {
      return "TetGen did not finish within " + format_seconds(wallSeconds) +
        " s of wall time (the machine is overloaded; the run was not retried, so that the "
        "result cannot depend on the load)";
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 4)
    {
      return "the TetGen helper " + helper + " could not read the request (another build?)";
    }
    return "TetGen child process ended without a result";
  }
  return failure;
}

int tetgen_helper_main()
{
  // TetGen prints some messages on standard output, which carries the response: they go to
  // standard error instead.
  const int responseFd = ::dup(1);
  if (responseFd < 0 || ::dup2(2, 1) < 0)
  {
    return 3;
  }
  std::uint64_t header[5];
  if (!read_blocking(0, header, sizeof(header)) || header[0] != RequestMagic ||
    header[1] > (1u << 16) || header[2] > (std::uint64_t(1) << 28) ||
    header[3] > (std::uint64_t(1) << 28))
  {
    return 4;
  }
  std::string switches(header[1], '\0');
  std::vector<std::array<double, 3>> points(header[2]);
  std::vector<std::array<int, 3>> triangles(header[3]);
  if (!read_blocking(0, switches.data(), switches.size()) ||
    !read_blocking(0, points.data(), points.size() * sizeof(points[0])) ||
    !read_blocking(0, triangles.data(), triangles.size() * sizeof(triangles[0])))
  {
    return 4;
  }
  for (const std::array<int, 3>& t : triangles)
  {
    for (int v : t)
    {
      if (v < 0 || static_cast<std::uint64_t>(v) >= header[2])
      {
        return 4;
      }
    }
  }
  limit_this_process(static_cast<double>(header[4]));
  const bool ok = answer(points, triangles, switches, responseFd);
  ::close(responseFd);
  return ok ? 0 : 3;
}

} // namespace tcr
