// Tests of the .csl reader and writer on hand-written files (no .csl file ships with the data):
// a ring and a disc, orientation by nesting, blank lines, empty planes, errors.
#include "io/cross_section_io.h"
#include "io/csl_format.h"
#include "core/file_utilities.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace
{

// Plane 1 (z = 0): a ring, the outer square given clockwise and the hole counter-clockwise
// (the wrong way round for our convention, so the reader must turn both). Plane 2 (x = 1,
// written with the opposite sign of d): a disc (triangle) closed by repeating its first index.
// Plane 3 has no vertices.
const char* kRingAndDisc = "CSLC\n"
                           "3 2\n"
                           "\n"
                           "1 8 2 0 0 1 0\n"
                           "\n"
                           "0 0 0\n0 4 0\n4 4 0\n4 0 0\n"
                           "1 1 0\n3 1 0\n3 3 0\n1 3 0\n"
                           "\n"
                           "4 1 0 1 2 3\n"
                           "4 0 4 5 6 7\n"
                           "\n"
                           "2 3 1 1 0 0 1\n"
                           "1 0 0\n1 2 0\n1 0 2\n"
                           "4 1 0 1 2 0\n"
                           "3 0 0 0 0 1 -7\n";

bool read_text(const std::string& text, tcr::CrossSectionSet& set, std::string* error,
  std::vector<std::string>* warnings = nullptr)
{
  std::istringstream in(text);
  return tcr::read_csl_stream(in, "test.csl", set, error, warnings);
}

void expect_error(const std::string& text, const std::vector<std::string>& parts)
{
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(read_text(text, set, &error)) << text;
  for (const std::string& part : parts)
  {
    EXPECT_NE(error.find(part), std::string::npos) << "message: " << error << "\nmissing: " << part;
  }
}

} // namespace

TEST(CslFormat, RingAndDiscOrientedByNesting)
{
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_text(kRingAndDisc, set, &error, &warnings)) << error;
  EXPECT_TRUE(warnings.empty());
  EXPECT_FALSE(set.labelsExplicit);
  ASSERT_EQ(set.planes.size(), 3u);
  ASSERT_EQ(set.curves.size(), 3u);
  EXPECT_EQ(set.curves[0].plane, 0);
  EXPECT_EQ(set.curves[1].plane, 0);
  EXPECT_EQ(set.curves[2].plane, 1);
  EXPECT_EQ(set.curves_on_plane(2), 0);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), 16.0, 1e-12); // outer: CCW
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[1]), -4.0, 1e-12); // hole: CW
  EXPECT_NEAR(tcr::signed_area(set.planes[1], set.curves[2]), 2.0, 1e-12);  // disc: CCW
  EXPECT_EQ(set.curves[2].points.size(), 3u) << "the repeated closing index is dropped";
  EXPECT_EQ(set.curves[0].points[0], Eigen::Vector3d(0, 0, 0)) << "turning keeps the start";
  // Plane 2 was written "1 0 0 1" although its points have x = 1: the sign of d is fixed.
  EXPECT_NEAR(set.planes[1].origin.x(), 1.0, 1e-15);
  EXPECT_EQ(set.planes[1].normal, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(set.planes[2].origin.z(), 7.0, 1e-15);
  for (const tcr::Curve& c : set.curves)
  {
    EXPECT_EQ(c.label, 1);
  }
}

TEST(CslFormat, RoundTripThroughTheWriterAndTheEntryPoint)
{
  tcr::CrossSectionSet set, again;
  std::string error;
  ASSERT_TRUE(read_text(kRingAndDisc, set, &error)) << error;
  const std::string path = tcr_test::temporary_folder() + "/sections.csl";
  ASSERT_TRUE(tcr::write_cross_sections(set, path, &error)) << error;
  ASSERT_TRUE(tcr::read_cross_sections({ path }, again, &error)) << error;
  ASSERT_EQ(again.planes.size(), set.planes.size());
  ASSERT_EQ(again.curves.size(), set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    EXPECT_EQ(again.curves[c].points, set.curves[c].points);
    EXPECT_EQ(again.curves[c].plane, set.curves[c].plane);
  }
  for (std::size_t p = 0; p < set.planes.size(); ++p)
  {
    EXPECT_LT((again.planes[p].normal - set.planes[p].normal).norm(), 1e-15);
    EXPECT_LT((again.planes[p].origin - set.planes[p].origin).norm(), 1e-12);
  }
}

