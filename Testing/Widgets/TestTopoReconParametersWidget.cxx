// qTopoReconParametersWidget with QtTest: defaults equal to the CLI's and the parameter node's,
// values <-> signals (one parametersChanged per change, from the user or a setter), Apply and
// Cancel, the running state and the progress bar, the advanced section collapsed, and a result
// shown from a real report's fields.
#include "qTopoReconParametersWidget.h"

#include <QDoubleSpinBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QToolButton>
#include <QtTest>

#include <limits>

class TestTopoReconParametersWidget : public QObject
{
  Q_OBJECT

private slots:
  void defaults()
  {
    qTopoReconParametersWidget w;
    QCOMPARE(w.genus(), 0);
    QCOMPARE(w.beta(), 100.0);
    QCOMPARE(w.priorBeta(), 100.0);
    QCOMPARE(w.curveSmoothing(), 0.0);
    QCOMPARE(w.meshDensity(), 0.04);
    QCOMPARE(w.smoothingIterations(), 3);
    QCOMPARE(w.beamWidth(), 0);
    QVERIFY(!w.isRunning());
    QVERIFY(!w.isAdvancedVisible());
    QVERIFY(w.findChild<QPushButton*>("applyButton")->isEnabled());
    QVERIFY(!w.findChild<QPushButton*>("cancelButton")->isEnabled());
  }

  void settersAndUserEditsSignalOncePerChange()
  {
    qTopoReconParametersWidget w;
    QSignalSpy changed(&w, &qTopoReconParametersWidget::parametersChanged);
    w.setGenus(2);
    QCOMPARE(changed.count(), 1);
    w.setGenus(2);
    QCOMPARE(changed.count(), 1); // the same value again is no change
    w.setBeta(250.0);
    w.setMeshDensity(0.02);
    w.setSmoothingIterations(5);
    w.setBeamWidth(64);
    w.setPriorBeta(0.0);
    w.setCurveSmoothing(1.5);
    QCOMPARE(changed.count(), 7);
    QCOMPARE(w.genus(), 2);
    QCOMPARE(w.beta(), 250.0);
    QCOMPARE(w.meshDensity(), 0.02);
    QCOMPARE(w.smoothingIterations(), 5);
    QCOMPARE(w.beamWidth(), 64);
    QCOMPARE(w.priorBeta(), 0.0);
    QCOMPARE(w.curveSmoothing(), 1.5);
    // A user's edit in the panel.
    auto* genusBox = w.findChild<QSpinBox*>("genusSpinBox");
    genusBox->setValue(3);
    QCOMPARE(changed.count(), 8);
    QCOMPARE(w.genus(), 3);
    // Out of range values are clamped to the panel's range, as the XML's constraints say.
    w.setMeshDensity(5.0);
    QCOMPARE(w.meshDensity(), 0.2);
  }

