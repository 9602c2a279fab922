// Tests of the Slicer markups reader: coordinate systems, several markups and files, undefined
// control points, open curves, grouping of coplanar curves, oblique planes, and the writer.
#include "io/cross_section_io.h"
#include "io/markups_format.h"
#include "pipeline_test_inputs.h"
#include "validation/validate_cross_sections.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{

// A closed-curve markup; `points` is "[x,y,z]" text per control point, `extra` more fields.
std::string markup(const std::vector<std::array<double, 3>>& points,
  const std::string& extra = "", const std::string& type = "ClosedCurve",
  const std::vector<std::string>& status = {})
{
  std::ostringstream s;
  s.precision(17);
  s << "{\"type\": \"" << type << "\", \"name\": \"CC\"" << extra << ", \"controlPoints\": [";
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    s << (i ? ", " : "") << "{\"id\": \"" << i + 1 << "\", \"position\": [" << points[i][0]
      << ", " << points[i][1] << ", " << points[i][2] << "]";
    if (i < status.size())
    {
      s << ", \"positionStatus\": \"" << status[i] << "\"";
    }
    s << "}";
  }
  s << "]}";
  return s.str();
}

std::string document(const std::vector<std::string>& markups)
{
  std::string s = "{\"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/master/"
                  "Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#\", "
                  "\"markups\": [";
  for (std::size_t i = 0; i < markups.size(); ++i)
  {
    s += (i ? ", " : "") + markups[i];
  }
  return s + "]}";
}

std::vector<std::array<double, 3>> square(double z, double x0 = 0, double size = 10)
{
  return { { x0, 0, z }, { x0 + size, 0, z }, { x0 + size, size, z }, { x0, size, z } };
}

std::string write_file(const std::string& name, const std::string& text)
{
  static const std::string folder = tcr_test::temporary_folder();
  return tcr_test::write_text(folder + "/" + name, text);
}

} // namespace

TEST(MarkupsFormat, LpsIsTheDefaultAndIsConvertedToRas)
{
  const std::string path = write_file("lps.mrk.json", document({ markup(square(5)) }));
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_FALSE(set.labelsExplicit);
  EXPECT_EQ(set.curves[0].label, 1);
  EXPECT_EQ(set.curves[0].points[1], Eigen::Vector3d(-10, 0, 5));
  EXPECT_EQ(set.curves[0].points[2], Eigen::Vector3d(-10, -10, 5));

  const std::string lps = write_file("lps2.mrk.json",
    document({ markup(square(5), ", \"coordinateSystem\": \"LPS\"") }));
  tcr::CrossSectionSet same;
  ASSERT_TRUE(tcr::read_markups({ lps }, same, &error)) << error;
  EXPECT_EQ(same.curves[0].points, set.curves[0].points);
}

TEST(MarkupsFormat, RasIsKeptAsIs)
{
  const std::string path = write_file("ras.mrk.json",
    document({ markup(square(5), ", \"coordinateSystem\": \"RAS\", \"coordinateUnits\": \"mm\"") }));
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error)) << error;
  EXPECT_EQ(set.curves[0].points[2], Eigen::Vector3d(10, 10, 5));
  EXPECT_NEAR(std::abs(set.planes[0].normal.z()), 1.0, 1e-12);
  EXPECT_NEAR(set.planes[0].origin.z(), 5.0, 1e-12);
}

TEST(MarkupsFormat, UnsupportedCoordinateSystemOrUnits)
{
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_markups({ write_file("ijk.mrk.json",
                 document({ markup(square(5), ", \"coordinateSystem\": \"IJK\"") })) },
    set, &error));
  EXPECT_NE(error.find("markup 0 ('CC'): coordinateSystem 'IJK'"), std::string::npos) << error;
  EXPECT_FALSE(tcr::read_markups({ write_file("um.mrk.json",
                 document({ markup(square(5), ", \"coordinateUnits\": \"um\"") })) },
    set, &error));
  EXPECT_NE(error.find("coordinateUnits 'um'"), std::string::npos) << error;
}

