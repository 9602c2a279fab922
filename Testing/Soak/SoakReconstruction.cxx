// Randomized soak test of the whole command line: many generated cases, each either a valid
// surface of the requested genus or a documented refusal.
//
// Every case is drawn from a seed: a synthetic shape of known genus (synthetic_shapes.h), a
// requested genus (usually the shape's own, sometimes another one, which must then be built or
// refused with the reachable genera listed), a plane set (parallel stacks along an axis or a
// random direction, orthogonal triples, random oblique planes, or a stack with oblique planes
// added) and a curve density (the slicing grid, from coarse to the ~200 vertices per curve a
// segmentation gives). The case is sliced in this process, written to a .contour file, and then
// `toporecon reconstruct` runs as a child process, so that a crash, a hang or memory use shows
// as what it is. A written surface is read back and checked here (closed, manifold, oriented,
// one component, the genus asked for, no self-intersections); with --threads-check K every K-th
// case is also run with one thread and must give the same bytes.
//
// Outcomes: ok, refused (exit 2: a reason on stderr), and the failures: failed (exit 1), crash
// (signal), timeout, invalid (exit 0 but the surface fails a check), differs (the one-thread run
// wrote other bytes). Cases the generator itself refuses (planes nearly tangent to the shape)
// are drawn again from the next sub-seed and do not count. The program exits 1 if any case
// failed. Usage: SoakReconstruction --toporecon PATH --out DIR [--cases N] [--seed S]
// [--max-resolution R] [--threads-check K] [--timeout SECONDS] [--smooth-curves S] (passed on to
// every run: the opt-in curve smoothing, validation/curve_smoothing.h) [--jitter J] (Gaussian
// noise in each curve's plane, J of its mean edge length in each direction: drawn or segmented
// curves) [--smooth-as-suggested] (each run smoothed by the width validation's rough-curves
// warning suggests for its curves, none where it has none: what a user told by the warning does)
#include "io/cross_section_io.h"
#include "core/file_utilities.h"
#include "fixtures/curve_noise.h"
#include "fixtures/slice_shape.h"
#include "surfacing/surface_checks.h"
#include "surfacing/surface_polydata.h"
#include "validation/validate_cross_sections.h"
#include "fixtures/synthetic_shapes.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace
{
namespace fs = std::filesystem;

struct Settings
{
  std::string toporecon;
  std::string out;
  int cases = 20;
  int first = 0;     // the index of the first case (to re-run one case of a long run)
  bool list = false; // write and print the cases, run nothing
  unsigned long long seed = 1;
  double minResolution = 0.002; // relative slicing grid: ~200 vertices per curve on the trefoil
  double maxResolution = 0.012;
  int threadsCheck = 0; // every K-th case again with one thread (0: never)
  double timeout = 600.0;
  double smoothCurves = 0.0; // passed on as --smooth-curves when positive
  double jitter = 0.0;       // in-plane Gaussian noise, of each curve's mean edge length
  bool smoothAsSuggested = false;
};

struct Case
{
  int index = 0;
  std::string shape;
  int shapeGenus = 0;
  int genus = 0;
  std::string planes;
  double resolution = 0.0;
  std::string file;
  int curves = 0, vertices = 0;
  double smoothing = 0.0; // --smooth-as-suggested: the suggested width (0: none suggested)
};

struct Outcome
{
  std::string kind; // ok, refused, failed, crash, timeout, invalid, differs
  int exitCode = 0;
  double seconds = 0.0;
  double megabytes = 0.0;
  std::string message;
};

// Uniform in [0, 1) from the engine's bits with our own mapping, so that a seed draws the same
// cases with every standard library.
double uniform(std::mt19937_64& engine)
{
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

int uniform_int(std::mt19937_64& engine, int lo, int hi)
{
  return lo + static_cast<int>(uniform(engine) * (hi - lo + 1));
}

std::string direction(std::mt19937_64& engine)
{
  if (uniform(engine) < 0.5)
  {
    const char* axes[] = { "x", "y", "z" };
    return axes[uniform_int(engine, 0, 2)];
  }
  // A random unit direction, written with a few digits (the spec is what the user would type).
  double d[3], n = 0.0;
  do
  {
    n = 0.0;
    for (double& c : d)
    {
      c = 2.0 * uniform(engine) - 1.0;
      n += c * c;
    }
  } while (n < 0.05 || n > 1.0);
  char text[96];
  std::snprintf(text, sizeof(text), "%.3f,%.3f,%.3f", d[0] / std::sqrt(n), d[1] / std::sqrt(n),
    d[2] / std::sqrt(n));
  return text;
}

std::string plane_spec(std::mt19937_64& engine)
{
  const int seed = uniform_int(engine, 1, 100000);
  switch (uniform_int(engine, 0, 3))
  {
    case 0:
      return "parallel:" + std::to_string(uniform_int(engine, 3, 24)) + ":" + direction(engine);
    case 1:
      return "orthogonal:" + std::to_string(uniform_int(engine, 1, 3));
    case 2:
      return "oblique:" + std::to_string(uniform_int(engine, 3, 12)) + ":" + std::to_string(seed);
    default:
      return "parallel:" + std::to_string(uniform_int(engine, 2, 8)) + ":" + direction(engine) +
        "+oblique:" + std::to_string(uniform_int(engine, 1, 4)) + ":" + std::to_string(seed);
  }
}

// Draws case `index` (sub-seeds until the generator accepts the plane set); false when none of
// 20 draws could be sliced.
bool make_case(const Settings& settings, int index, Case& c, std::string& why)
{
  const std::vector<std::string> names = tcr::shape_names();
  for (int draw = 0; draw < 20; ++draw)
  {
    std::mt19937_64 engine(settings.seed * 1000003ULL + static_cast<unsigned long long>(index) * 101ULL +
      static_cast<unsigned long long>(draw));
    c = Case();
    c.index = index;
    c.shape = names[static_cast<std::size_t>(uniform_int(engine, 0, static_cast<int>(names.size()) - 1))];
    const tcr::ImplicitShape shape = tcr::make_shape(c.shape);
    c.shapeGenus = shape.genus;
    c.genus = uniform(engine) < 0.85 ? shape.genus : uniform_int(engine, 0, 4);
    c.planes = plane_spec(engine);
    c.resolution = settings.minResolution *
      std::pow(settings.maxResolution / settings.minResolution, uniform(engine));
    tcr::SliceOptions options;
    options.relativeResolution = c.resolution;
    std::string error;
    tcr::CrossSectionSet set = tcr::generate_cross_sections(shape, c.planes, options, &error);
    if (!error.empty())
    {
      why = error;
      continue;
    }
    if (settings.jitter > 0.0)
    {
      // Its own stream, so that the cases drawn are the same with and without noise.
      tcr::add_spacing_noise(set, settings.jitter, settings.seed * 7919ULL + static_cast<unsigned long long>(index));
    }

    c.curves = static_cast<int>(set.curves.size());
    for (const tcr::Curve& curve : set.curves)
    {
      c.vertices += static_cast<int>(curve.points.size());
    }
    if (c.curves == 0)
    {
      why = "no plane meets the shape";
      continue;
    }
    c.file = settings.out + "/case" + std::to_string(index) + ".contour";
    if (!tcr::write_cross_sections(set, c.file, &error))
    {
      why = error;
      return false;
    }
    if (settings.smoothAsSuggested)
    {
      // From the file, as the user's own inspect would read it.
      tcr::CrossSectionSet checked;
      if (tcr::read_cross_sections({ c.file }, checked, &error))
      {
        c.smoothing = tcr::validate_cross_sections(checked).suggestedSmoothing;
      }
    }
    return true;
  }
  return false;
}

std::string last_line(const std::string& text)
{
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
  {
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      last = line;
    }
  }
  return last;
}

// Runs `args` with stdout and stderr into `log`, at most `timeout` seconds of wall time.
// `threads` > 0 sets VTK_SMP_MAX_THREADS for the child.
Outcome run(const std::vector<std::string>& args, const std::string& log, double timeout, int threads)
{
  Outcome o;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
  {
    if (std::string(*e).rfind("VTK_SMP_MAX_THREADS=", 0) != 0)
    {
      env.emplace_back(*e);
    }
  }
  if (threads > 0)
  {
    env.push_back("VTK_SMP_MAX_THREADS=" + std::to_string(threads));
  }
  std::vector<char*> argv, envp;
  for (const std::string& a : args)
  {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  for (const std::string& e : env)
  {
    envp.push_back(const_cast<char*>(e.c_str()));
  }
  envp.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
  {
    o.kind = "failed";
    o.message = "could not start " + args[0];
    return o;
  }
  int status = 0;
  rusage usage{};
  bool timedOut = false;
  for (;;)
  {
    const pid_t r = wait4(pid, &status, WNOHANG, &usage);
    if (r == pid)
    {
      break;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout)
    {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      timedOut = true;
      break;
    }
    usleep(20000);
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.megabytes = usage.ru_maxrss / 1024.0;
  std::string text;
  tcr::read_file_to_string(log, text, nullptr); // no log: no message
  o.message = last_line(text);
  if (timedOut)
  {
    o.kind = "timeout";
  }
  else if (WIFSIGNALED(status))
  {
    o.kind = "crash";
    o.message = "signal " + std::to_string(WTERMSIG(status)) + ": " + o.message;
  }
  else
  {
    o.exitCode = WEXITSTATUS(status);
    o.kind = o.exitCode == 0 ? "ok" : o.exitCode == 2 ? "refused" : "failed";
  }
  return o;
}

// The independent check of a written surface; "" when it is valid with genus `genus`.
std::string check_output(const std::string& path, int genus)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  tcr::TriangleSurface surface;
  std::string error;
  if (!tcr::polydata_to_surface(reader->GetOutput(), surface, &error))
  {
    return "unreadable output: " + error;
  }
  const tcr::SurfaceReport report = tcr::check_surface(surface);
  return report.problem(genus);
}

bool parse(int argc, char** argv, Settings& s)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        throw std::runtime_error(a + " needs a value");
      }
      return argv[++i];
    };
    if (a == "--toporecon")
      s.toporecon = value();
    else if (a == "--out")
      s.out = value();
    else if (a == "--cases")
      s.cases = std::stoi(value());
    else if (a == "--first")
      s.first = std::stoi(value());
    else if (a == "--list")
      s.list = true;
    else if (a == "--seed")
      s.seed = std::stoull(value());
    else if (a == "--min-resolution")
      s.minResolution = std::stod(value());
    else if (a == "--max-resolution")
      s.maxResolution = std::stod(value());
    else if (a == "--threads-check")
      s.threadsCheck = std::stoi(value());
    else if (a == "--timeout")
      s.timeout = std::stod(value());
    else if (a == "--jitter")
      s.jitter = std::max(0.0, std::stod(value()));
    else if (a == "--smooth-as-suggested")
      s.smoothAsSuggested = true;
    else if (a == "--smooth-curves")
      s.smoothCurves = std::stod(value());
    else
      throw std::runtime_error("unknown option " + a);
  }
  return !s.toporecon.empty() && !s.out.empty() && s.cases > 0;
}

