// One libFuzzer program per target (TOPORECON_FUZZ_TARGET names it, see CMakeLists.txt): the
// same function the replay test runs (fuzz_targets.h).
#include "fuzz_targets.h"

#include <vtkLogger.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

namespace
{
std::string scratch_folder()
{
  static const std::string folder = [] {
    std::string f = "/tmp/toporecon-fuzz-" + std::to_string(::getpid());
    std::system(("mkdir -p '" + f + "'").c_str());
    return f;
  }();
  return folder;
}
} // namespace

// TOPORECON_FUZZ_SEEDS=FOLDER: writes the target's seeds (fuzz_targets.h) there as files and
// exits, to start a corpus from (Docs/Reliability.md).
extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // As the command line does (Apps/toporecon/main.cxx): VTK's log lines on standard error would
  // cost more than some reads.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (const char* folder = std::getenv("TOPORECON_FUZZ_SEEDS"))
  {
    const std::vector<std::string> seeds =
      tcr_fuzz::seeds(tcr_fuzz::Target::TOPORECON_FUZZ_TARGET, scratch_folder());
    for (std::size_t i = 0; i < seeds.size(); ++i)
    {
      std::ofstream(std::string(folder) + "/seed-" + std::to_string(i), std::ios::binary) << seeds[i];
    }
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  tcr_fuzz::run(tcr_fuzz::Target::TOPORECON_FUZZ_TARGET, data, size, scratch_folder());
  return 0;
}
