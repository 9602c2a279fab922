#include "test_support.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace tcr_test
{
std::string paper_example(const std::string& name)
{
  const char* env = std::getenv("TOPORECON_DATA_DIR");
  const fs::path dir = env ? fs::path(env) : fs::path(TOPORECON_PAPER_DATA_DIR);
  const fs::path p = dir / name;
  return fs::exists(p) ? p.string() : std::string();
}

std::string temporary_folder()
{
  static std::atomic<int> counter{ 0 };
  const fs::path p = fs::temp_directory_path() /
    ("toporecon-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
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
