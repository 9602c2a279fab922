/**
 * @class   vtkTopologyConstrainedReconstruction
 * @brief   closed surface of a prescribed genus through planar cross-section curves
 *
 * The whole method of Zou, Holloway, Carr and Ju, "Topology-constrained surface reconstruction
 * from cross-sections" (SIGGRAPH 2015), as one filter (tcr::reconstruct):
 * 1. validation and repair of the curves (Docs/Validation.md);
 * 2. the arrangement of the planes into convex cells, with arcs and loops (Sec. 3, 5);
 * 3. per cell, in parallel: a TetGen mesh conforming to the shared face triangulations, the
 *    random-walk indicator (Eq. 1-2, biased by the optional intensity volume), its contour
 *    tree and the scored tiling sets (Sec. 4);
 * 4. dynamic programming for one tile per cell with one component of genus TargetGenus and
 *    the best total score (Sec. 5, Eq. 6-10);
 * 5. marching tetrahedra of the chosen contours snapped onto the curves, glued, refined and
 *    faired with the curves held fixed (Sec. 6);
 * 6. the checks: closed, manifold, one component, Euler characteristic 2 - 2g, no
 *    self-intersections, every curve vertex on the surface. A failed check is an error.
 *
 * Input port 0: the curves as vtkPolyData in the cross-section layout (cross_section_polydata.h:
 * closed polylines, "PlaneId"/"Label" cell data, "PlaneOrigin"/"PlaneNormal" field data) or
 * foreign closed polylines, which are grouped onto planes by fitting.
 * Input port 1 (optional): an intensity volume (vtkImageData) in the curves' world coordinates.
 *
 * Output: the surface, triangles oriented outward, with cell data "CellId" (arrangement cell)
 * and "ContourId", and point data "CurveVertex" (1 where the surface passes through a curve).
 * Nothing is produced when the genus cannot be reached: the error names the reachable genera.
 *
 * Progress events cover the whole run (exploration is most of it); AbortExecute cancels
 * between batches of cells and between stages, leaving the output empty.
 *
 * @warning Exploration runs TetGen in child processes (per cell, time-limited, retried with
 * the points reordered when a run hangs), so that a
 * TetGen crash or hang on a degenerate cell becomes an error instead of taking the host
 * application down.
 *
 * @sa vtkCrossSectionReader vtkCrossSectionArrangement vtkRandomWalkIndicator vtkTopologySelector
 */
#ifndef vtkTopologyConstrainedReconstruction_h
#define vtkTopologyConstrainedReconstruction_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkTopoReconLogicModule.h"

#include <atomic>

#include <string>

