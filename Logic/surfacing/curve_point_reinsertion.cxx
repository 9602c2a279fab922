// Reinsertion of left-out curve points (see curve_point_reinsertion.h).
#include "surfacing/curve_point_reinsertion.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace tcr
{
namespace
{
std::int64_t directed(int a, int b)
{
  return (static_cast<std::int64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

// The gluing's merge key: the tiles' curve vertices are copies of the face points.
TileVertexKey key_of(const Eigen::Vector3d& p)
{
  return { p.x(), p.y(), p.z() };
}
} // namespace

bool reinsert_curve_points(const std::vector<SimplifiedCurveSegment>& segments,
  GluedSurface& glued,
  CurveReinsertionReport& report,
  std::string& error)
{
  report = CurveReinsertionReport();
  error.clear();
  if (segments.empty())
  {
    return true;
  }
  const TriangleSurface& s = glued.surface;
  std::map<TileVertexKey, int> curveVertexAt;
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    if (v < glued.curveVertex.size() && glued.curveVertex[v])
    {
      curveVertexAt.emplace(key_of(s.points[v]), static_cast<int>(v));
    }
  }
  std::unordered_map<std::int64_t, int> edgeTriangles; // directed edge -> how many triangles
  for (const std::array<int, 3>& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++edgeTriangles[directed(t[k], t[(k + 1) % 3])];
    }
  }
  GluedSurface out = glued;
  std::unordered_map<std::int64_t, std::vector<int>> inserted; // directed edge -> new vertices
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const SimplifiedCurveSegment& segment = segments[i];
    const auto a = curveVertexAt.find(key_of(segment.a));
    const auto b = curveVertexAt.find(key_of(segment.b));
    if (a == curveVertexAt.end() || b == curveVertexAt.end())
    {
      error = "simplified curve segment " + std::to_string(i) + ": an end is not a surface vertex";
      return false;
    }
    const int va = a->second, vb = b->second;
    const auto ab = edgeTriangles.find(directed(va, vb));
    const auto ba = edgeTriangles.find(directed(vb, va));
    if (ab == edgeTriangles.end() || ba == edgeTriangles.end() || ab->second != 1 ||
      ba->second != 1 || inserted.count(directed(va, vb)) > 0)
    {
      error = "simplified curve segment " + std::to_string(i) + " is not an edge of two triangles";
      return false;
    }
    std::vector<int>& forward = inserted[directed(va, vb)];
    for (const Eigen::Vector3d& p : segment.dropped)
    {
      forward.push_back(static_cast<int>(out.surface.points.size()));
      out.surface.points.push_back(p);
      out.curveVertex.resize(out.surface.points.size(), 0);
      out.curveVertex.back() = 1;
    }
    inserted[directed(vb, va)] = std::vector<int>(forward.rbegin(), forward.rend());
    ++report.segments;
    report.pointsInserted += static_cast<int>(segment.dropped.size());
  }
  out.surface.triangles.clear();
  out.triangleCell.clear();
  out.triangleContour.clear();
  int flipped = -1; // the first triangle a fan of which turns over
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const std::array<int, 3>& tri = s.triangles[t];
    std::vector<int> polygon;
    int splitSides = 0, splitSide = -1;
    for (int k = 0; k < 3; ++k)
    {
      polygon.push_back(tri[k]);
      const auto it = inserted.find(directed(tri[k], tri[(k + 1) % 3]));
      if (it != inserted.end())
      {
        polygon.insert(polygon.end(), it->second.begin(), it->second.end());
        ++splitSides;
        splitSide = k;
      }
    }
    auto keep_tags = [&]() {
      out.triangleCell.push_back(t < glued.triangleCell.size() ? glued.triangleCell[t] : -1);
      out.triangleContour.push_back(t < glued.triangleContour.size() ? glued.triangleContour[t] : -1);
    };
    if (splitSides == 0)
    {
      out.surface.triangles.push_back(tri);
      keep_tags();
      continue;
    }
    const Eigen::Vector3d normal = (s.points[tri[1]] - s.points[tri[0]]).cross(s.points[tri[2]] - s.points[tri[0]]);
    auto add = [&](int a, int b, int c) {
      // Only a fan triangle on three curve vertices must not turn over: the fairing moves any
      // other (the raw tiles' slivers along the curves often turn a little and come right).
      const Eigen::Vector3d& pa = out.surface.points[a];
      if (out.curveVertex[a] && out.curveVertex[b] && out.curveVertex[c] &&
        !((out.surface.points[b] - pa).cross(out.surface.points[c] - pa).dot(normal) > 0.0))
      {
        flipped = flipped < 0 ? static_cast<int>(t) : flipped;
      }
      out.surface.triangles.push_back({ a, b, c });
      keep_tags();
    };
    const int n = static_cast<int>(polygon.size());
    if (splitSides == 1)
    {
      // The split side first, then the opposite corner, which is the fan's apex.
      std::rotate(polygon.begin(), std::find(polygon.begin(), polygon.end(), tri[splitSide]), polygon.end());
      for (int k = 0; k + 2 < n; ++k)
      {
        add(polygon[k], polygon[k + 1], polygon[n - 1]);
      }
    }
    else
    {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const int v : polygon)
      {
        centroid += out.surface.points[v];
      }
      const int c = static_cast<int>(out.surface.points.size());
      out.surface.points.push_back(centroid / n);
      out.curveVertex.resize(out.surface.points.size(), 0);
      for (int k = 0; k < n; ++k)
      {
        add(polygon[k], polygon[(k + 1) % n], c);
      }
      ++report.centroidFans;
    }
  }
  if (flipped >= 0)
  {
    // The curve bulges past the far corner of a flat tile triangle whose corners are all on
    // the curves: a fan triangle would face the other way, and its corners are fixed.
    error = "triangle " + std::to_string(flipped) + " cannot take its curve points back without turning over";
    return false;
  }
  out.curveVertex.resize(out.surface.points.size(), 0);
  glued = std::move(out);
  return true;
}

} // namespace tcr
