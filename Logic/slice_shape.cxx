// Slicing implicit shapes into validated cross-section sets.
//
// Marching squares, oriented. The grid's cells are visited with their corners in
// counter-clockwise order c0 (i, j), c1 (i+1, j), c2 (i+1, j+1), c3 (i, j+1) and edge k
// joining c_k to c_k+1. Walking the cell boundary counter-clockwise, an edge that goes from an
// inside corner to an outside one is where a contour (inside on its left) enters the cell, and
// an edge that goes from outside to inside is where it leaves. An ordinary cell has one of each;
// an ambiguous cell (inside corners on a diagonal) has two of each, paired as "start k -> end
// k+1" when its inside corners are joined through the cell (the asymptotic decider says the
// bilinear saddle is inside) and "start k -> end k-1" when they are separated. Each grid edge
// with a sign change carries one vertex, entered by one of its two cells and left by the other,
// so "next vertex" is a permutation and its cycles are the closed, consistently oriented curves.
//
// Accuracy. Vertices are roots of f itself on the grid edges (Illinois method to 1e-9 of a
// cell), so they lie on the surface to rounding; between vertices the polygon departs from the
// true section by its chord sagitta, about h^2 / (8 rho) for a section of curvature radius rho.
// Vertices are computed as origin + s u + t v, on the plane to rounding.
//
// Conditioning. Marching squares resolves a section only where its features span several
// cells. Near a plane's tangency with the surface (sections shrinking to a point, or two
// branches meeting at a saddle) the grid decides the topology, and two crossing planes'
// polygons may then disagree on their common line. Those places are detected (tiny curves,
// ambiguous cells, short or grazing runs of the crossing line) and refused with a message.
#include "slice_shape.h"

#include "plane_line.h"

