// Plane sets from a textual spec (grammar in plane_sets.h).
//
// Determinism: oblique planes come from std::mt19937_64, whose output sequence the standard
// fixes, mapped to [0, 1) by taking the top 53 bits. std::uniform_real_distribution and friends
// are not used because their algorithms differ between standard libraries.
// Degeneracy: nearly parallel planes make thin slivers of cells and nearly tangent crossing
// lines downstream, so oblique candidates too close in angle to a kept plane are redrawn.
#include "plane_sets.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

namespace tcr
{
namespace
{

constexpr double pi = 3.14159265358979323846;

struct Term
{
  enum Kind
  {
    Parallel,
    Orthogonal,
    Oblique
  } kind = Parallel;
  int count = 1;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  std::uint64_t seed = 1;
  std::string text;
};

std::vector<std::string> split(const std::string& s, char sep)
{
  std::vector<std::string> out;
  std::string::size_type start = 0;
  while (true)
  {
    const std::string::size_type at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos)
    {
      return out;
    }
    start = at + 1;
  }
}

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool parse_int(const std::string& s, int lo, int hi, int& value)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

bool parse_double(const std::string& s, double& value)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(s.c_str(), &end);
  return errno == 0 && *end == '\0' && std::isfinite(value);
}

bool parse_seed(const std::string& s, std::uint64_t& value)
{
  if (s.empty() || s[0] == '-')
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoull(s.c_str(), &end, 10);
  return errno == 0 && *end == '\0';
}

const char* const kGrammar =
  "expected terms joined by '+', each parallel:N[:x|y|z|dx,dy,dz], orthogonal[:K] or "
  "oblique:N[:SEED]";

bool parse_term(const std::string& text, Term& term, std::string& error)
{
  term.text = text;
  const std::vector<std::string> parts = split(text, ':');
  const std::string& name = parts[0];
  if (name == "parallel")
  {
    term.kind = Term::Parallel;
    if (parts.size() < 2 || parts.size() > 3 || !parse_int(parts[1], 1, 1000, term.count))
    {
      error = "'" + text + "': parallel needs a plane count from 1 to 1000 and at most an axis";
      return false;
    }
    if (parts.size() == 3)
    {
      const std::string& a = parts[2];
      if (a == "x" || a == "y" || a == "z")
      {
        term.direction = Eigen::Vector3d::Unit(a[0] - 'x');
      }
      else
      {
        const std::vector<std::string> c = split(a, ',');
        double d[3];
        if (c.size() != 3 || !parse_double(c[0], d[0]) || !parse_double(c[1], d[1]) ||
          !parse_double(c[2], d[2]) || Eigen::Vector3d(d[0], d[1], d[2]).norm() < 1e-12)
        {
          error = "'" + text + "': the axis must be x, y, z or a non-zero direction dx,dy,dz";
          return false;
        }
        term.direction = Eigen::Vector3d(d[0], d[1], d[2]).normalized();
      }
    }
    return true;
  }
  if (name == "orthogonal")
  {
    term.kind = Term::Orthogonal;
    if (parts.size() > 2 || (parts.size() == 2 && !parse_int(parts[1], 1, 300, term.count)))
    {
      error = "'" + text + "': orthogonal takes at most a count per axis from 1 to 300";
      return false;
    }
    return true;
  }
  if (name == "oblique")
  {
    term.kind = Term::Oblique;
    if (parts.size() < 2 || parts.size() > 3 || !parse_int(parts[1], 1, 1000, term.count) ||
      (parts.size() == 3 && !parse_seed(parts[2], term.seed)))
    {
      error = "'" + text + "': oblique needs a plane count from 1 to 1000 and at most a "
                           "non-negative integer seed";
      return false;
    }
    return true;
  }
  error = "'" + text + "': unknown plane family '" + name + "'; " + kGrammar;
  return false;
}

// Evenly spaced planes with normal d strictly inside the box's extent along d.
void stack(const Bounds& box, const Eigen::Vector3d& d, int n, std::vector<Plane>& out)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int c = 0; c < 8; ++c)
  {
    const Eigen::Vector3d corner((c & 1) ? box.max.x() : box.min.x(),
      (c & 2) ? box.max.y() : box.min.y(), (c & 4) ? box.max.z() : box.min.z());
    lo = std::min(lo, corner.dot(d));
    hi = std::max(hi, corner.dot(d));
  }
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  for (int i = 0; i < n; ++i)
  {
    const double s = lo + (hi - lo) * (i + 1) / (n + 1);
    Plane p;
    p.normal = d;
    p.origin = centre + (s - centre.dot(d)) * d;
    out.push_back(p);
  }
}

