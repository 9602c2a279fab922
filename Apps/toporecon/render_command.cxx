// `toporecon render FILE -o IMAGE.png`: an offscreen picture of curves or a surface, so that a
// run on a machine without a display still leaves something a person can look at.
#include "cli_args.h"
#include "cli_io.h"
#include "commands.h"

#include "io/cross_section_polydata.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <iostream>

namespace toporecon
{

const char* const kRenderUsage =
  "usage: toporecon render FILE -o IMAGE.png [--size WxH] [--azimuth DEG] [--elevation DEG]\n"
  "  Renders cross-section curves (any input format) or a surface (.vtp, .vtk, .stl, .ply,\n"
  "  .obj) offscreen to a PNG. Needs an X display: run under xvfb-run on a headless machine.\n";

int render_command(const std::vector<std::string>& argv)
{
  const Args args(argv, { "output", "size", "azimuth", "elevation" }, {});
  if (args.positional().size() != 1)
  {
    throw UsageError("render takes one input file");
  }
  const std::string output = args.require("output");
  int width = 800, height = 600;
  if (args.has("size") && std::sscanf(args.get("size").c_str(), "%dx%d", &width, &height) != 2)
  {
    throw UsageError("--size needs WIDTHxHEIGHT, e.g. 800x600");
  }
  vtkSmartPointer<vtkPolyData> data = read_render_input(args.positional()[0]);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (data->GetNumberOfPolys() + data->GetNumberOfStrips() > 0)
  {
    // A surface: one warm colour, lit, so that handles and tunnels read as shape.
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(0.89, 0.66, 0.41);
    actor->GetProperty()->SetSpecular(0.2);
  }
  else
  {
    // Curves: coloured by plane so that the planes can be told apart.
    vtkDataArray* planeIds = data->GetCellData()->GetArray(tcr::kPlaneIdArray);
    if (planeIds)
    {
      double range[2];
      planeIds->GetRange(range);
      mapper->SetScalarModeToUseCellFieldData();
      mapper->SelectColorArray(tcr::kPlaneIdArray);
      mapper->SetScalarRange(range);
      vtkNew<vtkLookupTable> lut;
      lut->SetHueRange(0.0, 0.8);
      lut->Build();
      mapper->SetLookupTable(lut);
    }
    else
    {
      actor->GetProperty()->SetColor(0.1, 0.2, 0.6);
    }
    actor->GetProperty()->SetLineWidth(2.5);
  }
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(args.get_double("azimuth", 30.0));
  renderer->GetActiveCamera()->Elevation(args.get_double("elevation", 20.0));
  renderer->ResetCamera();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  const std::string temporary = output + ".part";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(temporary.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(temporary))
  {
    std::filesystem::remove(temporary, ec);
    throw InputError("could not write " + output);
  }
  std::filesystem::rename(temporary, output, ec);
  if (ec)
  {
    std::filesystem::remove(temporary, ec);
    throw InputError("could not write " + output + ": " + ec.message());
  }
  return 0;
}

}