#include "plane_sets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace tcr
{
namespace
{

// The one sign rule used everywhere: 0 counts as outside.
inline bool inside(double f)
{
  return f < 0.0;
}

std::string point_text(const Eigen::Vector3d& p)
{
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  return buf;
}

std::string mm_text(double v)
{
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.3g mm", v);
  return buf;
}

// Root of f on the segment a -> b whose ends differ in sign (by the rule above), as the
// parameter in [0, 1]. Illinois variant of regula falsi: bracketed, superlinear on smooth f.
double edge_root(const std::function<double(const Eigen::Vector3d&)>& f,
  const Eigen::Vector3d& a, double fa, const Eigen::Vector3d& b, double fb, double tol)
{
  if (fa == 0.0)
  {
    return 0.0;
  }
  if (fb == 0.0)
  {
    return 1.0;
  }
  const double length = (b - a).norm();
  const bool insideA = inside(fa);
  double lo = 0.0, hi = 1.0, c = 0.5;
  int side = 0;
  for (int it = 0; it < 100; ++it)
  {
    c = (lo * fb - hi * fa) / (fb - fa);
    if (!(c > lo && c < hi))
    {
      c = 0.5 * (lo + hi);
    }
    const double fc = f(a + c * (b - a));
    if (fc == 0.0)
    {
      break;
    }
    if (inside(fc) == insideA)
    {
      lo = c;
      fa = fc;
      if (side == -1)
      {
        fb *= 0.5;
      }
      side = -1;
    }
    else
    {
      hi = c;
      fb = fc;
      if (side == 1)
      {
        fa *= 0.5;
      }
      side = 1;
    }
    if ((hi - lo) * length < tol || std::abs(fc) < tol)
    {
      break;
    }
  }
  return c;
}

// Parameters where a slice's polygons cross the line, by the validator's rule (plane_line.h).
std::vector<double> polygon_crossings(const PlaneSlice& slice, const Plane& plane,
  const Eigen::Vector3d& p0, const Eigen::Vector3d& d)
{
  std::vector<const std::vector<Eigen::Vector3d>*> polygons;
  for (const std::vector<Eigen::Vector3d>& pts : slice.curves)
  {
    polygons.push_back(&pts);
  }
  std::vector<double> out;
  for (const PolygonLineCrossing& x : polygon_line_crossings(polygons, plane, p0, d))
  {
    out.push_back(x.t);
  }
  return out;
}

// Golden-section search for the extremum of f along p0 + tau d in [lo, hi]: the minimum when
// `minimum`, else the maximum. Returns the extreme value.
double line_extremum(const std::function<double(const Eigen::Vector3d&)>& f,
  const Eigen::Vector3d& p0, const Eigen::Vector3d& d, double lo, double hi, bool minimum)
{
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  const double sign = minimum ? 1.0 : -1.0;
  auto F = [&](double t) { return sign * f(p0 + t * d); };
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = F(x1), f2 = F(x2);
  for (int it = 0; it < 40; ++it)
  {
    if (f1 < f2)
    {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = F(x1);
    }
    else
    {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = F(x2);
    }
  }
  return sign * std::min(f1, f2);
}

// Plane slices with their conditioning checked, in the planes' order, then validated.
CrossSectionSet assemble(const ImplicitShape& shape, const std::vector<Plane>& planes,
  std::vector<PlaneSlice>& slices, const SliceOptions& options, bool checkLines,
  std::string* error, ValidationReport* report)
{
  CrossSectionSet set;
  set.planes = planes;
  set.labelsExplicit = true; // we know the inside exactly
  set.source = "synthetic " + shape.name;
  std::string message;
  for (std::size_t p = 0; p < planes.size() && message.empty(); ++p)
  {
    if (options.checkConditioning && !slices[p].problem.empty())
    {
      message = "plane " + std::to_string(p + 1) + ": " + slices[p].problem;
    }
  }
  for (std::size_t a = 0; checkLines && options.checkConditioning && message.empty() &&
       a < planes.size();
       ++a)
  {
    for (std::size_t b = a + 1; b < planes.size() && message.empty(); ++b)
    {
      std::string reason;
      if (!crossing_line_conditioned(
            shape, planes[a], slices[a], planes[b], slices[b], options, &reason))
      {
        message = "planes " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + ": " +
          reason;
      }
    }
  }
  for (std::size_t p = 0; p < planes.size(); ++p)
  {
    for (std::vector<Eigen::Vector3d>& pts : slices[p].curves)
    {
      Curve c;
      c.plane = static_cast<int>(p);
      c.label = options.label;
      c.points = std::move(pts);
      set.curves.push_back(std::move(c));
    }
  }
  if (message.empty() && options.validate)
  {
    const ValidationReport r = validate_cross_sections(set, options.validation);
    if (!r.ok())
    {
      message = "the generated set does not validate (" + std::to_string(r.errors()) +
        " errors): " + r.first_error();
    }
    if (report)
    {
      *report = r;
    }
  }
  if (error)
  {
    *error = message.empty() ? std::string()
                             : "cannot slice " + shape.name + " as asked: " + message;
  }
  return set;
}

} // namespace

double slice_resolution(const ImplicitShape& shape, const SliceOptions& options)
{
  return options.resolution > 0 ? options.resolution
                                : options.relativeResolution * shape.bounds.diagonal();
}

PlaneSlice slice_plane(
  const ImplicitShape& shape, const Plane& plane, double resolution, const SliceOptions& options)
{
  PlaneSlice out;
  out.resolution = resolution;
  const double h = resolution;
  if (!shape.f || !shape.bounds.valid || !(h > 0))
  {
    out.problem = "nothing to slice (no shape function, no box or no positive resolution)";
    return out;
  }
  const Eigen::Vector3d n = plane.normal.normalized();
  Eigen::Vector3d u, v;
  plane_basis(n, u, v);
  const Eigen::Vector3d& o = plane.origin;

  // The grid covers the projection of the box plus one cell. Its origin is offset by an
  // irrational fraction of a cell so that grid lines do not fall on round coordinates, where
  // other planes of a regular set tend to lie (a vertex exactly on another plane is legal but
  // needlessly degenerate).
  double s0 = std::numeric_limits<double>::infinity(), s1 = -s0, t0 = s0, t1 = -s0;
  const Bounds& box = shape.bounds;
  for (int c = 0; c < 8; ++c)
  {
    const Eigen::Vector3d corner((c & 1) ? box.max.x() : box.min.x(),
      (c & 2) ? box.max.y() : box.min.y(), (c & 4) ? box.max.z() : box.min.z());
    s0 = std::min(s0, (corner - o).dot(u));
    s1 = std::max(s1, (corner - o).dot(u));
    t0 = std::min(t0, (corner - o).dot(v));
    t1 = std::max(t1, (corner - o).dot(v));
  }
  const double shift = 0.3183098861837907 * h; // 1/pi of a cell
  s0 -= h + shift;
  t0 -= h + 0.7 * shift;
  const int nx = static_cast<int>(std::ceil((s1 - s0) / h)) + 2;
  const int ny = static_cast<int>(std::ceil((t1 - t0) / h)) + 2;
  auto node = [&](int i, int j) -> Eigen::Vector3d
  { return o + (s0 + i * h) * u + (t0 + j * h) * v; };

  std::vector<double> val(static_cast<std::size_t>(nx) * ny);
  auto at = [&](int i, int j) -> double& { return val[static_cast<std::size_t>(j) * nx + i]; };
  bool any = false;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double fv = shape.f(node(i, j));
      at(i, j) = fv;
      any = any || inside(fv);
      const bool border = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      if (border && inside(fv))
      {
        out.problem = "the shape reaches the edge of its box at " + point_text(node(i, j));
        return out;
      }
    }
  }
  // Near misses: a node where f has a local extremum close to 0 with all eight neighbours on
  // its side, i.e. the plane passes just outside the surface (or just inside it) without
  // cutting there. A node next to a crossing is not one: a neighbour is on the other side.
  const double graze = options.grazeCells * h;
  for (int j = 1; j + 1 < ny; ++j)
  {
    for (int i = 1; i + 1 < nx; ++i)
    {
      const double c = at(i, j);
      if (std::abs(c) >= graze)
      {
        continue;
      }
      bool extremum = true;
      for (int dj = -1; dj <= 1 && extremum; ++dj)
      {
        for (int di = -1; di <= 1 && extremum; ++di)
        {
          const double q = at(i + di, j + dj);
          extremum = inside(q) == inside(c) && (inside(c) ? q <= c : q >= c);
        }
      }
      if (extremum)
      {
        out.problem = std::string("the plane passes ") + mm_text(std::abs(c)) +
          (inside(c) ? " inside" : " outside") + " the surface near " + point_text(node(i, j)) +
          " without crossing it (nearly tangent; at least " + mm_text(graze) +
          " is needed at resolution " + mm_text(h) + ")";
        return out;
      }
    }
  }
  if (!any)
  {
    return out; // the plane misses the shape: no curve
  }

  // One vertex per sign-changing grid edge: horizontal edges (i, j)-(i+1, j) first, then
  // vertical edges (i, j)-(i, j+1). Each is computed once, from its lower node, so both cells
  // sharing it get the same point.
  const int horizontal = (nx - 1) * ny;
  std::vector<int> edgeVertex(static_cast<std::size_t>(horizontal) + nx * (ny - 1), -1);
  std::vector<Eigen::Vector2d> st;
  const double rootTol = 1e-9 * h;
  auto vertex = [&](int edge) -> int
  {
    int& slot = edgeVertex[edge];
    if (slot >= 0)
    {
      return slot;
    }
    int i, j, di, dj;
    if (edge < horizontal)
    {
      i = edge % (nx - 1);
      j = edge / (nx - 1);
      di = 1;
      dj = 0;
    }
    else
    {
      i = (edge - horizontal) % nx;
      j = (edge - horizontal) / nx;
      di = 0;
      dj = 1;
    }
    const double w =
      edge_root(shape.f, node(i, j), at(i, j), node(i + di, j + dj), at(i + di, j + dj), rootTol);
    st.emplace_back(s0 + (i + w * di) * h, t0 + (j + w * dj) * h);
    slot = static_cast<int>(st.size()) - 1;
    return slot;
  };
  auto hid = [&](int i, int j) { return j * (nx - 1) + i; };
  auto vid = [&](int i, int j) { return horizontal + j * nx + i; };

  std::vector<int> next;
  Eigen::Vector3d firstAmbiguous = Eigen::Vector3d::Zero();
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const double c[4] = { at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) };
      const bool in[4] = { inside(c[0]), inside(c[1]), inside(c[2]), inside(c[3]) };
      if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3])
      {
        continue;
      }
      const int e[4] = { hid(i, j), vid(i + 1, j), hid(i, j + 1), vid(i, j) };
      const bool ambiguous = in[0] == in[2] && in[1] == in[3];
      bool joined = false;
      if (ambiguous)
      {
        // Asymptotic decider: value of the bilinear interpolant at its saddle point.
        const double saddle = (c[0] * c[2] - c[1] * c[3]) / (c[0] + c[2] - c[1] - c[3]);
        joined = inside(saddle);
        if (out.ambiguousCells++ == 0)
        {
          firstAmbiguous = o + (s0 + (i + 0.5) * h) * u + (t0 + (j + 0.5) * h) * v;
        }
      }
      for (int k = 0; k < 4; ++k)
      {
        if (!(in[k] && !in[(k + 1) % 4]))
        {
          continue;
        }
        int m = -1;
        if (ambiguous)
        {
          m = joined ? (k + 1) % 4 : (k + 3) % 4;
        }
        else
        {
          for (int q = 0; q < 4; ++q)
          {
            if (!in[q] && in[(q + 1) % 4])
            {
              m = q;
            }
          }
        }
        const int a = vertex(e[k]), b = vertex(e[m]);
        if (static_cast<int>(next.size()) < static_cast<int>(st.size()))
        {
          next.resize(st.size(), -1);
        }
        next[a] = b;
      }
    }
  }
  next.resize(st.size(), -1);

  // Trace the cycles. Consecutive vertices closer than a thousandth of a cell (roots next to a
  // node where f is almost 0) are merged: they add nothing but needlessly short edges.
  std::vector<char> used(st.size(), 0);
  const double merge = 1e-3 * h;
  std::string tiny;
  for (std::size_t start = 0; start < st.size(); ++start)
  {
    if (used[start])
    {
      continue;
    }
    std::vector<Eigen::Vector2d> poly;
    int cur = static_cast<int>(start);
    while (cur >= 0 && !used[cur])
    {
      used[cur] = 1;
      if (poly.empty() || (st[cur] - poly.back()).norm() > merge)
      {
        poly.push_back(st[cur]);
      }
      cur = next[cur];
    }
    if (cur != static_cast<int>(start))
    {
      // Cannot happen when every edge vertex has one successor; kept as a guard.
      out.problem = "internal error: an open contour on the grid";
      out.curves.clear();
      return out;
    }
    while (poly.size() > 1 && (poly.front() - poly.back()).norm() <= merge)
    {
      poly.pop_back();
    }
    Eigen::Vector2d lo = poly.front(), hi = poly.front();
    for (const Eigen::Vector2d& p : poly)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double size = (hi - lo).maxCoeff();
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    if (size < options.minFeatureCells * h && tiny.empty())
    {
      tiny = "a section of only " + mm_text(size) + " near " +
        point_text(o + mid.x() * u + mid.y() * v) +
        " (the plane nearly touches the surface there; resolution " + mm_text(h) + ")";
    }
    if (poly.size() < 3 || std::abs(signed_area(poly)) <= 1e-9 * h * h)
    {
      continue; // never emit a degenerate curve (it is reported above as tiny)
    }
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(poly.size());
    for (const Eigen::Vector2d& p : poly)
    {
      pts.push_back(o + p.x() * u + p.y() * v);
    }
    out.curves.push_back(std::move(pts));
  }
  if (!tiny.empty())
  {
    out.problem = tiny;
    return out;
  }
  if (out.ambiguousCells > 0)
  {
    out.problem = "the section's branches meet within one grid cell near " +
      point_text(firstAmbiguous) + " (the plane passes near a saddle of the surface; " +
      std::to_string(out.ambiguousCells) + " ambiguous cells at resolution " + mm_text(h) + ")";
    return out;
  }
  // Thin places: from every vertex, step half the smallest feature size along the in-plane
  // gradient, inward and outward. Where a probe lands on the wrong side the section (or the
  // gap between two branches) is thinner than the grid resolves reliably, as happens where the
  // plane almost touches the surface along a curve (a torus cut just below its top).
  const double probe = 0.5 * options.minFeatureCells * h, dh = 0.05 * h;
  for (const std::vector<Eigen::Vector3d>& pts : out.curves)
  {
    for (const Eigen::Vector3d& p : pts)
    {
      const Eigen::Vector2d g((shape.f(p + dh * u) - shape.f(p - dh * u)) / (2 * dh),
        (shape.f(p + dh * v) - shape.f(p - dh * v)) / (2 * dh));
      const double gn = g.norm();
      const Eigen::Vector3d dir = gn > 0 ? ((g.x() * u + g.y() * v) / gn).eval() : u;
      const bool inward = inside(shape.f(p - probe * dir));
      const bool outward = !inside(shape.f(p + probe * dir));
      if (gn < 1e-3 || !inward || !outward)
      {
        out.problem = std::string(gn < 1e-3 ? "the plane is tangent to the surface"
            : !inward               ? "the section is thinner than " + mm_text(probe)
                                    : "two branches of the section come closer than " +
                      mm_text(probe)) +
          " near " + point_text(p) + " (resolution " + mm_text(h) + ")";
        return out;
      }
    }
  }
  return out;
}

