// Synthetic shapes, plane sets and slicing: the project's own fixtures, checked against answers
// known by hand (signs at chosen points, curve counts and orientations of simple sections),
// against a voxel count of each shape's genus, and against validation.
#include "fixtures/plane_sets.h"
#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_shapes.h"
#include "validation/validate_cross_sections.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

using Eigen::Vector3d;
using tcr::CrossSectionSet;
using tcr::ImplicitShape;
using tcr::Plane;

namespace
{

constexpr double pi = 3.14159265358979323846;

ImplicitShape shape(const std::string& name)
{
  std::string error;
  ImplicitShape s = tcr::make_shape(name, &error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_TRUE(static_cast<bool>(s.f)) << name;
  return s;
}

Plane plane(const Vector3d& origin, const Vector3d& normal)
{
  Plane p;
  p.origin = origin;
  p.normal = normal.normalized();
  return p;
}

// Signed areas of the curves of one plane, sorted from most negative to most positive.
std::vector<double> areas(const CrossSectionSet& set, int p)
{
  std::vector<double> a;
  for (const tcr::Curve& c : set.curves)
  {
    if (c.plane == p)
    {
      a.push_back(tcr::signed_area(set.planes[p], c));
    }
  }
  std::sort(a.begin(), a.end());
  return a;
}

// Slices one plane without validation (validation needs crossing planes to do anything).
CrossSectionSet slice_one(const ImplicitShape& s, const Plane& p, std::string* error = nullptr)
{
  tcr::SliceOptions options;
  options.validate = false;
  std::string e;
  CrossSectionSet set = tcr::slice_shape(s, { p }, options, &e);
  if (error)
  {
    *error = e;
  }
  else
  {
    EXPECT_TRUE(e.empty()) << e;
  }
  return set;
}

// Every crossing point is shared: for each pair of non-parallel planes, no curve edge of one
// crosses the other plane except at a vertex, and every vertex of one plane's curves lying on
// the other plane appears with identical coordinates among the other plane's curves.
// Returns the number of such shared vertices (each counted from both planes).
int expect_shared_crossings(const CrossSectionSet& set, const std::string& what)
{
  const double eps = 1e-9 * set.bounds().diagonal();
  const int n = static_cast<int>(set.planes.size());
  int shared = 0;
  for (int a = 0; a < n; ++a)
  {
    for (int b = 0; b < n; ++b)
    {
      const Plane& A = set.planes[a];
      const Plane& B = set.planes[b];
      if (a == b || A.normal.cross(B.normal).norm() < 1e-9)
      {
        continue;
      }
      std::vector<Vector3d> onB; // vertices of B's curves (all of them lie on B)
      for (const tcr::Curve& c : set.curves)
      {
        if (c.plane == b)
        {
          onB.insert(onB.end(), c.points.begin(), c.points.end());
        }
      }
      for (std::size_t ci = 0; ci < set.curves.size(); ++ci)
      {
        const tcr::Curve& c = set.curves[ci];
        if (c.plane != a)
        {
          continue;
        }
        const std::size_t m = c.points.size();
        for (std::size_t i = 0; i < m; ++i)
        {
          const Vector3d& p = c.points[i];
          const Vector3d& q = c.points[(i + 1) % m];
          const double sp = B.normal.dot(p - B.origin), sq = B.normal.dot(q - B.origin);
          EXPECT_FALSE((sp > eps && sq < -eps) || (sp < -eps && sq > eps))
            << what << ": an edge of curve " << ci << " on plane " << a
            << " crosses plane " << b << " between vertices " << i << " and " << (i + 1) % m;
          if (std::abs(sp) <= eps)
          {
            const bool found = std::find(onB.begin(), onB.end(), p) != onB.end();
            EXPECT_TRUE(found) << what << ": vertex " << i << " of curve " << ci << " on plane "
                               << a << " lies on plane " << b
                               << " but is not a vertex of that plane's curves";
            shared += found ? 1 : 0;
          }
        }
      }
    }
  }
  return shared;
}

} // namespace

TEST(SyntheticShapes, NamesGenusAndUnknownName)
{
  const std::map<std::string, int> genus = { { "sphere", 0 }, { "torus", 1 },
    { "double-torus", 2 }, { "trefoil", 1 }, { "genus3", 3 }, { "cup", 1 } };
  ASSERT_EQ(tcr::shape_names().size(), genus.size());
  for (const std::string& name : tcr::shape_names())
  {
    const ImplicitShape s = shape(name);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.genus, genus.at(name)) << name;
    ASSERT_TRUE(s.bounds.valid);
    const Vector3d ext = s.bounds.max - s.bounds.min;
    EXPECT_GT(ext.maxCoeff(), 60.0) << name << " is organ-sized";
    EXPECT_LT(ext.maxCoeff(), 160.0) << name;
    EXPECT_LT((0.5 * (s.bounds.min + s.bounds.max)).norm(), 1.0) << name << " is centred";
  }
  std::string error;
  const ImplicitShape none = tcr::make_shape("klein-bottle", &error);
  EXPECT_FALSE(static_cast<bool>(none.f));
  EXPECT_NE(error.find("klein-bottle"), std::string::npos) << error;
  EXPECT_NE(error.find("double-torus"), std::string::npos) << error;
}

