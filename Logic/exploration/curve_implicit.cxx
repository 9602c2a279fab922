#include "exploration/curve_implicit.h"

#include "core/segment_distance.h"

#include <vtkSMPTools.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace tcr
{

namespace
{
struct CurveSample
{
  Eigen::Vector3d point;
  Eigen::Vector3d normal; // in-plane, outward (to the right of the curve seen from the normal)
  int curve = 0;
  int plane = 0;
  double arc = 0.0;    // arc length from the curve's first point
  double length = 0.0; // the curve's length
};

// The point at arc length `arc` (taken round the curve) along closed curve c, whose vertices'
// cumulative arc lengths are `cum` (cum[0] = 0, cum[n] = the length).
Eigen::Vector3d point_at_arc(const Curve& c, const std::vector<double>& cum, double arc)
{
  const double length = cum.back();
  arc = std::fmod(arc, length);
  if (arc < 0.0)
  {
    arc += length;
  }
  const std::size_t n = c.points.size();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(cum.begin(), cum.end(), arc) - cum.begin());
  i = std::min(std::max<std::size_t>(i, 1), n) - 1;
  const double segment = cum[i + 1] - cum[i];
  const double t = segment > 0.0 ? std::clamp((arc - cum[i]) / segment, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d& a = c.points[i];
  const Eigen::Vector3d& b = c.points[(i + 1) % n];
  return a + t * (b - a);
}

// `count` samples evenly spaced by arc length along a closed curve of `length`. The outward
// normal is the chord's between the points half a sample spacing before and after, not the
// segment's: a drawn or segmented curve's segments zigzag at its vertex spacing (a torus's
// curves jittered by 0.2 mm, 0.2 % of its size, gave the prior normals turned every way, and a
// pinched ring).
void sample_curve(const CrossSectionSet& set, int curveIndex, double length, int count,
  std::vector<CurveSample>& out)
{
  const Curve& c = set.curves[curveIndex];
  const Eigen::Vector3d& normal = set.planes[c.plane].normal;
  const std::vector<double> cum = closed_arc_lengths(c.points);
  if (!(cum.back() > 0.0) || count < 1)
  {
    return;
  }
  const double half = std::min(0.5 * length / count, 0.25 * length); // 0.25: one sample a curve
  for (int k = 0; k < count; ++k)
  {
    const double arc = length * k / count;
    const Eigen::Vector3d chord = point_at_arc(c, cum, arc + half) - point_at_arc(c, cum, arc - half);
    const Eigen::Vector3d outward = chord.cross(normal);
    if (!(outward.norm() > 0.0))
    {
      continue;
    }
    out.push_back({ point_at_arc(c, cum, arc), outward.normalized(), curveIndex, c.plane, arc, length });
  }
}

double cubed_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double r = (a - b).norm();
  return r * r * r;
}

// Samples evenly by arc length over all the curves, a few at least on each; curves of
// crossing planes meet on the crossing line, where one sample of the meeting is kept (only
// there: samples of one plane, or of parallel planes, are never merged).
std::vector<CurveSample> curve_samples(const CrossSectionSet& set, const CurveImplicitOptions& options)
{
  std::vector<double> lengths;
  double total = 0.0;
  for (const Curve& c : set.curves)
  {
    lengths.push_back(closed_arc_lengths(c.points).back());
    total += lengths.back();
  }
  const double spacing = total / std::max(1, options.maximumSamples);
  std::vector<CurveSample> samples;
  for (int c = 0; c < static_cast<int>(set.curves.size()); ++c)
  {
    const int count = std::max(options.minimumSamplesPerCurve, static_cast<int>(std::lround(lengths[c] / spacing)));
    sample_curve(set, c, lengths[c], count, samples);
  }
  // Many small curves (a segmentation's islands) would push the dense system past what is
  // cheap (its cost grows with the cube of the samples): keep every k-th sample instead. The
  // prior only weights the walk; curves left without samples still seed their cells.
  const std::size_t budget = 2 * static_cast<std::size_t>(std::max(1, options.maximumSamples));
  if (samples.size() > budget)
  {
    const std::size_t stride = (samples.size() + budget - 1) / budget;
    std::vector<CurveSample> thinned;
    for (std::size_t i = 0; i < samples.size(); i += stride)
    {
      thinned.push_back(samples[i]);
    }
    samples.swap(thinned);
  }

  std::vector<CurveSample> kept;
  for (const CurveSample& s : samples)
  {
    const double own = std::min(spacing, s.length / options.minimumSamplesPerCurve);
    const Eigen::Vector3d& normal = set.planes[s.plane].normal;
    const bool near = std::any_of(kept.begin(), kept.end(), [&](const CurveSample& k) {
      return k.plane != s.plane && std::abs(set.planes[k.plane].normal.dot(normal)) < 0.999 &&
        (k.point - s.point).norm() < 0.3 * own;
    });
    if (!near)
    {
      kept.push_back(s);
    }
  }
  return kept;
}

// The offset d of each sample, cut so that its off-curve points stay on their own side: at most
// 0.4 of the distance to another part of a curve on the same plane (a thin wall's two sides),
// and 0.4 of its curve's mean width 2 |area| / length (an island smaller than d would put its
// inside point past its own centre).
std::vector<double> sample_offsets(
  const CrossSectionSet& set, const std::vector<CurveSample>& kept, double offset)
{
  // Each curve's cumulative arc length at its vertices, and its cap.
  std::vector<std::vector<double>> arcs(set.curves.size());
  std::vector<double> caps(set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    arcs[c] = closed_arc_lengths(set.curves[c].points);
    const double length = arcs[c].back();
    const double area = std::abs(signed_area(set.planes[set.curves[c].plane], set.curves[c]));
    caps[c] = length > 0.0 ? 0.4 * 2.0 * area / length : 0.0;
  }
  std::vector<double> offsets(kept.size(), offset);
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    const CurveSample& s = kept[i];
    double d = std::min(offset, caps[s.curve]);
    for (std::size_t c = 0; c < set.curves.size(); ++c)
    {
      if (set.curves[c].plane != s.plane)
      {
        continue;
      }
      const std::vector<Eigen::Vector3d>& p = set.curves[c].points;
      for (std::size_t k = 0; k < p.size(); ++k)
      {
        if (static_cast<int>(c) == s.curve)
        {
          // The sample's own stretch of its curve is not "another part".
          auto along = [&](double arc) {
            const double a = std::abs(arc - s.arc);
            return std::min(a, s.length - a);
          };
          if (std::min(along(arcs[c][k]), along(arcs[c][k + 1])) < 3.0 * offset ||
            (arcs[c][k] <= s.arc && s.arc <= arcs[c][k + 1]))
          {
            continue;
          }
        }
        d = std::min(d, 0.4 * point_segment_distance(s.point, p[k], p[(k + 1) % p.size()]));
      }
    }
    offsets[i] = d;
  }
  return offsets;
}