bool crossing_line_conditioned(const ImplicitShape& shape, const Plane& a,
  const PlaneSlice& sliceA, const Plane& b, const PlaneSlice& sliceB, const SliceOptions& options,
  std::string* reason)
{
  auto fail = [reason](const std::string& why)
  {
    if (reason)
    {
      *reason = why;
    }
    return false;
  };
  Eigen::Vector3d p0, d;
  if (!plane_line(a, b, options.validation.parallelTolerance, p0, d))
  {
    return true;
  }
  // Clip the line to the box (slabs); outside it f > 0, so nothing crosses there.
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 3; ++k)
  {
    if (std::abs(d[k]) < 1e-15)
    {
      if (p0[k] < shape.bounds.min[k] || p0[k] > shape.bounds.max[k])
      {
        return true;
      }
      continue;
    }
    double t0 = (shape.bounds.min[k] - p0[k]) / d[k], t1 = (shape.bounds.max[k] - p0[k]) / d[k];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (!(hi > lo))
  {
    return true;
  }
  const double h = std::max(sliceA.resolution, sliceB.resolution);
  const double step = 0.25 * h;
  const int n = static_cast<int>(std::ceil((hi - lo) / step));
  std::vector<double> tau(n + 1), fv(n + 1);
  for (int k = 0; k <= n; ++k)
  {
    tau[k] = lo + (hi - lo) * k / n;
    fv[k] = shape.f(p0 + tau[k] * d);
  }
  std::vector<double> truth;
  for (int k = 0; k < n; ++k)
  {
    if (inside(fv[k]) != inside(fv[k + 1]))
    {
      const Eigen::Vector3d pa = p0 + tau[k] * d, pb = p0 + tau[k + 1] * d;
      const double w = edge_root(shape.f, pa, fv[k], pb, fv[k + 1], 1e-9 * h);
      truth.push_back(tau[k] + w * (tau[k + 1] - tau[k]));
    }
  }
  // A grazing line: a local extremum of f near 0 that does not change sign (or hides two
  // crossings between samples). Either way both planes' polygons could go either way there.
  const double graze = options.grazeCells * h;
  for (int k = 1; k < n; ++k)
  {
    const bool minimum = fv[k] <= fv[k - 1] && fv[k] <= fv[k + 1] && !inside(fv[k]);
    const bool maximum = fv[k] >= fv[k - 1] && fv[k] >= fv[k + 1] && inside(fv[k]);
    if ((minimum || maximum) && std::abs(fv[k]) < 2.0 * h)
    {
      const double e = line_extremum(shape.f, p0, d, tau[k - 1], tau[k + 1], minimum);
      if (std::abs(e) < graze || inside(e) != inside(fv[k]))
      {
        return fail("their common line grazes the surface near " +
          point_text(p0 + tau[k] * d) + " (it passes " + mm_text(std::abs(e)) +
          " from it; at least " + mm_text(graze) + " is needed at resolution " + mm_text(h) +
          ")");
      }
    }
  }
  for (std::size_t k = 0; k + 1 < truth.size(); ++k)
  {
    const double run = truth[k + 1] - truth[k];
    if (run < options.minRunCells * h)
    {
      return fail("their common line runs only " + mm_text(run) + (k % 2 == 0 ? " inside" : " outside") +
        " the shape near " + point_text(p0 + truth[k] * d) + " (at least " +
        mm_text(options.minRunCells * h) + " is needed at resolution " + mm_text(h) + ")");
    }
  }
  const PlaneSlice* slices[2] = { &sliceA, &sliceB };
  const Plane* planes[2] = { &a, &b };
  for (int s = 0; s < 2; ++s)
  {
    const std::vector<double> got = polygon_crossings(*slices[s], *planes[s], p0, d);
    bool agree = got.size() == truth.size();
    for (std::size_t k = 0; agree && k < got.size(); ++k)
    {
      agree = std::abs(got[k] - truth[k]) <= h;
    }
    if (!agree)
    {
      return fail("the sections' polygons cross their common line " + std::to_string(got.size()) +
        " times where the surface does " + std::to_string(truth.size()) + " times");
    }
  }
  return true;
}

