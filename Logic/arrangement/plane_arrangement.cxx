// Cells of a box cut by planes.
//
// Passes:
//  1. box_cell: the box is one cell with six faces, each a loop of global vertex ids, CCW seen
//     from outside;
//  2. cut_cells_by_plane, for each plane in turn: every current vertex is classified once as
//     NEG, ON or POS against the plane with tolerance eps; every cell with a NEG and a POS vertex
//     is split (PlaneCut::split_cell): each face is cut into its NEG and POS part (ON vertices go
//     to both; PlaneCut::cut_face), the point where an edge crosses the plane is created once per
//     edge (keyed by its two vertex ids) so that every cell holding that edge gets the same new
//     vertex, and the cap face on the plane is chained from the edges of the NEG parts that lie
//     on the plane (combinatorial, no angle sorting);
//  3. match_faces: faces are matched between cells by their vertex-id sets: an interior face
//     must occur in exactly two cells with opposite orientation, a box face in one;
//     link_neighbour_cells then lists each cell's neighbours.
// Why per-vertex classification: two cells holding the same vertex see the same sign, so the
// complex stays face-to-face (no T-junctions), and a vertex within eps of the plane is never
// split off, so no sliver cell of zero volume appears. Three or more planes through one line or
// point are handled by the same rule: the later plane finds the earlier vertices ON.
#include "arrangement/plane_arrangement.h"
#include "core/edge_key.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace tcr
{

void PlaneArrangement::plane_equation(int plane, Eigen::Vector3d& normal, double& offset) const
{
  if (plane >= 0)
  {
    normal = planes[plane].normal;
    offset = normal.dot(planes[plane].origin);
    return;
  }
  const int side = -plane - 1; // 0..5
  const int axis = side / 2;
  const bool isMax = (side % 2) == 1;
  normal = Eigen::Vector3d::Zero();
  normal[axis] = isMax ? 1.0 : -1.0;
  offset = isMax ? boxMax[axis] : -boxMin[axis];
}

double PlaneArrangement::signed_distance(int plane, const Eigen::Vector3d& x) const
{
  Eigen::Vector3d n;
  double d;
  plane_equation(plane, n, d);
  return n.dot(x) - d;
}

int PlaneArrangement::outward_sign(int face, int cell) const
{
  const ArrangementFace& f = faces[face];
  return f.cells[0] == cell ? 1 : (f.cells[1] == cell ? -1 : 0);
}

namespace
{

// A face while cutting: loop of vertex ids CCW seen from outside its cell.
struct WorkFace
{
  int plane;
  bool outwardPositive; // outward normal equals the plane normal
  std::vector<int> v;
};

using WorkCell = std::vector<WorkFace>;


// Chains directed edges (start -> end) into one cycle; false if they do not form exactly one.
bool chain_cycle(const std::vector<std::pair<int, int>>& edges, std::vector<int>& cycle)
{
  cycle.clear();
  if (edges.size() < 3)
  {
    return false;
  }
  std::unordered_map<int, int> next;
  for (const auto& e : edges)
  {
    if (!next.emplace(e.first, e.second).second)
    {
      return false;
    }
  }
  int v = edges.front().first;
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    cycle.push_back(v);
    auto it = next.find(v);
    if (it == next.end())
    {
      return false;
    }
    v = it->second;
  }
  return v == cycle.front();
}

// Volume and centroid of a closed polyhedron with outward CCW faces (fan triangulation around a
// reference point inside the bounding box, for accuracy).
void volume_and_centroid(const std::vector<Eigen::Vector3d>& x, const WorkCell& cell,
  double& volume, Eigen::Vector3d& centroid)
{
  const Eigen::Vector3d ref = x[cell.front().v.front()];
  double vol6 = 0.0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const WorkFace& f : cell)
  {
    const Eigen::Vector3d p0 = x[f.v[0]] - ref;
    for (std::size_t i = 1; i + 1 < f.v.size(); ++i)
    {
      const Eigen::Vector3d p1 = x[f.v[i]] - ref, p2 = x[f.v[i + 1]] - ref;
      const double t = p0.dot(p1.cross(p2));
      vol6 += t;
      c += t * (p0 + p1 + p2) / 4.0;
    }
  }
  volume = vol6 / 6.0;
  centroid = ref + (vol6 != 0.0 ? Eigen::Vector3d(c / vol6) : Eigen::Vector3d::Zero());
}