// How much of F's slope each sample's offset points should ask for along its in-plane normal
// n: cos of the angle at which the surface crosses the plane. A curve gives only n, the
// direction of the surface normal within the plane; an oblique plane cuts the surface at an
// angle the plane cannot show (on 8 oblique planes through a torus, n is 21 degrees off the
// true normal on average), and F(p +- d n) = +-d asks for a slope of 1 along n where a signed
// distance has cos. The previous fit, shaped by the neighbouring sections, gives the tangent
// of that angle: its slope across the plane (normal N) over its slope along n, both over the
// offset. Averaged over two samples each way along the curve (on a jittered curve the
// neighbours' estimates scatter) and capped at maximumTilt.
//
// The offset points stay on the plane and only their values change. Tilting the points
// themselves (p +- d (n cos + N sin)) is the more literal reading, but those points off the
// plane made the fit overshoot on jittered curves: a sphere's three circles, jittered by a
// fifth of their vertex spacing, came out 4 % too large between the cuts, against 0.8 % for
// in-plane normals and 0.2 % for these values.
std::vector<double> tilt_factors(const CurveImplicit& implicit, const CrossSectionSet& set,
  const std::vector<CurveSample>& samples, const std::vector<double>& offsets, double maximumTilt)
{
  const double cap = std::tan(std::clamp(maximumTilt, 0.0, 89.0) * 3.14159265358979323846 / 180.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> slope(samples.size(), nan);
  std::vector<std::vector<std::size_t>> byCurve(set.curves.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
  {
    const CurveSample& s = samples[i];
    const Eigen::Vector3d& N = set.planes[s.plane].normal;
    const double d = offsets[i];
    const double along = implicit.value(s.point + d * s.normal) - implicit.value(s.point - d * s.normal);
    const double across = implicit.value(s.point + d * N) - implicit.value(s.point - d * N);
    if (d > 0.0 && along > 0.0 && std::isfinite(across))
    {
      slope[i] = across / along;
    }
    byCurve[s.curve].push_back(i); // in arc order
  }
  std::vector<double> factors(samples.size(), 1.0);
  for (const std::vector<std::size_t>& ids : byCurve)
  {
    const int m = static_cast<int>(ids.size());
    for (int k = 0; k < m; ++k)
    {
      if (std::isnan(slope[ids[k]]))
      {
        continue;
      }
      double sum = 0.0;
      int count = 0;
      for (int j = -std::min(2, m / 2); j <= std::min(2, (m - 1) / 2); ++j)
      {
        const double v = slope[ids[(k + j + m) % m]];
        if (!std::isnan(v))
        {
          sum += v;
          ++count;
        }
      }
      const double t = std::min(std::abs(sum / count), cap);
      factors[ids[k]] = 1.0 / std::sqrt(1.0 + t * t);
    }
  }
  return factors;
}

// The interpolation system of the centres, factored once: the refits change only the values.
// A w + P c = v with P^T w = 0. r^3 is conditionally positive definite of order 2, so on the
// null space of P^T (w = Z y, Q = [Q1 Z] from the QR of P) the system is positive definite:
// one Cholesky factorisation of Z^T A Z, half the work of an LU of the whole saddle system.
// The linear part over the directions the centres span: curves on one plane leave the
// normal's coefficient undetermined (F is then even across the plane).
class InterpolationSystem
{
public:
  // False when Z^T A Z is not positive definite (centres coincide).
  bool factor(const std::vector<Eigen::Vector3d>& centres)
  {
    const int m = static_cast<int>(centres.size());
    mean_ = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& c : centres)
    {
      mean_ += c / m;
    }
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& c : centres)
    {
      covariance += (c - mean_) * (c - mean_).transpose() / m;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(covariance);
    directions_.clear();
    for (int a = 2; a >= 0; --a)
    {
      if (spread.eigenvalues()[a] > 1e-10 * std::max(1e-300, spread.eigenvalues()[2]))
      {
        directions_.push_back(spread.eigenvectors().col(a));
      }
    }
    q_ = 1 + static_cast<int>(directions_.size());
    A_.resize(m, m);
    P_.resize(m, q_);
    for (int k = 0; k < m; ++k)
    {
      A_(k, k) = 0.0;
      for (int l = 0; l < k; ++l)
      {
        A_(k, l) = A_(l, k) = cubed_distance(centres[k], centres[l]);
      }
      P_(k, 0) = 1.0;
      for (int j = 1; j < q_; ++j)
      {
        P_(k, j) = directions_[j - 1].dot(centres[k] - mean_);
      }
    }
    qr_.compute(P_);
    Eigen::MatrixXd QtAQ = A_; // q reflections from each side, not a dense product
    QtAQ.applyOnTheLeft(qr_.householderQ().adjoint());
    QtAQ.applyOnTheRight(qr_.householderQ());
    llt_.compute(QtAQ.bottomRightCorner(m - q_, m - q_));
    return llt_.info() == Eigen::Success;
  }

  // The weights and the linear part c0 + c . x interpolating `values`; false when the solution
  // is not finite or does not interpolate.
  bool solve(const std::vector<double>& values, std::vector<double>& weights, Eigen::Vector4d& linear) const
  {
    const int m = static_cast<int>(A_.rows());
    if (static_cast<int>(values.size()) != m)
    {
      return false;
    }
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(values.data(), m);
    Eigen::VectorXd Qtv = v;
    Qtv.applyOnTheLeft(qr_.householderQ().adjoint());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
    y.tail(m - q_) = llt_.solve(Qtv.tail(m - q_));
    Eigen::VectorXd w = y;
    w.applyOnTheLeft(qr_.householderQ());
    Eigen::VectorXd rest = v - A_ * w;
    rest.applyOnTheLeft(qr_.householderQ().adjoint());
    const Eigen::VectorXd polynomial =
      qr_.matrixQR().topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(rest.head(q_));
    const double residual = (A_ * w + P_ * polynomial - v).norm();
    if (!w.allFinite() || !polynomial.allFinite() || !(residual <= 1e-6 * std::max(1.0, v.norm())))
    {
      return false;
    }
    // Back to c0 + c . x.
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    for (int j = 1; j < q_; ++j)
    {
      gradient += polynomial[j] * directions_[j - 1];
    }
    linear << polynomial[0] - gradient.dot(mean_), gradient;
    weights.assign(w.data(), w.data() + m);
    return true;
  }

private:
  Eigen::Vector3d mean_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> directions_;
  int q_ = 1;
  Eigen::MatrixXd A_, P_;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};
} // namespace