TEST(SyntheticShapes, SignsAtKnownPoints)
{
  struct Probe
  {
    const char* shape;
    Vector3d p;
    bool inside;
  };
  // The cup's axis is at x = -13.75 (the shape is centred), wall mid-radius 30, thickness 4,
  // bottom at z = -35, handle ring of radius 20 about x = 30 + 5 on the axis's side +x.
  const double cx = -13.75;
  const Probe probes[] = {
    { "sphere", { 0, 0, 0 }, true },
    { "sphere", { 39.5, 0, 0 }, true },
    { "sphere", { 0, 0, 40.5 }, false },
    { "torus", { 30, 0, 0 }, true },
    { "torus", { 0, 0, 0 }, false },       // the hole
    { "torus", { 0, -41, 0 }, true },
    { "torus", { 30, 0, 12.5 }, false },
    { "double-torus", { -21, 0, 0 }, false }, // left hole
    { "double-torus", { 21, 0, 0 }, false },  // right hole
    { "double-torus", { 0, 0, 0 }, true },    // the fused middle
    { "double-torus", { -45, 0, 0 }, true },
    { "double-torus", { 0, 0, 9.5 }, true },   // the smooth union's fillet
    { "double-torus", { 0, 0, 11 }, false },
    { "genus3", { -35, 0, 0 }, false },
    { "genus3", { 0, 0, 0 }, false },
    { "genus3", { 35, 0, 0 }, false },
    { "genus3", { 17.5, 0, 0 }, true },
    { "genus3", { 0, 20, 0 }, true },
    { "genus3", { 0, 0, 8 }, false },
    { "trefoil", { 0, 0.47 * 14, 0 }, false }, // the knot's centre, 14 mm from every strand
    { "trefoil", { 0, 0.47 * 14 - 14, 0 }, true }, // on the knot at t = 0
    { "cup", { cx, 0, 0 }, false },            // the cavity
    { "cup", { cx + 30, 0, 0 }, true },        // in the wall
    { "cup", { cx - 30, 0, 0 }, true },
    { "cup", { cx, 0, -35 }, true },           // in the bottom
    { "cup", { cx, 0, -38 }, false },          // below it
    { "cup", { cx + 55, 0, 0 }, true },        // the handle's far side
    { "cup", { cx + 35, 0, 0 }, false },       // through the handle
    { "cup", { cx + 30 - 2.3, 0, 19.4 }, false }, // cavity side of the handle's attachment
    { "cup", { cx, 0, 36 }, false },           // above the open top
  };
  std::map<std::string, ImplicitShape> shapes;
  for (const Probe& q : probes)
  {
    if (!shapes.count(q.shape))
    {
      shapes[q.shape] = shape(q.shape);
    }
    const double f = shapes[q.shape].f(q.p);
    EXPECT_EQ(f < 0, q.inside) << q.shape << " at (" << q.p.transpose() << "): f = " << f;
  }
}

TEST(SyntheticShapes, BoxFacesAreOutside)
{
  for (const std::string& name : tcr::shape_names())
  {
    const ImplicitShape s = shape(name);
    const Vector3d lo = s.bounds.min, hi = s.bounds.max;
    double fmin = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int side = 0; side < 2; ++side)
      {
        for (int i = 0; i <= 40; ++i)
        {
          for (int j = 0; j <= 40; ++j)
          {
            Vector3d p;
            p[a] = side ? hi[a] : lo[a];
            p[b] = lo[b] + (hi[b] - lo[b]) * i / 40.0;
            p[c] = lo[c] + (hi[c] - lo[c]) * j / 40.0;
            fmin = std::min(fmin, s.f(p));
          }
        }
      }
    }
    EXPECT_GT(fmin, 5.0) << name << ": the box leaves a margin of several millimetres";
  }
}

