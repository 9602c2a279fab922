// The command line end to end: exit codes, JSON on stdout, messages on stderr, and no output
// file when anything fails.
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
std::string cli()
{
  return std::string("'") + TOPORECON_CLI + "'";
}

std::string quote(const std::string& s)
{
  return "'" + s + "'";
}
}

TEST(ToporeconCommand, InspectPaperExamplePrintsCountsAndExitsZero)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, "hip.contour");
  std::string out, err;
  ASSERT_EQ(tcr_test::run_command(cli() + " inspect " + quote(path), &out, &err), 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["planeCount"], 10);
  EXPECT_EQ(j["vertexCount"], 612);
  EXPECT_EQ(j["planes"].size(), 10u);
  EXPECT_TRUE(j["validation"]["valid"].get<bool>());
  EXPECT_TRUE(j["labelsExplicit"].get<bool>());
  EXPECT_EQ(j["planes"][0]["normal"].size(), 3u);
}

TEST(ToporeconCommand, InspectInvalidInputExitsTwoWithTheMessageOnStderr)
{
  const std::string dir = tcr_test::temporary_folder();
  // Two planes crossing on the y axis whose curves disagree there: a square of side 2 on z = 0
  // and a square shifted by 0.5 along y on x = 0.
  const std::string file = tcr_test::write_text(dir + "/bad.contour",
    "2\n"
    "0 0 1 0\n4 4\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n0 1 1 0\n1 2 1 0\n2 3 1 0\n3 0 1 0\n"
    "1 0 0 0\n4 4\n0 -0.5 -1\n0 1.5 -1\n0 1.5 1\n0 -0.5 1\n0 1 1 0\n1 2 1 0\n2 3 1 0\n3 0 1 0\n");
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(cli() + " inspect " + quote(file), &out, &err), 2);
  EXPECT_NE(err.find("planes 1 and 2"), std::string::npos) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["validation"]["valid"].get<bool>());
  EXPECT_EQ(j["validation"]["findings"][0]["code"], "crossing-mismatch");
}

TEST(ToporeconCommand, InspectUnreadableFileExitsTwo)
{
  const std::string dir = tcr_test::temporary_folder();
  const std::string file = tcr_test::write_text(dir + "/truncated.contour", "3\n0 0 1 0\n4 4\n0 0 0\n");
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(cli() + " inspect " + quote(file), &out, &err), 2);
  EXPECT_TRUE(out.empty());
  EXPECT_NE(err.find("truncated.contour"), std::string::npos) << err;
  EXPECT_EQ(tcr_test::run_command(cli() + " inspect " + quote(dir + "/missing.contour")), 2);
}

TEST(ToporeconCommand, UsageErrorsExitTwo)
{
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(cli(), &out, &err), 2);
  EXPECT_EQ(tcr_test::run_command(cli() + " frobnicate", &out, &err), 2);
  EXPECT_EQ(tcr_test::run_command(cli() + " inspect --no-such-option x.contour", &out, &err), 2);
  EXPECT_NE(err.find("--no-such-option"), std::string::npos) << err;
  EXPECT_EQ(tcr_test::run_command(cli() + " inspect --help", &out, &err), 0);
  EXPECT_NE(out.find("usage"), std::string::npos);
}

TEST(ToporeconCommand, GenerateWritesAValidSetOfTheRequestedPlanes)
{
  const std::string dir = tcr_test::temporary_folder();
  const std::string file = dir + "/torus.contour";
  std::string out, err;
  ASSERT_EQ(tcr_test::run_command(
              cli() + " generate torus --planes parallel:4:z+oblique:2:11 -o " + quote(file), &out,
              &err),
    0)
    << err;
  ASSERT_TRUE(fs::exists(file));
  ASSERT_EQ(tcr_test::run_command(cli() + " inspect " + quote(file), &out, &err), 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["planeCount"], 6);
  EXPECT_EQ(j["validation"]["errors"], 0);
  // The generator's output already holds its crossing points: nothing left to insert.
  EXPECT_EQ(j["validation"]["crossingPointsInserted"], 0);
}

TEST(ToporeconCommand, GenerateWithABadSpecWritesNothing)
{
  const std::string dir = tcr_test::temporary_folder();
  const std::string file = dir + "/x.contour";
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(
              cli() + " generate torus --planes diagonal:3 -o " + quote(file), &out, &err),
    2);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_EQ(tcr_test::run_command(
              cli() + " generate klein-bottle --planes parallel:3 -o " + quote(file), &out, &err),
    2);
  EXPECT_FALSE(fs::exists(file));
}

TEST(ToporeconCommand, ConvertRefusesInvalidInputWithoutWriting)
{
  const std::string dir = tcr_test::temporary_folder();
  // A bow tie: self-intersecting.
  const std::string file = tcr_test::write_text(dir + "/bowtie.contour",
    "1\n0 0 1 0\n4 4\n0 0 0\n2 2 0\n2 0 0\n0 2 0\n0 1 0 1\n1 2 0 1\n2 3 0 1\n3 0 0 1\n");
  const std::string output = dir + "/out.vtp";
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(cli() + " convert " + quote(file) + " -o " + quote(output), &out,
              &err),
    2);
  EXPECT_NE(err.find("intersects itself"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
}

TEST(ToporeconCommand, ConvertRoundTripsThroughVtp)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, "mug.contour");
  const std::string dir = tcr_test::temporary_folder();
  const std::string vtp = dir + "/mug.vtp";
  std::string out, err;
  ASSERT_EQ(tcr_test::run_command(cli() + " convert " + quote(path) + " -o " + quote(vtp), &out, &err), 0)
    << err;
  ASSERT_EQ(tcr_test::run_command(cli() + " inspect " + quote(vtp), &out, &err), 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["planeCount"], 5);
  EXPECT_EQ(j["curveCount"], 9);
  EXPECT_EQ(j["validation"]["crossingPointsInserted"], 0);
}

