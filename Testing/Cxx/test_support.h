// Small helpers shared by the GoogleTest programs: where the data is, temporary folders.
#ifndef toporecon_test_support_h
#define toporecon_test_support_h

#include <string>

namespace tcr_test
{
/// Path of one of the paper's examples ("hip.contour"), or "" when the folder is absent
/// (TOPORECON_DATA_DIR in the environment overrides the configured folder).
std::string paper_example(const std::string& name);

/// A fresh empty folder under the system temporary folder, unique per call; removed when the
/// test program exits unless TOPORECON_KEEP_TEST_FILES=1.
std::string temporary_folder();

/// Writes `text` to `path` (overwriting); returns the path.
std::string write_text(const std::string& path, const std::string& text);

/// The process's peak resident size so far, in MB (getrusage): a test bounds what a step added
/// by the difference before and after it.
double peak_resident_megabytes();

/// Runs a shell command; returns its exit code and captures stdout and stderr.
int run_command(const std::string& command, std::string* out = nullptr, std::string* err = nullptr);
}

/// Skips the current test when a paper example is not available on this machine.
#define TCR_REQUIRE_PAPER_EXAMPLE(var, name)                                                       \
  const std::string var = tcr_test::paper_example(name);                                          \
  if (var.empty())                                                                                 \
  {                                                                                                \
    GTEST_SKIP() << "paper example " << name << " not found";                                    \
  }

#endif