TEST(SyntheticShapes, CupHandleStaysOutOfTheCavity)
{
  // The cavity is r < 28 above the bottom (z > -33), less the inner fillet of radius 6 round
  // (r, z) = (22, -27); the wall and the handle must leave all of it empty, in particular
  // behind the handle's attachments (z = +-19.4, the +x side).
  const ImplicitShape s = shape("cup");
  const double cx = -13.75;
  for (int k = 0; k <= 60; ++k)
  {
    const double z = -32.9 + 67.8 * k / 60.0;
    for (int a = 0; a < 72; ++a)
    {
      for (const double r : { 0.0, 10.0, 20.0, 27.0, 27.9 })
      {
        if (r > 22 && z < -27 && std::hypot(r - 22, z + 27) >= 5.9)
        {
          continue; // in the fillet
        }
        const Vector3d p(cx + r * std::cos(2 * pi * a / 72), r * std::sin(2 * pi * a / 72), z);
        EXPECT_GT(s.f(p), 0.0) << "cup cavity at " << p.transpose();
      }
    }
  }
}

// The genus each shape claims, counted on a voxel grid (Euler characteristic of the cubical
// complex of inside grid points). Slow-ish: a million function values per shape.
TEST(SyntheticShapes, VoxelGenusMatchesClaimedGenus)
{
  for (const std::string& name : tcr::shape_names())
  {
    const ImplicitShape s = shape(name);
    const tcr::VoxelTopology t = tcr::voxel_topology(s, 0.8);
    EXPECT_EQ(t.components, 1) << name;
    EXPECT_EQ(t.genus, s.genus) << name << ": Euler characteristic " << t.euler;
  }
}

TEST(SyntheticShapes, VoxelTopologyOfTwoSpheresAndAHollowBall)
{
  // The counter itself on inputs with other answers: two components; and a cavity, which
  // makes the "no cavities" formula read genus -1 (components 1, Euler 2).
  ImplicitShape two;
  two.name = "two";
  two.bounds.add(Vector3d(-50, -20, -20));
  two.bounds.add(Vector3d(50, 20, 20));
  two.f = [](const Vector3d& p)
  { return std::min((p - Vector3d(-25, 0, 0)).norm(), (p - Vector3d(25, 0, 0)).norm()) - 12; };
  const tcr::VoxelTopology t2 = tcr::voxel_topology(two, 1.0);
  EXPECT_EQ(t2.components, 2);
  EXPECT_EQ(t2.euler, 2);
  ImplicitShape hollow = two;
  hollow.f = [](const Vector3d& p) { return std::abs(p.norm() - 15) - 3; };
  const tcr::VoxelTopology th = tcr::voxel_topology(hollow, 1.0);
  EXPECT_EQ(th.components, 1);
  EXPECT_EQ(th.euler, 2);
}

TEST(PlaneSets, ParallelStacks)
{
  tcr::Bounds box;
  box.add(Vector3d(-10, -20, -30));
  box.add(Vector3d(10, 20, 30));
  std::string error;
  const std::vector<Plane> z = tcr::make_planes("parallel:5", box, &error);
  ASSERT_EQ(z.size(), 5u) << error;
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(z[i].normal, Vector3d::UnitZ());
    EXPECT_NEAR(z[i].origin.z(), -30 + 60.0 * (i + 1) / 6, 1e-12); // strictly inside, even
  }
  const std::vector<Plane> x = tcr::make_planes("parallel:3:x", box, &error);
  ASSERT_EQ(x.size(), 3u) << error;
  EXPECT_EQ(x[1].normal, Vector3d::UnitX());
  EXPECT_NEAR(x[0].origin.x(), -5, 1e-12);
  EXPECT_NEAR(x[2].origin.x(), 5, 1e-12);
  const std::vector<Plane> d = tcr::make_planes("parallel:4:1,1,0", box, &error);
  ASSERT_EQ(d.size(), 4u) << error;
  EXPECT_NEAR((d[0].normal - Vector3d(1, 1, 0).normalized()).norm(), 0, 1e-12);
  // Along (1,1,0)/sqrt2 the box spans [-30/sqrt2, 30/sqrt2]: planes at -18, -6, 6, 18 /sqrt2.
  EXPECT_NEAR(d[0].normal.dot(d[0].origin), -18 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d[3].normal.dot(d[3].origin), 18 / std::sqrt(2.0), 1e-12);
}

