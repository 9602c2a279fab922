// The command line end to end: exit codes, JSON on stdout, messages on stderr, and no output
// file when anything fails.
#include "surfacing/surface_checks.h"
#include "surfacing/surface_polydata.h"
#include "test_support.h"

#include <vtkCompositeDataSet.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLMultiBlockDataReader.h>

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
  // The best score of each genus searched (0 and 1 here): the chosen genus's is the score.
  ASSERT_TRUE(j["genusScores"].is_array());
  ASSERT_FALSE(j["genusScores"].empty());
  const nlohmann::json& last = j["genusScores"].back();
  EXPECT_EQ(last["genus"], 1);
  EXPECT_EQ(last["score"].get<double>(), j["score"].get<double>());
  EXPECT_EQ(j["genusScoresSearchedUpTo"], 1);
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
  const std::string report = tcr_test::temporary_folder() + "/report.json";
  std::string out, err;
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) + " --genus 0 -o " +
                quote(output) + " --report " + quote(report), &out, &err),
    2);
  EXPECT_NE(err.find("reachable"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
  EXPECT_TRUE(fs::is_empty(dir)) << "no temporary file may be left behind";
  // The report names every reachable genus with its best score.
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "unreachable");
  ASSERT_FALSE(j["genusScores"].empty());
  std::vector<int> scored;
  for (const nlohmann::json& g : j["genusScores"])
  {
    scored.push_back(g["genus"].get<int>());
    EXPECT_TRUE(g["score"].is_number());
  }
  EXPECT_EQ(scored, j["reachableGenera"].get<std::vector<int>>());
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
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(example) +
                " --genus 1 --prior-beta -3 -o " + quote(dir + "/a.vtp"), &out, &err),
    2);
  EXPECT_NE(err.find("--prior-beta >= 0"), std::string::npos) << err;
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

