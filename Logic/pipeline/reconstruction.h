// The whole reconstruction (paper Sec. 3-6) as one call: validate and repair the curves,
// arrange the planes into cells, explore every cell, select one tile per cell for the target
// genus, extract and glue the chosen tiles, fair the surface, and check the result.
//
// Every stage is a kernel tested on its own (validate_cross_sections, build_arrangement,
// explore_arrangement, select_topology, extract_tile, glue_tiles, fair_surface,
// check_surface); this file only chains them, times them and turns their failures into one
// status with a message a user can act on. vtkTopologyConstrainedReconstruction and
// `toporecon reconstruct` are thin adapters over it.
#ifndef tcr_reconstruction_h
#define tcr_reconstruction_h

#include "exploration/arrangement_exploration.h"
#include "arrangement/cross_section_arrangement.h"
#include "surfacing/curve_point_reinsertion.h"
#include "surfacing/surface_checks.h"
#include "surfacing/surface_fairing.h"
#include "surfacing/tile_extraction.h"
#include "surfacing/tile_gluing.h"
#include "exploration/curve_implicit.h"
#include "selection/topology_selection.h"
#include "validation/validate_cross_sections.h"
#include "vtkTopoReconLogicModule.h"

#include <functional>
#include <string>
#include <vector>

namespace tcr
{

struct ReconstructionOptions
{
  int genus = 0;    // the target genus of the one closed surface
  double beta = 0;  // Eq. 2 with an intensity volume; 0: uniform random-walk weights
  // Without a volume, the walk is weighted by a shape prior fitted to all the curves
  // (curve_implicit.h) with this beta; 0: uniform weights, as the paper.
  double priorBeta = 100;
  CurveImplicitOptions prior;
  int beamWidth = 0; // 0: exact selection; k > 0: the k best states per step
  ValidationOptions validation;
  ArrangementOptions arrangement;
  ArrangementExplorationOptions exploration; // face density, TetGen, contour genus rule
  TileExtractionOptions extraction;
  FairingOptions fairing; // iterations = 0 keeps the raw glued tiles
  bool checkSelfIntersections = true;
  // Polled from worker threads (exploration: before each cell); must be thread safe (read an
  // atomic). A cancel through `progress` alone waits for the next progress report.
  std::function<bool()> cancelRequested;
};

enum class ReconstructionStatus
{
  Success,
  InvalidInput, // the curves fail validation (message names plane, curve, vertex)
  Unreachable,  // no selection has the target genus (message lists the reachable genera)
  Failed,       // an internal stage failed (message names the stage and the cell)
  Cancelled
};

struct StageTime
{
  std::string stage;
  double seconds = 0.0;
};

struct ReconstructionResult
{
  ReconstructionStatus status = ReconstructionStatus::Failed;
  std::string message;
  std::vector<std::string> warnings;
  GluedSurface surface;  // the result (empty unless Success)
  SurfaceReport check;   // checks of the result
  ValidationReport validation;
  SelectionResult selection;
  FairingReport fairing;  // iterations reached, local repairs, surface quality
  bool fairingRan = false; // false: the raw glued tiles were returned (fairingMessage says why)
  std::string fairingMessage;
  std::vector<int> candidatesPerCell; // #cells
  int cells = 0;
  int exploredCells = 0;
  long long tetrahedra = 0;
  int tetgenRetries = 0;        // TetGen runs after a cell's first (hangs, crashes, empty meshes)
  int cellsInRotatedFrame = 0;  // cells meshed in a rotated frame after their crashes
  GlueReport glue;              // what the gluing merged and repaired
  // Dense curves meshed simplified (face_triangulation.h) and their points put back; when that
  // run failed, the exact curves were meshed instead and simplificationFallback says why.
  int curvePointsSimplified = 0;
  CurveReinsertionReport reinsertion;
  std::string simplificationFallback;
  // Tiles with contours short of 0.5 cut at blended levels, and those whose blended contours
  // changed topology and kept the paper's levels (TileExtractionOptions::blendInset).
  int priorSamples = 0; // curve samples of the shape prior; 0: the walk was not weighted by it
  int tilesBlended = 0;
  int tilesBlendRefused = 0;
  std::vector<StageTime> times; // in stage order
  double totalSeconds = 0.0;
};

/// Reconstructs a closed surface of genus options.genus from `set` (copied: validation repairs
/// it). `intensity` is an IntensitySampler over a normalised volume (image_sampling.h) or empty.
/// `progress` receives the overall fraction done from the calling thread and may return false
/// to cancel.
/// @return true on Success
VTKTOPORECONLOGIC_EXPORT bool reconstruct(CrossSectionSet set,
  const ReconstructionOptions& options, const IntensitySampler& intensity,
  ReconstructionResult& result,
  const std::function<bool(double)>& progress = std::function<bool(double)>());

/// "success", "invalid-input", "unreachable", "failed", "cancelled"
VTKTOPORECONLOGIC_EXPORT const char* to_string(ReconstructionStatus status);

/// The run as JSON: status, message, genus, score, checks, surface quality (dihedral angles,
/// fairing iterations reached), stage times, cells, candidates per cell, selection statistics,
/// warnings (for `toporecon reconstruct --report`).
VTKTOPORECONLOGIC_EXPORT std::string reconstruction_report_json(const ReconstructionResult& r,
  const ReconstructionOptions& options);

} // namespace tcr

#endif
