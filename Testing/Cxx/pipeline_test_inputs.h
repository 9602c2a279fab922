// Inputs shared by the pipeline tests: generated cross-sections of the synthetic shapes and the
// paper's examples with the genus their authors asked for.
#ifndef toporecon_pipeline_test_inputs_h
#define toporecon_pipeline_test_inputs_h

#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace tcr_test
{
/// Cross-sections of a synthetic shape (plane spec as for `toporecon generate`), validated,
/// at a grid of `resolution` of the shape's diagonal (1 %: coarse enough for quick tests).
inline tcr::CrossSectionSet generated_sections(
  const std::string& shape, const std::string& spec, double resolution = 0.01)
{
  std::string error;
  const tcr::ImplicitShape s = tcr::make_shape(shape, &error);
  tcr::SliceOptions options;
  options.relativeResolution = resolution;
  tcr::CrossSectionSet set = tcr::generate_cross_sections(s, spec, options, &error);
  EXPECT_TRUE(error.empty()) << error;
  return set;
}

/// The eight examples of ../shared/data/cyclegrouping with their authors' genus (data README).
inline auto paper_examples_with_genus()
{
  return ::testing::Values(std::make_pair("chick_dense.contour", 1),
    std::make_pair("chick_sparse.contour", 1), std::make_pair("hand_dense.contour", 1),
    std::make_pair("hand_sparse.contour", 1), std::make_pair("hip.contour", 2),
    std::make_pair("knot.contour", 1), std::make_pair("mug.contour", 1),
    std::make_pair("vertebrae.contour", 3));
}

/// Test names from the example file names ("hip.contour" -> "hip").
struct PaperExampleName
{
  template <typename Info>
  std::string operator()(const Info& info) const
  {
    const std::string name = info.param.first;
    return name.substr(0, name.find('.'));
  }
};
}

#endif
