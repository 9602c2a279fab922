// The paper's eight examples (../shared/data/cyclegrouping) with the genus their authors asked
// for: a valid output of exactly that genus, passing every check. Skipped when the data folder
// is absent.
#include "io/contour_format.h"
#include "pipeline/reconstruction.h"
#include "test_support.h"

#include "pipeline_test_inputs.h"

#include <gtest/gtest.h>

namespace
{
class PaperExampleReconstruction : public ::testing::TestWithParam<std::pair<const char*, int>>
{
};
}

TEST_P(PaperExampleReconstruction, HasTheAuthorsGenusAndPassesEveryCheck)
{
  TCR_REQUIRE_PAPER_EXAMPLE(path, GetParam().first);
  tcr::CrossSectionSet set;
  std::string error;
  ASSERT_TRUE(tcr::read_contour(path, set, &error)) << error;
  tcr::ReconstructionOptions options;
  options.genus = GetParam().second;
  tcr::ReconstructionResult r;
  tcr::reconstruct(set, options, tcr::IntensitySampler(), r);
  ASSERT_EQ(r.status, tcr::ReconstructionStatus::Success) << r.message;
  EXPECT_TRUE(r.check.closed());
  EXPECT_TRUE(r.check.manifold());
  EXPECT_EQ(r.check.components, 1);
  EXPECT_EQ(r.check.genus, options.genus);
  EXPECT_EQ(r.check.selfIntersections, 0);
  EXPECT_EQ(r.check.curveVerticesOff, 0);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperExampleReconstruction,
  tcr_test::paper_examples_with_genus(), tcr_test::PaperExampleName());