TEST(CslFormat, MalformedFilesAreRefused)
{
  expect_error("", { "test.csl:", "empty" });
  expect_error("CSL\n1 2\n", { "test.csl:1:", "expected 'CSLC'" });
  std::string range = kRingAndDisc;
  range.replace(range.find("4 0 4 5 6 7"), 11, "4 0 4 5 6 8");
  expect_error(range, { "test.csl:16:", "vertex index 8 out of range" });
  std::string twice = kRingAndDisc;
  twice.replace(twice.find("4 0 4 5 6 7"), 11, "4 0 4 5 4 6");
  expect_error(twice, { "test.csl:16:", "plane 0, component 1", "vertex 4 is used twice",
                        "in this component" });
  // The hole syntax, malformed.
  for (const char* bad : { "4x0", "4h", "h0", "4h-1", "4h0h1", "-4" })
  {
    std::string hole = kRingAndDisc;
    hole.replace(hole.find("4 0 4 5 6 7"), 1, bad);
    expect_error(hole, { "test.csl:16:", "vertex count of plane 0, component 1",
                         "<count>h<component>", std::string("'") + bad + "'" });
  }
  std::string ownHole = kRingAndDisc;
  ownHole.replace(ownHole.find("4 0 4 5 6 7"), 3, "4h1");
  expect_error(ownHole, { "test.csl:16:", "hole of component 1, itself" });
  std::string noParent = kRingAndDisc;
  noParent.replace(noParent.find("4 0 4 5 6 7"), 3, "4h5");
  expect_error(noParent, { "test.csl:16:", "hole of component 5", "components 0 to 1" });
  std::string wrongLabel = kRingAndDisc;
  wrongLabel.replace(wrongLabel.find("4 0 4 5 6 7"), 3, "4h0 3");
  expect_error(wrongLabel, { "test.csl:16:", "a hole with label 3 in component 0 of label 1" });
  // The outer square marked as a hole of the inner one: it lies outside it.
  std::string outside = kRingAndDisc;
  outside.replace(outside.find("4 1 0 1 2 3"), 1, "4h1");
  expect_error(outside, { "test.csl:15:", "hole of component 1", "lies outside that component",
                          "(0, 0, 0)" });
  std::string nan = kRingAndDisc;
  nan.replace(nan.find("1 2 0\n"), 6, "1 nan 0\n");
  expect_error(nan, { "test.csl:20:", "not a finite number" });
  expect_error(std::string(kRingAndDisc).substr(0, 60), { "test.csl:", "plane 0" });
  expect_error("CSLC\n1 2\n1 1000000000 0 0 0 1 0\n0 0 0\n", { "bytes are left" });
  expect_error("CSLC\n1 2\n1 3 1 0 0 1 0\n0 0 0\n1 0 0\n0 1 0\n2 1 0 1\n",
    { "2 distinct vertices", "at least 3" });
  std::string extra = kRingAndDisc;
  extra += "1 2 3\n";
  expect_error(extra, { "unexpected data after the last of the 3 planes" });
}