TEST(MarkupsFormat, SeveralMarkupsAreGroupedByPlane)
{
  const std::string ras = ", \"coordinateSystem\": \"RAS\"";
  // Two curves on z = 5 (one nested in the other), one on z = 6 and one on z = 5 + 1e-5.
  const std::string path = write_file("many.mrk.json",
    document({ markup(square(5, 0, 10), ras), markup(square(6), ras),
      markup(square(5, 2, 3), ras), markup(square(5 + 1e-5, 20, 5), ras) }));
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 4u);
  ASSERT_EQ(set.planes.size(), 2u);
  EXPECT_EQ(set.curves[0].plane, 0);
  EXPECT_EQ(set.curves[1].plane, 1);
  EXPECT_EQ(set.curves[2].plane, 0);
  EXPECT_EQ(set.curves[3].plane, 0) << "1e-5 off is coplanar within the tolerance";
  for (const tcr::Curve& c : set.curves)
  {
    for (const Eigen::Vector3d& x : c.points)
    {
      const tcr::Plane& p = set.planes[c.plane];
      EXPECT_LT(std::abs((x - p.origin).dot(p.normal)), 1e-5);
    }
  }
}

TEST(MarkupsFormat, SeveralFilesAreMergedBeforeGrouping)
{
  const std::string ras = ", \"coordinateSystem\": \"RAS\"";
  const std::string a = write_file("a.mrk.json", document({ markup(square(5), ras) }));
  const std::string b = write_file("b.mrk.json",
    document({ markup(square(5, 20), ras), markup(square(9), ras) }));
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_markups({ a, b }, set, &error)) << error;
  ASSERT_EQ(set.curves.size(), 3u);
  EXPECT_EQ(set.planes.size(), 2u);
  EXPECT_EQ(set.curves[0].plane, set.curves[1].plane);
  EXPECT_EQ(set.source, a + ", " + b);
  tcr::CrossSectionSet viaEntry;
  ASSERT_TRUE(tcr::read_cross_sections({ a, b }, viaEntry, &error)) << error;
  EXPECT_EQ(viaEntry.planes.size(), 2u);
  EXPECT_EQ(viaEntry.curves.size(), 3u);
  EXPECT_FALSE(viaEntry.labelsExplicit);
}

TEST(MarkupsFormat, UndefinedControlPointsAreSkippedWithAWarning)
{
  auto points = square(5);
  points.push_back({ 99, 99, 99 });
  const std::string path = write_file("undefined.mrk.json",
    document({ markup(points, "", "ClosedCurve", { "defined", "defined", "defined", "defined",
      "undefined" }) }));
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error, &warnings)) << error;
  EXPECT_EQ(set.curves[0].points.size(), 4u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("markup 0 ('CC'): 1 control point(s) with positionStatus "
                             "'undefined'"),
    std::string::npos)
    << warnings[0];
}

TEST(MarkupsFormat, OpenCurveIsAnError)
{
  const std::string path = write_file("open.mrk.json",
    document({ markup(square(5)), markup(square(6), "", "Curve") }));
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_markups({ path }, set, &error));
  EXPECT_NE(error.find(path + ", markup 1 ('CC'): an open curve"), std::string::npos) << error;
}

TEST(MarkupsFormat, OtherMarkupTypesAreSkipped)
{
  const std::string path = write_file("mixed.mrk.json",
    document({ markup({ { 1, 2, 3 } }, "", "Fiducial"), markup(square(5)) }));
  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error, &warnings)) << error;
  EXPECT_EQ(set.curves.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("type 'Fiducial' is not a closed curve"), std::string::npos);
}

