// The reconstruction pipeline. Stages and their share of the progress bar (measured on the
// paper's examples: exploration and fairing dominate):
//   validate 0.02, arrange 0.03, explore 0.60, select 0.05, extract + glue 0.05, fair 0.20,
//   check 0.05.
// Progress is reported from the calling thread only (the kernels call back between their
// parallel batches), so a VTK filter can forward it as ProgressEvent.
#include "pipeline/reconstruction.h"

#include "pipeline/label_sets.h"

#include <nlohmann/json.hpp>

#include <vtkSMPTools.h>

#include <chrono>

namespace tcr
{

namespace
{
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Maps a stage's own 0..1 onto its slice of the overall progress.
struct Progress
{
  const std::function<bool(double)>& report;
  double begin = 0.0;
  double width = 0.0;
  bool cancelled = false;
  // Never backwards: a run on simplified curves that fails is run again on the exact ones, whose
  // stages report from their starts again; the bar then waits at the farthest point reached.
  double reached = 0.0;

  void stage(double b, double w)
  {
    begin = b;
    width = w;
  }
  bool operator()(double fraction)
  {
    reached = std::max(reached, begin + width * std::min(1.0, std::max(0.0, fraction)));
    if (report && !report(reached))
    {
      cancelled = true;
    }
    return !cancelled;
  }
};
}

const char* to_string(ReconstructionStatus status)
{
  switch (status)
  {
    case ReconstructionStatus::Success:
      return "success";
    case ReconstructionStatus::InvalidInput:
      return "invalid-input";
    case ReconstructionStatus::Unreachable:
      return "unreachable";
    case ReconstructionStatus::Failed:
      return "failed";
    case ReconstructionStatus::Cancelled:
      return "cancelled";
  }
  return "failed";
}

namespace
{
bool reconstruct_stages(CrossSectionSet set, const ReconstructionOptions& options,
  const IntensitySampler& intensity, ReconstructionResult& result,
  const std::function<bool(double)>& progress);
}

bool reconstruct(CrossSectionSet set, const ReconstructionOptions& options,
  const IntensitySampler& intensity, ReconstructionResult& result,
  const std::function<bool(double)>& progress)
{
  // Library code reports through the result; an exception (out of memory, a CGAL precondition)
  // must not escape into a VTK pipeline or a Qt event loop.
  try
  {
    return reconstruct_stages(std::move(set), options, intensity, result, progress);
  }
  catch (const std::bad_alloc&)
  {
    result.surface = GluedSurface();
    result.status = ReconstructionStatus::Failed;
    result.message = "out of memory; try a larger --mesh-density or --tet-volume";
  }
  catch (const std::exception& e)
  {
    result.surface = GluedSurface();
    result.status = ReconstructionStatus::Failed;
    result.message = std::string("internal error: ") + e.what();
  }
  return false;
}

namespace
{
// Whether a curve of `set` may have been simplified by the face triangulation
// (TriangulationOptions::denseCurveSpacing). The triangulation decides arc by arc, in the
// arrangement's box, so a curve counts up to twice the spacing: a needless exact run only
// repeats a failure.
bool has_dense_curves(const CrossSectionSet& set, const TriangulationOptions& options, double diagonal)
{
  if (!(options.curveSimplification > 0.0))
  {
    return false;
  }
  const double h = options.density * diagonal;
  for (const Curve& c : set.curves)
  {
    const double length = closed_arc_lengths(c.points).back();
    if (c.points.size() >= 4 && length < 2.0 * options.denseCurveSpacing * h * c.points.size())
    {
      return true;
    }
  }
  return false;
}

// One run of the pipeline: the inputs, the result being filled and what one stage hands the
// next. Each stage returns true to go on; a stage that stops the run has called finish(),
// whose status says why (the last stage's finish(Success) returns true).
struct PipelineRun
{
  CrossSectionSet& set;
  const ReconstructionOptions& options;
  const IntensitySampler& intensity;
  ReconstructionResult& result;
  Progress p;
  Clock::time_point total;
  Arrangement arrangement;
  ArrangementExploration exploration;
  GluedSurface glued;
  bool exactCurves = false; // the fallback run: dense curves meshed as they are
  IntensitySampler prior;   // the shape prior (empty: none), for every exploration run
  bool fairingChecked = false; // result.fairing.output is the check of result.surface