// Checks the box, stores it with the planes (normals made unit) and the absolute tolerance.
bool store_box_and_planes(const Eigen::Vector3d& boxMin, const Eigen::Vector3d& boxMax,
  const std::vector<Plane>& planes, const PlaneArrangementOptions& options,
  PlaneArrangement& out, std::string& error)
{
  if (!((boxMax - boxMin).minCoeff() > 0.0) || !boxMin.allFinite() || !boxMax.allFinite())
  {
    error = "the bounding box is empty or not finite";
    return false;
  }
  out.boxMin = boxMin;
  out.boxMax = boxMax;
  out.planes = planes;
  for (std::size_t k = 0; k < planes.size(); ++k)
  {
    const double len = planes[k].normal.norm();
    if (!(len > 0.0) || !std::isfinite(len) || !planes[k].origin.allFinite())
    {
      error = "plane " + std::to_string(k + 1) + " has no valid normal";
      return false;
    }
    out.planes[k].normal /= len;
  }
  out.eps = options.tolerance * (boxMax - boxMin).norm();
  return true;
}

// Pass 1: the box as the only cell; its corners become the first eight vertices.
std::vector<WorkCell> box_cell(const Eigen::Vector3d& boxMin, const Eigen::Vector3d& boxMax,
  std::vector<Eigen::Vector3d>& x)
{
  // Vertex i has bit 0 = x max, bit 1 = y max, bit 2 = z max.
  for (int i = 0; i < 8; ++i)
  {
    x.emplace_back((i & 1) ? boxMax.x() : boxMin.x(), (i & 2) ? boxMax.y() : boxMin.y(),
      (i & 4) ? boxMax.z() : boxMin.z());
  }
  std::vector<WorkCell> cells(1);
  // CCW seen from outside on every side.
  cells[0] = { { BoxXMin, true, { 0, 4, 6, 2 } }, { BoxXMax, true, { 1, 3, 7, 5 } },
    { BoxYMin, true, { 0, 1, 5, 4 } }, { BoxYMax, true, { 2, 6, 7, 3 } },
    { BoxZMin, true, { 0, 2, 3, 1 } }, { BoxZMax, true, { 4, 5, 7, 6 } } };
  return cells;
}

// The state of cutting the cells by plane k (pass 2): the side of every vertex that existed
// before the cut, and the vertices made where edges cross the plane, shared by all cells.
struct PlaneCut
{
  PlaneCut(std::vector<Eigen::Vector3d>& x_, const std::vector<signed char>& sign_,
    const std::vector<double>& dist_, std::size_t oldCount_, int k_, const Eigen::Vector3d& n_)
    : x(x_)
    , sign(sign_)
    , dist(dist_)
    , oldCount(oldCount_)
    , k(k_)
    , n(n_)
  {
  }

  std::vector<Eigen::Vector3d>& x;     // all vertices; cut points are appended
  const std::vector<signed char>& sign; // NEG -1, ON 0, POS 1 of the vertices older than the cut
  const std::vector<double>& dist;      // their signed distances from the plane
  const std::size_t oldCount;
  const int k;
  const Eigen::Vector3d n;
  std::unordered_map<std::uint64_t, int> cut; // edge key -> the vertex made on that edge

  int sgn(int v) const { return v < static_cast<int>(oldCount) ? sign[v] : 0; }
  int cut_vertex(int a, int b);
  void cut_face(const WorkFace& f, WorkCell& neg, WorkCell& pos,
    std::vector<std::pair<int, int>>& capEdges);
  bool split_cell(std::vector<WorkCell>& cells, std::size_t c,
    const PlaneArrangementOptions& options, std::string& error);
};

// The vertex where the plane crosses edge a-b, made once per edge so that every cell holding the
// edge gets the same one.
int PlaneCut::cut_vertex(int a, int b)
{
  auto it = cut.find(edge_key(a, b));
  if (it != cut.end())
  {
    return it->second;
  }
  // Interpolate from the lower id so that the point does not depend on the traversal.
  const int lo = std::min(a, b), hi = std::max(a, b);
  const double t = dist[lo] / (dist[lo] - dist[hi]);
  x.push_back(x[lo] + t * (x[hi] - x[lo]));
  const int id = static_cast<int>(x.size()) - 1;
  cut.emplace(edge_key(a, b), id);
  return id;
}