CrossSectionSet slice_shape(const ImplicitShape& shape, const std::vector<Plane>& planes,
  const SliceOptions& options, std::string* error, ValidationReport* report)
{
  const double h = slice_resolution(shape, options);
  std::vector<PlaneSlice> slices;
  slices.reserve(planes.size());
  for (const Plane& p : planes)
  {
    slices.push_back(slice_plane(shape, p, h, options));
  }
  return assemble(shape, planes, slices, options, true, error, report);
}

CrossSectionSet generate_cross_sections(const ImplicitShape& shape, const std::string& spec,
  const SliceOptions& options, std::string* error, ValidationReport* report)
{
  if (!shape.f)
  {
    if (error)
    {
      *error = "cannot slice: the shape has no function";
    }
    return CrossSectionSet();
  }
  const double h = slice_resolution(shape, options);
  // Slices of the planes kept so far, in the order make_planes kept them; the filter sees the
  // same order, and a plane it accepts is kept, so index k of both refer to the same plane.
  std::vector<std::pair<Plane, PlaneSlice>> kept;
  const PlaneFilter filter =
    [&](const std::vector<Plane>& accepted, const Plane& candidate, std::string* reason)
  {
    PlaneSlice slice = slice_plane(shape, candidate, h, options);
    if (options.checkConditioning)
    {
      if (!slice.problem.empty())
      {
        *reason = slice.problem;
        return false;
      }
      for (std::size_t k = 0; k < accepted.size(); ++k)
      {
        std::string why;
        if (!crossing_line_conditioned(
              shape, accepted[k], kept[k].second, candidate, slice, options, &why))
        {
          *reason = "with the plane " + std::to_string(k + 1) + " kept before it, " + why;
          return false;
        }
      }
    }
    kept.emplace_back(candidate, std::move(slice));
    return true;
  };
  std::string planeError;
  const std::vector<Plane> planes = make_planes(spec, shape.bounds, filter, &planeError);
  if (!planeError.empty())
  {
    if (error)
    {
      *error = "cannot slice " + shape.name + " with '" + spec + "': " + planeError;
    }
    return CrossSectionSet();
  }
  std::vector<PlaneSlice> slices;
  for (const Plane& p : planes)
  {
    const auto it = std::find_if(kept.begin(), kept.end(), [&](const auto& e)
      { return e.first.origin == p.origin && e.first.normal == p.normal; });
    slices.push_back(std::move(it->second));
  }
  CrossSectionSet set = assemble(shape, planes, slices, options, false, error, report);
  set.source = "synthetic " + shape.name + " " + spec;
  return set;
}

CrossSectionSet generate_labelled_cross_sections(const std::vector<ImplicitShape>& shapes,
  double gap, const std::string& spec, const SliceOptions& options, std::string* error)
{
  std::vector<ImplicitShape> placed;
  const ImplicitShape row = side_by_side(shapes, gap, &placed);
  CrossSectionSet set = generate_cross_sections(row, spec, options, error);
  if (error && !error->empty())
  {
    return set;
  }
  // A curve lies on one shape's surface (the shapes are apart): the one whose |f| is least
  // at its vertices.
  for (Curve& curve : set.curves)
  {
    std::size_t best = 0;
    double bestSum = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < placed.size(); ++k)
    {
      double sum = 0.0;
      for (const Eigen::Vector3d& x : curve.points)
      {
        sum += std::abs(placed[k].f(x));
      }
      if (sum < bestSum)
      {
        bestSum = sum;
        best = k;
      }
    }
    curve.label = static_cast<int>(best) + 1;
  }
  return set;
}

} // namespace tcr
