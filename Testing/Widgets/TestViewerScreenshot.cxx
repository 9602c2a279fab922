// toporecon-gui end to end, as a user sees it: the bundled torus reconstructed from the window
// (worker thread, progress into the panel), the window saved, and the picture checked: the
// panel drawn, the surface's colour filling part of the view, the curves' blue on it.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
bool have_xvfb()
{
  return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

// Runs toporecon-gui on the bundled torus (genus 1) under its own X server with `options`;
// stdout and stderr go to `log`. True when it exited with 0.
bool run_viewer(const std::string& options, const fs::path& log)
{
  const std::string command = std::string("xvfb-run -a -s '-screen 0 1280x800x24' '") + TOPORECON_GUI +
    "' '" + TOPORECON_RESOURCES_DIR + "/Examples/torus-orthogonal.contour' --genus 1 " + options +
    " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string text_of(const fs::path& p)
{
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
} // namespace

TEST(ViewerScreenshot, TheTorusAppearsBesideThePanel)
{
  if (!have_xvfb())
  {
    GTEST_SKIP() << "xvfb-run is not installed";
  }
  const std::string stem = "toporecon-gui-" + std::to_string(::getpid());
  const fs::path picture = fs::temp_directory_path() / (stem + ".png");
  const fs::path log = fs::temp_directory_path() / (stem + ".txt");
  ASSERT_TRUE(run_viewer("--screenshot '" + picture.string() + "'", log)) << text_of(log);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(picture.string().c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int d[3];
  image->GetDimensions(d);
  ASSERT_GT(d[0], 800);
  ASSERT_GT(d[1], 400);
  const int components = image->GetNumberOfScalarComponents();
  ASSERT_GE(components, 3);
  long surface = 0, curve = 0, panelDistinct = 0;
  unsigned char firstPanel[3] = { 0, 0, 0 };
  for (int y = 0; y < d[1]; y += 2)
  {
    for (int x = 0; x < d[0]; x += 2)
    {
      const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      if (x < d[0] / 5)
      {
        if (x == 0 && y == 0)
        {
          std::copy(p, p + 3, firstPanel);
        }
        panelDistinct += (p[0] != firstPanel[0] || p[1] != firstPanel[1] || p[2] != firstPanel[2]) ? 1 : 0;
      }
      else
      {
        surface += (p[0] > 120 && p[0] > p[2] + 40 && p[1] > 60) ? 1 : 0; // the surface's orange, shaded
        curve += (p[2] > 150 && p[2] > p[0] + 80) ? 1 : 0;                 // the curves' blue
      }
    }
  }
  const long viewSamples = static_cast<long>(d[0] - d[0] / 5) * d[1] / 4;
  EXPECT_GT(surface, viewSamples / 20) << "the surface must fill part of the view";
  EXPECT_GT(curve, 20) << "the curves are drawn on it";
  EXPECT_GT(panelDistinct, 500) << "the panel is drawn";
  std::error_code ignored;
  fs::remove(picture, ignored);
  fs::remove(log, ignored);
}

TEST(ViewerScreenshot, CancelStopsARunStartedFromTheWindow)
{
  // Apply from the window, Cancel half a second after the first progress reached the bar: the
  // run ends as cancelled (the latencies are printed for Docs/Slicer.md, not asserted).
  if (!have_xvfb())
  {
    GTEST_SKIP() << "xvfb-run is not installed";
  }
  const fs::path log = fs::temp_directory_path() / ("toporecon-gui-cancel-" + std::to_string(::getpid()) + ".txt");
  const bool ok = run_viewer("--measure-cancel 0.5", log);
  const std::string text = text_of(log);
  std::cout << "[figures] " << text;
  EXPECT_TRUE(ok) << text;
  EXPECT_NE(text.find("stopped"), std::string::npos) << text;
  std::error_code ignored;
  fs::remove(log, ignored);
}
