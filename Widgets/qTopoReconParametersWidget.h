// The TopoRecon parameters panel: genus and beta; mesh density, smoothing iterations and beam
// width under a collapsed "Advanced"; Apply and Cancel; a progress bar; and the result of the
// last run read from its JSON report (the genus reached, the best score of every genus the
// curves can reach, stage times, warnings). Plain Qt5, no MRML: the Slicer module widget binds
// it to the parameter node and the desktop viewer to the filter, both through these setters,
// signals and slots.
#ifndef qTopoReconParametersWidget_h
#define qTopoReconParametersWidget_h

#include "qTopoReconWidgetsExport.h"

#include <QScopedPointer>
#include <QWidget>

namespace Ui
{
class qTopoReconParametersWidget;
}

class QTOPORECON_WIDGETS_EXPORT qTopoReconParametersWidget : public QWidget
{
  Q_OBJECT
  Q_PROPERTY(int genus READ genus WRITE setGenus NOTIFY parametersChanged)
  Q_PROPERTY(double beta READ beta WRITE setBeta NOTIFY parametersChanged)
  Q_PROPERTY(double priorBeta READ priorBeta WRITE setPriorBeta NOTIFY parametersChanged)
  Q_PROPERTY(double curveSmoothing READ curveSmoothing WRITE setCurveSmoothing NOTIFY parametersChanged)
  Q_PROPERTY(double meshDensity READ meshDensity WRITE setMeshDensity NOTIFY parametersChanged)
  Q_PROPERTY(int smoothingIterations READ smoothingIterations WRITE setSmoothingIterations NOTIFY parametersChanged)
  Q_PROPERTY(int beamWidth READ beamWidth WRITE setBeamWidth NOTIFY parametersChanged)
  Q_PROPERTY(bool running READ isRunning WRITE setRunning)

public:
  explicit qTopoReconParametersWidget(QWidget* parent = nullptr);
  ~qTopoReconParametersWidget() override;

  int genus() const;
  double beta() const;
  double priorBeta() const;
  double curveSmoothing() const;
  double meshDensity() const;
  int smoothingIterations() const;
  int beamWidth() const;
  bool isRunning() const;
  bool isAdvancedVisible() const;
  /// 0..1, as last set by setProgress.
  double progress() const;
  /// The result texts, for tests and screenshots.
  QString resultText() const;
  QString scoresText() const;
  QString timesText() const;
  QString warningsText() const;

public slots:
  void setGenus(int genus);
  void setBeta(double beta);
  void setPriorBeta(double beta);
  void setCurveSmoothing(double width);
  void setMeshDensity(double density);
  void setSmoothingIterations(int iterations);
  void setBeamWidth(int width);
  void setAdvancedVisible(bool visible);
  /// A run starts (Apply off, Cancel on, the parameters read-only, progress from 0) or ends.
  void setRunning(bool running);
  /// The run's progress in [0, 1]; values outside are clamped, NaN ignored.
  void setProgress(double fraction);
  /// Shows a finished run: its status ("success", "unreachable", ...), its message and its JSON
  /// report (reconstruction_report_json; may be empty).
  void showResult(const QString& status, const QString& message, const QString& reportJson);
  void clearResult();

signals:
  /// Once per change of a value, by the user or a setter (not for a value set again).
  void parametersChanged();
  void applyRequested();
  void cancelRequested();
  /// The progress bar moved (setProgress with a new value).
  void progressChanged(double fraction);

private:
  QScopedPointer<Ui::qTopoReconParametersWidget> ui;
  double Progress = 0.0;
  bool Running = false;
  bool Updating = false; // a setter is writing a spin box: one signal, from the setter
};

#endif