double uniform01(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Plane random_plane(std::mt19937_64& rng, const Bounds& box)
{
  Eigen::Vector3d n;
  // Rejection sampling in the unit ball gives a direction uniform on the sphere.
  while (true)
  {
    // One statement per draw: the order of evaluation of function arguments is unspecified,
    // and compilers differ on it.
    const double x = 2 * uniform01(rng) - 1;
    const double y = 2 * uniform01(rng) - 1;
    const double z = 2 * uniform01(rng) - 1;
    n = Eigen::Vector3d(x, y, z);
    const double r2 = n.squaredNorm();
    if (r2 > 1e-4 && r2 <= 1.0)
    {
      break;
    }
  }
  n.normalize();
  // Canonical sign (largest component positive), as fit_plane does, for readable output.
  Eigen::Index k = 0;
  n.cwiseAbs().maxCoeff(&k);
  if (n[k] < 0)
  {
    n = -n;
  }
  Plane p;
  p.normal = n;
  for (int a = 0; a < 3; ++a)
  {
    p.origin[a] = box.min[a] + (0.25 + 0.5 * uniform01(rng)) * (box.max[a] - box.min[a]);
  }
  return p;
}

std::string plane_text(const Plane& p)
{
  char buf[160];
  std::snprintf(buf, sizeof(buf), "through (%.4g, %.4g, %.4g) with normal (%.4g, %.4g, %.4g)",
    p.origin.x(), p.origin.y(), p.origin.z(), p.normal.x(), p.normal.y(), p.normal.z());
  return buf;
}

} // namespace

std::vector<Plane> make_planes(const std::string& spec, const Bounds& box, std::string* error)
{
  return make_planes(spec, box, PlaneFilter(), error);
}

std::vector<Plane> make_planes(
  const std::string& spec, const Bounds& box, const PlaneFilter& accept, std::string* error)
{
  auto fail = [error](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return std::vector<Plane>();
  };
  if (!box.valid || !((box.max - box.min).minCoeff() > 0))
  {
    return fail("plane spec '" + spec + "': the box to slice is empty");
  }
  std::vector<Term> terms;
  for (const std::string& raw : split(spec, '+'))
  {
    Term t;
    std::string message;
    if (!parse_term(trim(raw), t, message))
    {
      return fail("plane spec '" + spec + "': " + message);
    }
    terms.push_back(t);
  }

  const double coincident = 1e-3 * box.diagonal();
  const double maxCos = std::cos(kMinObliqueAngleDegrees * pi / 180.0);
  // Planes of each term, and every plane kept so far in decision order (what filters see).
  std::vector<std::vector<Plane>> byTerm(terms.size());
  std::vector<Plane> kept;

  // Fixed terms first, so that random planes are drawn against the whole fixed skeleton.
  for (std::size_t t = 0; t < terms.size(); ++t)
  {
    const Term& term = terms[t];
    std::vector<Plane> planes;
    if (term.kind == Term::Parallel)
    {
      stack(box, term.direction, term.count, planes);
    }
    else if (term.kind == Term::Orthogonal)
    {
      for (int a = 0; a < 3; ++a)
      {
        stack(box, Eigen::Vector3d::Unit(a), term.count, planes);
      }
    }
    for (const Plane& p : planes)
    {
      for (const Plane& q : kept)
      {
        const bool parallel = std::abs(p.normal.dot(q.normal)) > 1.0 - 1e-12;
        if (parallel && std::abs(p.normal.dot(p.origin - q.origin)) < coincident)
        {
          return fail("plane spec '" + spec + "': term '" + term.text + "' repeats the plane " +
            plane_text(p) + "; coincident planes cannot both hold curves");
        }
      }
      std::string reason;
      if (accept && !accept(kept, p, &reason))
      {
        return fail("plane spec '" + spec + "': the plane " + plane_text(p) + " of term '" +
          term.text + "' is degenerate" + (reason.empty() ? "" : ": " + reason) +
          "; choose another count or a finer resolution");
      }
      kept.push_back(p);
      byTerm[t].push_back(p);
    }
  }

  for (std::size_t t = 0; t < terms.size(); ++t)
  {
    const Term& term = terms[t];
    if (term.kind != Term::Oblique)
    {
      continue;
    }
    std::mt19937_64 rng(term.seed);
    for (int i = 0; i < term.count; ++i)
    {
      bool found = false;
      std::string lastReason;
      for (int attempt = 0; attempt < kMaxObliqueAttempts && !found; ++attempt)
      {
        const Plane p = random_plane(rng, box);
        bool ok = true;
        for (const Plane& q : kept)
        {
          ok = ok && std::abs(p.normal.dot(q.normal)) < maxCos;
        }
        std::string reason;
        if (ok && accept && !accept(kept, p, &reason))
        {
          ok = false;
          lastReason = reason;
        }
        if (ok)
        {
          kept.push_back(p);
          byTerm[t].push_back(p);
          found = true;
        }
      }
      if (!found)
      {
        return fail("plane spec '" + spec + "': term '" + term.text + "' found no plane " +
          std::to_string(i + 1) + " in " + std::to_string(kMaxObliqueAttempts) +
          " draws that is at least " + std::to_string(int(kMinObliqueAngleDegrees)) +
          " degrees from every other plane" +
          (lastReason.empty() ? "" : " and well placed (last refusal: " + lastReason + ")") +
          "; ask for fewer planes");
      }
    }
  }

  std::vector<Plane> out;
  for (const std::vector<Plane>& planes : byTerm)
  {
    out.insert(out.end(), planes.begin(), planes.end());
  }
  if (error)
  {
    error->clear();
  }
  return out;
}

} // namespace tcr
