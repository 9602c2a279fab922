#include "validation/curve_roughness.h"
#include "validation/curve_smoothing.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tcr
{

CurveRoughness measure_curve_roughness(const CrossSectionSet& set, int minimumVertices)
{
  CurveRoughness result;
  std::vector<double> ratios, spacings;
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    const std::vector<Eigen::Vector3d>& p = set.curves[c].points;
    const int n = static_cast<int>(p.size());
    if (n < std::max(4, minimumVertices))
    {
      continue;
    }
    const double spacing = closed_arc_lengths(p).back() / n;
    if (!(spacing > 0.0) || !std::isfinite(spacing))
    {
      continue;
    }
    const std::vector<Eigen::Vector3d> smooth = smooth_closed_curve(p, 2.0 * spacing);
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
      sum += (p[i] - smooth[i]).squaredNorm();
    }
    const double ratio = std::sqrt(sum / n) / spacing;
    if (!std::isfinite(ratio))
    {
      continue;
    }
    ratios.push_back(ratio);
    spacings.push_back(spacing);
    if (ratio > result.largestRatio)
    {
      result.largestRatio = ratio;
      result.roughestCurve = c;
    }
  }
  result.curvesMeasured = static_cast<int>(ratios.size());
  if (ratios.empty())
  {
    return result;
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  result.medianRatio = median(ratios);
  result.medianSpacing = median(spacings);
  return result;
}

} // namespace tcr
