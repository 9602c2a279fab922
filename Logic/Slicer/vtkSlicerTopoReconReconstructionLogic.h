// The module's Apply, on MRML alone (no Qt, no Slicer application): it turns the parameter
// node's closed-curve markups nodes (control points in world RAS, whatever view they were drawn
// on) and scalar volume node (its voxels placed by IJK-to-RAS, direction cosines and a linear
// parent transform included) into vtkTopologyConstrainedReconstruction's inputs, runs it with
// progress and abort, and writes the output model node (with a display node) only on success,
// in one modify batch. On failure the status and message land on the parameter node and the
// previous model stays as it was.
//
// Slicer's loadable module logic (vtkSlicerModuleLogic, which needs Slicer's Base libraries)
// delegates to this class, so that Apply is tested against the real MRML libraries on a real
// scene (Testing/Slicer) without a Slicer build.
#ifndef vtkSlicerTopoReconReconstructionLogic_h
#define vtkSlicerTopoReconReconstructionLogic_h

#include "vtkSlicerTopoReconModuleLogicExport.h"

#include <vtkMRMLAbstractLogic.h>
#include <vtkSmartPointer.h>

#include <atomic>
#include <string>

class vtkImageData;
class vtkMRMLScalarVolumeNode;
class vtkMRMLTopoReconParametersNode;
class vtkPolyData;

class VTK_SLICER_TOPORECON_MODULE_LOGIC_EXPORT vtkSlicerTopoReconReconstructionLogic
  : public vtkMRMLAbstractLogic
{
public:
  static vtkSlicerTopoReconReconstructionLogic* New();
  vtkTypeMacro(vtkSlicerTopoReconReconstructionLogic, vtkMRMLAbstractLogic);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Runs the reconstruction the parameter node describes. Returns true when the output model
  /// holds the new surface. Progress: vtkCommand::ProgressEvent on this logic with a double*
  /// in [0, 1] as call data. Call it from the thread that owns the scene (Slicer's main
  /// thread): it edits MRML nodes. An output model under a transform is refused.
  bool Apply(vtkMRMLTopoReconParametersNode* parameters);

  /// Asks the running Apply to stop (from a progress observer, or from another thread: the
  /// flag is atomic); it returns false with the status "cancelled". Apply clears the flag when
  /// it starts, so a request made before a run does not cancel it.
  void RequestCancel() { this->CancelRequested = true; }

  /// The curves of the parameter node as the filter's input: one closed polyline per closed-curve
  /// node, its control points in world RAS. Null with a message when a curve is missing or has
  /// fewer than 4 control points.
  static vtkSmartPointer<vtkPolyData> CurvesAsPolyData(
    vtkMRMLTopoReconParametersNode* parameters, std::string& error);

  /// The volume's voxels in world RAS: a shallow copy of its image data with origin, spacing
  /// and direction from IJK-to-RAS and a linear parent transform. Null with a message for a
  /// volume without image data or under a non-linear transform.
  static vtkSmartPointer<vtkImageData> VolumeInWorld(vtkMRMLScalarVolumeNode* volume, std::string& error);

protected:
  vtkSlicerTopoReconReconstructionLogic() = default;
  ~vtkSlicerTopoReconReconstructionLogic() override = default;
  vtkSlicerTopoReconReconstructionLogic(const vtkSlicerTopoReconReconstructionLogic&) = delete;
  void operator=(const vtkSlicerTopoReconReconstructionLogic&) = delete;

  /// Registers the parameter node class with the scene, as Slicer's RegisterNodes does.
  void SetMRMLSceneInternal(vtkMRMLScene* scene) override;

  std::atomic<bool> CancelRequested{ false };
};

#endif