TEST(PlaneSets, OrthogonalTriples)
{
  tcr::Bounds box;
  box.add(Vector3d(-10, -20, -30));
  box.add(Vector3d(30, 20, 30));
  std::string error;
  const std::vector<Plane> one = tcr::make_planes("orthogonal", box, &error);
  ASSERT_EQ(one.size(), 3u) << error;
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_EQ(one[a].normal, Vector3d::Unit(a));
    EXPECT_NEAR(one[a].origin[a], a == 0 ? 10.0 : 0.0, 1e-12); // through the box centre
  }
  const std::vector<Plane> two = tcr::make_planes("orthogonal:2", box, &error);
  ASSERT_EQ(two.size(), 6u) << error;
  EXPECT_EQ(two[0].normal, Vector3d::UnitX());
  EXPECT_EQ(two[1].normal, Vector3d::UnitX());
  EXPECT_EQ(two[2].normal, Vector3d::UnitY());
  EXPECT_NEAR(two[5].origin.z(), 10.0, 1e-12);
}

TEST(PlaneSets, ObliqueIsDeterministicSpreadAndInTheMiddle)
{
  tcr::Bounds box;
  box.add(Vector3d(-40, -40, -20));
  box.add(Vector3d(40, 40, 20));
  std::string error;
  const std::vector<Plane> a = tcr::make_planes("oblique:12:7", box, &error);
  const std::vector<Plane> b = tcr::make_planes("oblique:12:7", box, &error);
  const std::vector<Plane> c = tcr::make_planes("oblique:12:8", box, &error);
  ASSERT_EQ(a.size(), 12u) << error;
  ASSERT_EQ(b.size(), 12u);
  ASSERT_EQ(c.size(), 12u);
  bool differs = false;
  for (int i = 0; i < 12; ++i)
  {
    EXPECT_EQ(a[i].origin, b[i].origin);
    EXPECT_EQ(a[i].normal, b[i].normal);
    differs = differs || a[i].normal != c[i].normal;
    EXPECT_NEAR(a[i].normal.norm(), 1.0, 1e-12);
    for (int k = 0; k < 3; ++k)
    {
      const double rel = (a[i].origin[k] - box.min[k]) / (box.max[k] - box.min[k]);
      EXPECT_GE(rel, 0.25);
      EXPECT_LE(rel, 0.75);
    }
    for (int j = 0; j < i; ++j)
    {
      EXPECT_LT(std::abs(a[i].normal.dot(a[j].normal)), std::cos(10 * pi / 180) + 1e-12)
        << "planes " << j << " and " << i << " are nearly parallel";
    }
  }
  EXPECT_TRUE(differs) << "another seed gives other planes";
  // The default seed is 1, and the first plane of a seed does not depend on the count.
  const std::vector<Plane> d1 = tcr::make_planes("oblique:2", box, &error);
  const std::vector<Plane> d2 = tcr::make_planes("oblique:3:1", box, &error);
  ASSERT_EQ(d1.size(), 2u);
  ASSERT_EQ(d2.size(), 3u);
  EXPECT_EQ(d1[1].normal, d2[1].normal);
  // Portability: std::mt19937_64's sequence is fixed by the standard (its 10000th output from
  // the default seed is 9981545732273789042), and the mapping to [0, 1) is ours, so these
  // numbers, worked out by hand from the generator's first twelve outputs for seed 7 (three
  // rejected draws in the ball, then the normal, then the origin), must come out everywhere.
  std::mt19937_64 check;
  check.discard(9999);
  EXPECT_EQ(check(), 9981545732273789042ull);
  EXPECT_NEAR(a[0].normal.x(), 0.623502748807326, 1e-12);
  EXPECT_NEAR(a[0].normal.y(), 0.7317740811173677, 1e-12);
  EXPECT_NEAR(a[0].normal.z(), 0.2752290254216306, 1e-12);
  EXPECT_NEAR(a[0].origin.x(), -4.102181823370643, 1e-9);
}

