// Several labels: splitting a set by label, the genus per label, the contact check between the
// surfaces, and a generated two-organ case end to end against the binary runs of its labels.
#include "pipeline/label_sets.h"
#include "pipeline/multi_label_reconstruction.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"

#include <gtest/gtest.h>

namespace
{

// An axis-aligned box surface (12 triangles, outward) from lo to hi.
tcr::TriangleSurface box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  tcr::TriangleSurface s;
  for (int k = 0; k < 8; ++k)
  {
    s.points.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  }
  s.triangles = { { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 }, { 1, 5, 4 },
    { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  return s;
}

tcr::LabelReconstruction labelled(int label, const tcr::TriangleSurface& surface)
{
  tcr::LabelReconstruction l;
  l.label = label;
  l.result.surface.surface = surface;
  return l;
}

const tcr::CrossSectionSet& torus_and_sphere()
{
  static const tcr::CrossSectionSet set = [] {
    std::string error;
    tcr::CrossSectionSet s = tcr::generate_labelled_cross_sections(
      { tcr::make_shape("torus"), tcr::make_shape("sphere") }, 15.0, "parallel:5:z+oblique:2:5",
      tcr::SliceOptions(), &error);
    EXPECT_TRUE(error.empty()) << error;
    return s;
  }();
  return set;
}

tcr::ReconstructionOptions fast_options()
{
  tcr::ReconstructionOptions o;
  o.exploration.triangulation.density = 0.08;
  return o;
}

} // namespace

TEST(MultiLabelReconstruction, SelectLabelKeepsEveryPlaneAndOnlyItsCurves)
{
  const tcr::CrossSectionSet& set = torus_and_sphere();
  EXPECT_EQ(tcr::material_labels(set), (std::vector<int>{ 1, 2 }));
  EXPECT_EQ(tcr::labels_text({ 1, 4, 7 }), "1, 4 and 7");
  std::size_t curves = 0;
  for (int label : { 1, 2 })
  {
    const tcr::CrossSectionSet one = tcr::select_label(set, label);
    EXPECT_EQ(one.planes.size(), set.planes.size());
    EXPECT_EQ(tcr::material_labels(one), std::vector<int>{ label });
    curves += one.curves.size();
  }
  EXPECT_EQ(curves, set.curves.size());
  // The torus stands left of the sphere.
  for (const tcr::Curve& c : set.curves)
  {
    EXPECT_EQ(c.label, c.points[0].x() < 0 ? 1 : 2);
  }
}

TEST(MultiLabelReconstruction, ContactsAreFoundBetweenSurfacesOnly)
{
  std::vector<tcr::LabelSurfaceContact> contacts;
  // Apart: none. Overlapping boxes: one contact of labels 2 and 5; the third box touches none.
  ASSERT_TRUE(tcr::label_surface_contacts(
    { labelled(2, box({ 0, 0, 0 }, { 1, 1, 1 })), labelled(5, box({ 2, 0, 0 }, { 3, 1, 1 })) },
    contacts));
  EXPECT_TRUE(contacts.empty());
  ASSERT_TRUE(tcr::label_surface_contacts({ labelled(2, box({ 0, 0, 0 }, { 1, 1, 1 })),
                                            labelled(5, box({ 0.5, 0.2, 0.2 }, { 1.5, 0.8, 0.8 })),
                                            labelled(7, box({ 5, 5, 5 }, { 6, 6, 6 })) },
    contacts));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].label, 2);
  EXPECT_EQ(contacts[0].otherLabel, 5);
  EXPECT_GT(contacts[0].trianglePairs, 0);
  // A box inside another does not intersect it.
  ASSERT_TRUE(tcr::label_surface_contacts(
    { labelled(1, box({ 0, 0, 0 }, { 3, 3, 3 })), labelled(2, box({ 1, 1, 1 }, { 2, 2, 2 })) },
    contacts));
  EXPECT_TRUE(contacts.empty());
}

