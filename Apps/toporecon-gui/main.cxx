// toporecon-gui: the parameters panel beside a VTK view, for users without Slicer and for our
// screenshots.
//   toporecon-gui [CURVES...] [--volume IMAGE] [--genus G]
//   toporecon-gui CURVES... --genus G --screenshot OUT.png   reconstruct, save the window, exit
//   toporecon-gui CURVES... --genus G --measure-cancel S      Apply, Cancel S seconds after the
//       first progress, print how long the first progress and the stop took, exit
// Exit code in those modes: 0 done (saved; or stopped as cancelled), 1 otherwise; 2 bad arguments.
#include "TopoReconViewerWindow.h"

#include "qTopoReconParametersWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  std::vector<std::string> curves;
  std::string volume, screenshot;
  int genus = -1;
  double cancelAfter = -1.0;
  const QStringList args = QApplication::arguments();
  for (int i = 1; i < args.size(); ++i)
  {
    const std::string a = args[i].toStdString();
    const bool hasValue = i + 1 < args.size();
    if (a == "--volume" && hasValue)
    {
      volume = args[++i].toStdString();
    }
    else if (a == "--genus" && hasValue)
    {
      bool ok = false;
      genus = args[++i].toInt(&ok);
      if (!ok || genus < 0)
      {
        std::cerr << "toporecon-gui: --genus takes a whole number >= 0\n";
        return 2;
      }
    }
    else if (a == "--screenshot" && hasValue)
    {
      screenshot = args[++i].toStdString();
    }
    else if (a == "--measure-cancel" && hasValue)
    {
      bool ok = false;
      cancelAfter = args[++i].toDouble(&ok);
      if (!ok || cancelAfter < 0.0)
      {
        std::cerr << "toporecon-gui: --measure-cancel takes seconds >= 0\n";
        return 2;
      }
    }
    else if (!a.empty() && a[0] == '-')
    {
      std::cerr << "usage: toporecon-gui [CURVES...] [--volume IMAGE] [--genus G] [--screenshot OUT.png]\n";
      return 2;
    }
    else
    {
      curves.push_back(a);
    }
  }
  if ((!screenshot.empty() || cancelAfter >= 0.0) && (curves.empty() || genus < 0))
  {
    std::cerr << "toporecon-gui: --screenshot and --measure-cancel need curves and --genus\n";
    return 2;
  }

  TopoReconViewerWindow window;
  std::string error;
  if (!curves.empty() && !window.openCurves(curves, error))
  {
    std::cerr << "toporecon-gui: " << error << "\n";
    return 2;
  }
  if (!volume.empty() && !window.openVolume(volume, error))
  {
    std::cerr << "toporecon-gui: " << error << "\n";
    return 2;
  }
  if (genus >= 0)
  {
    window.panel()->setGenus(genus);
  }
  window.show();
  if (cancelAfter >= 0.0)
  {
    // The panel's latencies as a user meets them: Apply to the first progress on the bar, and
    // Cancel to the end of the run, through the event loop.
    QElapsedTimer clock;
    double firstProgress = -1.0, cancelledAt = -1.0;
    int code = 1;
    QObject::connect(window.panel(), &qTopoReconParametersWidget::progressChanged, [&](double) {
      if (firstProgress < 0.0)
      {
        firstProgress = clock.elapsed() / 1000.0;
        QTimer::singleShot(static_cast<int>(cancelAfter * 1000.0), [&]() {
          cancelledAt = clock.elapsed() / 1000.0;
          window.cancel();
        });
      }
    });
    QObject::connect(&window, &TopoReconViewerWindow::finished, [&](bool success) {
      const double end = clock.elapsed() / 1000.0;
      std::cout << "first progress " << firstProgress << " s after Apply; ";
      if (cancelledAt >= 0.0)
      {
        std::cout << "stopped " << end - cancelledAt << " s after Cancel";
      }
      else
      {
        std::cout << "the run ended before Cancel (" << end << " s)";
      }
      std::cout << "; status " << (success ? "success" : "not success") << "\n";
      code = !success && cancelledAt >= 0.0 ? 0 : 1;
      application.quit();
    });
    QTimer::singleShot(0, [&]() {
      clock.start();
      window.apply();
    });
    application.exec();
    return code;
  }
  if (screenshot.empty())
  {
    return application.exec();
  }
  // Screenshot mode: run once, save the whole window (panel and view), exit.
  int code = 1;
  QObject::connect(&window, &TopoReconViewerWindow::finished, [&](bool success) {
    application.processEvents();
    const QImage image = window.grab().toImage();
    if (success && image.save(QString::fromStdString(screenshot)))
    {
      std::cout << "saved " << screenshot << "\n";
      code = 0;
    }
    else
    {
      std::cerr << "toporecon-gui: " << (success ? "cannot save " + screenshot : "the run failed: " +
        window.panel()->resultText().toStdString()) << "\n";
    }
    application.quit();
  });
  QTimer::singleShot(0, &window, &TopoReconViewerWindow::apply);
  application.exec();
  return code;
}
