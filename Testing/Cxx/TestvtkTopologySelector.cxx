// vtkTopologySelector as a VTK filter: settings, output tables and arrays by name, errors
// naming the reachable genera, progress and abort. Inputs are built in code.
#include "selection_test_problems.h"
#include "vtkTopologySelector.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{

// Records error and warning messages of the observed object (and keeps them off stderr).
class MessageLog : public vtkCommand
{
public:
  static MessageLog* New() { return new MessageLog; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? errors : warnings).push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

// A ring of six cells around a torus: tube (score -1) or caps (-1 - cost).
tcr::SelectionProblem ring()
{
  const std::vector<double> cost = { 3.0, 2.5, 0.7, 4.0, 1.5, 2.0 };
  tcr::SelectionProblem p;
  const int n = static_cast<int>(cost.size());
  p.arcs.resize(n);
  p.cells.resize(n);
  for (int i = 0; i < n; ++i)
  {
    p.cells[i].loops = { { { (i + n - 1) % n }, {} }, { { i }, {} } };
    p.cells[i].candidates = { tcr_test::tile({ { 0, 1 } }, -1.0),
      tcr_test::tile({ { 0 }, { 1 } }, -1.0 - cost[i]) };
  }
  return p;
}

struct Observed
{
  vtkNew<vtkTopologySelector> filter;
  vtkNew<MessageLog> log;
  Observed()
  {
    filter->AddObserver(vtkCommand::ErrorEvent, log);
    filter->AddObserver(vtkCommand::WarningEvent, log);
  }
};

} // namespace

TEST(vtkTopologySelector, DefaultsAndClamps)
{
  vtkNew<vtkTopologySelector> f;
  EXPECT_EQ(f->GetTargetGenus(), 0);
  EXPECT_EQ(f->GetBeamWidth(), 0);
  EXPECT_EQ(f->GetSelectionMode(), vtkTopologySelector::EXACT_GENUS);
  EXPECT_DOUBLE_EQ(f->GetMemoryBudgetMB(), 1024.0);
  f->SetTargetGenus(-3);
  EXPECT_EQ(f->GetTargetGenus(), 0);
  f->SetBeamWidth(-1);
  EXPECT_EQ(f->GetBeamWidth(), 0);
  f->SetSelectionMode(7);
  EXPECT_EQ(f->GetSelectionMode(), vtkTopologySelector::ALL_GENUS_UP_TO);
  f->SetSelectionModeToExactGenus();
  EXPECT_EQ(f->GetSelectionMode(), vtkTopologySelector::EXACT_GENUS);
  std::ostringstream os;
  f->Print(os);
  for (const char* word : { "TargetGenus: 0", "BeamWidth: 0", "SelectionMode: ExactGenus",
         "MemoryBudgetMB: 1024" })
  {
    EXPECT_NE(os.str().find(word), std::string::npos) << word << " not printed";
  }
  EXPECT_EQ(f->GetNumberOfInputPorts(), 0);
  EXPECT_EQ(f->GetNumberOfOutputPorts(), 2);
}

TEST(vtkTopologySelector, RingOfCellsGivesTorusTilesAndTables)
{
  Observed o;
  o.filter->SetProblem(ring());
  o.filter->SetTargetGenus(1);
  o.filter->Update();
  ASSERT_TRUE(o.log->errors.empty()) << o.log->errors.front();
  EXPECT_EQ(o.filter->GetChosenCandidates(), std::vector<int>(6, 0));
  EXPECT_DOUBLE_EQ(o.filter->GetOptimalScore(), -6.0);
  EXPECT_EQ(o.filter->GetSelectedGenus(), 1);

  vtkTable* cells = vtkTable::SafeDownCast(o.filter->GetOutputDataObject(0));
  ASSERT_NE(cells, nullptr);
  ASSERT_EQ(cells->GetNumberOfRows(), 6);
  auto* chosen =
    vtkIntArray::SafeDownCast(cells->GetColumnByName(vtkTopologySelector::ChosenTileArrayName));
  auto* ids = vtkIdTypeArray::SafeDownCast(
    cells->GetColumnByName(vtkTopologySelector::CellIdArrayName));
  auto* score = vtkDoubleArray::SafeDownCast(
    cells->GetColumnByName(vtkTopologySelector::TileScoreArrayName));
  auto* order = vtkIntArray::SafeDownCast(
    cells->GetColumnByName(vtkTopologySelector::OrderIndexArrayName));
  auto* states = vtkIdTypeArray::SafeDownCast(
    cells->GetColumnByName(vtkTopologySelector::StatesAfterStepArrayName));
  ASSERT_TRUE(chosen && ids && score && order && states) << "an output array is missing";
  std::vector<int> seenOrder(6, 0);
  for (vtkIdType c = 0; c < 6; ++c)
  {
    EXPECT_EQ(ids->GetValue(c), c);
    EXPECT_EQ(chosen->GetValue(c), 0);
    EXPECT_DOUBLE_EQ(score->GetValue(c), -1.0);
    ASSERT_GE(order->GetValue(c), 0);
    ASSERT_LT(order->GetValue(c), 6);
    seenOrder[order->GetValue(c)] += 1;
    EXPECT_GT(states->GetValue(c), 0);
  }
  EXPECT_EQ(seenOrder, std::vector<int>(6, 1)) << "OrderIndex is not a permutation";
  auto* optimal = cells->GetFieldData()->GetArray(vtkTopologySelector::OptimalScoreArrayName);
  ASSERT_NE(optimal, nullptr);
  EXPECT_DOUBLE_EQ(optimal->GetTuple1(0), -6.0);

  vtkTable* genera = vtkTable::SafeDownCast(o.filter->GetOutputDataObject(1));
  ASSERT_NE(genera, nullptr);
  ASSERT_EQ(genera->GetNumberOfRows(), 2); // genus 0 (met on the way) and the target 1
  auto* reachable =
    genera->GetColumnByName(vtkTopologySelector::ReachableArrayName);
  auto* best = genera->GetColumnByName(vtkTopologySelector::BestScoreArrayName);
  ASSERT_TRUE(reachable && best);
  EXPECT_EQ(reachable->GetVariantValue(0).ToInt(), 1);
  EXPECT_DOUBLE_EQ(best->GetVariantValue(0).ToDouble(), -6.7);
  EXPECT_DOUBLE_EQ(best->GetVariantValue(1).ToDouble(), -6.0);

  const std::string report = o.filter->GetReport();
  EXPECT_NE(report.find("Success"), std::string::npos) << report;
  EXPECT_NE(report.find("beam: off"), std::string::npos) << report;
}

