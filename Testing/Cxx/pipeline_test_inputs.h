// Inputs shared by the pipeline tests: generated cross-sections of the synthetic shapes and the
// paper's examples with the genus their authors asked for.
#ifndef toporecon_pipeline_test_inputs_h
#define toporecon_pipeline_test_inputs_h

#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

/// `set` with noise as drawn and segmented curves have it: every vertex moved in its plane by
/// up to `jitter` in each direction (a deterministic hash of the vertex and curve numbers, the
/// same on every platform) and by a smooth wobble of amplitude `wobble` that differs per plane.
inline void add_curve_noise(tcr::CrossSectionSet& set, double jitter, double wobble)
{
  for (std::size_t k = 0; k < set.curves.size(); ++k)
  {
    tcr::Curve& curve = set.curves[k];
    Eigen::Vector3d u, v;
    tcr::plane_basis(set.planes[curve.plane].normal, u, v);
    const double phase = 1.7 * curve.plane;
    for (std::size_t i = 0; i < curve.points.size(); ++i)
    {
      Eigen::Vector3d& p = curve.points[i];
      const double a = std::sin(12.9898 * (i + 1) + 78.233 * (k + 1)) * 43758.5453;
      const double b = std::sin(39.3468 * (i + 1) + 11.135 * (k + 1)) * 24634.6345;
      const Eigen::Vector3d shake = jitter * (2.0 * (a - std::floor(a)) - 1.0) * u +
        jitter * (2.0 * (b - std::floor(b)) - 1.0) * v;
      const Eigen::Vector3d wave =
        wobble * (std::sin(0.25 * p.y() + phase) * u + std::sin(0.25 * p.x() + 2 * phase) * v);
      p += shake + wave;
    }
  }
}

/// `set` with Gaussian noise of deviation `sigma` in each in-plane direction on every curve
/// vertex, from std::mt19937 (whose outputs the standard fixes) by Box-Muller (the standard's
/// distributions differ between libraries): the same curves on every platform.
inline void add_gaussian_curve_noise(tcr::CrossSectionSet& set, double sigma, unsigned seed)
{
  std::mt19937 random(seed);
  const auto uniform = [&]() { return (static_cast<double>(random()) + 0.5) / 4294967296.0; };
  for (tcr::Curve& curve : set.curves)
  {
    Eigen::Vector3d u, v;
    tcr::plane_basis(set.planes[curve.plane].normal, u, v);
    for (Eigen::Vector3d& p : curve.points)
    {
      const double r = sigma * std::sqrt(-2.0 * std::log(uniform()));
      const double angle = 2.0 * 3.14159265358979323846 * uniform();
      p += r * std::cos(angle) * u + r * std::sin(angle) * v;
    }
  }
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
