#include "qSlicerTopoReconModuleWidget.h"
#include "ui_qSlicerTopoReconModuleWidget.h"

#include "vtkSlicerTopoReconLogic.h"

#include <vtkMRMLTopoReconParametersNode.h>

#include <vtkMRMLMarkupsClosedCurveNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <QApplication>
#include <QCursor>
#include <QDebug>
#include <QSignalBlocker>

class qSlicerTopoReconModuleWidgetPrivate : public Ui_qSlicerTopoReconModuleWidget
{
  Q_DECLARE_PUBLIC(qSlicerTopoReconModuleWidget);

protected:
  qSlicerTopoReconModuleWidget* const q_ptr;

public:
  explicit qSlicerTopoReconModuleWidgetPrivate(qSlicerTopoReconModuleWidget& object)
    : q_ptr(&object)
  {
  }

  vtkSlicerTopoReconLogic* logic() const;
  /// The selectors stay still during a run: Apply reads the node once, at its start, and the
  /// events processed for Cancel must not change what the result is shown against.
  void setSelectorsEnabled(bool enabled);
  /// Selects the scene's first parameter node when none is selected, creating one when the
  /// scene has none, so that the panel always has something to write to.
  void selectParametersNode();

  vtkWeakPointer<vtkMRMLTopoReconParametersNode> ParametersNode;
  /// updateWidgetFromMRML is writing the widgets: their signals must not write back, or a
  /// half-updated panel would overwrite the node's other values.
  bool UpdatingWidget = false;
  bool Running = false;
};

vtkSlicerTopoReconLogic* qSlicerTopoReconModuleWidgetPrivate::logic() const
{
  Q_Q(const qSlicerTopoReconModuleWidget);
  return vtkSlicerTopoReconLogic::SafeDownCast(q->logic());
}

void qSlicerTopoReconModuleWidgetPrivate::setSelectorsEnabled(bool enabled)
{
  this->ParametersNodeComboBox->setEnabled(enabled);
  this->InputCurvesComboBox->setEnabled(enabled);
  this->InputVolumeComboBox->setEnabled(enabled);
  this->OutputModelComboBox->setEnabled(enabled);
}

void qSlicerTopoReconModuleWidgetPrivate::selectParametersNode()
{
  Q_Q(qSlicerTopoReconModuleWidget);
  vtkMRMLScene* scene = q->mrmlScene();
  if (!scene)
  {
    qWarning() << Q_FUNC_INFO << ": no scene";
    return;
  }
  if (this->ParametersNodeComboBox->currentNode())
  {
    return;
  }
  vtkMRMLNode* node = scene->GetFirstNodeByClass("vtkMRMLTopoReconParametersNode");
  if (!node)
  {
    vtkNew<vtkMRMLTopoReconParametersNode> created;
    node = scene->AddNode(created);
  }
  this->ParametersNodeComboBox->setCurrentNode(node);
}

qSlicerTopoReconModuleWidget::qSlicerTopoReconModuleWidget(QWidget* parent)
  : Superclass(parent)
  , d_ptr(new qSlicerTopoReconModuleWidgetPrivate(*this))
{
}

qSlicerTopoReconModuleWidget::~qSlicerTopoReconModuleWidget() = default;

void qSlicerTopoReconModuleWidget::setup()
{
  Q_D(qSlicerTopoReconModuleWidget);
  d->setupUi(this);
  this->Superclass::setup();

  connect(d->ParametersNodeComboBox,
    SIGNAL(currentNodeChanged(vtkMRMLNode*)),
    this,
    SLOT(setParametersNode(vtkMRMLNode*)));
  connect(
    d->InputCurvesComboBox, SIGNAL(checkedNodesChanged()), this, SLOT(onCheckedCurvesChanged()));
  connect(d->InputVolumeComboBox,
    SIGNAL(currentNodeChanged(vtkMRMLNode*)),
    this,
    SLOT(setInputVolume(vtkMRMLNode*)));
  connect(d->OutputModelComboBox,
    SIGNAL(currentNodeChanged(vtkMRMLNode*)),
    this,
    SLOT(setOutputModel(vtkMRMLNode*)));
  connect(d->ParametersWidget, SIGNAL(parametersChanged()), this, SLOT(onParametersChanged()));
  connect(d->ParametersWidget, SIGNAL(applyRequested()), this, SLOT(onApply()));
  connect(d->ParametersWidget, SIGNAL(cancelRequested()), this, SLOT(onCancel()));
}