TEST(vtkTopologySelector, AllGenusUpToReportsEachGenus)
{
  Observed o;
  o.filter->SetProblem(ring());
  o.filter->SetTargetGenus(3);
  o.filter->SetSelectionModeToAllGenusUpTo();
  o.filter->Update();
  ASSERT_TRUE(o.log->errors.empty()) << o.log->errors.front();
  EXPECT_EQ(o.filter->GetSelectedGenus(), 1);
  vtkTable* genera = vtkTable::SafeDownCast(o.filter->GetOutputDataObject(1));
  ASSERT_EQ(genera->GetNumberOfRows(), 4);
  auto* reachable = genera->GetColumnByName(vtkTopologySelector::ReachableArrayName);
  auto* best = genera->GetColumnByName(vtkTopologySelector::BestScoreArrayName);
  EXPECT_EQ(reachable->GetVariantValue(2).ToInt(), 0);
  EXPECT_TRUE(std::isnan(best->GetVariantValue(3).ToDouble()));
}

TEST(vtkTopologySelector, UnreachableGenusIsAnErrorNamingTheReachableOnes)
{
  Observed o;
  o.filter->SetProblem(ring());
  o.filter->SetTargetGenus(2);
  o.filter->Update();
  ASSERT_EQ(o.log->errors.size(), 1u);
  EXPECT_NE(o.log->errors[0].find("genus 2"), std::string::npos) << o.log->errors[0];
  EXPECT_NE(o.log->errors[0].find("reachable genera (searched 0 to 2): 0, 1"),
    std::string::npos)
    << o.log->errors[0];
  vtkTable* cells = vtkTable::SafeDownCast(o.filter->GetOutputDataObject(0));
  EXPECT_EQ(cells->GetNumberOfRows(), 0);
  EXPECT_EQ(o.filter->GetResult().status, tcr::SelectionStatus::Unreachable);
}

TEST(vtkTopologySelector, MemoryBudgetAndInvalidProblemAreErrors)
{
  Observed o;
  o.filter->SetProblem(tcr_test::trefoil_slabs(30));
  o.filter->SetTargetGenus(3);
  o.filter->SetMemoryBudgetMB(0.004);
  o.filter->Update();
  ASSERT_EQ(o.log->errors.size(), 1u);
  EXPECT_NE(o.log->errors[0].find("beam width"), std::string::npos) << o.log->errors[0];

  Observed bad;
  tcr::SelectionProblem p = ring();
  p.cells[2].candidates[0].groups = { { 0 } }; // loop 1 unused
  bad.filter->SetProblem(p);
  bad.filter->Update();
  ASSERT_EQ(bad.log->errors.size(), 1u);
  EXPECT_NE(bad.log->errors[0].find("cell 2 candidate 0 uses loop 1 0 times"), std::string::npos)
    << bad.log->errors[0];
}

TEST(vtkTopologySelector, BeamThatCutsWarns)
{
  Observed o;
  o.filter->SetProblem(tcr_test::trefoil_slabs(20));
  o.filter->SetTargetGenus(2);
  o.filter->SetBeamWidth(3);
  o.filter->Update();
  EXPECT_TRUE(o.filter->GetResult().report.beamCut);
  if (o.filter->GetResult().status == tcr::SelectionStatus::Success)
  {
    ASSERT_EQ(o.log->warnings.size(), 1u);
    EXPECT_NE(o.log->warnings[0].find("may not be optimal"), std::string::npos);
  }
  EXPECT_NE(o.filter->GetReport().find("cut states"), std::string::npos);
}

TEST(vtkTopologySelector, ProgressAndAbort)
{
  Observed o;
  o.filter->SetProblem(tcr_test::trefoil_slabs(15));
  o.filter->SetTargetGenus(1);
  int progressEvents = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&progressEvents);
  counter->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    ++*static_cast<int*>(client);
  });
  o.filter->AddObserver(vtkCommand::ProgressEvent, counter);
  o.filter->Update();
  EXPECT_GT(progressEvents, 5);
  EXPECT_EQ(o.filter->GetResult().status, tcr::SelectionStatus::Success);

  // Abort from a progress observer, as a cancel button does: empty output, no error.
  Observed a;
  a.filter->SetProblem(tcr_test::trefoil_slabs(15));
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    auto* f = static_cast<vtkTopologySelector*>(caller);
    if (f->GetProgress() > 0.3)
    {
      f->AbortExecuteOn();
    }
  });
  a.filter->AddObserver(vtkCommand::ProgressEvent, abort);
  a.filter->Update();
  EXPECT_TRUE(a.log->errors.empty());
  EXPECT_EQ(a.filter->GetResult().status, tcr::SelectionStatus::Cancelled);
  EXPECT_EQ(vtkTable::SafeDownCast(a.filter->GetOutputDataObject(0))->GetNumberOfRows(), 0);
}
