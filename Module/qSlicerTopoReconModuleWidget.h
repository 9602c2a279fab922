// The TopoRecon module panel: node selectors (parameter node, closed curves, volume, output
// model) above the plain-Qt parameters panel (Widgets/qTopoReconParametersWidget), bound to the
// parameter node as CropVolume's widget is bound to its own: each edit writes one thing to the
// node, and the node's ModifiedEvent is the only path back (updateWidgetFromMRML). Apply runs
// vtkSlicerTopoReconLogic::Apply on the main thread, forwarding its progress to the panel and
// processing events so that Cancel can be clicked. No conversion happens here: it all lives in
// vtkSlicerTopoReconReconstructionLogic.
//
// Built only with a full Slicer (-DSlicer_DIR); written against Slicer 5.2's API and NOT
// compiled here (Docs/Slicer.md).
#ifndef qSlicerTopoReconModuleWidget_h
#define qSlicerTopoReconModuleWidget_h

#include "qSlicerAbstractModuleWidget.h"

#include "qSlicerTopoReconModuleExport.h"

class qSlicerTopoReconModuleWidgetPrivate;
class vtkMRMLNode;
class vtkMRMLScene;
class vtkObject;

class Q_SLICER_QTMODULES_TOPORECON_EXPORT qSlicerTopoReconModuleWidget
  : public qSlicerAbstractModuleWidget
{
  Q_OBJECT

public:
  typedef qSlicerAbstractModuleWidget Superclass;
  explicit qSlicerTopoReconModuleWidget(QWidget* parent = nullptr);
  ~qSlicerTopoReconModuleWidget() override;

  /// Selects a parameter node (Slicer's "edit this node" from the Data module).
  bool setEditedNode(vtkMRMLNode* node,
    QString role = QString(),
    QString context = QString()) override;

public slots:
  void setParametersNode(vtkMRMLNode* node);
  void setMRMLScene(vtkMRMLScene* scene) override;

protected:
  QScopedPointer<qSlicerTopoReconModuleWidgetPrivate> d_ptr;

  void setup() override;
  /// Selects the first parameter node, creating one when the scene has none.
  void enter() override;

protected slots:
  void setInputVolume(vtkMRMLNode* node);
  void setOutputModel(vtkMRMLNode* node);
  void onCheckedCurvesChanged();
  void onParametersChanged();
  void onApply();
  void onCancel();
  /// The logic's ProgressEvent during Apply (call data: double* in [0, 1]).
  void onLogicProgress(vtkObject* caller, void* callData);
  void onSceneEndClose();
  void updateWidgetFromMRML();

private:
  Q_DECLARE_PRIVATE(qSlicerTopoReconModuleWidget);
  Q_DISABLE_COPY(qSlicerTopoReconModuleWidget);
};

#endif
