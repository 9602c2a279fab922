// The desktop viewer's window: the parameters panel beside a VTK view of the curves and the
// reconstructed surface. The reconstruction runs on a worker thread (tcr::reconstruct) so that
// the window stays live: progress reaches the panel through queued calls, Cancel makes the
// progress callback return false, and the result replaces the shown surface only on success.
#ifndef TopoReconViewerWindow_h
#define TopoReconViewerWindow_h

#include "core/cross_section_set.h"
#include "pipeline/reconstruction.h"

#include <QMainWindow>

#include <vtkSmartPointer.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

class QVTKOpenGLNativeWidget;
class qTopoReconParametersWidget;
class vtkActor;
class vtkRenderer;

class TopoReconViewerWindow : public QMainWindow
{
  Q_OBJECT

public:
  explicit TopoReconViewerWindow(QWidget* parent = nullptr);
  ~TopoReconViewerWindow() override;

  /// Reads the curves (any format toporecon reads; several files are merged) and shows them.
  bool openCurves(const std::vector<std::string>& paths, std::string& error);
  /// An intensity volume for the random walk; "" removes it.
  bool openVolume(const std::string& path, std::string& error);
  qTopoReconParametersWidget* panel() const { return Panel; }
  bool isRunning() const { return Worker.joinable(); }

public slots:
  void apply();
  void cancel();

signals:
  /// A run ended (after the panel and the view were updated); true on success.
  void finished(bool success);

private slots:
  void openCurvesDialog();
  void runEnded();

private:
  void showCurves();
  void showSurface();

  qTopoReconParametersWidget* Panel = nullptr;
  QVTKOpenGLNativeWidget* View = nullptr;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> CurvesActor;
  vtkSmartPointer<vtkActor> SurfaceActor;
  tcr::CrossSectionSet Curves;
  bool HaveCurves = false;
  std::vector<std::string> ReaderWarnings;
  tcr::IntensitySampler Intensity;
  std::thread Worker;
  std::atomic<bool> CancelRequested{ false };
  tcr::ReconstructionOptions Options;
  std::unique_ptr<tcr::ReconstructionResult> Result;
};

#endif