void qSlicerTopoReconModuleWidget::enter()
{
  Q_D(qSlicerTopoReconModuleWidget);
  d->selectParametersNode();
  this->Superclass::enter();
  this->updateWidgetFromMRML();
}

void qSlicerTopoReconModuleWidget::setMRMLScene(vtkMRMLScene* scene)
{
  this->Superclass::setMRMLScene(scene);
  // A closed scene takes the parameter node with it; a visible panel gets a new one.
  qvtkReconnect(this->mrmlScene(), vtkMRMLScene::EndCloseEvent, this, SLOT(onSceneEndClose()));
  this->updateWidgetFromMRML();
}

void qSlicerTopoReconModuleWidget::onSceneEndClose()
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (this->isEntered())
  {
    d->selectParametersNode();
  }
}

bool qSlicerTopoReconModuleWidget::setEditedNode(vtkMRMLNode* node, QString role, QString context)
{
  Q_D(qSlicerTopoReconModuleWidget);
  Q_UNUSED(role);
  Q_UNUSED(context);
  if (vtkMRMLTopoReconParametersNode::SafeDownCast(node))
  {
    d->ParametersNodeComboBox->setCurrentNode(node);
    return true;
  }
  return false;
}

void qSlicerTopoReconModuleWidget::setParametersNode(vtkMRMLNode* node)
{
  Q_D(qSlicerTopoReconModuleWidget);
  vtkMRMLTopoReconParametersNode* parameters = vtkMRMLTopoReconParametersNode::SafeDownCast(node);
  qvtkReconnect(
    d->ParametersNode, parameters, vtkCommand::ModifiedEvent, this, SLOT(updateWidgetFromMRML()));
  d->ParametersNode = parameters;
  this->updateWidgetFromMRML();
}

void qSlicerTopoReconModuleWidget::setInputVolume(vtkMRMLNode* node)
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (d->UpdatingWidget || !d->ParametersNode)
  {
    return;
  }
  d->ParametersNode->SetAndObserveInputVolumeNodeID(node ? node->GetID() : nullptr);
}

void qSlicerTopoReconModuleWidget::setOutputModel(vtkMRMLNode* node)
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (d->UpdatingWidget || !d->ParametersNode)
  {
    return;
  }
  d->ParametersNode->SetOutputModelNodeID(node ? node->GetID() : nullptr);
}

void qSlicerTopoReconModuleWidget::onCheckedCurvesChanged()
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (d->UpdatingWidget || !d->ParametersNode)
  {
    return;
  }
  // The list is rewritten whole, in the selector's (scene) order, in one modify batch so that
  // the panel is updated once.
  const int wasModifying = d->ParametersNode->StartModify();
  d->ParametersNode->RemoveAllInputCurveNodes();
  for (vtkMRMLNode* curve : d->InputCurvesComboBox->checkedNodes())
  {
    d->ParametersNode->AddInputCurveNodeID(curve->GetID());
  }
  d->ParametersNode->EndModify(wasModifying);
}

void qSlicerTopoReconModuleWidget::onParametersChanged()
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (d->UpdatingWidget || !d->ParametersNode)
  {
    return;
  }
  const int wasModifying = d->ParametersNode->StartModify();
  d->ParametersNode->SetGenus(d->ParametersWidget->genus());
  d->ParametersNode->SetBeta(d->ParametersWidget->beta());
  d->ParametersNode->SetShapePriorBeta(d->ParametersWidget->priorBeta());
  d->ParametersNode->SetCurveSmoothing(d->ParametersWidget->curveSmoothing());
  d->ParametersNode->SetMeshDensity(d->ParametersWidget->meshDensity());
  d->ParametersNode->SetSmoothingIterations(d->ParametersWidget->smoothingIterations());
  d->ParametersNode->SetBeamWidth(d->ParametersWidget->beamWidth());
  d->ParametersNode->EndModify(wasModifying);
}

