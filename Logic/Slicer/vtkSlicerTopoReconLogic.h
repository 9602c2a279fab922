// The TopoRecon loadable module's logic: the vtkSlicerModuleLogic that Slicer's module manager
// creates (qSlicerTopoReconModule::createLogic) and Python reaches as
// slicer.modules.toporecon.logic(). It is a shell around vtkSlicerTopoReconReconstructionLogic,
// which does the work on MRML alone and is tested without Slicer (Testing/Slicer); this class
// only exists because vtkSlicerModuleLogic lives in Slicer's Base libraries.
//
// Built only with a full Slicer (-DSlicer_DIR), from Module/CMakeLists.txt; written against
// Slicer's loadable module template and NOT compiled here (Docs/Slicer.md).
#ifndef vtkSlicerTopoReconLogic_h
#define vtkSlicerTopoReconLogic_h

#include "vtkSlicerTopoReconLoadableModuleLogicExport.h"

#include <vtkSlicerModuleLogic.h>
#include <vtkSmartPointer.h>

class vtkCallbackCommand;
class vtkMRMLTopoReconParametersNode;
class vtkSlicerTopoReconReconstructionLogic;

class VTK_SLICER_TOPORECON_LOADABLE_MODULE_LOGIC_EXPORT vtkSlicerTopoReconLogic
  : public vtkSlicerModuleLogic
{
public:
  static vtkSlicerTopoReconLogic* New();
  vtkTypeMacro(vtkSlicerTopoReconLogic, vtkSlicerModuleLogic);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Runs the reconstruction the parameter node describes
  /// (vtkSlicerTopoReconReconstructionLogic::Apply). True when the output model holds the new
  /// surface; otherwise the node's LastStatus and LastMessage say why. Progress:
  /// vtkCommand::ProgressEvent on this logic, a double* in [0, 1] as call data. Main thread only.
  bool Apply(vtkMRMLTopoReconParametersNode* parameters);

  /// Asks the running Apply to stop (from a progress observer); it then returns false with the
  /// status "cancelled". A request made before a run does not cancel it.
  void RequestCancel();

#ifndef __VTK_WRAP__
  /// The logic that does the work (not wrapped: its library is not Python-wrapped).
  vtkSlicerTopoReconReconstructionLogic* GetReconstructionLogic();
#endif

protected:
  vtkSlicerTopoReconLogic();
  ~vtkSlicerTopoReconLogic() override;
  vtkSlicerTopoReconLogic(const vtkSlicerTopoReconLogic&) = delete;
  void operator=(const vtkSlicerTopoReconLogic&) = delete;

  /// The held logic follows this one's scene.
  void SetMRMLSceneInternal(vtkMRMLScene* scene) override;
  void RegisterNodes() override;

  vtkSmartPointer<vtkSlicerTopoReconReconstructionLogic> ReconstructionLogic;
  /// Re-invokes the held logic's ProgressEvent on this logic, where the module widget and
  /// Python observe it.
  vtkSmartPointer<vtkCallbackCommand> ProgressForwarder;
};

#endif
