#include "test_support.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace tcr_test
{
double peak_resident_megabytes()
{
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

std::string paper_example(const std::string& name)
{
  const char* env = std::getenv("TOPORECON_DATA_DIR");
  const fs::path dir = env ? fs::path(env) : fs::path(TOPORECON_PAPER_DATA_DIR);
  const fs::path p = dir / name;
  return fs::exists(p) ? p.string() : std::string();
}

namespace
{
// The folders a test program made, removed when it exits (hundreds of runs of the suite
// otherwise leave gigabytes under /tmp); TOPORECON_KEEP_TEST_FILES=1 keeps them for a look.
struct TemporaryFolders
{
  std::mutex mutex;
  std::vector<fs::path> paths;
  ~TemporaryFolders()
  {
    const char* keep = std::getenv("TOPORECON_KEEP_TEST_FILES");
    if (keep && *keep && std::string(keep) != "0")
    {
      return;
    }
    for (const fs::path& p : paths)
    {
      std::error_code ignored;
      fs::remove_all(p, ignored);
    }
  }
};

TemporaryFolders& temporary_folders()
{
  static TemporaryFolders folders;
  return folders;
}
}

std::string temporary_folder()
{
  static std::atomic<int> counter{ 0 };
  const fs::path p = fs::temp_directory_path() /
    ("toporecon-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  TemporaryFolders& folders = temporary_folders();
  std::lock_guard<std::mutex> lock(folders.mutex);
  folders.paths.push_back(p);
  return p.string();
}

std::string write_text(const std::string& path, const std::string& text)
{
  std::ofstream f(path, std::ios::binary);
  f << text;
  return path;
}

static std::string slurp(const fs::path& p)
{
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

int run_command(const std::string& command, std::string* out, std::string* err)
{
  const std::string dir = temporary_folder();
  const std::string o = dir + "/stdout", e = dir + "/stderr";
  const std::string full = command + " >" + o + " 2>" + e + " </dev/null";
  const int status = std::system(full.c_str());
  if (out)
  {
    *out = slurp(o);
  }
  if (err)
  {
    *err = slurp(e);
  }
  fs::remove_all(dir);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}