TEST(PlaneSets, CombinationsAndErrors)
{
  tcr::Bounds box;
  box.add(Vector3d(-40, -40, -20));
  box.add(Vector3d(40, 40, 20));
  std::string error;
  const std::vector<Plane> p = tcr::make_planes("parallel:5:z+oblique:2:7", box, &error);
  ASSERT_EQ(p.size(), 7u) << error;
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(p[i].normal, Vector3d::UnitZ());
  }
  for (int i = 5; i < 7; ++i)
  {
    EXPECT_LT(std::abs(p[i].normal.z()), std::cos(10 * pi / 180)) << "oblique vs the stack";
  }
  for (const char* bad : { "", "parallel", "parallel:0", "parallel:3:w", "parallel:3:0,0,0",
         "parallel:2x", "oblique:2:-1", "oblique", "orthogonal:0", "helix:3", "parallel:3+",
         "parallel:1:z+orthogonal" /* coincident planes through the centre */ })
  {
    error.clear();
    EXPECT_TRUE(tcr::make_planes(bad, box, &error).empty()) << "'" << bad << "'";
    EXPECT_FALSE(error.empty()) << "'" << bad << "' gives a message";
  }
  tcr::Bounds empty;
  EXPECT_TRUE(tcr::make_planes("parallel:3", empty, &error).empty());
  EXPECT_FALSE(error.empty());
  // A filter refusing everything: fixed planes are an error, random ones run out of draws.
  const tcr::PlaneFilter no = [](const std::vector<Plane>&, const Plane&, std::string* r)
  {
    *r = "refused";
    return false;
  };
  EXPECT_TRUE(tcr::make_planes("parallel:2", box, no, &error).empty());
  EXPECT_NE(error.find("refused"), std::string::npos) << error;
  EXPECT_TRUE(tcr::make_planes("oblique:1", box, no, &error).empty());
  EXPECT_NE(error.find("refused"), std::string::npos) << error;
}

TEST(SliceShape, SphereThroughItsCentreIsOneCircle)
{
  const ImplicitShape s = shape("sphere");
  const CrossSectionSet set = slice_one(s, plane({ 0, 0, 0 }, { 0, 0, 1 }));
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_NEAR(tcr::signed_area(set.planes[0], set.curves[0]), pi * 40 * 40, 0.002 * pi * 1600);
  for (const Vector3d& p : set.curves[0].points)
  {
    EXPECT_NEAR(p.norm(), 40.0, 1e-6);
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
  }
  // Seen from the other side the same circle still has its inside on the left.
  const CrossSectionSet flip = slice_one(s, plane({ 0, 0, 0 }, { 0, 0, -1 }));
  ASSERT_EQ(flip.curves.size(), 1u);
  EXPECT_GT(tcr::signed_area(flip.planes[0], flip.curves[0]), 0.0);
}

TEST(SliceShape, PlanesMissingTheShapeHoldNoCurve)
{
  EXPECT_TRUE(slice_one(shape("sphere"), plane({ 0, 0, 45 }, { 0, 0, 1 })).curves.empty());
  EXPECT_TRUE(slice_one(shape("torus"), plane({ 0, 0, 13 }, { 0, 0, 1 })).curves.empty());
  EXPECT_TRUE(slice_one(shape("cup"), plane({ 0, 0, 38 }, { 0, 0, 1 })).curves.empty());
  // A whole set: a stack over the torus whose outer planes miss it keeps those planes empty.
  const ImplicitShape t = shape("torus");
  std::string error;
  const CrossSectionSet set = tcr::slice_shape(t,
    { plane({ 0, 0, -15 }, { 0, 0, 1 }), plane({ 0, 0, 3 }, { 0, 0, 1 }),
      plane({ 0, 0, 15 }, { 0, 0, 1 }), plane({ 1, 0, 0 }, { 1, 0, 0 }) },
    tcr::SliceOptions(), &error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(set.planes.size(), 4u);
  EXPECT_EQ(set.curves_on_plane(0), 0);
  EXPECT_EQ(set.curves_on_plane(1), 2);
  EXPECT_EQ(set.curves_on_plane(2), 0);
  EXPECT_EQ(set.curves_on_plane(3), 2);
}

TEST(SliceShape, TorusEquatorIsAnnulusWithClockwiseHole)
{
  const CrossSectionSet set = slice_one(shape("torus"), plane({ 0, 0, 0 }, { 0, 0, 1 }));
  const std::vector<double> a = areas(set, 0);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0], -pi * 18 * 18, 0.003 * pi * 18 * 18) << "inner circle r = 18, clockwise";
  EXPECT_NEAR(a[1], pi * 42 * 42, 0.003 * pi * 42 * 42) << "outer circle r = 42, CCW";
  // The hole's curve runs inside the outer one.
  const bool firstIsOuter = tcr::signed_area(set.planes[0], set.curves[0]) > 0;
  const auto outer = tcr::project_to_plane(set.planes[0], set.curves[firstIsOuter ? 0 : 1].points);
  const auto inner = tcr::project_to_plane(set.planes[0], set.curves[firstIsOuter ? 1 : 0].points);
  EXPECT_TRUE(tcr::point_in_polygon(inner[0], outer));
  EXPECT_FALSE(tcr::point_in_polygon(outer[0], inner));
}