class VTKTOPORECONLOGIC_EXPORT vtkTopologyConstrainedReconstruction : public vtkPolyDataAlgorithm
{
public:
  ///@{
  /// Standard methods for instantiation, type information and printing.
  static vtkTopologyConstrainedReconstruction* New();
  vtkTypeMacro(vtkTopologyConstrainedReconstruction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /// The genus of the one closed surface to build. Default 0 (a sphere-like organ).
  vtkSetClampMacro(TargetGenus, int, 0, 250);
  vtkGetMacro(TargetGenus, int);
  ///@}

  ///@{
  /// The label (material) to reconstruct when the curves hold several (organs of one scan;
  /// the "Label" cell data): only its curves are used, with every plane. 0 (the default) takes
  /// the curves' one label and is an error, naming the labels, when they hold several.
  vtkSetClampMacro(Label, int, 0, VTK_INT_MAX);
  vtkGetMacro(Label, int);
  ///@}

  ///@{
  /// Eq. 2 weight fall-off for the intensity volume (normalised to [0, 1]); used only with a
  /// volume on port 1. Default 100.
  vtkSetClampMacro(Beta, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /// Without a volume, the random walk is weighted by a shape prior: one smooth implicit
  /// surface through all the curves (a tube crossing a large cell obliquely is then not cut
  /// pinched). This is its Eq. 2 beta; 0 gives uniform weights, as the paper. Default 100.
  vtkSetClampMacro(ShapePriorBeta, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShapePriorBeta, double);
  ///@}

  ///@{
  /// Opt-in: each curve is smoothed in its plane by a Gaussian of this width along it, in the
  /// curves' own units (e.g. mm), before the crossing lines are checked; for jittered or
  /// staircase curves, whose zigzag the surface would otherwise follow. The surface then
  /// interpolates the smoothed curves. Default 0: the curves as given.
  vtkSetClampMacro(CurveSmoothing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CurveSmoothing, double);
  ///@}

  ///@{
  /// Face triangulation edge length relative to the curves' bounding-box diagonal; the cell
  /// meshes follow it. Smaller is finer and slower. Default 0.04.
  vtkSetClampMacro(MeshDensity, double, 1e-4, 0.5);
  vtkGetMacro(MeshDensity, double);
  ///@}

  ///@{
  /// Curves sampled finer than an eighth of the face edge are meshed simplified to within this
  /// many face edges (every input point is still a vertex of the output); 0 meshes them as
  /// they are. Default 0.1.
  vtkSetClampMacro(CurveSimplification, double, 0.0, 0.5);
  vtkGetMacro(CurveSimplification, double);
  ///@}

  ///@{
  /// A tube whose levels do not reach 0.5 is cut this fraction of its range inside its end,
  /// blended to 0.5 towards the cell's faces, instead of just inside its end as in the paper
  /// (which pinches it to a thread in large cells); 0 gives the paper's levels. Default 0.25.
  vtkSetClampMacro(LevelInset, double, 0.0, 0.95);
  vtkGetMacro(LevelInset, double);
  ///@}

  ///@{
  /// Largest tetrahedron as a fraction of its cell's volume (TetGen -a). Default 5e-4.
  vtkSetClampMacro(TetVolumeFraction, double, 1e-7, 1.0);
  vtkGetMacro(TetVolumeFraction, double);
  ///@}

  ///@{
  /// Selection beam: keep the k best states per step (0: exact, the default). A beam bounds
  /// time and memory on inputs with many curves, possibly missing the optimum.
  vtkSetClampMacro(BeamWidth, int, 0, VTK_INT_MAX);
  vtkGetMacro(BeamWidth, int);
  ///@}

  ///@{
  /// Refinement and fairing iterations (0 keeps the raw glued tiles). Default 3.
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /// Tolerance of the crossing-line agreement check, relative to the diagonal. Default 0.02.
  vtkSetClampMacro(CrossingTolerance, double, 0.0, 1.0);
  vtkGetMacro(CrossingTolerance, double);
  ///@}

  /// The intensity volume (input port 1); nullptr removes it.
  void SetIntensityData(vtkDataObject* image);
  void SetIntensityConnection(vtkAlgorithmOutput* output);

  /// The last run as JSON: status, genus, checks, stage times, cells, candidates per cell.
  const char* GetReport() const { return this->Report.c_str(); }
  /// The last error ("" after a success).
  const char* GetLastError() const { return this->LastError.c_str(); }
  /// The genus of the last output (-1 when there is none).
  vtkGetMacro(AchievedGenus, int);

#ifndef __VTK_WRAP__
  /// A flag another thread sets to cancel (C++ only; not owned, null for none). The worker
  /// threads read it before each cell, so a cancel does not wait for the next progress event as
  /// AbortExecute does.
  void SetCancelFlag(const std::atomic<bool>* flag) { this->CancelFlag = flag; }
#endif

protected:
  vtkTopologyConstrainedReconstruction();
  ~vtkTopologyConstrainedReconstruction() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int TargetGenus = 0;
  int Label = 0;
  double Beta = 100.0;
  double ShapePriorBeta = 100.0;
  double CurveSmoothing = 0.0;
  double MeshDensity = 0.04;
  double CurveSimplification = 0.1;
  double LevelInset = 0.25;
  double TetVolumeFraction = 5e-4;
  int BeamWidth = 0;
  int SmoothingIterations = 3;
  double CrossingTolerance = 0.02;
  int AchievedGenus = -1;
  std::string Report;
  std::string LastError;
  const std::atomic<bool>* CancelFlag = nullptr;

private:
  vtkTopologyConstrainedReconstruction(const vtkTopologyConstrainedReconstruction&) = delete;
  void operator=(const vtkTopologyConstrainedReconstruction&) = delete;
};

#endif
