/**
 * @class   vtkTopologySelector
 * @brief   picks one candidate tile per cell so that the surface is one component of a genus
 *
 * vtkTopologySelector is the topology-selection stage of the reconstruction from cross-sections
 * (Zou, Holloway, Carr, Ju, SIGGRAPH 2015, Sec. 5). Given the arrangement's cells, the arcs of
 * the section curves and each cell's loops, and the scored candidate tiles of every cell, it
 * chooses one tile per cell such that the glued surface is a single closed component of the
 * requested genus and the total score (sum of log-likelihoods) is the largest possible.
 *
 * The algorithm is a bottom-up dynamic programme over a growing known volume (Sec. 5.2): a
 * state is the topology of the surface in the volume (which loops of its boundary bound which
 * component, and the genus); the topological union (Eq. 7-10) merges a state with a tile of the
 * next cell; cells join in a greedy order that keeps few loops on the volume's boundary; states
 * with a premature closed component or too much genus are pruned. An optional beam keeps only
 * the best BeamWidth states per step. The kernels are tcr::select_topology
 * (topology_selection.h) and tcr::topological_union (topological_union.h); the input contract
 * is documented in selection_problem.h.
 *
 * Input: until the exploration filter exists, the problem is given with SetProblem(); the
 * filter has no input port.
 *
 * Output port 0, a vtkTable with one row per cell of the problem:
 * - "CellId" (vtkIdTypeArray): the cell's index in the problem.
 * - "ChosenTile" (vtkIntArray): index of the chosen candidate in the cell's candidate list;
 *   -1 for a cell without loops (the empty tile).
 * - "TileScore" (vtkDoubleArray): the chosen candidate's score (0 for the empty tile).
 * - "OrderIndex" (vtkIntArray): the step at which the cell joined the known volume (0-based).
 * - "StatesAfterStep" (vtkIdTypeArray): states kept after that step.
 * Its field data holds "OptimalScore" and "SelectedGenus" (one tuple each).
 *
 * Output port 1, a vtkTable with one row per genus 0..TargetGenus: "Genus" (vtkIntArray),
 * "Reachable" (vtkIntArray, 0/1) and "BestScore" (vtkDoubleArray, NaN when unreachable). In
 * ExactGenus mode the lower genera are those met on the way (the search prunes only above the
 * target); in AllGenusUpTo mode it answers "which genus do the curves favour".
 *
 * Errors: an unreachable genus, an invalid problem, or a search beyond MemoryBudgetMB raises
 * vtkErrorMacro with the kernel's message (for an unreachable genus it names the reachable
 * genera) and RequestData returns 0; the per-genus table is still filled when known. If
 * AbortExecute is set during the search, the outputs are left empty and RequestData returns 1.
 *
 * @warning The search is exact only with BeamWidth 0; with a beam the result may be
 * sub-optimal, and a vtkWarningMacro says so when the beam actually dropped states.
 * @warning At most 255 loops may lie on a known volume's boundary, and genus is at most 250.
 *
 * @sa vtkCrossSectionArrangement vtkRandomWalkIndicator
 */
#ifndef vtkTopologySelector_h
#define vtkTopologySelector_h

#include "vtkTableAlgorithm.h"
#include "vtkTopoReconLogicModule.h"

#include "core/selection_problem.h"
#include "selection/topology_selection.h"

#include <memory>
#include <string>
#include <vector>

class VTKTOPORECONLOGIC_EXPORT vtkTopologySelector : public vtkTableAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for construction, type information and printing.
   */
  static vtkTopologySelector* New();
  vtkTypeMacro(vtkTopologySelector, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  /// Names of the output arrays.
  static constexpr const char* CellIdArrayName = "CellId";
  static constexpr const char* ChosenTileArrayName = "ChosenTile";
  static constexpr const char* TileScoreArrayName = "TileScore";
  static constexpr const char* OrderIndexArrayName = "OrderIndex";
  static constexpr const char* StatesAfterStepArrayName = "StatesAfterStep";
  static constexpr const char* OptimalScoreArrayName = "OptimalScore";
  static constexpr const char* SelectedGenusArrayName = "SelectedGenus";
  static constexpr const char* GenusArrayName = "Genus";
  static constexpr const char* ReachableArrayName = "Reachable";
  static constexpr const char* BestScoreArrayName = "BestScore";

  enum SelectionModes
  {
    EXACT_GENUS = 0,    // one component of genus TargetGenus
    ALL_GENUS_UP_TO = 1 // the best of each genus 0..TargetGenus; the best of them is chosen
  };

  ///@{
  /**
   * The genus of the single closed component to reconstruct (ExactGenus), or the largest genus
   * reported (AllGenusUpTo). Default 0 (a sphere). Cost grows about linearly with it.
   */
  vtkSetClampMacro(TargetGenus, int, 0, 250);
  vtkGetMacro(TargetGenus, int);
  ///@}

  ///@{
  /**
   * 0 (default) for the exact search; k > 0 keeps only the k best states after each step, for
   * inputs whose exact search would be too large (time and memory then linear in the cells).
   */
  vtkSetClampMacro(BeamWidth, int, 0, VTK_INT_MAX);
  vtkGetMacro(BeamWidth, int);
  ///@}

  ///@{
  /**
   * ExactGenus (default) or AllGenusUpTo, see the class documentation.
   */
  vtkSetClampMacro(SelectionMode, int, EXACT_GENUS, ALL_GENUS_UP_TO);
  vtkGetMacro(SelectionMode, int);
  void SetSelectionModeToExactGenus() { this->SetSelectionMode(EXACT_GENUS); }
  void SetSelectionModeToAllGenusUpTo() { this->SetSelectionMode(ALL_GENUS_UP_TO); }
  ///@}

  ///@{
  /**
   * Memory the search may use, in MiB (default 1024). Beyond it the filter stops with an error
   * that suggests a beam width, instead of being killed by the system.
   */
  vtkSetClampMacro(MemoryBudgetMB, double, 0.001, 1.0e9);
  vtkGetMacro(MemoryBudgetMB, double);
  ///@}

  /**
   * The selection input: cells, arcs, loops and scored candidates (selection_problem.h).
   */
  void SetProblem(const tcr::SelectionProblem& problem);
  const tcr::SelectionProblem& GetProblem() const;

  ///@{
  /**
   * Results of the last update: the chosen candidate per cell (-1: empty tile), the optimal
   * score, the genus selected, the kernel's full result and a readable report (status, cell
   * order, states per step, time, per-genus bests, whether the beam cut anything).
   */
  const std::vector<int>& GetChosenCandidates() const;
  double GetOptimalScore() const;
  int GetSelectedGenus() const;
  const tcr::SelectionResult& GetResult() const;
  std::string GetReport() const;
  ///@}

protected:
  vtkTopologySelector();
  ~vtkTopologySelector() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int TargetGenus = 0;
  int BeamWidth = 0;
  int SelectionMode = EXACT_GENUS;
  double MemoryBudgetMB = 1024.0;

private:
  vtkTopologySelector(const vtkTopologySelector&) = delete;
  void operator=(const vtkTopologySelector&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
