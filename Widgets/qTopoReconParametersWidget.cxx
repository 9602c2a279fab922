#include "qTopoReconParametersWidget.h"

#include "ui_qTopoReconParametersWidget.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>

#include <cmath>

qTopoReconParametersWidget::qTopoReconParametersWidget(QWidget* parent)
  : QWidget(parent)
  , ui(new Ui::qTopoReconParametersWidget)
{
  ui->setupUi(this);
  setAdvancedVisible(false);
  // A user's edit is one change; a setter emits its own signal (Updating) so that each change
  // is reported once.
  auto changed = [this]() {
    if (!Updating)
    {
      emit parametersChanged();
    }
  };
  connect(ui->genusSpinBox, QOverload<int>::of(&QSpinBox::valueChanged), this, changed);
  connect(ui->betaSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, changed);
  connect(ui->priorBetaSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, changed);
  connect(ui->curveSmoothingSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, changed);
  connect(ui->meshDensitySpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, changed);
  connect(ui->smoothingSpinBox, QOverload<int>::of(&QSpinBox::valueChanged), this, changed);
  connect(ui->beamSpinBox, QOverload<int>::of(&QSpinBox::valueChanged), this, changed);
  connect(ui->advancedButton, &QToolButton::toggled, this, &qTopoReconParametersWidget::setAdvancedVisible);
  connect(ui->applyButton, &QPushButton::clicked, this, &qTopoReconParametersWidget::applyRequested);
  connect(ui->cancelButton, &QPushButton::clicked, this, &qTopoReconParametersWidget::cancelRequested);
}

qTopoReconParametersWidget::~qTopoReconParametersWidget() = default;

int qTopoReconParametersWidget::genus() const { return ui->genusSpinBox->value(); }
double qTopoReconParametersWidget::beta() const { return ui->betaSpinBox->value(); }
double qTopoReconParametersWidget::priorBeta() const { return ui->priorBetaSpinBox->value(); }
double qTopoReconParametersWidget::curveSmoothing() const { return ui->curveSmoothingSpinBox->value(); }
double qTopoReconParametersWidget::meshDensity() const { return ui->meshDensitySpinBox->value(); }
int qTopoReconParametersWidget::smoothingIterations() const { return ui->smoothingSpinBox->value(); }
int qTopoReconParametersWidget::beamWidth() const { return ui->beamSpinBox->value(); }
bool qTopoReconParametersWidget::isRunning() const { return Running; }
bool qTopoReconParametersWidget::isAdvancedVisible() const { return !ui->advancedPanel->isHidden(); }
double qTopoReconParametersWidget::progress() const { return Progress; }
QString qTopoReconParametersWidget::resultText() const { return ui->resultLabel->text(); }
QString qTopoReconParametersWidget::scoresText() const { return ui->scoresLabel->text(); }
QString qTopoReconParametersWidget::timesText() const { return ui->timesLabel->text(); }
QString qTopoReconParametersWidget::warningsText() const { return ui->warningsText->toPlainText(); }

namespace
{
// Sets a spin box and says whether its value changed (a clamped or equal value may not).
template <typename Box, typename Value>
bool set_value(Box* box, Value value)
{
  const auto before = box->value();
  box->setValue(value);
  return box->value() != before;
}
} // namespace

#define TOPORECON_SETTER(Name, Type, Box)                                                        \
  void qTopoReconParametersWidget::Name(Type value)                                              \
  {                                                                                              \
    Updating = true;                                                                             \
    const bool changed = set_value(ui->Box, value);                                              \
    Updating = false;                                                                            \
    if (changed)                                                                                 \
    {                                                                                            \
      emit parametersChanged();                                                                  \
    }                                                                                            \
  }
TOPORECON_SETTER(setGenus, int, genusSpinBox)
TOPORECON_SETTER(setBeta, double, betaSpinBox)
TOPORECON_SETTER(setPriorBeta, double, priorBetaSpinBox)
TOPORECON_SETTER(setCurveSmoothing, double, curveSmoothingSpinBox)
TOPORECON_SETTER(setMeshDensity, double, meshDensitySpinBox)
TOPORECON_SETTER(setSmoothingIterations, int, smoothingSpinBox)
TOPORECON_SETTER(setBeamWidth, int, beamSpinBox)
#undef TOPORECON_SETTER