  bool finish(ReconstructionStatus status, const std::string& message)
  {
    result.status = status;
    result.message = message;
    result.totalSeconds = seconds_since(total);
    if (status != ReconstructionStatus::Success)
    {
      result.surface = GluedSurface(); // never hand out a half-made surface
    }
    return status == ReconstructionStatus::Success;
  }
  bool cancelled() { return finish(ReconstructionStatus::Cancelled, "cancelled"); }
  void timed(const char* stage, Clock::time_point start)
  {
    result.times.push_back({ stage, seconds_since(start) });
  }

  bool validate();
  bool arrange();
  void shape_prior();
  bool explore();
  bool select();
  bool surface();
  bool fair();
  bool check();
};

// 1. Validation and repair.
bool PipelineRun::validate()
{
  const std::vector<int> labels = material_labels(set);
  if (labels.size() > 1)
  {
    return finish(ReconstructionStatus::InvalidInput,
      "the curves bound " + std::to_string(labels.size()) + " materials (labels " +
        labels_text(labels) + "); each is reconstructed on its own (reconstruct_labels, as "
        "`toporecon reconstruct` does, or select_label)");
  }
  Clock::time_point start = Clock::now();
  p.stage(0.0, 0.02);
  result.validation = validate_cross_sections(set, options.validation);
  timed("validate", start);
  for (const Finding& f : result.validation.findings)
  {
    if (f.severity == Severity::Warning)
    {
      result.warnings.push_back(f.message);
    }
  }
  if (!result.validation.ok())
  {
    return finish(ReconstructionStatus::InvalidInput, result.validation.first_error());
  }
  if (set.curves.empty())
  {
    return finish(ReconstructionStatus::InvalidInput, "the input holds no curves");
  }
  if (!p(1.0))
  {
    return cancelled();
  }
  return true;
}

// 2. Arrangement.
bool PipelineRun::arrange()
{
  Clock::time_point start = Clock::now();
  p.stage(0.02, 0.03);
  std::string error;
  if (!build_arrangement(set, options.arrangement, arrangement, error))
  {
    return finish(ReconstructionStatus::Failed, "arrangement: " + error);
  }
  timed("arrange", start);
  result.cells = static_cast<int>(arrangement.cells.cells.size());
  if (!p(1.0))
  {
    return cancelled();
  }
  return true;
}

// 2b. The shape prior, once: it depends on the curves alone, so the exact-curve run reuses it.
void PipelineRun::shape_prior()
{
  if (intensity || !(options.priorBeta > 0.0))
  {
    return;
  }
  Clock::time_point start = Clock::now();
  std::string error;
  prior = curve_shape_prior(set, options.prior, &error, &result.priorSamples);
  if (!prior)
  {
    result.warnings.push_back(error + "; the random walk runs unweighted");
  }
  timed("prior", start);
}

// 3. Exploration.
bool PipelineRun::explore()
{
  Clock::time_point start = Clock::now();
  p.stage(0.05, 0.60);
  ArrangementExplorationOptions exploreOptions = options.exploration;
  if (exactCurves)
  {
    exploreOptions.triangulation.curveSimplification = 0.0;
  }
  result.candidatesPerCell.clear();
  result.exploredCells = 0;
  result.tetrahedra = 0;
  exploreOptions.exploration.randomWalk.beta = intensity ? options.beta : prior ? options.priorBeta : 0.0;
  if (options.cancelRequested)
  {
    exploreOptions.cancelRequested = options.cancelRequested;
  }
  std::string error;
  const bool explored = explore_arrangement(arrangement, exploreOptions, intensity ? intensity : prior,
    exploration, error, std::ref(p));
  result.curvePointsSimplified = exploration.triangulation.droppedCurvePoints;
  if (!explored)
  {
    const bool polled = options.cancelRequested && options.cancelRequested();
    return p.cancelled || polled ? cancelled()
                                 : finish(ReconstructionStatus::Failed, "exploration: " + error);
  }
  timed("explore", start);
  for (const std::string& w : exploration.warnings)
  {
    result.warnings.push_back(w);
  }
  for (const CellExploration& e : exploration.cells)
  {
    result.candidatesPerCell.push_back(static_cast<int>(e.candidates.size()));
    result.exploredCells += e.mesh.tets.empty() ? 0 : 1;
    result.tetrahedra += static_cast<long long>(e.mesh.tets.size());
    result.tetgenRetries += std::max(0, e.meshReport.attempts - 1);
    result.cellsInRotatedFrame += e.meshReport.rotatedFrames;
  }
  return true;
}

// 4. Selection.
bool PipelineRun::select()
{
  Clock::time_point start = Clock::now();
  p.stage(0.65, 0.05);
  SelectionOptions selectOptions;
  selectOptions.genus = options.genus;
  selectOptions.beamWidth = options.beamWidth;
  selectOptions.progress = std::ref(p);
  select_topology(exploration.problem, selectOptions, result.selection);
  timed("select", start);
  if (p.cancelled)
  {
    return cancelled();
  }
  if (result.selection.status == SelectionStatus::Unreachable)
  {
    return finish(ReconstructionStatus::Unreachable, result.selection.message);
  }
  if (result.selection.status != SelectionStatus::Success)
  {
    return finish(ReconstructionStatus::Failed, "selection: " + result.selection.message);
  }
  return true;
}

// 5. Surfacing: the chosen tiles, glued along the section curves.
bool PipelineRun::surface()
{
  Clock::time_point start = Clock::now();
  p.stage(0.70, 0.05);
  // Cells are extracted side by side, each into its own slot, and gathered in cell order (the
  // first failing cell's message), so the result does not depend on the thread count.
  std::vector<Tile> cellTiles(result.cells);
  std::vector<std::string> cellErrors(result.cells);
  std::vector<char> extracted(result.cells, 0);
  vtkSMPTools::For(0, result.cells, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const int k = result.selection.chosen[c];
        if (k >= 0) // else a loop-less cell: the empty tile
        {
          extracted[c] = extract_tile(exploration.cells[c], exploration.cells[c].candidates[k],
                           static_cast<int>(c), options.extraction, cellTiles[c], cellErrors[c])
            ? 1
            : 0;
        }
      }
    });
  std::vector<Tile> tiles;
  std::string error;
  for (int c = 0; c < result.cells; ++c)
  {
    if (result.selection.chosen[c] < 0)
    {
      continue;
    }
    if (!extracted[c])
    {
      return finish(ReconstructionStatus::Failed, "surfacing: " + cellErrors[c]);
    }
    result.tilesBlended += cellTiles[c].levels == Tile::Levels::Blended ? 1 : 0;
    result.tilesBlendRefused += cellTiles[c].levels == Tile::Levels::Refused ? 1 : 0;
    tiles.push_back(std::move(cellTiles[c]));
  }
  if (!glue_tiles(tiles, glued, result.glue, error))
  {
    // Blended tiles are checked one by one (tile_extraction.h), the glue step's repairs were
    // found on the paper's levels: before giving up, the blended cells go back to those.
    if (result.tilesBlended == 0)
    {
      return finish(ReconstructionStatus::Failed, "gluing the tiles: " + error);
    }
    TileExtractionOptions paperLevels = options.extraction;
    paperLevels.blendInset = 0.0;
    for (Tile& tile : tiles)
    {
      if (tile.levels == Tile::Levels::Blended)
      {
        const int c = tile.cell;
        const CellCandidate& chosen = exploration.cells[c].candidates[result.selection.chosen[c]];
        std::string cellError;
        if (!extract_tile(exploration.cells[c], chosen, c, paperLevels, tile, cellError))
        {
          return finish(ReconstructionStatus::Failed, "surfacing: " + cellError);
        }
        tile.levels = Tile::Levels::Refused;
      }
    }
    result.warnings.push_back("gluing the tiles failed with " + std::to_string(result.tilesBlended) +
      " tiles at blended levels (" + error + "); they were cut at the paper's levels instead");
    result.tilesBlendRefused += result.tilesBlended;
    result.tilesBlended = 0;
    result.glue = GlueReport();
    glued = GluedSurface();
    if (!glue_tiles(tiles, glued, result.glue, error))
    {
      return finish(ReconstructionStatus::Failed, "gluing the tiles: " + error);
    }
  }
  if (!reinsert_curve_points(exploration.triangulation.simplified, glued, result.reinsertion, error))
  {
    return finish(ReconstructionStatus::Failed, "putting back the simplified curves' points: " + error);
  }
  timed("surface", start);
  if (!p(1.0))
  {
    return cancelled();
  }
  return true;
}