TEST(MultiLabelReconstruction, EachLabelGetsItsGenusAndMatchesItsBinaryRun)
{
  const tcr::CrossSectionSet& set = torus_and_sphere();
  tcr::ReconstructionOptions options = fast_options();
  options.genus = -1;
  tcr::MultiLabelResult result;
  double last = 0.0;
  bool rising = true;
  ASSERT_TRUE(tcr::reconstruct_labels(set, { { 1, 1 }, { 2, 0 } }, options, {}, result,
    [&](double f) {
      rising = rising && f >= last - 1e-12;
      last = f;
      return true;
    }))
    << result.message;
  EXPECT_TRUE(rising);
  EXPECT_DOUBLE_EQ(last, 1.0);
  ASSERT_EQ(result.labels.size(), 2u);
  EXPECT_TRUE(result.contactsChecked);
  EXPECT_TRUE(result.contacts.empty());
  for (const tcr::LabelReconstruction& l : result.labels)
  {
    EXPECT_EQ(l.result.check.genus, l.genus);
    EXPECT_EQ(l.genus, l.label == 1 ? 1 : 0);
    // The same surface as the binary pipeline on that label alone (the whole-set validation
    // changes nothing here: the labels' curves are far apart).
    tcr::ReconstructionOptions one = fast_options();
    one.genus = l.genus;
    tcr::ReconstructionResult binary;
    ASSERT_TRUE(tcr::reconstruct(tcr::select_label(set, l.label), one, {}, binary))
      << binary.message;
    EXPECT_EQ(binary.surface.surface.points, l.result.surface.surface.points);
    EXPECT_EQ(binary.surface.surface.triangles, l.result.surface.surface.triangles);
  }
  const std::string json = tcr::multi_label_report_json(result, options);
  EXPECT_NE(json.find("\"contacts\": []"), std::string::npos);

  // The binary pipeline refuses the mixed set, naming the labels.
  tcr::ReconstructionResult mixed;
  options.genus = 1;
  EXPECT_FALSE(tcr::reconstruct(set, options, {}, mixed));
  EXPECT_EQ(mixed.status, tcr::ReconstructionStatus::InvalidInput);
  EXPECT_NE(mixed.message.find("labels 1 and 2"), std::string::npos) << mixed.message;
}

TEST(MultiLabelReconstruction, AMissingOrForeignGenusIsInvalidInput)
{
  const tcr::CrossSectionSet& set = torus_and_sphere();
  tcr::ReconstructionOptions options = fast_options();
  options.genus = -1;
  tcr::MultiLabelResult result;
  EXPECT_FALSE(tcr::reconstruct_labels(set, { { 1, 1 } }, options, {}, result));
  EXPECT_EQ(result.status, tcr::ReconstructionStatus::InvalidInput);
  EXPECT_NE(result.message.find("no genus is given for label 2"), std::string::npos)
    << result.message;
  EXPECT_FALSE(tcr::reconstruct_labels(set, { { 1, 1 }, { 2, 0 }, { 3, 0 } }, options, {}, result));
  EXPECT_NE(result.message.find("label 3, which has no curves"), std::string::npos)
    << result.message;
  EXPECT_TRUE(result.labels.empty()) << "refused before anything was built";
}

TEST(MultiLabelReconstruction, CurvesOfDifferentLabelsThatCrossAreRefused)
{
  tcr::CrossSectionSet set;
  set.planes.push_back({ Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ() });
  for (int label : { 1, 2 })
  {
    tcr::Curve c;
    c.label = label;
    for (int i = 0; i < 32; ++i)
    {
      const double a = 2.0 * M_PI * i / 32;
      c.points.emplace_back(1.2 * (label - 1) + std::cos(a), std::sin(a), 0.0);
    }
    set.curves.push_back(c);
  }
  tcr::ReconstructionOptions options = fast_options();
  tcr::MultiLabelResult result;
  EXPECT_FALSE(tcr::reconstruct_labels(set, {}, options, {}, result));
  EXPECT_EQ(result.status, tcr::ReconstructionStatus::InvalidInput);
  EXPECT_NE(result.message.find("curves 1 and 2 on plane 1 cross or touch"), std::string::npos)
    << result.message;
  EXPECT_NE(result.message.find("different materials (labels 1 and 2)"), std::string::npos)
    << result.message;
  EXPECT_TRUE(result.labels.empty()) << "refused before anything was built";
}

TEST(MultiLabelReconstruction, CurvesOfDifferentLabelsThatOnlyTouchAreReconstructed)
{
  // Two organs side by side on one slice, their outlines sharing a vertex: not an overlap. Each
  // label is reconstructed; where the surfaces touch, the contact is reported, not refused.
  tcr::CrossSectionSet set;
  set.planes.push_back({ Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ() });
  for (int label : { 1, 2 })
  {
    tcr::Curve c;
    c.label = label;
    const double x0 = label == 1 ? -10.0 : 0.0;
    for (int i = 0; i < 40; ++i)
    {
      const double a = 2.0 * M_PI * i / 40;
      // A circle of radius 5 through the origin (its vertex 20 or 0 is the origin).
      c.points.emplace_back(x0 + 5.0 + 5.0 * std::cos(a + (label == 1 ? 0.0 : M_PI)),
        5.0 * std::sin(a + (label == 1 ? 0.0 : M_PI)), 0.0);
    }
    set.curves.push_back(c);
  }
  tcr::ReconstructionOptions options = fast_options();
  options.genus = 0;
  tcr::MultiLabelResult result;
  ASSERT_TRUE(tcr::reconstruct_labels(set, {}, options, {}, result)) << result.message;
  ASSERT_EQ(result.labels.size(), 2u);
  for (const tcr::LabelReconstruction& l : result.labels)
  {
    EXPECT_EQ(l.result.check.genus, 0);
  }
  EXPECT_TRUE(result.contactsChecked);
}
