// vtkMRMLTopoReconParametersNode on Slicer's own MRMLCore (the kit's Slicer 5.2): defaults and
// ranges, a scene XML round trip with its curve, volume and model references, copy, references
// that follow the removal of the referenced nodes, and Modified events (one per change, one per
// batch, none for a value set again).
#include "vtkMRMLTopoReconParametersNode.h"

#include <vtkMRMLMarkupsClosedCurveNode.h>
#include <vtkMRMLMarkupsDisplayNode.h>
#include <vtkMRMLMarkupsJsonStorageNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <string>

namespace
{
void register_classes(vtkMRMLScene* scene)
{
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLTopoReconParametersNode>::New());
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsClosedCurveNode>::New());
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsDisplayNode>::New());
  scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLMarkupsJsonStorageNode>::New());
}

// A scene with three closed curves, a scan and a model, and a parameter node referring to them.
struct Scene
{
  vtkNew<vtkMRMLScene> scene;
  vtkMRMLTopoReconParametersNode* parameters = nullptr;
  vtkMRMLMarkupsClosedCurveNode* curves[3] = { nullptr, nullptr, nullptr };
  vtkMRMLScalarVolumeNode* volume = nullptr;
  vtkMRMLModelNode* model = nullptr;

  Scene()
  {
    register_classes(scene);
    for (int c = 0; c < 3; ++c)
    {
      curves[c] = vtkMRMLMarkupsClosedCurveNode::SafeDownCast(
        scene->AddNewNodeByClass("vtkMRMLMarkupsClosedCurveNode", "Section" + std::to_string(c + 1)));
      for (int k = 0; k < 4; ++k)
      {
        curves[c]->AddControlPoint(vtkVector3d(k % 2 ? 10.0 : 0.0, k / 2 ? 10.0 : 0.0, 5.0 * c));
      }
    }
    volume = vtkMRMLScalarVolumeNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLScalarVolumeNode", "CT"));
    model = vtkMRMLModelNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLModelNode", "Vertebra"));
    parameters = vtkMRMLTopoReconParametersNode::SafeDownCast(
      scene->AddNewNodeByClass("vtkMRMLTopoReconParametersNode", "TopoRecon"));
    for (auto* c : curves)
    {
      parameters->AddInputCurveNodeID(c->GetID());
    }
    parameters->SetAndObserveInputVolumeNodeID(volume->GetID());
    parameters->SetOutputModelNodeID(model->GetID());
  }
};

struct EventCounter
{
  int modified = 0;
  vtkNew<vtkCallbackCommand> callback;
  explicit EventCounter(vtkObject* observed)
  {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<EventCounter*>(self)->modified;
    });
    observed->AddObserver(vtkCommand::ModifiedEvent, callback);
  }
};
} // namespace

TEST(TopoReconParametersNode, DefaultsAndRanges)
{
  vtkNew<vtkMRMLTopoReconParametersNode> p;
  EXPECT_EQ(p->GetGenus(), 0);
  EXPECT_EQ(p->GetBeta(), 100.0);
  EXPECT_EQ(p->GetShapePriorBeta(), 100.0);
  EXPECT_EQ(p->GetCurveSmoothing(), 0.0);
  EXPECT_EQ(p->GetMeshDensity(), 0.04);
  EXPECT_EQ(p->GetSmoothingIterations(), 3);
  EXPECT_EQ(p->GetBeamWidth(), 0);
  EXPECT_EQ(p->GetAchievedGenus(), -1);
  EXPECT_EQ(p->GetLastStatus(), "");
  p->SetGenus(-2);
  p->SetBeta(-1.0);
  p->SetShapePriorBeta(-1.0);
  p->SetCurveSmoothing(-1.0);
  p->SetMeshDensity(0.0);
  p->SetSmoothingIterations(-1);
  EXPECT_EQ(p->GetGenus(), 0);
  EXPECT_EQ(p->GetBeta(), 0.0);
  EXPECT_EQ(p->GetShapePriorBeta(), 0.0);
  EXPECT_EQ(p->GetCurveSmoothing(), 0.0);
  EXPECT_GT(p->GetMeshDensity(), 0.0);
  EXPECT_EQ(p->GetSmoothingIterations(), 0);
  EXPECT_STREQ(p->GetNodeTagName(), "TopoReconParameters");
}

