#include "vtkMRMLTopoReconParametersNode.h"

#include <vtkMRMLMarkupsClosedCurveNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>

#include <vtkObjectFactory.h>

#include <cstring>

vtkMRMLNodeNewMacro(vtkMRMLTopoReconParametersNode);

void vtkMRMLTopoReconParametersNode::WriteXML(ostream& of, int indent)
{
  this->Superclass::WriteXML(of, indent); // includes the node references
  vtkMRMLWriteXMLBeginMacro(of);
  vtkMRMLWriteXMLIntMacro(genus, Genus);
  vtkMRMLWriteXMLFloatMacro(beta, Beta);
  vtkMRMLWriteXMLFloatMacro(shapePriorBeta, ShapePriorBeta);
  vtkMRMLWriteXMLFloatMacro(curveSmoothing, CurveSmoothing);
  vtkMRMLWriteXMLFloatMacro(meshDensity, MeshDensity);
  vtkMRMLWriteXMLIntMacro(smoothingIterations, SmoothingIterations);
  vtkMRMLWriteXMLIntMacro(beamWidth, BeamWidth);
  vtkMRMLWriteXMLStdStringMacro(lastStatus, LastStatus);
  vtkMRMLWriteXMLStdStringMacro(lastMessage, LastMessage);
  vtkMRMLWriteXMLIntMacro(achievedGenus, AchievedGenus);
  vtkMRMLWriteXMLStdStringMacro(lastReport, LastReport);
  vtkMRMLWriteXMLEndMacro();
}

void vtkMRMLTopoReconParametersNode::ReadXMLAttributes(const char** atts)
{
  MRMLNodeModifyBlocker blocker(this);
  this->Superclass::ReadXMLAttributes(atts);
  vtkMRMLReadXMLBeginMacro(atts);
  vtkMRMLReadXMLIntMacro(genus, Genus);
  vtkMRMLReadXMLFloatMacro(beta, Beta);
  vtkMRMLReadXMLFloatMacro(shapePriorBeta, ShapePriorBeta);
  vtkMRMLReadXMLFloatMacro(curveSmoothing, CurveSmoothing);
  vtkMRMLReadXMLFloatMacro(meshDensity, MeshDensity);
  vtkMRMLReadXMLIntMacro(smoothingIterations, SmoothingIterations);
  vtkMRMLReadXMLIntMacro(beamWidth, BeamWidth);
  vtkMRMLReadXMLStdStringMacro(lastStatus, LastStatus);
  vtkMRMLReadXMLStdStringMacro(lastMessage, LastMessage);
  vtkMRMLReadXMLIntMacro(achievedGenus, AchievedGenus);
  vtkMRMLReadXMLStdStringMacro(lastReport, LastReport);
  vtkMRMLReadXMLEndMacro();
}

void vtkMRMLTopoReconParametersNode::CopyContent(vtkMRMLNode* source, bool deepCopy)
{
  MRMLNodeModifyBlocker blocker(this);
  this->Superclass::CopyContent(source, deepCopy);
  vtkMRMLCopyBeginMacro(source);
  vtkMRMLCopyIntMacro(Genus);
  vtkMRMLCopyFloatMacro(Beta);
  vtkMRMLCopyFloatMacro(ShapePriorBeta);
  vtkMRMLCopyFloatMacro(CurveSmoothing);
  vtkMRMLCopyFloatMacro(MeshDensity);
  vtkMRMLCopyIntMacro(SmoothingIterations);
  vtkMRMLCopyIntMacro(BeamWidth);
  vtkMRMLCopyStdStringMacro(LastStatus);
  vtkMRMLCopyStdStringMacro(LastMessage);
  vtkMRMLCopyIntMacro(AchievedGenus);
  vtkMRMLCopyStdStringMacro(LastReport);
  vtkMRMLCopyEndMacro();
}

void vtkMRMLTopoReconParametersNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMRMLPrintBeginMacro(os, indent);
  vtkMRMLPrintIntMacro(Genus);
  vtkMRMLPrintFloatMacro(Beta);
  vtkMRMLPrintFloatMacro(ShapePriorBeta);
  vtkMRMLPrintFloatMacro(CurveSmoothing);
  vtkMRMLPrintFloatMacro(MeshDensity);
  vtkMRMLPrintIntMacro(SmoothingIterations);
  vtkMRMLPrintIntMacro(BeamWidth);
  vtkMRMLPrintStdStringMacro(LastStatus);
  vtkMRMLPrintStdStringMacro(LastMessage);
  vtkMRMLPrintIntMacro(AchievedGenus);
  vtkMRMLPrintEndMacro();
}

void vtkMRMLTopoReconParametersNode::AddInputCurveNodeID(const char* id)
{
  if (!id)
  {
    return;
  }
  // Each curve once: a second reference to the same node would give the curve twice.
  for (int n = 0; n < this->GetNumberOfNodeReferences(InputCurveReferenceRole()); ++n)
  {
    const char* existing = this->GetNthNodeReferenceID(InputCurveReferenceRole(), n);
    if (existing && std::strcmp(existing, id) == 0)
    {
      return;
    }
  }
  this->AddAndObserveNodeReferenceID(InputCurveReferenceRole(), id);
}

void vtkMRMLTopoReconParametersNode::RemoveInputCurveNodeID(const char* id)
{
  for (int n = this->GetNumberOfNodeReferences(InputCurveReferenceRole()) - 1; id && n >= 0; --n)
  {
    const char* existing = this->GetNthNodeReferenceID(InputCurveReferenceRole(), n);
    if (existing && std::strcmp(existing, id) == 0)
    {
      this->RemoveNthNodeReferenceID(InputCurveReferenceRole(), n);
    }
  }
}

void vtkMRMLTopoReconParametersNode::RemoveAllInputCurveNodes()
{
  this->RemoveNodeReferenceIDs(InputCurveReferenceRole());
}

int vtkMRMLTopoReconParametersNode::GetNumberOfInputCurveNodes()
{
  return this->GetNumberOfNodeReferences(InputCurveReferenceRole());
}

vtkMRMLMarkupsClosedCurveNode* vtkMRMLTopoReconParametersNode::GetNthInputCurveNode(int n)
{
  return vtkMRMLMarkupsClosedCurveNode::SafeDownCast(
    this->GetNthNodeReference(InputCurveReferenceRole(), n));
}

void vtkMRMLTopoReconParametersNode::SetAndObserveInputVolumeNodeID(const char* id)
{
  this->SetAndObserveNodeReferenceID(InputVolumeReferenceRole(), id);
}

vtkMRMLScalarVolumeNode* vtkMRMLTopoReconParametersNode::GetInputVolumeNode()
{
  return vtkMRMLScalarVolumeNode::SafeDownCast(this->GetNodeReference(InputVolumeReferenceRole()));
}

void vtkMRMLTopoReconParametersNode::SetOutputModelNodeID(const char* id)
{
  this->SetNodeReferenceID(OutputModelReferenceRole(), id);
}

vtkMRMLModelNode* vtkMRMLTopoReconParametersNode::GetOutputModelNode()
{
  return vtkMRMLModelNode::SafeDownCast(this->GetNodeReference(OutputModelReferenceRole()));
}