// 6. Fairing with the curve vertices held fixed.
bool PipelineRun::fair()
{
  Clock::time_point start = Clock::now();
  p.stage(0.75, 0.20);
  // A surface fairing cannot take is still a valid reconstruction: it is returned unfaired,
  // and the user is told (the command line says so in its exit message).
  // The surface's edge length follows --mesh-density (a quarter of the face triangulation's
  // length), not the curves' sampling alone (surface_fairing.h).
  FairingOptions fairing = options.fairing;
  if (fairing.preferredEdgeLength <= 0.0)
  {
    fairing.preferredEdgeLength =
      0.25 * options.exploration.triangulation.density * result.validation.diagonal;
  }
  fairing.progress = std::ref(p); // a cancel reaches the fairing between its passes
  if (result.reinsertion.pointsInserted > 0)
  {
    // The raw tiles of simplified curves are much coarser than the target (surface_fairing.h).
    fairing.firstPassRemeshIterations = std::max(fairing.firstPassRemeshIterations, 2);
    fairing.firstPassTargetScale = std::max(fairing.firstPassTargetScale, 2.0);
  }
  std::string error;
  if (fair_surface(glued, fairing, result.surface, result.fairing, error))
  {
    fairingChecked = true;
    if (p.cancelled)
    {
      return cancelled();
    }
    result.fairingRan = options.fairing.iterations > 0 &&
      options.fairing.smoothing != FairingSmoothing::None;
    if (result.fairing.stopped)
    {
      result.fairingMessage = "fairing stopped: " + result.fairing.stopReason;
    }
  }
  else
  {
    result.surface = glued;
    result.fairingMessage = "fairing could not run (" + error + "); the surface is the raw glued tiles";
    result.warnings.push_back(result.fairingMessage);
  }
  for (const std::string& w : result.fairing.warnings)
  {
    result.warnings.push_back(w);
  }
  timed("fair", start);
  if (!p(1.0))
  {
    return cancelled();
  }
  return true;
}