double CurveImplicit::value(const Eigen::Vector3d& world) const
{
  const Eigen::Vector3d x = (world - shift) / scale;
  double f = linear[0] + linear.tail<3>().dot(x);
  for (std::size_t k = 0; k < centres.size(); ++k)
  {
    f += weights[k] * cubed_distance(x, centres[k]);
  }
  return f * scale;
}

bool fit_curve_implicit(const CrossSectionSet& set, const CurveImplicitOptions& options,
  CurveImplicit& implicit, std::string* error)
{
  auto fail = [&](const std::string& message) {
    if (error)
    {
      *error = "shape prior: " + message;
    }
    return false;
  };
  implicit = CurveImplicit();
  const Bounds bounds = set.bounds();
  const double diagonal = bounds.diagonal();
  if (set.curves.empty() || !(diagonal > 0.0))
  {
    return fail("no curves");
  }

  const std::vector<CurveSample> kept = curve_samples(set, options);
  const std::vector<double> offsets = sample_offsets(set, kept, options.offset * diagonal);
  const int n = static_cast<int>(kept.size());

  // The system in coordinates scaled to the unit diagonal: [A P; P^T 0] [w; c] = [v; 0].
  implicit.scale = diagonal;
  implicit.shift = 0.5 * (bounds.min + bounds.max);
  implicit.curveSamples = n;
  // Centres: each sample, then its two offset points (none where the scaled offset is 0); the
  // values below follow the same scaled offsets.
  std::vector<double> scaledOffsets;
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector3d x = (kept[i].point - implicit.shift) / diagonal;
    const double d = offsets[i] / diagonal;
    scaledOffsets.push_back(d);
    implicit.centres.push_back(x);
    if (d > 0.0)
    {
      implicit.centres.push_back(x + d * kept[i].normal);
      implicit.centres.push_back(x - d * kept[i].normal);
    }
  }
  if (implicit.centres.size() < 4)
  {
    return fail("too few curve samples");
  }
  InterpolationSystem system;
  if (!system.factor(implicit.centres))
  {
    return fail("the interpolation system is singular (curve samples coincide)");
  }
  std::vector<double> factors(n, 1.0);
  for (int pass = 0; pass <= std::max(0, options.tiltPasses); ++pass)
  {
    if (pass > 0)
    {
      factors = tilt_factors(implicit, set, kept, offsets, options.maximumTilt);
    }
    std::vector<double> values;
    for (int i = 0; i < n; ++i)
    {
      values.push_back(0.0);
      if (const double d = scaledOffsets[i]; d > 0.0)
      {
        values.push_back(d * factors[i]);
        values.push_back(-d * factors[i]);
      }
    }
    std::vector<double> weights;
    Eigen::Vector4d linear;
    if (!system.solve(values, weights, linear))
    {
      if (pass == 0)
      {
        return fail("the interpolation system is singular (curve samples coincide)");
      }
      break; // a refit that does not interpolate keeps the fit before it
    }
    implicit.weights.swap(weights);
    implicit.linear = linear;
  }
  return true;
}