TEST(SliceShape, TorusThroughItsAxisIsTwoDiscs)
{
  for (const Vector3d& n : { Vector3d(0, 1, 0), Vector3d(1, 1, 0).normalized() })
  {
    const CrossSectionSet set = slice_one(shape("torus"), plane({ 0, 0, 0 }, n));
    const std::vector<double> a = areas(set, 0);
    ASSERT_EQ(a.size(), 2u);
    for (double x : a)
    {
      EXPECT_NEAR(x, pi * 144, 0.003 * pi * 144) << "a disc of the tube, r = 12";
    }
  }
}

TEST(SliceShape, TorusOffTheEquatorIsAThinnerAnnulus)
{
  const CrossSectionSet set = slice_one(shape("torus"), plane({ 0, 0, 7.2 }, { 0, 0, 1 }));
  const std::vector<double> a = areas(set, 0);
  ASSERT_EQ(a.size(), 2u);
  const double w = std::sqrt(144 - 7.2 * 7.2); // half-width of the tube at this height
  EXPECT_NEAR(a[0], -pi * (30 - w) * (30 - w), 0.005 * pi * (30 - w) * (30 - w));
  EXPECT_NEAR(a[1], pi * (30 + w) * (30 + w), 0.005 * pi * (30 + w) * (30 + w));
}

TEST(SliceShape, EquatorsOfTheChainsShowTheirHoles)
{
  const std::vector<double> d = areas(slice_one(shape("double-torus"), plane(Vector3d::Zero(), { 0, 0, 1 })), 0);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_LT(d[0], 0);
  EXPECT_LT(d[1], 0);
  EXPECT_GT(d[2], 0);
  // Each hole is the disc of radius R - r = 15 less the other ring's tube reaching into it;
  // its area counted on a 0.1 mm grid.
  const ImplicitShape dt = shape("double-torus");
  int outside = 0;
  for (int i = 0; i < 300; ++i)
  {
    for (int j = 0; j < 300; ++j)
    {
      const Vector3d p(-36 + 0.1 * (i + 0.5), -15 + 0.1 * (j + 0.5), 0);
      outside += dt.f(p) >= 0 && (p - Vector3d(-21, 0, 0)).norm() < 15 ? 1 : 0;
    }
  }
  EXPECT_LT(outside * 0.01, pi * 225 - 10) << "the other ring reaches into the hole";
  EXPECT_NEAR(d[0], -outside * 0.01, 0.003 * outside * 0.01);
  EXPECT_NEAR(d[1], d[0], 1e-4 * std::abs(d[0])) << "the two holes are mirror images";
  const std::vector<double> g = areas(slice_one(shape("genus3"), plane(Vector3d::Zero(), { 0, 0, 1 })), 0);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_LT(g[2], 0);
  EXPECT_GT(g[3], 0);
}

TEST(SliceShape, TrefoilMeetsItsMidPlaneInSixDiscs)
{
  // z(t) = -14 sin 3t vanishes six times around the knot, each time crossing the plane z = 0
  // transversally; the plane z = 0 shifted off the symmetric crossing height a little.
  const std::vector<double> a =
    areas(slice_one(shape("trefoil"), plane({ 0, 0, 0.37 }, { 0, 0, 1 })), 0);
  ASSERT_EQ(a.size(), 6u);
  for (double x : a)
  {
    EXPECT_GT(x, pi * 5.88 * 5.88 * 0.9) << "each section at least the tube's disc";
  }
}

TEST(SliceShape, CupSectionsThroughTheHandle)
{
  const ImplicitShape cup = shape("cup");
  // Horizontal at mid-height: the wall's annulus (outer CCW, inner CW) and the handle's far
  // side (CCW); the handle's near side lies in the cavity region and is clipped away.
  const std::vector<double> h = areas(slice_one(cup, plane({ 0, 0, 0.3 }, { 0, 0, 1 })), 0);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_NEAR(h[0], -pi * 28 * 28, 0.003 * pi * 28 * 28);
  EXPECT_GT(h[1], 0);
  EXPECT_LT(h[1], 2 * pi * 4.5 * 4.5) << "the handle's section";
  EXPECT_NEAR(h[2], pi * 32 * 32, 0.003 * pi * 32 * 32);
  // Through the handle's plane (y = 0): the U of the wall and the handle form one region
  // with one hole (the handle's opening).
  const std::vector<double> v = areas(slice_one(cup, plane({ 0, 0.2, 0 }, { 0, 1, 0 })), 0);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_LT(v[0], 0);
  EXPECT_GT(v[1], 0);
  // Horizontal just above the handle's attachments: the handle's two sides and the annulus.
  const std::vector<double> a = areas(slice_one(cup, plane({ 0, 0, 14.1 }, { 0, 0, 1 })), 0);
  EXPECT_TRUE(a.size() == 3u || a.size() == 4u) << a.size() << " curves";
}