void qSlicerTopoReconModuleWidget::updateWidgetFromMRML()
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (d->Running)
  {
    // Apply's own writes to the node; the result is shown once it returns.
    return;
  }
  d->UpdatingWidget = true;
  vtkMRMLTopoReconParametersNode* parameters = d->ParametersNode;
  d->InputVolumeComboBox->setCurrentNode(parameters ? parameters->GetInputVolumeNode() : nullptr);
  d->OutputModelComboBox->setCurrentNode(parameters ? parameters->GetOutputModelNode() : nullptr);
  {
    // setCheckState emits checkedNodesChanged once per node.
    const QSignalBlocker blocker(d->InputCurvesComboBox);
    QList<vtkMRMLNode*> referenced;
    for (int n = 0; parameters && n < parameters->GetNumberOfInputCurveNodes(); ++n)
    {
      referenced << parameters->GetNthInputCurveNode(n);
    }
    for (vtkMRMLNode* curve : d->InputCurvesComboBox->nodes())
    {
      d->InputCurvesComboBox->setCheckState(
        curve, referenced.contains(curve) ? Qt::Checked : Qt::Unchecked);
    }
  }
  if (parameters)
  {
    d->ParametersWidget->setGenus(parameters->GetGenus());
    d->ParametersWidget->setBeta(parameters->GetBeta());
    d->ParametersWidget->setPriorBeta(parameters->GetShapePriorBeta());
    d->ParametersWidget->setCurveSmoothing(parameters->GetCurveSmoothing());
    d->ParametersWidget->setMeshDensity(parameters->GetMeshDensity());
    d->ParametersWidget->setSmoothingIterations(parameters->GetSmoothingIterations());
    d->ParametersWidget->setBeamWidth(parameters->GetBeamWidth());
    if (parameters->GetLastStatus().empty())
    {
      d->ParametersWidget->clearResult();
    }
    else
    {
      d->ParametersWidget->showResult(QString::fromStdString(parameters->GetLastStatus()),
        QString::fromStdString(parameters->GetLastMessage()),
        QString::fromStdString(parameters->GetLastReport()));
    }
  }
  else
  {
    d->ParametersWidget->clearResult();
  }
  d->ParametersWidget->setEnabled(parameters != nullptr);
  d->UpdatingWidget = false;
}

void qSlicerTopoReconModuleWidget::onApply()
{
  Q_D(qSlicerTopoReconModuleWidget);
  vtkSlicerTopoReconLogic* logic = d->logic();
  // Held for the run: the events processed during it could otherwise delete the node.
  vtkSmartPointer<vtkMRMLTopoReconParametersNode> parameters = d->ParametersNode.GetPointer();
  if (d->Running || !logic || !parameters)
  {
    return;
  }
  if (!parameters->GetOutputModelNode())
  {
    // The logic refuses to run without an output; create one as CropVolume's auto-fix does.
    d->OutputModelComboBox->addNode();
  }
  // The logic holds the output model by a plain pointer for the whole run (the curves and the
  // volume are copied at its start); keep it alive if the scene is closed meanwhile.
  vtkSmartPointer<vtkMRMLModelNode> output = parameters->GetOutputModelNode();

  d->Running = true;
  d->setSelectorsEnabled(false);
  d->ParametersWidget->setRunning(true);
  QApplication::setOverrideCursor(QCursor(Qt::BusyCursor));
  // Direct: the call data points at the logic's stack and is read before the slot returns.
  qvtkConnect(logic,
    vtkCommand::ProgressEvent,
    this,
    SLOT(onLogicProgress(vtkObject*, void*)),
    0.0,
    Qt::DirectConnection);
  logic->Apply(parameters);
  qvtkDisconnect(logic, vtkCommand::ProgressEvent, this, SLOT(onLogicProgress(vtkObject*, void*)));
  QApplication::restoreOverrideCursor();
  d->ParametersWidget->setRunning(false);
  d->setSelectorsEnabled(true);
  d->Running = false;
  // Status, message and report are on the node, success or not.
  this->updateWidgetFromMRML();
}

void qSlicerTopoReconModuleWidget::onCancel()
{
  Q_D(qSlicerTopoReconModuleWidget);
  if (d->Running && d->logic())
  {
    d->logic()->RequestCancel();
  }
}

void qSlicerTopoReconModuleWidget::onLogicProgress(vtkObject* caller, void* callData)
{
  Q_D(qSlicerTopoReconModuleWidget);
  Q_UNUSED(caller);
  if (callData)
  {
    d->ParametersWidget->setProgress(*static_cast<double*>(callData));
  }
  // Apply runs on this thread: without this, the progress bar would not repaint and the Cancel
  // click would only be seen after the run.
  QApplication::processEvents();
}