void qTopoReconParametersWidget::setAdvancedVisible(bool visible)
{
  ui->advancedPanel->setVisible(visible);
  ui->advancedButton->setChecked(visible);
  ui->advancedButton->setArrowType(visible ? Qt::DownArrow : Qt::RightArrow);
}

void qTopoReconParametersWidget::setRunning(bool running)
{
  Running = running;
  ui->applyButton->setEnabled(!running);
  ui->cancelButton->setEnabled(running);
  for (QWidget* w : { static_cast<QWidget*>(ui->genusSpinBox), static_cast<QWidget*>(ui->betaSpinBox),
         static_cast<QWidget*>(ui->meshDensitySpinBox), static_cast<QWidget*>(ui->smoothingSpinBox),
         static_cast<QWidget*>(ui->beamSpinBox), static_cast<QWidget*>(ui->priorBetaSpinBox),
         static_cast<QWidget*>(ui->curveSmoothingSpinBox) })
  {
    w->setEnabled(!running);
  }
  if (running)
  {
    clearResult();
    setProgress(0.0);
  }
}

void qTopoReconParametersWidget::setProgress(double fraction)
{
  if (std::isnan(fraction))
  {
    return;
  }
  const double clamped = std::min(1.0, std::max(0.0, fraction));
  const bool moved = clamped != Progress;
  Progress = clamped;
  ui->progressBar->setValue(static_cast<int>(std::lround(Progress * ui->progressBar->maximum())));
  if (moved)
  {
    emit progressChanged(Progress);
  }
}

void qTopoReconParametersWidget::clearResult()
{
  ui->resultLabel->clear();
  ui->scoresLabel->clear();
  ui->timesLabel->clear();
  ui->warningsText->clear();
}

void qTopoReconParametersWidget::showResult(
  const QString& status, const QString& message, const QString& reportJson)
{
  clearResult();
  const QJsonObject report = QJsonDocument::fromJson(reportJson.toUtf8()).object();
  if (status == "success")
  {
    QString text = tr("Genus %1 reached (score %2).")
                     .arg(report.value("genus").toInt(-1))
                     .arg(report.value("score").toDouble(), 0, 'f', 2);
    // Rough curves (validation's rough-curves warning): the surface followed every zigzag;
    // say by how much to smooth them, where the user will look.
    const double suggested = report.value("curveSmoothing").toObject().value("suggested").toDouble(0.0);
    if (suggested > 0.0)
    {
      text += tr(" The curves zigzag: a Curve smoothing of %1 gives a smoother surface.").arg(suggested);
    }
    ui->resultLabel->setText(text);
  }
  else
  {
    ui->resultLabel->setText(message.isEmpty() ? tr("The reconstruction failed (%1).").arg(status)
                                               : message);
  }
  // The best score of every genus the curves can reach: what another genus would cost.
  QStringList scores;
  const int chosen = status == "success" ? report.value("genus").toInt(-1) : -1;
  for (const QJsonValue& entry : report.value("genusScores").toArray())
  {
    const QJsonObject g = entry.toObject();
    const int genus = g.value("genus").toInt();
    scores << tr("genus %1: %2%3")
                .arg(genus)
                .arg(g.value("score").toDouble(), 0, 'f', 2)
                .arg(genus == chosen ? tr(" (chosen)") : QString());
  }
  if (!scores.isEmpty())
  {
    ui->scoresLabel->setText(tr("Best score per genus: %1").arg(scores.join(", ")));
  }
  QStringList times;
  const QJsonObject seconds = report.value("seconds").toObject();
  for (const char* stage : { "validate", "arrange", "explore", "select", "surface", "fair", "check", "total" })
  {
    if (seconds.contains(stage))
    {
      times << QString("%1 %2 s").arg(stage).arg(seconds.value(stage).toDouble(), 0, 'f', 2);
    }
  }
  if (!times.isEmpty())
  {
    ui->timesLabel->setText(tr("Times: %1").arg(times.join(", ")));
  }
  QStringList warnings;
  for (const QJsonValue& w : report.value("warnings").toArray())
  {
    warnings << w.toString();
  }
  ui->warningsText->setPlainText(warnings.join("\n"));
}
