#include "qSlicerTopoReconModule.h"

#include "qSlicerTopoReconModuleWidget.h"

#include <vtkSlicerTopoReconLogic.h>

#include <QIcon>

// Nothing private yet; kept so that members can be added without changing the ABI.
class qSlicerTopoReconModulePrivate
{
};

qSlicerTopoReconModule::qSlicerTopoReconModule(QObject* parent)
  : Superclass(parent)
  , d_ptr(new qSlicerTopoReconModulePrivate)
{
}

qSlicerTopoReconModule::~qSlicerTopoReconModule() = default;

QString qSlicerTopoReconModule::helpText() const
{
  return tr("Reconstructs a closed surface of a chosen genus from closed-curve markups drawn on "
            "cross-sections in any orientation, optionally guided by a scalar volume. Choose the "
            "curves, the output model and the genus, then Apply; the result shows the genus "
            "reached and the best score of every genus the curves allow. "
            "The same reconstruction runs as the CLI module TopoReconCLI and from Python "
            "(slicer.modules.toporecon.logic().Apply(parametersNode)).");
}

QString qSlicerTopoReconModule::acknowledgementText() const
{
  return tr("Implements Zou, Holloway, Carr and Ju, \"Topology-constrained surface "
            "reconstruction from cross-sections\" (SIGGRAPH 2015).");
}

QStringList qSlicerTopoReconModule::contributors() const
{
  return QStringList() << QString("TopoRecon developers");
}

QIcon qSlicerTopoReconModule::icon() const
{
  // No icon of our own yet: the default loadable module icon.
  return this->Superclass::icon();
}

QStringList qSlicerTopoReconModule::categories() const
{
  return QStringList() << "Surface Models";
}

QStringList qSlicerTopoReconModule::dependencies() const
{
  // Markups registers vtkMRMLMarkupsClosedCurveNode, which the parameter node refers to.
  return QStringList() << "Markups";
}

QStringList qSlicerTopoReconModule::associatedNodeTypes() const
{
  return QStringList() << "vtkMRMLTopoReconParametersNode";
}

void qSlicerTopoReconModule::setup()
{
  this->Superclass::setup();
}

qSlicerAbstractModuleRepresentation* qSlicerTopoReconModule::createWidgetRepresentation()
{
  return new qSlicerTopoReconModuleWidget;
}

vtkMRMLAbstractLogic* qSlicerTopoReconModule::createLogic()
{
  return vtkSlicerTopoReconLogic::New();
}