double percentile(std::vector<double> v, double p)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)))];
}
} // namespace

int main(int argc, char** argv)
{
  Settings settings;
  try
  {
    if (!parse(argc, argv, settings))
    {
      std::cerr << "usage: SoakReconstruction --toporecon PATH --out DIR [--cases N] [--first I] [--list] [--seed S] "
                   "[--min-resolution R] [--max-resolution R] [--threads-check K] [--timeout S] "
                   "[--smooth-curves S] [--jitter J] [--smooth-as-suggested]\n";
      return 2;
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  fs::create_directories(settings.out);
  std::map<std::string, int> counts;
  std::vector<double> seconds;
  double maxMegabytes = 0.0;
  std::vector<std::string> problems;
  int generatorSkips = 0;
  for (int i = settings.first; i < settings.first + settings.cases; ++i)
  {
    Case c;
    std::string why;
    if (!make_case(settings, i, c, why))
    {
      ++generatorSkips;
      std::cout << "case " << i << ": generator refused every draw (" << why << ")\n";
      continue;
    }
    if (settings.list)
    {
      // The resolution to the last bit, so that a test can slice the case again exactly.
      std::ostringstream resolution;
      resolution.precision(17);
      resolution << c.resolution;
      std::cout << "case " << i << ": " << c.shape << " genus " << c.genus << " (shape "
                << c.shapeGenus << ") " << c.planes << " res " << resolution.str() << ": " << c.file
                << "\n";
      continue;
    }
    const std::string output = settings.out + "/case" + std::to_string(i) + ".vtp";
    fs::remove(output);
    const auto reconstruct_args = [&](const std::string& to) {
      std::vector<std::string> args{ settings.toporecon, "reconstruct", c.file, "--genus",
        std::to_string(c.genus), "-o", to, "--quiet" };
      // --smooth-as-suggested: the suggestion, or none where there is none.
      const double smoothing = settings.smoothAsSuggested ? c.smoothing : settings.smoothCurves;
      if (smoothing > 0.0)
      {
        std::ostringstream width;
        width.precision(17);
        width << smoothing;
        args.insert(args.end(), { "--smooth-curves", width.str() });
      }
      return args;
    };
    Outcome o = run(reconstruct_args(output), settings.out + "/case" + std::to_string(i) + ".log",
      settings.timeout, 0);
    if (o.kind == "ok")
    {
      const std::string problem = check_output(output, c.genus);
      if (!problem.empty())
      {
        o.kind = "invalid";
        o.message = problem;
      }
      else if (settings.threadsCheck > 0 && i % settings.threadsCheck == 0)
      {
        const std::string single = settings.out + "/case" + std::to_string(i) + ".1thread.vtp";
        const Outcome o1 = run(reconstruct_args(single), settings.out + "/case" + std::to_string(i) + ".1thread.log",
          settings.timeout, 1);
        std::string a, b;
        const bool same = tcr::read_file_to_string(output, a, nullptr) &&
          tcr::read_file_to_string(single, b, nullptr) && a == b;
        if (o1.kind != "ok" || !same)
        {
          o.kind = "differs";
          o.message = "one thread: " + o1.kind + (o1.kind == "ok" ? " with other bytes" : ": " + o1.message);
        }
        fs::remove(single);
      }
    }
    // A refusal must say why (an unreachable genus lists the reachable ones, an input defect
    // names what is wrong): exit 2 with no message is a failure.
    else if (o.kind == "refused" && o.message.empty())
    {
      o.kind = "failed";
      o.message = "exit 2 without a reason";
    }
    // A run that did not succeed must not leave a (half-written) surface behind.
    if (o.kind != "ok" && o.kind != "invalid" && o.kind != "differs" && fs::exists(output))
    {
      o.kind = "failed";
      o.message = "exit " + std::to_string(o.exitCode) + " left an output file: " + o.message;
    }
    ++counts[o.kind];
    seconds.push_back(o.seconds);
    maxMegabytes = std::max(maxMegabytes, o.megabytes);
    char line[512];
    char smoothedText[64] = "";
    if (c.smoothing > 0.0)
    {
      std::snprintf(smoothedText, sizeof(smoothedText), " smoothed %.3g", c.smoothing);
    }
    const std::string smoothed = smoothedText;
    std::snprintf(line, sizeof(line), "case %d: %s genus %d (shape %d) %s res %.6g: %d curves %d vertices%s: %s %.1f s %.0f MB",
      i, c.shape.c_str(), c.genus, c.shapeGenus, c.planes.c_str(), c.resolution, c.curves,
      c.vertices, smoothed.c_str(), o.kind.c_str(), o.seconds, o.megabytes);
    std::cout << line << (o.kind == "ok" ? "" : ": " + o.message) << std::endl;
    if (o.kind != "ok" && o.kind != "refused")
    {
      problems.push_back(line + (": " + o.message));
    }
    if (o.kind == "ok")
    {
      fs::remove(output); // keep the folder small; the .contour reproduces the case
    }
  }
  std::cout << "\nsummary: " << settings.cases << " cases (seed " << settings.seed << ")";
  for (const auto& [kind, n] : counts)
  {
    std::cout << ", " << n << " " << kind;
  }
  std::cout << ", " << generatorSkips << " not generated\n";
  std::printf("time per case: median %.1f s, 90%% %.1f s, max %.1f s; largest memory %.0f MB\n",
    percentile(seconds, 0.5), percentile(seconds, 0.9), percentile(seconds, 1.0), maxMegabytes);
  for (const std::string& p : problems)
  {
    std::cout << "FAILED " << p << "\n";
  }
  return problems.empty() ? 0 : 1;
}
