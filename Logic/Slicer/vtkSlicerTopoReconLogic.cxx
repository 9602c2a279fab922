#include "vtkSlicerTopoReconLogic.h"

#include "vtkMRMLTopoReconParametersNode.h"
#include "vtkSlicerTopoReconReconstructionLogic.h"

#include <vtkMRMLScene.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSlicerTopoReconLogic);

vtkSlicerTopoReconLogic::vtkSlicerTopoReconLogic()
  : ReconstructionLogic(vtkSmartPointer<vtkSlicerTopoReconReconstructionLogic>::New())
  , ProgressForwarder(vtkSmartPointer<vtkCallbackCommand>::New())
{
  this->ProgressForwarder->SetClientData(this);
  this->ProgressForwarder->SetCallback(
    [](vtkObject*, unsigned long, void* self, void* data)
    {
      // Observers of this logic may call RequestCancel; the held logic checks the flag right
      // after its own observers return, so the cancel takes effect at this progress step.
      static_cast<vtkSlicerTopoReconLogic*>(self)->InvokeEvent(vtkCommand::ProgressEvent, data);
    });
  this->ReconstructionLogic->AddObserver(vtkCommand::ProgressEvent, this->ProgressForwarder);
}

vtkSlicerTopoReconLogic::~vtkSlicerTopoReconLogic()
{
  this->ReconstructionLogic->RemoveObserver(this->ProgressForwarder);
  this->ReconstructionLogic->SetMRMLScene(nullptr);
}

void vtkSlicerTopoReconLogic::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReconstructionLogic: " << this->ReconstructionLogic.GetPointer() << "\n";
}

void vtkSlicerTopoReconLogic::SetMRMLSceneInternal(vtkMRMLScene* scene)
{
  this->Superclass::SetMRMLSceneInternal(scene);
  // Its own SetMRMLSceneInternal registers the parameter node class too; RegisterNodes below
  // checks first, so the class is registered once whichever runs first.
  this->ReconstructionLogic->SetMRMLScene(scene);
}

void vtkSlicerTopoReconLogic::RegisterNodes()
{
  vtkMRMLScene* scene = this->GetMRMLScene();
  if (scene && !scene->IsNodeClassRegistered("vtkMRMLTopoReconParametersNode"))
  {
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLTopoReconParametersNode>::New());
  }
}

bool vtkSlicerTopoReconLogic::Apply(vtkMRMLTopoReconParametersNode* parameters)
{
  if (!this->GetMRMLScene())
  {
    vtkErrorMacro("Apply: no scene");
    return false;
  }
  return this->ReconstructionLogic->Apply(parameters);
}

void vtkSlicerTopoReconLogic::RequestCancel()
{
  this->ReconstructionLogic->RequestCancel();
}

vtkSlicerTopoReconReconstructionLogic* vtkSlicerTopoReconLogic::GetReconstructionLogic()
{
  return this->ReconstructionLogic;
}
