// TetGen behind a process boundary (tetgen_process.h): the helper executable is found in the
// build tree, gives the same mesh as TetGen in this process and as a fork()ed child, refuses a
// garbled request, and a helper that dies is a clear error, not a hang or a crash.
#include "core/tetgen_process.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace
{
// A unit cube's surface, outward.
void cube(std::vector<std::array<double, 3>>& points, std::vector<std::array<int, 3>>& triangles)
{
  points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
    { 1, 1, 1 }, { 0, 1, 1 } };
  triangles = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 }, { 0, 5, 4 },
    { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } };
}

const char* const Switches = "pzQqa0.01";
} // namespace

TEST(TetGenProcess, TheHelperIsFoundInTheBuildTree)
{
  if (std::getenv("TOPORECON_HELPER"))
  {
    GTEST_SKIP() << "TOPORECON_HELPER is set";
  }
  const std::string& helper = tcr::helper_path();
  ASSERT_FALSE(helper.empty());
  EXPECT_NE(helper.find("toporecon-helper"), std::string::npos) << helper;
}

TEST(TetGenProcess, HelperForkAndThisProcessGiveTheSameMesh)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;
  cube(points, triangles);
  tcr::TetGenOutput here, helper, forked;
  ASSERT_EQ(tcr::run_tetgen(points, triangles, Switches, here), "");
  ASSERT_EQ(tcr::run_tetgen_isolated(points, triangles, Switches, 10, 60, helper), "");
  ASSERT_EQ(tcr::run_tetgen_isolated(points, triangles, Switches, 10, 60, forked, false), "");
  EXPECT_GT(here.tets.size(), 5u * 4u) << "the volume limit refines the cube";
  EXPECT_EQ(helper.points, here.points);
  EXPECT_EQ(helper.tets, here.tets);
  EXPECT_EQ(forked.points, here.points);
  EXPECT_EQ(forked.tets, here.tets);
}

TEST(TetGenProcess, WhatTetGenDoesWithBadInputStaysInTheChild)
{
  // Two triangles crossing each other, not a closed surface: Debian's TetGen 1.5 segfaults on
  // it (a TetGen error code would do as well); either way a message, and this process goes on.
  std::vector<std::array<double, 3>> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { 0.2, 0.2, -1 }, { 0.2, 0.2, 1 }, { 1, 1, 0.5 } };
  std::vector<std::array<int, 3>> triangles = { { 0, 1, 2 }, { 3, 4, 5 } };
  tcr::TetGenOutput out;
  const std::string failure = tcr::run_tetgen_isolated(points, triangles, "pzQ", 10, 60, out);
  EXPECT_EQ(failure.rfind("TetGen", 0), 0u) << failure;
  EXPECT_TRUE(out.tets.empty());
}

TEST(TetGenProcess, TheHelperRefusesAGarbledRequest)
{
  const std::string& helper = tcr::helper_path();
  if (helper.empty())
  {
    GTEST_SKIP() << "no helper";
  }
  const std::string dir = tcr_test::temporary_folder();
  tcr_test::write_text(dir + "/garbage", "not a request, just some bytes that are long enough");
  EXPECT_EQ(tcr_test::run_command("'" + helper + "' < /dev/null", nullptr, nullptr), 4);
  EXPECT_EQ(tcr_test::run_command("'" + helper + "' < '" + dir + "/garbage'", nullptr, nullptr), 4);
}

TEST(TetGenProcess, AHelperThatDiesIsAClearFailure)
{
  // /bin/false exits at once without reading: every cell's TetGen fails, and the command
  // says so and exits 1 (not a hang, not a crash, no output file).
  const std::string dir = tcr_test::temporary_folder();
  const std::string input = dir + "/sphere.contour";
  const std::string cli = std::string("'") + TOPORECON_CLI + "'";
  ASSERT_EQ(tcr_test::run_command(cli + " generate sphere --planes parallel:3:z -o '" + input + "'",
              nullptr, nullptr),
    0);
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command("TOPORECON_HELPER=/bin/false " + cli + " reconstruct '" +
                input + "' --genus 0 -o '" + dir + "/out.vtp' --quiet",
              &out, &err),
    1);
  EXPECT_NE(err.find("TetGen child process ended without a result"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(dir + "/out.vtp").good());
}