TEST(TopoReconParametersNode, SceneXMLRoundTripKeepsValuesResultsAndReferences)
{
  Scene s;
  s.parameters->SetGenus(2);
  s.parameters->SetBeta(250.5);
  s.parameters->SetShapePriorBeta(0.0);
  s.parameters->SetCurveSmoothing(1.5);
  s.parameters->SetMeshDensity(0.02);
  s.parameters->SetSmoothingIterations(5);
  s.parameters->SetBeamWidth(64);
  s.parameters->SetLastStatus("unreachable");
  s.parameters->SetLastMessage("genus 2 is not reachable; reachable: 0, 1 <\"&'>");
  s.parameters->SetAchievedGenus(-1);
  s.parameters->SetLastReport("{\n  \"status\": \"unreachable\",\n  \"reachableGenera\": [0, 1]\n}");
  s.scene->SetSaveToXMLString(1);
  ASSERT_TRUE(s.scene->Commit());
  const std::string xml = s.scene->GetSceneXMLString();
  EXPECT_NE(xml.find("<TopoReconParameters"), std::string::npos);

  vtkNew<vtkMRMLScene> loaded;
  register_classes(loaded);
  loaded->SetLoadFromXMLString(1);
  loaded->SetSceneXMLString(xml);
  ASSERT_TRUE(loaded->Import());
  auto* p = vtkMRMLTopoReconParametersNode::SafeDownCast(
    loaded->GetFirstNodeByClass("vtkMRMLTopoReconParametersNode"));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->GetGenus(), 2);
  EXPECT_EQ(p->GetBeta(), 250.5);
  EXPECT_EQ(p->GetShapePriorBeta(), 0.0) << "not the default";
  EXPECT_EQ(p->GetCurveSmoothing(), 1.5);
  EXPECT_EQ(p->GetMeshDensity(), 0.02);
  EXPECT_EQ(p->GetSmoothingIterations(), 5);
  EXPECT_EQ(p->GetBeamWidth(), 64);
  EXPECT_EQ(p->GetLastStatus(), "unreachable");
  EXPECT_EQ(p->GetLastMessage(), s.parameters->GetLastMessage());
  EXPECT_EQ(p->GetLastReport(), s.parameters->GetLastReport()) << "newlines and quotes survive";
  ASSERT_EQ(p->GetNumberOfInputCurveNodes(), 3);
  for (int c = 0; c < 3; ++c)
  {
    ASSERT_NE(p->GetNthInputCurveNode(c), nullptr);
    EXPECT_EQ(std::string(p->GetNthInputCurveNode(c)->GetName()), "Section" + std::to_string(c + 1))
      << "curves keep their order";
  }
  ASSERT_NE(p->GetInputVolumeNode(), nullptr);
  EXPECT_EQ(std::string(p->GetInputVolumeNode()->GetName()), "CT");
  ASSERT_NE(p->GetOutputModelNode(), nullptr);
  EXPECT_EQ(std::string(p->GetOutputModelNode()->GetName()), "Vertebra");
}

TEST(TopoReconParametersNode, CopyTakesEveryValue)
{
  Scene s;
  s.parameters->SetGenus(3);
  s.parameters->SetBeta(12.0);
  s.parameters->SetShapePriorBeta(30.0);
  s.parameters->SetCurveSmoothing(0.75);
  s.parameters->SetBeamWidth(8);
  s.parameters->SetLastStatus("success");
  s.parameters->SetAchievedGenus(3);
  vtkNew<vtkMRMLTopoReconParametersNode> copy;
  copy->Copy(s.parameters);
  EXPECT_EQ(copy->GetGenus(), 3);
  EXPECT_EQ(copy->GetBeta(), 12.0);
  EXPECT_EQ(copy->GetShapePriorBeta(), 30.0);
  EXPECT_EQ(copy->GetCurveSmoothing(), 0.75);
  EXPECT_EQ(copy->GetBeamWidth(), 8);
  EXPECT_EQ(copy->GetLastStatus(), "success");
  EXPECT_EQ(copy->GetAchievedGenus(), 3);
}

TEST(TopoReconParametersNode, ReferencesFollowTheRemovalOfTheirNodes)
{
  Scene s;
  s.parameters->AddInputCurveNodeID(s.curves[1]->GetID()); // already there: not twice
  ASSERT_EQ(s.parameters->GetNumberOfInputCurveNodes(), 3);
  s.scene->RemoveNode(s.curves[1]);
  ASSERT_EQ(s.parameters->GetNumberOfInputCurveNodes(), 2);
  EXPECT_EQ(std::string(s.parameters->GetNthInputCurveNode(0)->GetName()), "Section1");
  EXPECT_EQ(std::string(s.parameters->GetNthInputCurveNode(1)->GetName()), "Section3");
  s.scene->RemoveNode(s.volume);
  EXPECT_EQ(s.parameters->GetInputVolumeNode(), nullptr);
  s.scene->RemoveNode(s.model);
  EXPECT_EQ(s.parameters->GetOutputModelNode(), nullptr);
  s.parameters->RemoveInputCurveNodeID(s.curves[0]->GetID());
  EXPECT_EQ(s.parameters->GetNumberOfInputCurveNodes(), 1);
  s.parameters->RemoveAllInputCurveNodes();
  EXPECT_EQ(s.parameters->GetNumberOfInputCurveNodes(), 0);
}

TEST(TopoReconParametersNode, ModifiedOncePerChangeAndOncePerBatch)
{
  vtkNew<vtkMRMLTopoReconParametersNode> p;
  EventCounter events(p);
  p->SetGenus(1);
  EXPECT_EQ(events.modified, 1);
  p->SetGenus(1);
  EXPECT_EQ(events.modified, 1) << "the same value again is no change";
  const int wasModifying = p->StartModify();
  p->SetGenus(2);
  p->SetBeta(50.0);
  p->SetLastStatus("success");
  p->SetAchievedGenus(2);
  p->EndModify(wasModifying);
  EXPECT_EQ(events.modified, 2) << "a run's results land as one change";
}