TEST(ToporeconCommand, SeveralLabelsGiveOneSurfacePerLabelOrNothing)
{
  const std::string dir = tcr_test::temporary_folder();
  const std::string curves = dir + "/organs.csl";
  std::string out, err;
  // A torus (label 1) beside a sphere (label 2), cut by the same planes, through .csl.
  ASSERT_EQ(tcr_test::run_command(cli() + " generate torus,sphere --planes parallel:6:z+oblique:2:5 -o " +
                quote(curves), &out, &err),
    0)
    << err;

  ASSERT_EQ(tcr_test::run_command(cli() + " inspect " + quote(curves), &out, &err), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(out)["labels"], nlohmann::json::array({ 1, 2 }));

  // Per-label genus into a multi-block: blocks named by label, each surface valid.
  const std::string vtm = dir + "/organs.vtm";
  const std::string report = dir + "/organs.json";
  ASSERT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(curves) +
                " --genus 1:1,2:0 --quiet --mesh-density 0.08 -o " + quote(vtm) + " --report " + quote(report),
              &out, &err),
    0)
    << err;
  EXPECT_NE(out.find("label 1, genus 1"), std::string::npos) << out;
  EXPECT_NE(out.find("label 2, genus 0"), std::string::npos) << out;
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(vtm.c_str());
  reader->Update();
  vtkMultiBlockDataSet* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  ASSERT_NE(blocks, nullptr);
  ASSERT_EQ(blocks->GetNumberOfBlocks(), 2u);
  const int genus[] = { 1, 0 };
  for (unsigned int b = 0; b < 2; ++b)
  {
    EXPECT_STREQ(blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()),
      std::to_string(b + 1).c_str());
    tcr::TriangleSurface surface;
    ASSERT_TRUE(tcr::polydata_to_surface(vtkPolyData::SafeDownCast(blocks->GetBlock(b)), surface));
    const tcr::SurfaceReport check = tcr::check_surface(surface);
    EXPECT_TRUE(check.valid(genus[b])) << "label " << b + 1 << ": " << check.problem(genus[b]);
  }
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "success");
  ASSERT_EQ(j["labels"].size(), 2u);
  EXPECT_EQ(j["labels"][0]["label"], 1);
  EXPECT_EQ(j["labels"][0]["genus"], 1);
  EXPECT_EQ(j["labels"][1]["genus"], 0);
  EXPECT_TRUE(j["contactsChecked"].get<bool>());
  EXPECT_TRUE(j["contacts"].empty()) << "the shapes stand 15 mm apart";

  // One genus for every label, one file per label beside OUT.
  ASSERT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(curves) +
                " --genus 1 --quiet --mesh-density 0.08 -o " + quote(dir + "/organs.stl"), &out, &err),
    0)
    << err;
  EXPECT_TRUE(fs::exists(dir + "/organs-label1.stl"));
  EXPECT_TRUE(fs::exists(dir + "/organs-label2.stl"));
  EXPECT_FALSE(fs::exists(dir + "/organs.stl"));

  // Nothing is written unless every label succeeds: genus 2 is unreachable for the sphere's
  // few curves after the torus succeeded.
  const std::string none = dir + "/none";
  fs::create_directory(none);
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(curves) +
                " --genus 1:1,2:7 --quiet --mesh-density 0.08 -o " + quote(none + "/x.vtp"), &out, &err),
    2);
  EXPECT_NE(err.find("label 2: "), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(none)) << "label 1's surface must not be left behind";

  // Bad per-label genus specifications.
  for (const char* spec : { "1:1", "1:1,2:0,9:0", "1:x", "0:1,2:0", "1:1,1:2,2:0", "1:-1,2:0" })
  {
    EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(curves) + " --genus " + spec +
                  " --quiet -o " + quote(none + "/x.vtm"), &out, &err),
      2)
      << spec;
    EXPECT_TRUE(fs::is_empty(none)) << spec;
  }
  EXPECT_EQ(tcr_test::run_command(cli() + " reconstruct " + quote(curves) +
                " --genus 1:1 --quiet -o " + quote(none + "/x.vtm"), &out, &err),
    2);
  EXPECT_NE(err.find("no genus is given for label 2"), std::string::npos) << err;
}

TEST(ToporeconCommand, CslRepairsAreReportedAndMalformedHoleMarksExitTwoWithTheLine)
{
  const std::string dir = tcr_test::temporary_folder();
  // A square with a marked hole, the hole's plane equation a little noisy.
  const std::string ok = tcr_test::write_text(dir + "/ring.csl",
    "CSLC\n1 2\n1 8 2 0 0 1 -0.01\n"
    "0 0 0\n40 0 0\n40 40 0\n0 40 0\n10 10 0.02\n30 10 0\n30 30 0.02\n10 30 0\n"
    "4 1 0 1 2 3\n4h0 1 4 5 6 7\n");
  std::string out, err;
  ASSERT_EQ(tcr_test::run_command(cli() + " inspect " + quote(ok), &out, &err), 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j["readerWarnings"].size(), 1u) << out;
  EXPECT_NE(j["readerWarnings"][0].get<std::string>().find("ring.csl:3: plane 0"),
    std::string::npos);
  EXPECT_NE(err.find("warning: "), std::string::npos) << "repairs are also printed";
  const std::string bad = tcr_test::write_text(dir + "/bad.csl",
    "CSLC\n1 2\n1 8 2 0 0 1 0\n"
    "0 0 0\n40 0 0\n40 40 0\n0 40 0\n10 10 0\n30 10 0\n30 30 0\n10 30 0\n"
    "4 1 0 1 2 3\n4h 1 4 5 6 7\n");
  EXPECT_EQ(tcr_test::run_command(cli() + " inspect " + quote(bad), &out, &err), 2);
  EXPECT_NE(err.find("bad.csl:13:"), std::string::npos) << err;
  EXPECT_NE(err.find("'4h'"), std::string::npos) << err;
}
