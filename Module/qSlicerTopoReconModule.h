// The TopoRecon loadable module: what Slicer's module manager loads (a Qt plugin), naming the
// module and creating its widget (qSlicerTopoReconModuleWidget) and logic
// (vtkSlicerTopoReconLogic). Built only with a full Slicer (-DSlicer_DIR); written against
// Slicer 5.2's loadable module template and NOT compiled here (Docs/Slicer.md).
#ifndef qSlicerTopoReconModule_h
#define qSlicerTopoReconModule_h

#include "qSlicerLoadableModule.h"

#include "qSlicerTopoReconModuleExport.h"

class qSlicerTopoReconModulePrivate;

class Q_SLICER_QTMODULES_TOPORECON_EXPORT qSlicerTopoReconModule : public qSlicerLoadableModule
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.slicer.modules.loadable.qSlicerLoadableModule/1.0");
  Q_INTERFACES(qSlicerLoadableModule);

public:
  typedef qSlicerLoadableModule Superclass;
  explicit qSlicerTopoReconModule(QObject* parent = nullptr);
  ~qSlicerTopoReconModule() override;

  // QTMODULE_TITLE is defined by slicerMacroBuildLoadableModule (TITLE).
  qSlicerGetTitleMacro(QTMODULE_TITLE);

  QString helpText() const override;
  QString acknowledgementText() const override;
  QStringList contributors() const override;
  QIcon icon() const override;
  QStringList categories() const override;
  QStringList dependencies() const override;
  QStringList associatedNodeTypes() const override;

protected:
  void setup() override;
  qSlicerAbstractModuleRepresentation* createWidgetRepresentation() override;
  vtkMRMLAbstractLogic* createLogic() override;

  QScopedPointer<qSlicerTopoReconModulePrivate> d_ptr;

private:
  Q_DECLARE_PRIVATE(qSlicerTopoReconModule);
  Q_DISABLE_COPY(qSlicerTopoReconModule);
};

#endif
