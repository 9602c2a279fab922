// The fairing's refinement pass (surface_fairing.h), tile by tile. Tiles meet only along the
// section curves, whose vertices are fixed and whose edges are protected, so isotropic
// remeshing never crosses from one tile into another: each tile can be remeshed as a mesh of
// its own. That gives two things the whole-surface pass did not have:
//  - a pass that made two triangles intersect is run again on the tiles near the intersection
//    only (with the faces there left out), the other tiles keep their result; before, the whole
//    surface was remeshed again (four fifths of the refinement's time on a dense surface);
//  - the tiles are remeshed in parallel (vtkSMPTools), each on its own, so the result is the
//    same bytes whatever the thread count or the order in which the tiles finish.
// A tile's border (its curve edges, and any vertex it shares with another tile) is held: its
// vertices are neither moved nor removed, its edges neither split nor collapsed. A vertex
// where the tile's faces form several fans (two parts of the tile touching at a curve vertex)
// gets one copy per fan in the tile's mesh; the copies are merged again on assembly.
// Kernel header: no VTK, no CGAL (CGAL's isotropic_remeshing is in the .cxx).
#ifndef tcr_tile_remeshing_h
#define tcr_tile_remeshing_h

#include "surfacing/delaunay_flips.h"
#include "surfacing/surface_checks.h"
#include "vtkTopoReconLogicModule.h"

#include <array>
#include <vector>

namespace tcr
{

struct TileRemeshReport
{
  int tilesRemeshed = 0; // tiles remeshed by the last remesh()
  int tilesFailed = 0;   // of those, tiles the remesher refused or threw on (kept as they were)
};

/// A surface split into its tiles once, then remeshed tile by tile any number of times, each
/// time from the surface it was built with.
class VTKTOPORECONLOGIC_EXPORT TileRemesher
{
public:
  /// Splits `surface` into its tiles.
  /// @param[in] surface  a manifold surface (closed or not)
  /// @param[in] fixed  #V: 1 for a curve vertex (never moved or removed)
  /// @param[in] tile  #F: the tile of every triangle (>= 0)
  /// @returns false when a tile index is negative or a size does not match
  bool build(const TriangleSurface& surface, const std::vector<char>& fixed,
    const std::vector<int>& tile);

  /// Remeshes the listed tiles towards `targetEdgeLength`, from the built surface (a tile
  /// remeshed before gets its new result); the triangles set in `excluded` (#F of the built
  /// surface) are left as they are, their border held like a curve. Unlisted tiles keep what
  /// they had.
  void remesh(const std::vector<int>& tiles, const std::vector<char>& excluded,
    double targetEdgeLength, int iterations, TileRemeshReport& report);

  /// Every tile's current result as one surface, the tiles in order and each tile's vertices in
  /// its own order, a vertex of several tiles (or fans) once; `fixed` and `tile` follow.
  void assemble(TriangleSurface& surface, std::vector<char>& fixed, std::vector<int>& tile) const;

  int tile_count() const { return static_cast<int>(Pieces.size()); }

  /// The edge flips every remeshed tile gets afterwards (maxPasses 0: none).
  void set_flips(const DelaunayFlipOptions& flips) { Flips = flips; }
  /// The flips in every tile's current result (0 for a tile not remeshed since build()).
  DelaunayFlipReport flips() const;

private:
  // One tile as a mesh of its own, and where its vertices came from.
  struct Piece
  {
    std::vector<Eigen::Vector3d> points;
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> origin;  // local vertex -> built vertex; -1 for one the remesher made
    std::vector<char> fixed;  // local vertex: a curve vertex
    std::vector<int> faces;   // the built triangles of the tile (as built), increasing
    DelaunayFlipReport flips; // made on this result
  };
  // Remeshes `piece` in place (false, and the piece unchanged, when the remesher refused it).
  static bool Remesh(Piece& piece, const std::vector<char>& excludedFaces, double target,
    int iterations, const DelaunayFlipOptions& flips);

  int BuiltVertices = 0;
  std::vector<Piece> Input;  // the tiles as built
  std::vector<Piece> Pieces; // their current results
  DelaunayFlipOptions Flips;
};

} // namespace tcr

#endif