TEST(MarkupsFormat, ObliquePlane)
{
  // A hexagon on the plane through (1, 2, 3) with normal (1, 1, 1) / sqrt(3).
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 1).normalized();
  const Eigen::Vector3d u = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d v = n.cross(u);
  const Eigen::Vector3d o(1, 2, 3);
  std::vector<std::array<double, 3>> points;
  for (int k = 0; k < 6; ++k)
  {
    const double a = k * M_PI / 3;
    const Eigen::Vector3d x = o + 4 * std::cos(a) * u + 4 * std::sin(a) * v;
    points.push_back({ x.x(), x.y(), x.z() });
  }
  const std::string path = write_file("oblique.mrk.json",
    document({ markup(points, ", \"coordinateSystem\": \"RAS\"") }));
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error)) << error;
  ASSERT_EQ(set.planes.size(), 1u);
  EXPECT_NEAR(std::abs(set.planes[0].normal.dot(n)), 1.0, 1e-12);
  EXPECT_NEAR((set.planes[0].origin - o).dot(n), 0.0, 1e-12);
}

TEST(MarkupsFormat, NonPlanarCurveIsAnError)
{
  auto points = square(5);
  points[2][2] = 8; // 3 mm off on a 14 mm curve
  const std::string path = write_file("bent.mrk.json", document({ markup(points) }));
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_markups({ path }, set, &error));
  EXPECT_NE(error.find("markup 0 ('CC'): the curve is not planar"), std::string::npos) << error;
}

TEST(MarkupsFormat, BrokenFilesAreErrors)
{
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_markups({ write_file("bad.mrk.json", "{\"markups\": [") }, set, &error));
  EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
  EXPECT_FALSE(tcr::read_markups({ write_file("nomarkups.mrk.json", "{}") }, set, &error));
  EXPECT_NE(error.find("no 'markups' array"), std::string::npos) << error;
  EXPECT_FALSE(tcr::read_markups({ write_file("two.mrk.json",
                 document({ markup({ { 0, 0, 0 }, { 1, 0, 0 } }) })) },
    set, &error));
  EXPECT_NE(error.find("2 control points; a drawn cross-section needs at least 4"),
    std::string::npos)
    << error;
  // Three points: Slicer shows a round loop through them, their polygon is a triangle.
  EXPECT_FALSE(tcr::read_markups({ write_file("three.mrk.json",
                 document({ markup(square(0)), markup({ { 0, 0, 5 }, { 1, 0, 5 }, { 0, 1, 5 } }) })) },
    set, &error));
  EXPECT_NE(error.find("markup 1 ('CC'): 3 control points"), std::string::npos) << error;
  EXPECT_NE(error.find("add points along the outline"), std::string::npos) << error;
  EXPECT_FALSE(tcr::read_markups({ write_file("pos.mrk.json",
                 document({ "{\"type\": \"ClosedCurve\", \"controlPoints\": [{\"position\": "
                            "[1, 2]}]}" })) },
    set, &error));
  EXPECT_NE(error.find("markup 0, control point 0: 'position' is not an array of 3 numbers"),
    std::string::npos)
    << error;
  EXPECT_FALSE(tcr::read_markups({ write_file("empty.mrk.json", document({})) }, set, &error));
  EXPECT_NE(error.find("no closed curves"), std::string::npos) << error;
  EXPECT_FALSE(tcr::read_markups({ "/nonexistent.mrk.json" }, set, &error));
  EXPECT_NE(error.find("/nonexistent.mrk.json: cannot open"), std::string::npos) << error;
}

TEST(MarkupsFormat, WriterRoundTrip)
{
  const std::string ras = ", \"coordinateSystem\": \"RAS\"";
  const std::string path = write_file("src.mrk.json",
    document({ markup(square(5, 0, 10), ras), markup(square(6, 0.5, 7.25), ras) }));
  tcr::CrossSectionSet set, again;
  std::string error;
  ASSERT_TRUE(tcr::read_markups({ path }, set, &error)) << error;
  const std::string copy = write_file("copy.mrk.json", "");
  ASSERT_TRUE(tcr::write_cross_sections(set, copy, &error)) << error;
  ASSERT_TRUE(tcr::read_markups({ copy }, again, &error)) << error;
  ASSERT_EQ(again.curves.size(), set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    EXPECT_EQ(again.curves[c].points, set.curves[c].points);
    EXPECT_EQ(again.curves[c].plane, set.curves[c].plane);
  }
}