// Cuts one face of a split cell into its NEG part (for neg) and its POS part (for pos), ON
// vertices going to both, and collects the edges of the NEG part on the plane, from which the
// cap face is chained.
void PlaneCut::cut_face(const WorkFace& f, WorkCell& neg, WorkCell& pos,
  std::vector<std::pair<int, int>>& capEdges)
{
  WorkFace fn { f.plane, f.outwardPositive, {} }, fp { f.plane, f.outwardPositive, {} };
  const std::size_t m = f.v.size();
  for (std::size_t i = 0; i < m; ++i)
  {
    const int a = f.v[i], b = f.v[(i + 1) % m];
    if (sgn(a) <= 0)
    {
      fn.v.push_back(a);
    }
    if (sgn(a) >= 0)
    {
      fp.v.push_back(a);
    }
    if (sgn(a) * sgn(b) < 0)
    {
      const int q = cut_vertex(a, b);
      fn.v.push_back(q);
      fp.v.push_back(q);
    }
  }
  const bool allOn =
    std::all_of(f.v.begin(), f.v.end(), [&](int v) { return sgn(v) == 0; });
  if (allOn)
  {
    // A face within eps of the plane in a cell that the plane still crosses (only when
    // the tolerance is near the cell size): give it to the side its outward normal faces.
    const Eigen::Vector3d fnrm = (x[f.v[1]] - x[f.v[0]]).cross(x[f.v[2]] - x[f.v[0]]);
    (fnrm.dot(n) > 0 ? neg : pos).push_back(f);
    return;
  }
  for (WorkFace* part : { &fn, &fp })
  {
    if (part->v.size() < 3)
    {
      continue;
    }
    if (part == &fn)
    {
      const std::size_t pm = fn.v.size();
      for (std::size_t i = 0; i < pm; ++i)
      {
        const int a = fn.v[i], b = fn.v[(i + 1) % pm];
        if (sgn(a) == 0 && sgn(b) == 0)
        {
          capEdges.emplace_back(b, a); // the cap runs the shared edge the other way
        }
      }
    }
    (part == &fn ? neg : pos).push_back(*part);
  }
}

// Splits cell c, when it has vertices strictly on both sides of the plane, into its NEG part
// (kept at c) and its POS part (appended), each closed by a cap face on the plane; false when
// the section is not one polygon.
bool PlaneCut::split_cell(std::vector<WorkCell>& cells, std::size_t c,
  const PlaneArrangementOptions& options, std::string& error)
{
  bool hasNeg = false, hasPos = false;
  for (const WorkFace& f : cells[c])
  {
    for (int v : f.v)
    {
      hasNeg |= sgn(v) < 0;
      hasPos |= sgn(v) > 0;
    }
  }
  if (!hasNeg || !hasPos)
  {
    return true; // the plane misses this cell or only touches it
  }
  WorkCell neg, pos;
  std::vector<std::pair<int, int>> capEdges; // on the plane, as seen by the NEG cell's cap
  for (const WorkFace& f : cells[c])
  {
    cut_face(f, neg, pos, capEdges);
  }
  WorkFace capNeg { k, true, {} };
  if (!chain_cycle(capEdges, capNeg.v))
  {
    error = "plane " + std::to_string(k + 1) +
      " cuts a cell in a degenerate way (its section is not one polygon); the tolerance " +
      std::to_string(options.tolerance) + " may be too large";
    return false;
  }
  WorkFace capPos { k, false, std::vector<int>(capNeg.v.rbegin(), capNeg.v.rend()) };
  neg.push_back(std::move(capNeg));
  pos.push_back(std::move(capPos));
  cells[c] = std::move(neg);
  cells.push_back(std::move(pos));
  return true;
}

// Pass 2 for plane k: classifies every current vertex once against the plane (sign and dist are
// the caller's buffers), then splits the cells the plane crosses; cells made by this plane are
// not visited again.
bool cut_cells_by_plane(int k, const PlaneArrangementOptions& options, PlaneArrangement& out,
  std::vector<WorkCell>& cells, std::vector<signed char>& sign, std::vector<double>& dist,
  std::string& error)
{
  std::vector<Eigen::Vector3d>& x = out.vertices;
  const Eigen::Vector3d n = out.planes[k].normal;
  const double d = n.dot(out.planes[k].origin);
  const std::size_t oldCount = x.size();
  sign.assign(oldCount, 0);
  dist.assign(oldCount, 0.0);
  for (std::size_t i = 0; i < oldCount; ++i)
  {
    dist[i] = n.dot(x[i]) - d;
    sign[i] = dist[i] > out.eps ? 1 : (dist[i] < -out.eps ? -1 : 0);
  }
  PlaneCut planeCut(x, sign, dist, oldCount, k, n);

  const std::size_t cellCount = cells.size();
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (!planeCut.split_cell(cells, c, options, error))
    {
      return false;
    }
  }
  return true;
}

