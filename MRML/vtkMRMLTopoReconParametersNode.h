// The TopoRecon module's parameter node: what the user set (genus, beta, mesh density, smoothing
// iterations, beam width), which nodes the reconstruction reads (the closed-curve markups, the
// optional scalar volume) and writes (the output model), and what the last run gave (status,
// message, achieved genus, the JSON report). Saved with the scene, copied, and its node
// references follow the referenced nodes (a curve removed from the scene leaves the list).
//
// Built on Slicer's MRMLCore and Markups MRML only (no Qt), as CropVolume's parameter node is,
// so that it is tested against the real libraries without a Slicer application.
#ifndef vtkMRMLTopoReconParametersNode_h
#define vtkMRMLTopoReconParametersNode_h

#include "vtkSlicerTopoReconModuleMRMLExport.h"

#include <vtkMRMLNode.h>

#include <string>

class vtkMRMLMarkupsClosedCurveNode;
class vtkMRMLModelNode;
class vtkMRMLScalarVolumeNode;

class VTK_SLICER_TOPORECON_MODULE_MRML_EXPORT vtkMRMLTopoReconParametersNode : public vtkMRMLNode
{
public:
  static vtkMRMLTopoReconParametersNode* New();
  vtkTypeMacro(vtkMRMLTopoReconParametersNode, vtkMRMLNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkMRMLNode* CreateNodeInstance() override;
  const char* GetNodeTagName() override { return "TopoReconParameters"; }
  void ReadXMLAttributes(const char** atts) override;
  void WriteXML(ostream& of, int indent) override;
  vtkMRMLCopyContentMacro(vtkMRMLTopoReconParametersNode);

  /// Genus of the surface (>= 0; 0 for most organs, 1 or more for a vertebra).
  vtkSetClampMacro(Genus, int, 0, VTK_INT_MAX);
  vtkGetMacro(Genus, int);
  /// Fall-off of the random walk's weights with intensity (paper Eq. 2; used with a volume).
  vtkSetClampMacro(Beta, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Beta, double);
  /// Without a volume: the shape prior's Eq. 2 beta (0: uniform weights, as the paper).
  vtkSetClampMacro(ShapePriorBeta, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShapePriorBeta, double);
  /// Width (mm) by which each curve is smoothed in its plane first (0: the curves as drawn).
  vtkSetClampMacro(CurveSmoothing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CurveSmoothing, double);
  /// Face triangulation edge length relative to the curves' bounding-box diagonal.
  vtkSetClampMacro(MeshDensity, double, 1e-4, 0.5);
  vtkGetMacro(MeshDensity, double);
  /// Refinement and fairing iterations (0 keeps the raw tiles).
  vtkSetClampMacro(SmoothingIterations, int, 0, 100);
  vtkGetMacro(SmoothingIterations, int);
  /// Best states kept per step of the topology search; 0 is the exact search.
  vtkSetClampMacro(BeamWidth, int, 0, VTK_INT_MAX);
  vtkGetMacro(BeamWidth, int);

  /// The closed curves, in order (node reference role "inputCurve", one per curve).
  void AddInputCurveNodeID(const char* id);
  void RemoveInputCurveNodeID(const char* id);
  void RemoveAllInputCurveNodes();
  int GetNumberOfInputCurveNodes();
  vtkMRMLMarkupsClosedCurveNode* GetNthInputCurveNode(int n);

  /// The scan guiding the random walk (optional).
  void SetAndObserveInputVolumeNodeID(const char* id);
  vtkMRMLScalarVolumeNode* GetInputVolumeNode();

  /// The model the surface is written to.
  void SetOutputModelNodeID(const char* id);
  vtkMRMLModelNode* GetOutputModelNode();

  /// The last run: "" (none yet), "success", "invalid-input", "unreachable", "failed",
  /// "cancelled" (reconstruction.h's status names), its message, the genus reached (-1 when
  /// none) and the JSON report.
  vtkSetMacro(LastStatus, std::string);
  vtkGetMacro(LastStatus, std::string);
  vtkSetMacro(LastMessage, std::string);
  vtkGetMacro(LastMessage, std::string);
  vtkSetMacro(AchievedGenus, int);
  vtkGetMacro(AchievedGenus, int);
  vtkSetMacro(LastReport, std::string);
  vtkGetMacro(LastReport, std::string);

  static const char* InputCurveReferenceRole() { return "inputCurve"; }
  static const char* InputVolumeReferenceRole() { return "inputVolume"; }
  static const char* OutputModelReferenceRole() { return "outputModel"; }

protected:
  vtkMRMLTopoReconParametersNode() = default;
  ~vtkMRMLTopoReconParametersNode() override = default;
  vtkMRMLTopoReconParametersNode(const vtkMRMLTopoReconParametersNode&) = delete;
  void operator=(const vtkMRMLTopoReconParametersNode&) = delete;

  int Genus = 0;
  double Beta = 100.0;
  double ShapePriorBeta = 100.0;
  double CurveSmoothing = 0.0;
  double MeshDensity = 0.04;
  int SmoothingIterations = 3;
  int BeamWidth = 0;
  std::string LastStatus;
  std::string LastMessage;
  int AchievedGenus = -1;
  std::string LastReport;
};

#endif