TEST(MarkupsFormat, GeneratedSliceViewsInLpsWithNoiseAndOtherMarkups)
{
  // What a Slicer user saves: dense closed curves (hundreds of points, as drawn or as a
  // segmentation's outlines) on oblique reformatted views, a hair off their planes, in LPS,
  // beside fiducials and a line in the same scene. A torus cut through its hole gives nested
  // curves on one plane.
  const tcr::CrossSectionSet truth =
    tcr_test::generated_sections("torus", "parallel:3:z+oblique:3:21", 0.003);
  std::size_t densest = 0;
  bool nested = false;
  for (int p = 0; p < static_cast<int>(truth.planes.size()); ++p)
  {
    nested = nested || truth.curves_on_plane(p) >= 2;
  }
  ASSERT_TRUE(nested) << "the fixture must hold a plane with a curve inside another";
  const double hair = 1e-4 * truth.bounds().diagonal();
  std::vector<std::string> markups;
  unsigned state = 12345;
  auto jitter = [&]() {
    state = state * 1103515245u + 12345u;
    return ((state >> 8) % 2001) / 1000.0 - 1.0; // in [-1, 1]
  };
  for (const tcr::Curve& c : truth.curves)
  {
    densest = std::max(densest, c.points.size());
    std::vector<std::array<double, 3>> lps;
    for (const Eigen::Vector3d& x : c.points)
    {
      const Eigen::Vector3d off = x + hair * jitter() * truth.planes[c.plane].normal;
      lps.push_back({ -off.x(), -off.y(), off.z() });
    }
    markups.push_back(markup(lps, ", \"coordinateSystem\": \"LPS\""));
  }
  markups.push_back(markup({ { 1, 2, 3 } }, "", "Fiducial"));
  markups.push_back(markup({ { 1, 2, 3 }, { 4, 5, 6 } }, "", "Line"));
  ASSERT_GE(densest, 200u) << "hundreds of points per curve";
  const std::string path = write_file("scene.mrk.json", document(markups));

  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(tcr::read_cross_sections({ path }, set, &error, &warnings)) << error;
  EXPECT_EQ(warnings.size(), 2u) << "the fiducial and the line are skipped, with a warning each";
  ASSERT_EQ(set.planes.size(), truth.planes.size());
  ASSERT_EQ(set.curves.size(), truth.curves.size());
  const tcr::ValidationReport report = tcr::validate_cross_sections(set);
  ASSERT_TRUE(report.ok()) << report.first_error();
  // Back in RAS, every curve where it was (up to the hair), on a plane parallel to the truth's.
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    const tcr::Plane& plane = set.planes[set.curves[c].plane];
    const tcr::Plane& truePlane = truth.planes[truth.curves[c].plane];
    EXPECT_GT(std::abs(plane.normal.dot(truePlane.normal)), 1.0 - 1e-6);
    double farthest = 0.0;
    for (const Eigen::Vector3d& x : truth.curves[c].points)
    {
      double nearest = 1e300;
      for (const Eigen::Vector3d& y : set.curves[c].points)
      {
        nearest = std::min(nearest, (x - y).norm());
      }
      farthest = std::max(farthest, nearest);
    }
    EXPECT_LT(farthest, 3 * hair) << "curve " << c;
    // Orientation from nesting: the same sides as the truth's.
    EXPECT_EQ(tcr::signed_area(plane, set.curves[c]) > 0,
      tcr::signed_area(truePlane, truth.curves[c]) > 0)
      << "curve " << c;
  }
}