// Pass 3: stores every face once, with the cells on its two sides, and each cell's faces, volume
// and centroid; refuses a cell without volume and a face not shared face-to-face.
bool match_faces(const std::vector<WorkCell>& cells, PlaneArrangement& out, std::string& error)
{
  const std::vector<Eigen::Vector3d>& x = out.vertices;
  std::map<std::vector<int>, int> byKey;
  out.cells.resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    ArrangementCell& cell = out.cells[c];
    volume_and_centroid(x, cells[c], cell.volume, cell.centroid);
    if (!(cell.volume > 0.0))
    {
      error = "cell " + std::to_string(c) + " has no positive volume";
      return false;
    }
    for (const WorkFace& f : cells[c])
    {
      std::vector<int> key = f.v;
      std::sort(key.begin(), key.end());
      auto it = byKey.find(key);
      const int slot = f.outwardPositive ? 0 : 1;
      if (it == byKey.end())
      {
        ArrangementFace face;
        face.plane = f.plane;
        face.vertices = f.v;
        if (!f.outwardPositive)
        {
          std::reverse(face.vertices.begin(), face.vertices.end());
        }
        face.cells[slot] = static_cast<int>(c);
        out.faces.push_back(std::move(face));
        byKey.emplace(std::move(key), static_cast<int>(out.faces.size()) - 1);
        cell.faces.push_back(static_cast<int>(out.faces.size()) - 1);
        continue;
      }
      ArrangementFace& face = out.faces[it->second];
      if (face.cells[slot] >= 0 || face.plane != f.plane || f.plane < 0)
      {
        error = "face on plane " + std::to_string(f.plane + 1) + " of cell " + std::to_string(c) +
          " is not shared consistently with one neighbouring cell";
        return false;
      }
      face.cells[slot] = static_cast<int>(c);
      cell.faces.push_back(it->second);
    }
  }
  return true;
}

// Lists the neighbours of every cell (ascending, once each) across the faces on input planes;
// refuses such a face with a cell on one side only.
bool link_neighbour_cells(PlaneArrangement& out, std::string& error)
{
  for (std::size_t fi = 0; fi < out.faces.size(); ++fi)
  {
    const ArrangementFace& f = out.faces[fi];
    if (f.plane >= 0 && (f.cells[0] < 0 || f.cells[1] < 0))
    {
      error = "face " + std::to_string(fi) + " on plane " + std::to_string(f.plane + 1) +
        " has a cell on one side only";
      return false;
    }
    if (f.plane >= 0)
    {
      out.cells[f.cells[0]].neighbours.push_back(f.cells[1]);
      out.cells[f.cells[1]].neighbours.push_back(f.cells[0]);
    }
  }
  for (ArrangementCell& cell : out.cells)
  {
    std::sort(cell.neighbours.begin(), cell.neighbours.end());
    cell.neighbours.erase(
      std::unique(cell.neighbours.begin(), cell.neighbours.end()), cell.neighbours.end());
  }
  return true;
}

} // namespace

bool build_plane_arrangement(const Eigen::Vector3d& boxMin, const Eigen::Vector3d& boxMax,
  const std::vector<Plane>& planes, const PlaneArrangementOptions& options,
  PlaneArrangement& out, std::string& error)
{
  error.clear();
  out = PlaneArrangement();
  if (!store_box_and_planes(boxMin, boxMax, planes, options, out, error))
  {
    return false;
  }

  // Pass 1: the box.
  std::vector<WorkCell> cells = box_cell(boxMin, boxMax, out.vertices);

  // Pass 2: cut by each plane.
  std::vector<signed char> sign;
  std::vector<double> dist;
  for (int k = 0; k < static_cast<int>(planes.size()); ++k)
  {
    if (!cut_cells_by_plane(k, options, out, cells, sign, dist, error))
    {
      return false;
    }
  }

  // Pass 3: match faces between cells.
  if (!match_faces(cells, out, error))
  {
    return false;
  }
  return link_neighbour_cells(out, error);
}

} // namespace tcr