TEST(ToporeconCommand, InspectArrangementPrintsEveryCell)
{
  const std::string example = std::string(TOPORECON_RESOURCES_DIR) + "/Examples/torus-orthogonal.contour";
  std::string out, err;
  ASSERT_EQ(tcr_test::run_command(cli() + " inspect --arrangement " + quote(example), &out, &err), 0)
    << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  const nlohmann::json& a = j["arrangement"];
  // Three orthogonal planes through the torus cut the box into 8 octants.
  EXPECT_EQ(a["cells"], 8);
  ASSERT_EQ(a["cell"].size(), 8u);
  double volume = 0.0;
  for (const nlohmann::json& c : a["cell"])
  {
    volume += c["volume"].get<double>();
    EXPECT_EQ(c["faces"], 6);
    EXPECT_EQ(c["loops"].get<int>(), static_cast<int>(c["arcsPerLoop"].size()));
  }
  EXPECT_NEAR(volume, a["boxVolume"].get<double>(), 1e-9 * volume);
}

TEST(ToporeconCommand, ReconstructWritesTheSurfaceAndAReport)
{
  const std::string example = std::string(TOPORECON_RESOURCES_DIR) + "/Examples/torus-orthogonal.contour";
  const std::string dir = tcr_test::temporary_folder();
  const std::string output = dir + "/torus.stl";
  const std::string report = dir + "/report.json";
  std::string out, err;
  ASSERT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) + " --genus 1 -o " +
                quote(output) + " --report " + quote(report),
              &out, &err),
    0)
    << err;
  EXPECT_GT(fs::file_size(output), 1000u);
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "success");
  EXPECT_EQ(j["genus"], 1);
  EXPECT_TRUE(j["checks"]["closed"].get<bool>());
  EXPECT_EQ(j["checks"]["selfIntersections"], 0);
  EXPECT_EQ(j["checks"]["curveVerticesOffSurface"], 0);
  EXPECT_EQ(j["cells"], 8);
  EXPECT_EQ(j["candidatesPerCell"].size(), 8u);
  for (const char* stage : { "validate", "arrange", "explore", "select", "surface", "fair", "total" })
  {
    EXPECT_TRUE(j["seconds"].contains(stage)) << stage;
  }
}

TEST(ToporeconCommand, ReconstructUnreachableGenusExitsTwoAndWritesNothing)
{
  const std::string example = std::string(TOPORECON_RESOURCES_DIR) + "/Examples/torus-orthogonal.contour";
  const std::string dir = tcr_test::temporary_folder();
  const std::string output = dir + "/torus.vtp";
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(
              cli() + " reconstruct " + quote(example) + " --genus 0 -o " + quote(output), &out, &err),
    2);
  EXPECT_NE(err.find("reachable"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
  EXPECT_TRUE(fs::is_empty(dir)) << "no temporary file may be left behind";
}

TEST(ToporeconCommand, ReconstructRefusesBadArguments)
{
  const std::string example = std::string(TOPORECON_RESOURCES_DIR) + "/Examples/torus-orthogonal.contour";
  const std::string dir = tcr_test::temporary_folder();
  std::string out, err;
  // No genus, an unknown output format, a missing volume.
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) + " -o " + quote(dir + "/a.vtp"), &out, &err), 2);
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) + " --genus 1 -o " + quote(dir + "/a.xyz"), &out, &err), 2);
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) + " --genus 1 --volume " +
                quote(dir + "/none.nrrd") + " -o " + quote(dir + "/a.vtp"), &out, &err),
    2);
  EXPECT_NE(err.find("none.nrrd"), std::string::npos) << err;
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) +
                " --genus 1 --fairing wavelets -o " + quote(dir + "/a.vtp"), &out, &err),
    2);
  EXPECT_NE(err.find("--fairing"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(ToporeconCommand, GenerateWithAnUnknownVolumeFormatWritesNothing)
{
  const std::string dir = tcr_test::temporary_folder();
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(cli() + " generate torus --planes parallel:3:x --volume " +
                quote(dir + "/v.png") + " -o " + quote(dir + "/t.contour"), &out, &err),
    2);
  EXPECT_NE(err.find(".nrrd"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(dir));
  ASSERT_EQ(tcr_test::run_command(cli() + " generate torus --planes parallel:3:x --volume " +
              quote(dir + "/v.nrrd") + " -o " + quote(dir + "/t.contour"), &out, &err),
    0)
    << err;
  EXPECT_TRUE(fs::exists(dir + "/v.nrrd"));
  EXPECT_TRUE(fs::exists(dir + "/t.contour"));
}
