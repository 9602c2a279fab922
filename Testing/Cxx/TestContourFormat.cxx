// Tests of the .contour reader and writer: the paper's eight examples, the orientation rule,
// round trips, and one test per kind of malformed input.
#include "io/contour_format.h"
#include "io/cross_section_io.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{

bool read_text(const std::string& text, tcr::CrossSectionSet& set, std::string* error,
  std::vector<std::string>* warnings = nullptr)
{
  std::istringstream in(text);
  return tcr::read_contour_stream(in, "test.contour", set, error, warnings);
}

// Expects `text` to be refused with a message containing every one of `parts`.
void expect_error(const std::string& text, const std::vector<std::string>& parts)
{
  tcr::CrossSectionSet set;
  set.source = "unchanged";
  std::string error;
  EXPECT_FALSE(read_text(text, set, &error)) << text;
  for (const std::string& part : parts)
  {
    EXPECT_NE(error.find(part), std::string::npos) << "message: " << error << "\nmissing: " << part;
  }
  EXPECT_EQ(set.source, "unchanged") << "a failed read must leave the set as it was";
}

// Nesting depth of curve c among the curves of its plane (by its first vertex).
int nesting_depth(const tcr::CrossSectionSet& set, std::size_t c)
{
  const tcr::Plane& plane = set.planes[set.curves[c].plane];
  const Eigen::Vector2d p = tcr::project_to_plane(plane, { set.curves[c].points[0] })[0];
  int depth = 0;
  for (std::size_t o = 0; o < set.curves.size(); ++o)
  {
    if (o != c && set.curves[o].plane == set.curves[c].plane &&
      tcr::point_in_polygon(p, tcr::project_to_plane(plane, set.curves[o].points)))
    {
      ++depth;
    }
  }
  return depth;
}

void expect_same(const tcr::CrossSectionSet& a, const tcr::CrossSectionSet& b)
{
  ASSERT_EQ(a.planes.size(), b.planes.size());
  ASSERT_EQ(a.curves.size(), b.curves.size());
  EXPECT_EQ(a.labelsExplicit, b.labelsExplicit);
  for (std::size_t p = 0; p < a.planes.size(); ++p)
  {
    EXPECT_LT((a.planes[p].normal - b.planes[p].normal).norm(), 1e-12) << "plane " << p;
    // Origins may differ along the plane; the planes must be the same.
    EXPECT_LT(std::abs((a.planes[p].origin - b.planes[p].origin).dot(a.planes[p].normal)), 1e-12)
      << "plane " << p;
  }
  for (std::size_t c = 0; c < a.curves.size(); ++c)
  {
    EXPECT_EQ(a.curves[c].plane, b.curves[c].plane) << "curve " << c;
    EXPECT_EQ(a.curves[c].label, b.curves[c].label) << "curve " << c;
    EXPECT_EQ(a.curves[c].points, b.curves[c].points) << "curve " << c;
  }
}

// A ring on z = 2 in the shipped style: outer square clockwise and hole counter-clockwise about
// +z, every edge "i j 0 1".
const char* kRing = "1\n"
                    "0 0 1 -2\n"
                    "8 8\n"
                    "0 0 2\n0 4 2\n4 4 2\n4 0 2\n"
                    "1 1 2\n3 1 2\n3 3 2\n1 3 2\n"
                    "0 1 0 1\n1 2 0 1\n2 3 0 1\n3 0 0 1\n"
                    "4 5 0 1\n5 6 0 1\n6 7 0 1\n7 4 0 1\n";

struct Example
{
  const char* name;
  int planes;
  std::size_t vertices;
};

const Example kExamples[] = { { "chick_dense.contour", 8, 1860 },
  { "chick_sparse.contour", 6, 1379 }, { "hand_dense.contour", 17, 975 },
  { "hand_sparse.contour", 11, 653 }, { "hip.contour", 10, 612 }, { "knot.contour", 6, 581 },
  { "mug.contour", 5, 1083 }, { "vertebrae.contour", 11, 1219 } };

} // namespace