TEST(CslFormat, MarkedHolesAndSeveralLabels)
{
  // Plane 1: material 1 is a ring (its hole marked "h0", label as the parent's), material 4 a
  // square beside it; plane 2: material 4 only. Orientation in the file is arbitrary.
  const char* text = "CSLC\n"
                     "2 5\n"
                     "1 12 3 0 0 1 0\n"
                     "0 0 0\n4 0 0\n4 4 0\n0 4 0\n"
                     "1 1 0\n1 3 0\n3 3 0\n3 1 0\n"
                     "6 0 0\n8 0 0\n8 2 0\n6 2 0\n"
                     "4 1 0 1 2 3\n"
                     "4h0 1 4 5 6 7\n"
                     "4 4 8 9 10 11\n"
                     "2 4 1 0 0 1 -1\n"
                     "6 0 1\n8 0 1\n8 2 1\n6 2 1\n"
                     "4 4 3 2 1 0\n";
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(text, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 4u);
  EXPECT_EQ(set.curves[0].label, 1);
  EXPECT_EQ(set.curves[1].label, 1);
  EXPECT_EQ(set.curves[2].label, 4);
  EXPECT_EQ(set.curves[3].label, 4);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), 16.0, 1e-12);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[1]), -4.0, 1e-12) << "hole: CW";
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[2]), 4.0, 1e-12);
  EXPECT_NEAR(tcr::signed_area(set.planes[1], set.curves[3]), 4.0, 1e-12);

  // Written back: the hole keeps its mark, every label survives, and a reread is the same.
  const std::string path = tcr_test::temporary_folder() + "/labels.csl";
  ASSERT_TRUE(tcr::write_cross_sections(set, path, &error)) << error;
  std::string written;
  ASSERT_TRUE(tcr::read_file_to_string(path, written, &error)) << error;
  EXPECT_NE(written.find("\n4h0 1 "), std::string::npos) << written;
  EXPECT_NE(written.find("\n2 5\n"), std::string::npos) << "nLabels = largest + 1: " << written;
  tcr::CrossSectionSet again;
  ASSERT_TRUE(tcr::read_cross_sections({ path }, again, &error)) << error;
  ASSERT_EQ(again.curves.size(), set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    EXPECT_EQ(again.curves[c].points, set.curves[c].points);
    EXPECT_EQ(again.curves[c].label, set.curves[c].label);
    EXPECT_EQ(again.curves[c].plane, set.curves[c].plane);
  }

  // Label 0 on an outermost curve is ambiguous once the file has two materials.
  std::string ambiguous = text;
  ambiguous.replace(ambiguous.find("4 4 8 9 10 11"), 3, "4 0");
  expect_error(ambiguous, { "test.csl:18:", "label 0", "2 materials" });
}

TEST(CslFormat, ComponentsSharingAVertexAreReadAsTouchingCurves)
{
  // Two squares of one plane share vertex 2 (two lobes of a segmentation touching).
  const char* text = "CSLC\n1 2\n1 7 2 0 0 1 0\n"
                     "0 0 0\n2 0 0\n2 2 0\n0 2 0\n4 2 0\n4 4 0\n2 4 0\n"
                     "4 1 0 1 2 3\n4 1 2 4 5 6\n";
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(text, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 2u);
  EXPECT_EQ(set.curves[0].points[2], set.curves[1].points[0]);
  EXPECT_GT(tcr::signed_area(set.planes[0], set.curves[1]), 0) << "a lobe, not a hole";

  // A marked hole whose first vertex is its parent's corner: containment is judged elsewhere.
  const char* corner = "CSLC\n1 2\n1 6 2 0 0 1 0\n"
                       "0 0 0\n4 0 0\n4 4 0\n0 4 0\n3 2 0\n2 3 0\n"
                       "4 1 0 1 2 3\n3h0 0 2 4 5\n";
  ASSERT_TRUE(read_text(corner, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 2u);
  EXPECT_EQ(set.curves[1].label, 1);
  EXPECT_LT(tcr::signed_area(set.planes[0], set.curves[1]), 0) << "the hole runs clockwise";
}

TEST(CslFormat, NoisyPlaneEquationIsRefittedWithTheMoveReported)
{
  std::string noisy = kRingAndDisc;
  noisy.replace(noisy.find("3 3 0\n"), 6, "3 3 0.015\n");
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_text(noisy, set, &error, &warnings)) << error;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("test.csl:4: plane 0"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("moved by up to"), std::string::npos) << warnings[0];
  for (std::size_t c = 0; c < 2; ++c)
  {
    for (const Eigen::Vector3d& x : set.curves[c].points)
    {
      EXPECT_NEAR(set.planes[0].normal.dot(x - set.planes[0].origin), 0.0, 1e-12);
    }
  }
  // Far beyond noise (a quarter of the curve's size): not planar.
  std::string bent = kRingAndDisc;
  bent.replace(bent.find("3 3 0\n"), 6, "3 3 1.5\n");
  expect_error(bent, { "test.csl:4:", "plane 0", "does not match", "not planar" });
}
