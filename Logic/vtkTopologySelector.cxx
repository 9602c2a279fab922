// vtkTopologySelector: the VTK face of tcr::select_topology.
//
// The work is all in the kernel (topology_selection.cxx; its header comment describes the
// passes and the state). This class converts settings to tcr::SelectionOptions, forwards the
// kernel's progress to UpdateProgress (the kernel runs in the calling thread, so this is
// allowed) and AbortExecute back as a cancel, and turns the result into two vtkTables. Errors
// are the kernel's messages, which name the numbers (reachable genera, states, budget).
#include "vtkTopologySelector.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <cmath>
#include <exception>
#include <limits>

struct vtkTopologySelector::Internals
{
  tcr::SelectionProblem Problem;
  tcr::SelectionResult Result;
};

vtkStandardNewMacro(vtkTopologySelector);

vtkTopologySelector::vtkTopologySelector()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkTopologySelector::~vtkTopologySelector() = default;

void vtkTopologySelector::SetProblem(const tcr::SelectionProblem& problem)
{
  this->Internal->Problem = problem;
  this->Modified();
}

const tcr::SelectionProblem& vtkTopologySelector::GetProblem() const
{
  return this->Internal->Problem;
}

const std::vector<int>& vtkTopologySelector::GetChosenCandidates() const
{
  return this->Internal->Result.chosen;
}

double vtkTopologySelector::GetOptimalScore() const
{
  return this->Internal->Result.score;
}

int vtkTopologySelector::GetSelectedGenus() const
{
  return this->Internal->Result.genus;
}

const tcr::SelectionResult& vtkTopologySelector::GetResult() const
{
  return this->Internal->Result;
}

std::string vtkTopologySelector::GetReport() const
{
  return tcr::format_selection_report(this->Internal->Result);
}

namespace
{

void fill_genus_table(const tcr::SelectionResult& result, vtkTable* table)
{
  vtkNew<vtkIntArray> genus;
  genus->SetName(vtkTopologySelector::GenusArrayName);
  vtkNew<vtkIntArray> reachable;
  reachable->SetName(vtkTopologySelector::ReachableArrayName);
  vtkNew<vtkDoubleArray> best;
  best->SetName(vtkTopologySelector::BestScoreArrayName);
  for (const tcr::GenusOutcome& g : result.perGenus)
  {
    genus->InsertNextValue(g.genus);
    reachable->InsertNextValue(g.reachable ? 1 : 0);
    best->InsertNextValue(g.reachable ? g.score : std::numeric_limits<double>::quiet_NaN());
  }
  table->AddColumn(genus);
  table->AddColumn(reachable);
  table->AddColumn(best);
}

void fill_cell_table(
  const tcr::SelectionProblem& problem, const tcr::SelectionResult& result, vtkTable* table)
{
  const vtkIdType n = static_cast<vtkIdType>(problem.cells.size());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(vtkTopologySelector::CellIdArrayName);
  ids->SetNumberOfValues(n);
  vtkNew<vtkIntArray> chosen;
  chosen->SetName(vtkTopologySelector::ChosenTileArrayName);
  chosen->SetNumberOfValues(n);
  vtkNew<vtkDoubleArray> score;
  score->SetName(vtkTopologySelector::TileScoreArrayName);
  score->SetNumberOfValues(n);
  vtkNew<vtkIntArray> order;
  order->SetName(vtkTopologySelector::OrderIndexArrayName);
  order->SetNumberOfValues(n);
  vtkNew<vtkIdTypeArray> states;
  states->SetName(vtkTopologySelector::StatesAfterStepArrayName);
  states->SetNumberOfValues(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    const int t = result.chosen[c];
    ids->SetValue(c, c);
    chosen->SetValue(c, t);
    score->SetValue(c, t >= 0 ? problem.cells[c].candidates[t].score : 0.0);
  }
  const tcr::SelectionReport& r = result.report;
  for (std::size_t s = 0; s < r.cellOrder.size(); ++s)
  {
    order->SetValue(r.cellOrder[s], static_cast<int>(s));
    states->SetValue(r.cellOrder[s], s < r.states.size() ? r.states[s] : 0);
  }
  table->AddColumn(ids);
  table->AddColumn(chosen);
  table->AddColumn(score);
  table->AddColumn(order);
  table->AddColumn(states);
  vtkNew<vtkDoubleArray> optimal;
  optimal->SetName(vtkTopologySelector::OptimalScoreArrayName);
  optimal->InsertNextValue(result.score);
  vtkNew<vtkIntArray> genus;
  genus->SetName(vtkTopologySelector::SelectedGenusArrayName);
  genus->InsertNextValue(result.genus);
  table->GetFieldData()->AddArray(optimal);
  table->GetFieldData()->AddArray(genus);
}

} // namespace

int vtkTopologySelector::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* cells = vtkTable::GetData(outputVector, 0);
  vtkTable* genera = vtkTable::GetData(outputVector, 1);
  if (!cells || !genera)
  {
    vtkErrorMacro("the outputs are not vtkTables");
    return 0;
  }
  tcr::SelectionResult& result = this->Internal->Result;
  result = tcr::SelectionResult();

  tcr::SelectionOptions options;
  options.genus = this->TargetGenus;
  options.mode = this->SelectionMode == ALL_GENUS_UP_TO ? tcr::SelectionMode::AllGenusUpTo
                                                        : tcr::SelectionMode::ExactGenus;
  options.beamWidth = this->BeamWidth;
  options.memoryBudgetBytes = static_cast<std::size_t>(this->MemoryBudgetMB * 1024.0 * 1024.0);
  options.progress = [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };
  try
  {
    tcr::select_topology(this->Internal->Problem, options, result);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("topology selection failed: " << e.what());
    return 0;
  }

  switch (result.status)
  {
    case tcr::SelectionStatus::Success:
      fill_cell_table(this->Internal->Problem, result, cells);
      fill_genus_table(result, genera);
      if (result.report.beamCut)
      {
        vtkWarningMacro("the beam of " << this->BeamWidth << " states dropped states: the "
                                       << "selection may not be optimal");
      }
      vtkDebugMacro(<< "selected genus " << result.genus << ", score " << result.score << ", "
                    << result.report.peakStates << " states at most");
      return 1;
    case tcr::SelectionStatus::Cancelled:
      return 1;
    case tcr::SelectionStatus::Unreachable:
      fill_genus_table(result, genera);
      vtkErrorMacro(<< result.message);
      return 0;
    default:
      vtkErrorMacro(<< result.message);
      return 0;
  }
}

void vtkTopologySelector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetGenus: " << this->TargetGenus << "\n";
  os << indent << "BeamWidth: " << this->BeamWidth << "\n";
  os << indent << "SelectionMode: "
     << (this->SelectionMode == ALL_GENUS_UP_TO ? "AllGenusUpTo" : "ExactGenus") << "\n";
  os << indent << "MemoryBudgetMB: " << this->MemoryBudgetMB << "\n";
  os << indent << "Problem: " << this->Internal->Problem.cells.size() << " cells, "
     << this->Internal->Problem.arcs.size() << " arcs\n";
  os << indent << "Last status: " << tcr::to_string(this->Internal->Result.status) << "\n";
}