TEST(ContourFormat, ShippedExamplesLoadWithTheirCountsAndOrientation)
{
  for (const Example& example : kExamples)
  {
    SCOPED_TRACE(example.name);
    TCR_REQUIRE_PAPER_EXAMPLE(path, example.name);
    tcr::CrossSectionSet set;
    std::string error;
    std::vector<std::string> warnings;
    ASSERT_TRUE(tcr::read_contour(path, set, &error, &warnings)) << error;
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    EXPECT_EQ(static_cast<int>(set.planes.size()), example.planes);
    EXPECT_EQ(set.vertex_count(), example.vertices);
    EXPECT_TRUE(set.labelsExplicit);
    EXPECT_EQ(set.source, path);
    for (std::size_t c = 0; c < set.curves.size(); ++c)
    {
      const tcr::Curve& curve = set.curves[c];
      EXPECT_EQ(curve.label, 1);
      // The rule measured on these files: material on the left of l1 ... after reading, curves
      // at even nesting depth (outer boundaries) run counter-clockwise, holes clockwise.
      const double area = tcr::signed_area(set.planes[curve.plane], curve);
      const bool outer = nesting_depth(set, c) % 2 == 0;
      EXPECT_EQ(area > 0, outer) << "curve " << c << " on plane " << curve.plane
                                 << " area " << area;
      for (const Eigen::Vector3d& x : curve.points)
      {
        const tcr::Plane& plane = set.planes[curve.plane];
        EXPECT_LT(std::abs((x - plane.origin).dot(plane.normal)), 1e-4);
      }
    }
  }
}

TEST(ContourFormat, ShippedExamplesRoundTrip)
{
  for (const Example& example : kExamples)
  {
    SCOPED_TRACE(example.name);
    TCR_REQUIRE_PAPER_EXAMPLE(path, example.name);
    tcr::CrossSectionSet set, again;
    std::string error;
    ASSERT_TRUE(tcr::read_contour(path, set, &error)) << error;
    const std::string copy = tcr_test::temporary_folder() + "/copy.contour";
    ASSERT_TRUE(tcr::write_contour(set, copy, &error)) << error;
    ASSERT_TRUE(tcr::read_contour(copy, again, &error)) << error;
    expect_same(set, again);
  }
}

TEST(ContourFormat, RingOrientationFollowsLabels)
{
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(kRing, set, &error)) << error;
  ASSERT_EQ(set.planes.size(), 1u);
  ASSERT_EQ(set.curves.size(), 2u);
  EXPECT_NEAR(set.planes[0].origin.z(), 2.0, 1e-15);
  EXPECT_EQ(set.planes[0].normal, Eigen::Vector3d::UnitZ());
  // Outer square turned counter-clockwise (area +16), hole clockwise (area -4); both start at
  // their lowest vertex.
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), 16.0, 1e-12);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[1]), -4.0, 1e-12);
  EXPECT_EQ(set.curves[0].points[0], Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(set.curves[0].points[1], Eigen::Vector3d(4, 0, 2));
}

TEST(ContourFormat, EdgeDirectionAndOrderDoNotMatterOnlyLabelSides)
{
  // The ring's outer square with edges shuffled, some reversed with their labels swapped.
  const std::string text = "1\n0 0 1 -2\n4 4\n0 0 2\n0 4 2\n4 4 2\n4 0 2\n"
                           "2 3 0 1\n1 0 1 0\n3 0 0 1\n2 1 1 0\n";
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(text, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), 16.0, 1e-12);
}

TEST(ContourFormat, OppositeSignOfDIsAccepted)
{
  std::string flipped = kRing;
  flipped.replace(flipped.find("0 0 1 -2"), 8, "0 0 1 2");
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_text(flipped, set, &error, &warnings)) << error;
  EXPECT_TRUE(warnings.empty());
  EXPECT_NEAR(set.planes[0].origin.z(), 2.0, 1e-15);
  EXPECT_EQ(set.planes[0].normal, Eigen::Vector3d::UnitZ());
}

