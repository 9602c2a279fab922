// toporecon-gui: the parameters panel beside a VTK view, for users without Slicer and for our
// screenshots.
//   toporecon-gui [CURVES...] [--volume IMAGE] [--genus G]
//   toporecon-gui CURVES... --genus G --screenshot OUT.png   reconstruct, save the window, exit
// Exit code in screenshot mode: 0 saved after a successful run, 1 otherwise; 2 bad arguments.
#include "TopoReconViewerWindow.h"

#include "qTopoReconParametersWidget.h"

#include <QApplication>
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
  if (!screenshot.empty() && (curves.empty() || genus < 0))
  {
    std::cerr << "toporecon-gui: --screenshot needs curves and --genus\n";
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
