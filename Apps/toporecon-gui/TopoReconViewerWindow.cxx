#include "TopoReconViewerWindow.h"

#include "qTopoReconParametersWidget.h"

#include "io/cross_section_io.h"
#include "io/cross_section_polydata.h"
#include "surfacing/surface_polydata.h"
#include "io/volume_io.h"

#include <QAction>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaObject>
#include <QSplitter>
#include <QStatusBar>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

TopoReconViewerWindow::TopoReconViewerWindow(QWidget* parent)
  : QMainWindow(parent)
{
  setWindowTitle("TopoRecon");
  auto* splitter = new QSplitter(this);
  Panel = new qTopoReconParametersWidget(splitter);
  View = new QVTKOpenGLNativeWidget(splitter);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  View->setRenderWindow(window);
  Renderer = vtkSmartPointer<vtkRenderer>::New();
  Renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(Renderer);
  splitter->addWidget(Panel);
  splitter->addWidget(View);
  splitter->setStretchFactor(1, 1);
  setCentralWidget(splitter);
  resize(1100, 650);

  QAction* open = menuBar()->addMenu("&File")->addAction("&Open curves...");
  connect(open, &QAction::triggered, this, &TopoReconViewerWindow::openCurvesDialog);
  connect(Panel, &qTopoReconParametersWidget::applyRequested, this, &TopoReconViewerWindow::apply);
  connect(Panel, &qTopoReconParametersWidget::cancelRequested, this, &TopoReconViewerWindow::cancel);
}

TopoReconViewerWindow::~TopoReconViewerWindow()
{
  CancelRequested = true;
  if (Worker.joinable())
  {
    Worker.join();
  }
}

bool TopoReconViewerWindow::openCurves(const std::vector<std::string>& paths, std::string& error)
{
  tcr::CrossSectionSet set;
  std::vector<std::string> warnings;
  if (!tcr::read_cross_sections(paths, set, &error, &warnings))
  {
    return false;
  }
  Curves = std::move(set);
  ReaderWarnings = std::move(warnings);
  HaveCurves = true;
  showCurves();
  return true;
}

bool TopoReconViewerWindow::openVolume(const std::string& path, std::string& error)
{
  if (path.empty())
  {
    Intensity = {};
    return true;
  }
  Intensity = tcr::read_intensity_sampler(path, &error);
  return static_cast<bool>(Intensity);
}

void TopoReconViewerWindow::openCurvesDialog()
{
  const QStringList files = QFileDialog::getOpenFileNames(this, "Open curves", QString(),
    "Curves (*.contour *.csl *.mrk.json *.vtp *.vtk)");
  if (files.isEmpty())
  {
    return;
  }
  std::vector<std::string> paths;
  for (const QString& f : files)
  {
    paths.push_back(f.toStdString());
  }
  std::string error;
  if (!openCurves(paths, error))
  {
    QMessageBox::warning(this, "TopoRecon", QString::fromStdString(error));
  }
}

void TopoReconViewerWindow::showCurves()
{
  if (CurvesActor)
  {
    Renderer->RemoveActor(CurvesActor);
  }
  if (SurfaceActor)
  {
    Renderer->RemoveActor(SurfaceActor);
    SurfaceActor = nullptr;
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(tcr::to_polydata(Curves));
  mapper->ScalarVisibilityOff();
  CurvesActor = vtkSmartPointer<vtkActor>::New();
  CurvesActor->SetMapper(mapper);
  CurvesActor->GetProperty()->SetColor(0.1, 0.3, 0.8);
  CurvesActor->GetProperty()->SetLineWidth(2.0);
  Renderer->AddActor(CurvesActor);
  Renderer->ResetCamera();
  View->renderWindow()->Render();
  statusBar()->showMessage(QString("%1 curves on %2 planes").arg(Curves.curves.size()).arg(Curves.planes.size()));
}

void TopoReconViewerWindow::showSurface()
{
  if (SurfaceActor)
  {
    Renderer->RemoveActor(SurfaceActor);
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(tcr::surface_to_polydata(Result->surface));
  mapper->ScalarVisibilityOff();
  SurfaceActor = vtkSmartPointer<vtkActor>::New();
  SurfaceActor->SetMapper(mapper);
  SurfaceActor->GetProperty()->SetColor(0.95, 0.75, 0.5);
  Renderer->AddActor(SurfaceActor);
  Renderer->ResetCamera();
  View->renderWindow()->Render();
}

void TopoReconViewerWindow::apply()
{
  if (Worker.joinable() || !HaveCurves)
  {
    if (!HaveCurves)
    {
      Panel->showResult("invalid-input", "open the curves first (File > Open curves)", QString());
    }
    return;
  }
  Options = tcr::ReconstructionOptions();
  Options.genus = Panel->genus();
  Options.beta = Panel->beta();
  Options.priorBeta = Panel->priorBeta();
  Options.validation.curveSmoothing = Panel->curveSmoothing();
  Options.exploration.triangulation.density = Panel->meshDensity();
  Options.fairing.iterations = Panel->smoothingIterations();
  Options.beamWidth = Panel->beamWidth();
  CancelRequested = false;
  Options.cancelRequested = [this]() { return CancelRequested.load(); }; // between cells too
  Result = std::make_unique<tcr::ReconstructionResult>();
  Panel->setRunning(true);
  // The worker owns copies of its inputs; it talks to the window only through queued calls.
  Worker = std::thread([this, set = Curves, options = Options, intensity = Intensity]() {
    tcr::reconstruct(set, options, intensity, *Result, [this](double fraction) {
      QMetaObject::invokeMethod(Panel, [panel = Panel, fraction]() { panel->setProgress(fraction); },
        Qt::QueuedConnection);
      return !CancelRequested.load();
    });
    QMetaObject::invokeMethod(this, &TopoReconViewerWindow::runEnded, Qt::QueuedConnection);
  });
}

void TopoReconViewerWindow::cancel()
{
  CancelRequested = true;
}

void TopoReconViewerWindow::runEnded()
{
  Worker.join();
  Panel->setRunning(false);
  const bool success = Result->status == tcr::ReconstructionStatus::Success;
  Result->warnings.insert(Result->warnings.begin(), ReaderWarnings.begin(), ReaderWarnings.end());
  Panel->setProgress(success ? 1.0 : Panel->progress());
  Panel->showResult(QString::fromStdString(tcr::to_string(Result->status)),
    QString::fromStdString(Result->message),
    QString::fromStdString(tcr::reconstruction_report_json(*Result, Options)));
  if (success)
  {
    showSurface();
  }
  emit finished(success);
}