TEST(ContourFormat, UnnormalizedPlaneEquation)
{
  std::string scaled = kRing;
  scaled.replace(scaled.find("0 0 1 -2"), 8, "0 0 5 -10");
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(scaled, set, &error)) << error;
  EXPECT_EQ(set.planes[0].normal, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(set.planes[0].origin.z(), 2.0, 1e-15);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), 16.0, 1e-12);

  // Label sides are relative to (a, b, c): flipping the normal flips which side is material,
  // so the square's outside becomes the material (validation reports the contradiction with
  // nesting); the reader must not silently reinterpret it.
  scaled.replace(scaled.find("0 0 5 -10"), 9, "0 0 -5 10");
  ASSERT_TRUE(read_text(scaled, set, &error)) << error;
  EXPECT_EQ(set.planes[0].normal, -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(set.planes[0].origin.z(), 2.0, 1e-15);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), -16.0, 1e-12);
}

TEST(ContourFormat, WrongDIsRefittedWithAWarning)
{
  std::string off = kRing;
  off.replace(off.find("0 0 1 -2"), 8, "0 0 1 -2.5");
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_text(off, set, &error, &warnings)) << error;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("test.contour:2: plane 0"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("fitted"), std::string::npos) << warnings[0];
  EXPECT_NEAR(set.planes[0].origin.z(), 2.0, 1e-12);
  EXPECT_NEAR(set.planes[0].normal.z(), 1.0, 1e-12);
}

TEST(ContourFormat, NoisyPlaneIsRefittedAndItsVerticesProjected)
{
  // Vertices up to 0.01 off z = 2 (real planes carry noise): far beyond the exact tolerance
  // (1e-4 of the 5.7 diagonal), well inside 1 % of it.
  std::string noisy = kRing;
  noisy.replace(noisy.find("4 4 2\n"), 6, "4 4 2.01\n");
  noisy.replace(noisy.find("1 1 2\n"), 6, "1 1 1.995\n");
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_text(noisy, set, &error, &warnings)) << error;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("test.contour:2: plane 0"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("projected"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("moved by up to"), std::string::npos) << warnings[0];
  for (const tcr::Curve& c : set.curves)
  {
    for (const Eigen::Vector3d& x : c.points)
    {
      EXPECT_NEAR(set.planes[0].normal.dot(x - set.planes[0].origin), 0.0, 1e-12);
      EXPECT_NEAR(x.z(), 2.0, 0.02);
    }
  }
}

TEST(ContourFormat, CurvesOfDifferentMaterialsKeepTheirLabels)
{
  // A triangle of material 1 and one of material 2 on one plane (two organs).
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text("1\n0 0 1 0\n6 6\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n"
                        "0 2 0 1\n2 1 0 1\n1 0 0 1\n3 5 0 2\n5 4 0 2\n4 3 0 2\n",
    set, &error))
    << error;
  ASSERT_EQ(set.curves.size(), 2u);
  EXPECT_EQ(set.curves[0].label, 1);
  EXPECT_EQ(set.curves[1].label, 2);
  EXPECT_GT(tcr::signed_area(set.planes[0], set.curves[0]), 0);
  EXPECT_GT(tcr::signed_area(set.planes[0], set.curves[1]), 0);
}

TEST(ContourFormat, PlaneThatFitsNoVerticesIsAnError)
{
  // One vertex lifted by 1: neither the equation nor a refit fits.
  std::string bent = kRing;
  bent.replace(bent.find("4 4 2\n"), 6, "4 4 3\n");
  expect_error(bent, { "test.contour:2:", "plane 0", "does not match" });
  // A plane equation with the wrong normal (x = 2 for curves on z = 2).
  std::string wrong = kRing;
  wrong.replace(wrong.find("0 0 1 -2"), 8, "1 0 0 -2");
  expect_error(wrong, { "plane 0", "does not match" });
}

TEST(ContourFormat, EmptyPlanesAreKept)
{
  const std::string text = "3\n0 0 1 0\n0 0\n0 0 1 -1\n3 3\n0 0 1\n1 0 1\n0 1 1\n"
                           "0 2 0 1\n2 1 0 1\n1 0 0 1\n1 0 0 -5\n0 0\n";
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(text, set, &error)) << error;
  ASSERT_EQ(set.planes.size(), 3u);
  EXPECT_EQ(set.curves_on_plane(0), 0);
  EXPECT_EQ(set.curves_on_plane(1), 1);
  EXPECT_EQ(set.curves_on_plane(2), 0);
  EXPECT_NEAR(set.planes[2].origin.x(), 5.0, 1e-15);
  EXPECT_EQ(set.curves[0].plane, 1);
  EXPECT_GT(tcr::signed_area(set.planes[1], set.curves[0]), 0);
}

