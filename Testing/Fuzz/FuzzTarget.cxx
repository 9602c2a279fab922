// One libFuzzer program per target (TOPORECON_FUZZ_TARGET names it, see CMakeLists.txt): the
// same function the replay test runs (fuzz_targets.h).
#include "fuzz_targets.h"

#include <cstdlib>
#include <string>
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

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  tcr_fuzz::run(tcr_fuzz::Target::TOPORECON_FUZZ_TARGET, data, size, scratch_folder());
  return 0;
}