TEST(SliceShape, VerticesLieOnTheSurfaceAndPolygonsNearIt)
{
  for (const std::string& name : tcr::shape_names())
  {
    const ImplicitShape s = shape(name);
    const double h = tcr::slice_resolution(s, tcr::SliceOptions());
    std::string error;
    const CrossSectionSet set = tcr::generate_cross_sections(s, "orthogonal:2", {}, &error);
    ASSERT_TRUE(error.empty()) << name << ": " << error;
    double worstVertex = 0, worstMid = 0;
    for (const tcr::Curve& c : set.curves)
    {
      for (std::size_t i = 0; i < c.points.size(); ++i)
      {
        const Vector3d& p = c.points[i];
        const Vector3d& q = c.points[(i + 1) % c.points.size()];
        worstVertex = std::max(worstVertex, std::abs(s.f(p)));
        worstMid = std::max(worstMid, std::abs(s.f(0.5 * (p + q))));
        const Plane& pl = set.planes[c.plane];
        EXPECT_LT(std::abs(pl.normal.dot(p - pl.origin)), 1e-9);
      }
    }
    // Crossing points inserted by validation sit on the polygon, within its chord error.
    EXPECT_LT(worstVertex, 0.05 * h) << name;
    // Chord error h^2 / (8 rho): a few hundredths of a cell on these shapes (the cup's
  // fillets, the tightest curvature, measure 0.07 h).
  EXPECT_LT(worstMid, 0.1 * h) << name;
  }
}

TEST(SliceShape, NearTangentPlanesAreRefusedWithAMessage)
{
  std::string error;
  // Just under the sphere's pole: a section of a fraction of a millimetre.
  tcr::slice_shape(shape("sphere"), { plane({ 0, 0, 39.99 }, { 0, 0, 1 }) }, {}, &error);
  EXPECT_NE(error.find("plane 1"), std::string::npos) << error;
  // Just under the torus's top circle: a thin annulus.
  tcr::slice_shape(shape("torus"), { plane({ 0, 0, 11.995 }, { 0, 0, 1 }) }, {}, &error);
  EXPECT_NE(error.find("plane 1"), std::string::npos) << error;
  // Features between one and a few cells wide: a plate 0.7 mm thick cut across, and two
  // spheres 0.7 mm apart cut through their centres, at resolution 0.4 mm and 4 cells.
  tcr::SliceOptions fine;
  fine.resolution = 0.4;
  fine.minFeatureCells = 4;
  fine.validate = false;
  ImplicitShape plate;
  plate.name = "plate";
  plate.bounds.add(Vector3d(-25, -25, -5));
  plate.bounds.add(Vector3d(25, 25, 5));
  plate.f = [](const Vector3d& p) { return std::max(std::abs(p.z()) - 0.35, p.norm() - 20); };
  tcr::slice_shape(plate, { plane({ 0.1, 0, 0 }, { 1, 0, 0 }) }, fine, &error);
  EXPECT_NE(error.find("thinner"), std::string::npos) << error;
  ImplicitShape pair;
  pair.name = "pair";
  pair.bounds.add(Vector3d(-45, -25, -25));
  pair.bounds.add(Vector3d(45, 25, 25));
  pair.f = [](const Vector3d& p)
  { return std::min((p - Vector3d(-20.35, 0, 0)).norm(), (p - Vector3d(20.35, 0, 0)).norm()) - 20; };
  tcr::slice_shape(pair, { plane({ 0, 0, 0.1 }, { 0, 0, 1 }) }, fine, &error);
  EXPECT_NE(error.find("closer"), std::string::npos) << error;
  fine.minFeatureCells = 1.5; // a probe of 0.3 mm: both are resolved now
  tcr::slice_shape(plate, { plane({ 0.1, 0, 0 }, { 1, 0, 0 }) }, fine, &error);
  EXPECT_TRUE(error.empty()) << error;
  tcr::slice_shape(pair, { plane({ 0, 0, 0.1 }, { 0, 0, 1 }) }, fine, &error);
  EXPECT_TRUE(error.empty()) << error;
  // Just above the pole: no curve, but a near miss (0.02 mm).
  tcr::slice_shape(shape("sphere"), { plane({ 0, 0, 40.02 }, { 0, 0, 1 }) }, {}, &error);
  EXPECT_NE(error.find("without crossing"), std::string::npos) << error;
  // Two planes whose common line grazes the sphere (passes 0.01 mm outside it).
  tcr::slice_shape(shape("sphere"),
    { plane({ 0, 0, 0 }, { 0, 0, 1 }), plane({ 40.01, 0, 0 }, { 1, 0, 1 }) }, {}, &error);
  EXPECT_NE(error.find("planes 1 and 2"), std::string::npos) << error;
  EXPECT_NE(error.find("grazes"), std::string::npos) << error;
  // ... and one that runs inside for less than a cell (a chord 0.6 mm long).
  const double x = std::sqrt(40.0 * 40.0 - 0.3 * 0.3);
  tcr::slice_shape(shape("sphere"),
    { plane({ 0, 0, 0 }, { 0, 0, 1 }), plane({ x, 0, 0 }, { 1, 0, 1 }) }, {}, &error);
  EXPECT_NE(error.find("runs only"), std::string::npos) << error;
  // The generator refuses a fixed plane lying on a flat face of the surface: a slab whose
  // top face is the plane z = 0 of "orthogonal" (f = 0 all over the face).
  ImplicitShape slab;
  slab.name = "slab";
  slab.genus = 0;
  slab.bounds.add(Vector3d(-30, -30, -30));
  slab.bounds.add(Vector3d(30, 30, 30));
  slab.f = [](const Vector3d& p)
  { return std::max({ std::abs(p.x()) - 20, std::abs(p.y()) - 20, p.z(), -p.z() - 20 }); };
  const CrossSectionSet none = tcr::generate_cross_sections(slab, "orthogonal", {}, &error);
  EXPECT_NE(error.find("degenerate"), std::string::npos) << error;
  EXPECT_NE(error.find("without crossing"), std::string::npos) << error;
  EXPECT_TRUE(none.planes.empty());
  // Shifted off the face, the same slab slices and validates.
  slab.f = [](const Vector3d& p)
  { return std::max({ std::abs(p.x()) - 20, std::abs(p.y()) - 20, p.z() - 3, -p.z() - 17 }); };
  tcr::generate_cross_sections(slab, "orthogonal", {}, &error);
  EXPECT_TRUE(error.empty()) << error;
}