TEST(ContourFormat, UnusedVertexIsDroppedWithAWarning)
{
  std::string text = "1\n0 0 1 0\n4 3\n0 0 0\n1 0 0\n0 1 0\n9 9 0\n0 2 0 1\n2 1 0 1\n1 0 0 1\n";
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(read_text(text, set, &error, &warnings)) << error;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("test.contour:7: plane 0, vertex 3"), std::string::npos)
    << warnings[0];
  EXPECT_EQ(set.vertex_count(), 3u);
}

TEST(ContourFormat, MalformedFilesAreRefusedWithFileAndLine)
{
  expect_error("", { "test.contour:", "empty" });
  expect_error("   \n\n", { "empty" });
  // Truncated in the middle of the vertices.
  expect_error(std::string(kRing).substr(0, 40), { "test.contour:3:", "plane 0",
                                                   "more numbers" });
  std::string lastEdge = kRing;
  lastEdge.resize(lastEdge.size() - 4);
  expect_error(lastEdge, { "test.contour:3:", "needs at least 56 more numbers" });
  // Truncated in the last edge: the byte bound cannot catch it, the end of file does.
  std::string cut = kRing;
  cut.resize(cut.size() - 4);
  cut += std::string(40, ' ');
  expect_error(cut, { "test.contour:", "end of file", "edge 7 of plane 0" });
  // Too few planes declared: leftovers after the last plane.
  const std::string fewer = std::string(kRing) + "0 0 1 -3\n0 0\n";
  expect_error(fewer, { "test.contour:20:", "unexpected data after the last of the 1 planes" });
  // Too few edges declared: the curve is open.
  std::string open = kRing;
  open.replace(open.find("8 8"), 3, "8 7");
  expect_error(open, { "test.contour:8: plane 0, vertex 4", "not closed" });
  // More planes declared than present.
  std::string more = kRing;
  more[0] = '2';
  expect_error(more, { "end of file", "plane 1" });
  // Not a number, NaN, infinity, negative count, fractional count.
  std::string word = kRing;
  word.replace(word.find("0 4 2"), 5, "0 abc 2");
  expect_error(word, { "test.contour:5:", "expected a number", "y of vertex 1 of plane 0",
                       "'abc'" });
  std::string nan = kRing;
  nan.replace(nan.find("0 4 2"), 5, "nan 4 2");
  expect_error(nan, { "test.contour:5:", "not a finite number", "'nan'" });
  std::string inf = kRing;
  inf.replace(inf.find("0 4 2"), 5, "0 inf 2");
  expect_error(inf, { "not a finite number" });
  expect_error("1\n0 0 1 0\n-3 3\n", { "test.contour:3:", "vertex count", "-3" });
  expect_error("1.5\n", { "expected an integer", "plane count" });
  expect_error("1\n0 0 0 1\n0 0\n", { "test.contour:2:", "normal (a, b, c) is zero" });
}

TEST(ContourFormat, HugeCountsAreRefusedBeforeAllocating)
{
  // 10^12 does not even fit the index type; 10^9 does, but the file cannot hold it: both must
  // fail at once (the byte bound), never by trying to allocate gigabytes.
  expect_error("1\n0 0 1 0\n1000000000000 3\n0 0 0\n", { "test.contour:3:", "vertex count" });
  expect_error("1\n0 0 1 0\n1000000000 1000000000\n0 0 0\n",
    { "test.contour:3:", "plane 0 (1000000000 vertices, 1000000000 edges)", "bytes are left" });
  expect_error("2000000000\n0 0 1 0\n0 0\n", { "2000000000 planes", "bytes are left" });
}