// 7. The checks every output must pass.
bool PipelineRun::check()
{
  Clock::time_point start = Clock::now();
  p.stage(0.95, 0.05);
  SurfaceCheckOptions checkOptions;
  checkOptions.selfIntersections = options.checkSelfIntersections;
  for (const Curve& c : set.curves)
  {
    checkOptions.curveVertices.insert(checkOptions.curveVertices.end(), c.points.begin(), c.points.end());
  }
  checkOptions.curveTolerance = 1e-9 * std::max(result.validation.diagonal, 1e-300);
  // The fairing's last check tested this very surface for intersections (the costly part of
  // the checks: a third of a second on 130 k triangles); its count is taken over.
  const bool tested = fairingChecked && checkOptions.selfIntersections &&
    result.fairing.output.selfIntersections >= 0;
  checkOptions.selfIntersections = checkOptions.selfIntersections && !tested;
  result.check = check_surface(result.surface.surface, checkOptions);
  if (tested)
  {
    result.check.selfIntersections = result.fairing.output.selfIntersections;
  }
  timed("check", start);
  const std::string problem = result.check.problem(options.genus);
  if (!problem.empty())
  {
    return finish(ReconstructionStatus::Failed, "the result fails its checks: " + problem);
  }
  p(1.0);
  return finish(ReconstructionStatus::Success, "");
}