// The generator's contract: each shape with each family of plane sets validates with no error,
// and every crossing point is shared exactly by the curves of both planes.
class GeneratedSets : public ::testing::TestWithParam<std::tuple<std::string, std::string>>
{
};

TEST_P(GeneratedSets, ValidateWithSharedCrossings)
{
  const auto& [name, spec] = GetParam();
  const ImplicitShape s = shape(name);
  std::string error;
  tcr::ValidationReport report;
  const CrossSectionSet set = tcr::generate_cross_sections(s, spec, {}, &error, &report);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(report.errors(), 0) << report.first_error();
  EXPECT_GT(set.curves.size(), 0u);
  EXPECT_TRUE(set.labelsExplicit);
  // Validate once more, on the repaired set: nothing left to insert.
  CrossSectionSet again = set;
  const tcr::ValidationReport second = tcr::validate_cross_sections(again);
  EXPECT_EQ(second.errors(), 0) << second.first_error();
  EXPECT_EQ(second.crossingPointsInserted, 0);
  const int shared = expect_shared_crossings(set, name + " " + spec);
  if (spec.find("parallel") != 0 || spec.find('+') != std::string::npos)
  {
    EXPECT_GT(shared, 0) << "crossing planes share crossing points";
  }
  // Same spec, same set.
  const CrossSectionSet twice = tcr::generate_cross_sections(s, spec, {}, &error);
  ASSERT_EQ(twice.curves.size(), set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    EXPECT_EQ(twice.curves[c].points, set.curves[c].points);
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapesAllFamilies, GeneratedSets,
  ::testing::Combine(::testing::Values("sphere", "torus", "double-torus", "trefoil", "genus3",
                       "cup"),
    ::testing::Values("parallel:5:z", "parallel:4:x", "orthogonal", "orthogonal:2",
      "oblique:4:1", "parallel:3:z+oblique:2:7")),
  [](const auto& info)
  {
    std::string n = std::get<0>(info.param) + "_" + std::get<1>(info.param);
    for (char& c : n)
    {
      c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    }
    return n;
  });