TEST(ContourFormat, TopologyErrorsNameThePlaneVertexAndLine)
{
  // Open curve: the last edge is missing.
  expect_error("1\n0 0 1 0\n3 2\n0 0 0\n1 0 0\n0 1 0\n0 1 0 1\n1 2 0 1\n",
    { "test.contour:4: plane 0, vertex 0", "not closed" });
  // Branch: vertex 0 has three edges.
  expect_error("1\n0 0 1 0\n4 4\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 1 0 1\n1 2 0 1\n2 0 0 1\n"
               "0 3 0 1\n",
    { "plane 0, vertex 0", "3 edges meet" });
  // Index out of range.
  expect_error("1\n0 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 1 0 1\n1 3 0 1\n2 0 0 1\n",
    { "test.contour:8:", "edge 1 (1 3)", "index 3 out of range", "3 vertices" });
  // Self-loop.
  expect_error("1\n0 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 0 0 1\n1 2 0 1\n2 0 0 1\n",
    { "test.contour:7:", "joins a vertex to itself" });
  // Same label on both sides.
  expect_error("1\n0 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 1 1 1\n1 2 0 1\n2 0 0 1\n",
    { "test.contour:7:", "both sides have label 1" });
  // Two materials on one edge; one curve whose edges change material.
  expect_error("1\n0 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 1 2 1\n1 2 0 1\n2 0 0 1\n",
    { "test.contour:7:", "labels 2 and 1", "shared by two materials", "not supported" });
  expect_error("1\n0 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 2 0 1\n2 1 0 1\n1 0 0 2\n",
    { "test.contour:9:", "material 2 at this edge", "material 1 at line 7",
      "bounds one material" });
  // Labels that switch sides along one curve.
  expect_error("1\n0 0 1 0\n3 3\n0 0 0\n1 0 0\n0 1 0\n0 1 0 1\n1 2 1 0\n2 0 0 1\n",
    { "plane 0, curve through vertex 0", "changes sides" });
  // A two-vertex "cycle" (a doubled edge).
  expect_error("1\n0 0 1 0\n2 2\n0 0 0\n1 0 0\n0 1 0 1\n1 0 1 0\n",
    { "at least 3 vertices" });
}

TEST(ContourFormat, WriteReproducesLabelsAndShippedEdgeStyle)
{
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(kRing, set, &error)) << error;
  set.curves[0].label = set.curves[1].label = 3;
  std::ostringstream out;
  ASSERT_TRUE(tcr::write_contour_stream(set, out, &error)) << error;
  // Every edge written as "i j 0 L" (outside on the left), like the shipped files.
  EXPECT_NE(out.str().find("\n1 0 0 3\n"), std::string::npos) << out.str();
  tcr::CrossSectionSet again;
  ASSERT_TRUE(read_text(out.str(), again, &error)) << error;
  expect_same(set, again);
  EXPECT_EQ(again.curves[0].label, 3);
}

TEST(ContourFormat, WriterRefusesInvalidSets)
{
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(kRing, set, &error)) << error;
  std::ostringstream out;
  tcr::CrossSectionSet bad = set;
  bad.curves[1].label = 0;
  EXPECT_FALSE(tcr::write_contour_stream(bad, out, &error));
  EXPECT_NE(error.find("curve 1: label 0"), std::string::npos) << error;
  bad = set;
  bad.curves[0].plane = 4;
  EXPECT_FALSE(tcr::write_contour_stream(bad, out, &error));
  EXPECT_NE(error.find("plane index 4 out of range"), std::string::npos) << error;
}

TEST(ContourFormat, FailedWriteLeavesNoFileAndKeepsAnExistingOne)
{
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(read_text(kRing, set, &error)) << error;
  // A NaN in the last curve is found only after most of the file has been written.
  set.curves[1].points[3].x() = std::nan("");
  const std::string folder = tcr_test::temporary_folder();
  const std::string path = folder + "/out.contour";
  EXPECT_FALSE(tcr::write_contour(set, path, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("vertex 3: non-finite"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(folder)) << "a failed write left a file behind";

  tcr_test::write_text(path, "old content");
  EXPECT_FALSE(tcr::write_cross_sections(set, path, &error));
  std::ifstream in(path);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "old content");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}

TEST(ContourFormat, MissingFileIsAnError)
{
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_contour("/nonexistent/x.contour", set, &error));
  EXPECT_NE(error.find("/nonexistent/x.contour: cannot open"), std::string::npos) << error;
  EXPECT_FALSE(tcr::write_contour(set, "/nonexistent/folder/x.contour", &error));
  EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
}
