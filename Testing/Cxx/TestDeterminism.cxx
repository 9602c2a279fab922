// The same input and options give the same surface, byte for byte, whatever the thread count
// and however often it runs: on a paper example and on a dense generated case (curves of a few
// hundred vertices, parallel and oblique planes). The command line runs as a child process with
// VTK_SMP_MAX_THREADS set, as a user would run it.
#include "core/file_utilities.h"
#include "test_support.h"

#include <gtest/gtest.h>


namespace
{
std::string cli()
{
  return std::string("'") + TOPORECON_CLI + "'";
}

// Runs reconstruct with `threads` threads into `output` and returns the written bytes.
std::string reconstruct(const std::string& input, int genus, int threads, const std::string& output)
{
  std::string out, err;
  const int code = tcr_test::run_command("VTK_SMP_MAX_THREADS=" + std::to_string(threads) + " " +
      cli() + " reconstruct '" + input + "' --genus " + std::to_string(genus) + " -o '" + output +
      "' --quiet",
    &out, &err);
  EXPECT_EQ(code, 0) << err;
  std::string bytes;
  EXPECT_TRUE(tcr::read_file_to_string(output, bytes, &err)) << err;
  return bytes;
}

void expect_identical_runs(const std::string& input, int genus)
{
  const std::string dir = tcr_test::temporary_folder();
  const std::string first = reconstruct(input, genus, 2, dir + "/a.vtp");
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(reconstruct(input, genus, 2, dir + "/b.vtp") == first) << "second run differs";
  EXPECT_TRUE(reconstruct(input, genus, 1, dir + "/c.vtp") == first) << "one thread differs";
}
} // namespace

TEST(Determinism, PaperExampleGivesTheSameBytesWithOneAndTwoThreads)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, "hip.contour");
  expect_identical_runs(path, 2);
}

TEST(Determinism, DenseGeneratedCaseGivesTheSameBytesWithOneAndTwoThreads)
{
  const std::string dir = tcr_test::temporary_folder();
  const std::string input = dir + "/dense.contour";
  std::string out, err;
  // About 150 vertices per curve; parallel planes and two oblique ones.
  ASSERT_EQ(tcr_test::run_command(cli() + " generate torus --planes parallel:4:z+oblique:2:11 "
                                          "--resolution 0.004 -o '" + input + "'",
              &out, &err),
    0)
    << err;
  expect_identical_runs(input, 1);
}