NormalisedVolume sample_curve_implicit(
  const CurveImplicit& implicit, const Bounds& bounds, const CurveImplicitOptions& options)
{
  NormalisedVolume grid;
  const double margin = options.margin * bounds.diagonal();
  const Eigen::Vector3d lo = bounds.min - Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d extent = bounds.max - bounds.min + Eigen::Vector3d::Constant(2.0 * margin);
  const double step = extent.maxCoeff() / std::max(1, options.gridCells);
  for (int a = 0; a < 3; ++a)
  {
    grid.dimensions[a] = static_cast<int>(std::ceil(extent[a] / step)) + 1;
    grid.origin[a] = lo[a];
    grid.spacing[a] = step;
  }
  const int nx = grid.dimensions[0], ny = grid.dimensions[1], nz = grid.dimensions[2];
  grid.values.resize(static_cast<std::size_t>(nx) * ny * nz);
  // Row by row, centre by centre over a row's points: Eigen's packet sqrt makes this several
  // times faster than value() point by point.
  Eigen::ArrayXd xs(nx);
  for (int x = 0; x < nx; ++x)
  {
    xs[x] = (lo[0] + step * x - implicit.shift[0]) / implicit.scale;
  }
  const std::size_t centres = implicit.centres.size();
  vtkSMPTools::For(0, ny * nz, [&](int r0, int r1) {
    Eigen::ArrayXd sum(nx), dx(nx);
    for (int r = r0; r < r1; ++r)
    {
      const int y = r % ny, z = r / ny;
      const double py = (lo[1] + step * y - implicit.shift[1]) / implicit.scale;
      const double pz = (lo[2] + step * z - implicit.shift[2]) / implicit.scale;
      sum = implicit.linear[0] + implicit.linear[1] * xs + implicit.linear[2] * py + implicit.linear[3] * pz;
      for (std::size_t k = 0; k < centres; ++k)
      {
        const Eigen::Vector3d& c = implicit.centres[k];
        const double yz = (py - c[1]) * (py - c[1]) + (pz - c[2]) * (pz - c[2]);
        dx = ((xs - c[0]).square() + yz).sqrt();
        sum += implicit.weights[k] * dx.cube();
      }
      float* row = grid.values.data() + static_cast<std::size_t>(r) * nx;
      for (int x = 0; x < nx; ++x)
      {
        row[x] = static_cast<float>(sum[x] * implicit.scale);
      }
    }
  });
  auto range = std::minmax_element(grid.values.begin(), grid.values.end());
  grid.range = { *range.first, *range.second };
  return grid;
}

std::function<double(const std::array<double, 3>&)> curve_shape_prior(
  const CrossSectionSet& set, const CurveImplicitOptions& options, std::string* error,
  int* curveSamples)
{
  CurveImplicit implicit;
  if (!fit_curve_implicit(set, options, implicit, error))
  {
    return {};
  }
  const Bounds bounds = set.bounds();
  // A width growing with sparse samples (a fifth of the curve length per sample) was measured
  // and dropped: the cup's long thin-walled curves lost 0.03-0.04 IoU with the softer prior.
  const double width = options.edgeWidth * bounds.diagonal();
  if (!(width > 0.0))
  {
    if (error)
    {
      *error = "shape prior: the edge width must be positive";
    }
    return {};
  }
  if (curveSamples)
  {
    *curveSamples = implicit.curveSamples;
  }
  auto grid = std::make_shared<const NormalisedVolume>(sample_curve_implicit(implicit, bounds, options));
  return [grid, width](const std::array<double, 3>& p) {
    return 1.0 / (1.0 + std::exp(grid->sample(p) / width)); // exp(inf) = inf gives 0, not NaN
  };
}

} // namespace tcr