bool reconstruct_stages(CrossSectionSet set, const ReconstructionOptions& options,
  const IntensitySampler& intensity, ReconstructionResult& result,
  const std::function<bool(double)>& progress)
{
  result = ReconstructionResult();
  PipelineRun run{ set, options, intensity, result, Progress{ progress }, Clock::now(), {}, {},
    {} };
  if (!run.validate() || !run.arrange())
  {
    return false;
  }
  run.shape_prior();
  // What the stages after the arrangement add is dropped if the exact curves are run again.
  const std::vector<std::string> warnings = result.warnings;
  const std::vector<StageTime> times = result.times;
  if (run.explore() && run.select() && run.surface() && run.fair() && run.check())
  {
    return true;
  }
  // A run on simplified dense curves that failed inside (not a refusal: an unreachable genus is
  // the curves', not the simplification's) is run again on the exact curves, the pipeline as it
  // was before simplification. Whether any curve was dense is asked of the set, since a face
  // that failed leaves no triangulation to count on.
  if (result.status != ReconstructionStatus::Failed ||
    !has_dense_curves(set, options.exploration.triangulation, result.validation.diagonal))
  {
    return false;
  }
  const std::string why = result.message;
  const ValidationReport validation = result.validation;
  const int cells = result.cells;
  const int priorSamples = result.priorSamples; // the prior is the first run's, reused
  result = ReconstructionResult();
  result.validation = validation;
  result.cells = cells;
  result.priorSamples = priorSamples;
  result.warnings = warnings;
  result.times = times;
  result.simplificationFallback = why;
  result.warnings.push_back("the run on simplified dense curves failed (" + why +
    "); the exact curves were meshed instead");
  run.exactCurves = true;
  run.glued = GluedSurface();
  return run.explore() && run.select() && run.surface() && run.fair() && run.check();
}
} // namespace