  void applyCancelAndProgress()
  {
    qTopoReconParametersWidget w;
    QSignalSpy apply(&w, &qTopoReconParametersWidget::applyRequested);
    QSignalSpy cancel(&w, &qTopoReconParametersWidget::cancelRequested);
    auto* applyButton = w.findChild<QPushButton*>("applyButton");
    auto* cancelButton = w.findChild<QPushButton*>("cancelButton");
    auto* bar = w.findChild<QProgressBar*>("progressBar");
    QTest::mouseClick(applyButton, Qt::LeftButton);
    QCOMPARE(apply.count(), 1);
    w.setRunning(true);
    QVERIFY(!applyButton->isEnabled());
    QVERIFY(cancelButton->isEnabled());
    QVERIFY(!w.findChild<QSpinBox*>("genusSpinBox")->isEnabled());
    QVERIFY(!w.findChild<QDoubleSpinBox*>("priorBetaSpinBox")->isEnabled());
    QVERIFY(!w.findChild<QDoubleSpinBox*>("curveSmoothingSpinBox")->isEnabled());
    QCOMPARE(bar->value(), 0);
    QSignalSpy moved(&w, &qTopoReconParametersWidget::progressChanged);
    w.setProgress(0.42);
    QCOMPARE(bar->value(), 420);
    w.setProgress(0.42);
    QCOMPARE(moved.count(), 1); // once per new value
    w.setProgress(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(bar->value(), 420);
    w.setProgress(3.0);
    QCOMPARE(w.progress(), 1.0);
    QTest::mouseClick(cancelButton, Qt::LeftButton);
    QCOMPARE(cancel.count(), 1);
    w.setRunning(false);
    QVERIFY(applyButton->isEnabled());
    QVERIFY(!cancelButton->isEnabled());
    QVERIFY(w.findChild<QSpinBox*>("genusSpinBox")->isEnabled());
  }

  void advancedSectionOpensAndCloses()
  {
    qTopoReconParametersWidget w;
    w.show();
    auto* button = w.findChild<QToolButton*>("advancedButton");
    QVERIFY(!w.isAdvancedVisible());
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(w.isAdvancedVisible());
    QVERIFY(w.findChild<QDoubleSpinBox*>("meshDensitySpinBox")->isVisible());
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(!w.isAdvancedVisible());
  }

  void resultFromAReport()
  {
    qTopoReconParametersWidget w;
    // The fields reconstruction_report_json writes (status, genus, score, genusScores, seconds,
    // warnings).
    const QString report = R"({"status": "success", "genus": 1, "score": -812.25,
      "genusScores": [{"genus": 0, "score": -820.5}, {"genus": 1, "score": -812.25}],
      "seconds": {"validate": 0.01, "explore": 1.5, "fair": 0.75, "total": 2.5},
      "warnings": ["where planes cross, 2 crossing points were inserted"]})";
    w.showResult("success", "", report);
    QVERIFY2(w.resultText().contains("Genus 1"), qPrintable(w.resultText()));
    QVERIFY(w.resultText().contains("-812.25"));
    QVERIFY2(w.scoresText().contains("genus 0: -820.50"), qPrintable(w.scoresText()));
    QVERIFY(w.scoresText().contains("genus 1: -812.25 (chosen)"));
    QVERIFY2(w.timesText().contains("explore 1.50 s"), qPrintable(w.timesText()));
    QVERIFY(w.timesText().contains("total 2.50 s"));
    QVERIFY(w.warningsText().contains("crossing points were inserted"));

    const QString unreachable = R"({"status": "unreachable", "reachableGenera": [1, 2],
      "genusScores": [{"genus": 1, "score": -5.0}, {"genus": 2, "score": -9.0}]})";
    w.showResult("unreachable", "no choice of tiles gives genus 0; reachable genera: 1, 2", unreachable);
    QVERIFY(w.resultText().contains("reachable genera: 1, 2"));
    QVERIFY(w.scoresText().contains("genus 2: -9.00"));
    QVERIFY(!w.scoresText().contains("chosen"));
    QVERIFY(w.warningsText().isEmpty());

    QVERIFY(!w.resultText().contains("zigzag"));
    // Rough curves: the report's suggested width is offered with the result.
    w.showResult("success", "", R"({"status": "success", "genus": 1, "score": -5.5,
      "curveSmoothing": {"width": 0.0, "curvesSmoothed": 0, "roughness": 0.47, "suggested": 3.5}})");
    QVERIFY2(w.resultText().contains("Curve smoothing of 3.5"), qPrintable(w.resultText()));
    w.showResult("success", "", R"({"status": "success", "genus": 1, "score": -5.5,
      "curveSmoothing": {"width": 0.0, "curvesSmoothed": 0, "roughness": 0.01, "suggested": 0.0}})");
    QVERIFY(!w.resultText().contains("zigzag"));

    w.setRunning(true); // a new run clears the last result
    QVERIFY(w.resultText().isEmpty());
  }

  void screenshotIsNotBlank()
  {
    // The panel as the README shows it, after a run; saved beside the test for the docs.
    qTopoReconParametersWidget w;
    w.setGenus(1);
    w.setAdvancedVisible(true);
    w.setProgress(1.0);
    w.showResult("success", "", R"({"status": "success", "genus": 1, "score": -812.25,
      "genusScores": [{"genus": 0, "score": -820.5}, {"genus": 1, "score": -812.25}],
      "seconds": {"explore": 1.5, "fair": 0.75, "total": 2.5}, "warnings": []})");
    w.resize(420, 520);
    w.show();
    const QImage image = w.grab().toImage();
    QVERIFY(!image.isNull());
    int differing = 0;
    const QRgb first = image.pixel(0, 0);
    for (int y = 0; y < image.height(); y += 4)
    {
      for (int x = 0; x < image.width(); x += 4)
      {
        differing += image.pixel(x, y) != first ? 1 : 0;
      }
    }
    QVERIFY2(differing > 100, "the panel rendered as one colour");
    QVERIFY(image.save("qTopoReconParametersWidget.png"));
  }
};

QTEST_MAIN(TestTopoReconParametersWidget)
#include "TestTopoReconParametersWidget.moc"