std::string reconstruction_report_json(const ReconstructionResult& r, const ReconstructionOptions& o)
{
  nlohmann::ordered_json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["targetGenus"] = o.genus;
  j["beta"] = o.beta;
  j["priorBeta"] = o.priorBeta;
  // Whether the walk was weighted by the shape prior (no volume, priorBeta > 0, the fit worked).
  j["shapePrior"] = { { "used", r.priorSamples > 0 }, { "curveSamples", r.priorSamples } };
  j["beamWidth"] = o.beamWidth;
  // The opt-in smoothing of the curves in their planes: how many and how far they moved.
  j["curveSmoothing"] = { { "width", o.validation.curveSmoothing },
    { "curvesSmoothed", r.validation.curvesSmoothed },
    { "largestMove", r.validation.largestSmoothingMove },
    { "roughness", r.validation.curveRoughness }, { "suggested", r.validation.suggestedSmoothing } };
  if (r.status == ReconstructionStatus::Success)
  {
    j["genus"] = r.check.genus;
    j["score"] = r.selection.score;
  }
  if (r.status == ReconstructionStatus::Unreachable)
  {
    j["reachableGenera"] = r.selection.report.reachableGenera;
    j["reachableSearchedUpTo"] = r.selection.report.reachableSearchedUpTo;
  }
  // The best score of every genus the search reached (0 to the target, or to the wider bound
  // when the target was unreachable): what another genus would cost the user.
  nlohmann::ordered_json genusScores = nlohmann::ordered_json::array();
  for (const GenusOutcome& g : r.selection.perGenus)
  {
    if (g.reachable)
    {
      genusScores.push_back({ { "genus", g.genus }, { "score", g.score } });
    }
  }
  j["genusScores"] = genusScores;
  j["genusScoresSearchedUpTo"] = r.selection.report.reachableSearchedUpTo;
  const SurfaceReport& c = r.check;
  const FairingReport& f = r.fairing;
  const SurfaceQuality& q = f.outputQuality;
  j["quality"] = { { "dihedralMeanDegrees", q.dihedralMean },
    { "dihedralP95Degrees", q.dihedralP95 }, { "curveEdgeDihedralMeanDegrees", q.curveDihedralMean },
    { "otherEdgeDihedralMeanDegrees", q.otherDihedralMean }, { "curveEdges", q.curveEdges },
    { "curveEdgeLocalRatio", q.curveLocalRatio },
    { "curveEdgeNeighbourDihedralMeanDegrees", q.curveNeighbourDihedralMean },
    { "minTriangleAngleDegrees", q.minAngle } };
  j["fairing"] = { { "ran", r.fairingRan }, { "mode", to_string(o.fairing.smoothing) },
    { "iterationsRequested", f.iterationsRequested }, { "iterationsReached", f.iterationsReached },
    { "steps", f.steps }, { "shapeSteps", f.shapeSteps }, { "stopped", f.stopped },
    { "stopReason", f.stopReason },
    { "message", r.fairingMessage }, { "remeshPassesUndone", f.remeshUndone },
    { "remeshPassesLocallyUndone", f.remeshLocallyUndone },
    { "defectsRepaired", f.defectsRepaired }, { "verticesDamped", f.verticesDamped },
    { "verticesReverted", f.verticesReverted }, { "targetEdgeLength", f.targetEdgeLength },
    { "curveVerticesInserted", f.curveVerticesInserted },
    { "firstPassBandTriangles", f.firstPassBandTriangles },
    { "remeshFlips", f.remeshFlips }, { "capsFlipped", f.capsFlipped },
    { "foldsBeforeUnfolding", f.foldsBeforeUnfolding }, { "foldsAfterUnfolding", f.foldsAfterUnfolding },
    { "unfoldRounds", f.unfoldRounds }, { "unfoldSeconds", f.unfoldSeconds },
    { "needleCurves", f.needleCurves },
    { "rawDihedralMeanDegrees", f.inputQuality.dihedralMean },
    { "rawCurveEdgeDihedralMeanDegrees", f.inputQuality.curveDihedralMean },
    { "seconds", f.seconds }, { "remeshSeconds", f.remeshSeconds },
    { "smoothSeconds", f.smoothSeconds }, { "repairSeconds", f.repairSeconds } };
  j["checks"] = { { "closed", c.closed() }, { "manifold", c.manifold() },
    { "oriented", c.oriented() }, { "components", c.components }, { "euler", c.euler },
    { "genus", c.genus }, { "selfIntersections", c.selfIntersections },
    { "curveVerticesOffSurface", c.curveVerticesOff }, { "curveDistance", c.curveDistance },
    { "vertices", c.vertices }, { "triangles", c.triangles } };
  nlohmann::ordered_json times = nlohmann::ordered_json::object();
  for (const StageTime& t : r.times)
  {
    times[t.stage] = t.seconds;
  }
  times["total"] = r.totalSeconds;
  j["seconds"] = times;
  j["cells"] = r.cells;
  j["exploredCells"] = r.exploredCells;
  j["tetrahedra"] = r.tetrahedra;
  j["tetgenRetries"] = r.tetgenRetries;
  j["cellsInRotatedFrame"] = r.cellsInRotatedFrame;
  j["curveSimplification"] = { { "pointsLeftOut", r.curvePointsSimplified },
    { "segments", r.reinsertion.segments }, { "pointsPutBack", r.reinsertion.pointsInserted },
    { "centroidFans", r.reinsertion.centroidFans }, { "fallback", r.simplificationFallback } };
  j["blendedLevels"] = { { "tiles", r.tilesBlended }, { "refused", r.tilesBlendRefused } };
  const GlueReport& g = r.glue;
  j["gluing"] = { { "mergedSnappedVertices", g.mergedSnappedVertices },
    { "degenerateTrianglesRemoved", g.degenerateTrianglesRemoved },
    { "foldedPairsRemoved", g.foldedPairsRemoved }, { "pinchesSnapped", g.pinchesSnapped },
    { "bubblesCollapsed", g.bubblesCollapsed }, { "foldsSnapped", g.foldsSnapped },
    { "pinchesBridged", g.pinchesBridged }, { "pinchesSplit", g.pinchesSplit } };
  j["candidatesPerCell"] = r.candidatesPerCell;
  j["chosenPerCell"] = r.selection.chosen;
  j["selection"] = { { "peakStates", r.selection.report.peakStates },
    { "beamUsed", r.selection.report.beamUsed }, { "beamCut", r.selection.report.beamCut },
    { "seconds", r.selection.report.orderSeconds + r.selection.report.searchSeconds } };
  j["warnings"] = r.warnings;
  return j.dump(2);
}

} // namespace tcr
