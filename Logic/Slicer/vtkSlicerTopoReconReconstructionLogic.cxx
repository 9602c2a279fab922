#include "vtkSlicerTopoReconReconstructionLogic.h"

#include "vtkMRMLTopoReconParametersNode.h"
#include "vtkTopologyConstrainedReconstruction.h"

#include <vtkMRMLMarkupsClosedCurveNode.h>
#include <vtkMRMLModelDisplayNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLTransformNode.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <cmath>

vtkStandardNewMacro(vtkSlicerTopoReconReconstructionLogic);

namespace
{
// The markups reader's minimum (markups_format.h): three points are a triangle nobody drew.
constexpr int kMinimumControlPoints = 4;

std::string status_of(const std::string& report)
{
  const nlohmann::json j = nlohmann::json::parse(report, nullptr, false);
  return j.is_object() && j.contains("status") && j["status"].is_string()
    ? j["status"].get<std::string>()
    : std::string("failed");
}
} // namespace

void vtkSlicerTopoReconReconstructionLogic::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

void vtkSlicerTopoReconReconstructionLogic::SetMRMLSceneInternal(vtkMRMLScene* scene)
{
  this->Superclass::SetMRMLSceneInternal(scene);
  if (scene && !scene->IsNodeClassRegistered("vtkMRMLTopoReconParametersNode"))
  {
    scene->RegisterNodeClass(vtkSmartPointer<vtkMRMLTopoReconParametersNode>::New());
  }
}

vtkSmartPointer<vtkPolyData> vtkSlicerTopoReconReconstructionLogic::CurvesAsPolyData(
  vtkMRMLTopoReconParametersNode* parameters, std::string& error)
{
  const int count = parameters->GetNumberOfInputCurveNodes();
  if (count == 0)
  {
    error = "no closed curves: add the closed-curve markups the surface must pass through";
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (int n = 0; n < count; ++n)
  {
    vtkMRMLMarkupsClosedCurveNode* curve = parameters->GetNthInputCurveNode(n);
    if (!curve)
    {
      error = "input curve " + std::to_string(n + 1) + " is not a closed-curve markups node";
      return nullptr;
    }
    const int controlPoints = curve->GetNumberOfControlPoints();
    if (controlPoints < kMinimumControlPoints)
    {
      error = std::string("closed curve '") + (curve->GetName() ? curve->GetName() : "") + "' has " +
        std::to_string(controlPoints) + " control points; at least " +
        std::to_string(kMinimumControlPoints) + " are needed";
      return nullptr;
    }
    // The control points, not the curve's interpolated spline: the surface passes through what
    // the user placed, as it does for a .mrk.json file.
    lines->InsertNextCell(controlPoints + 1);
    const vtkIdType first = points->GetNumberOfPoints();
    for (int k = 0; k < controlPoints; ++k)
    {
      double p[3];
      curve->GetNthControlPointPositionWorld(k, p);
      lines->InsertCellPoint(points->InsertNextPoint(p));
    }
    lines->InsertCellPoint(first);
  }
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetLines(lines);
  return polydata;
}

vtkSmartPointer<vtkImageData> vtkSlicerTopoReconReconstructionLogic::VolumeInWorld(
  vtkMRMLScalarVolumeNode* volume, std::string& error)
{
  if (!volume->GetImageData())
  {
    error = std::string("volume '") + (volume->GetName() ? volume->GetName() : "") + "' has no image data";
    return nullptr;
  }
  vtkNew<vtkMatrix4x4> ijkToWorld;
  volume->GetIJKToRASMatrix(ijkToWorld);
  if (vtkMRMLTransformNode* parent = volume->GetParentTransformNode())
  {
    vtkNew<vtkMatrix4x4> toWorld;
    if (!parent->IsTransformToWorldLinear() || !parent->GetMatrixTransformToWorld(toWorld))
    {
      error = std::string("volume '") + (volume->GetName() ? volume->GetName() : "") +
        "' is under a non-linear transform: harden it first";
      return nullptr;
    }
    vtkMatrix4x4::Multiply4x4(toWorld, ijkToWorld, ijkToWorld);
  }
  double spacing[3];
  vtkNew<vtkMatrix3x3> direction;
  for (int c = 0; c < 3; ++c)
  {
    spacing[c] = std::sqrt(ijkToWorld->GetElement(0, c) * ijkToWorld->GetElement(0, c) +
      ijkToWorld->GetElement(1, c) * ijkToWorld->GetElement(1, c) +
      ijkToWorld->GetElement(2, c) * ijkToWorld->GetElement(2, c));
    if (!(spacing[c] > 0.0))
    {
      error = std::string("volume '") + (volume->GetName() ? volume->GetName() : "") +
        "' has a degenerate IJK-to-RAS matrix";
      return nullptr;
    }
    for (int r = 0; r < 3; ++r)
    {
      direction->SetElement(r, c, ijkToWorld->GetElement(r, c) / spacing[c]);
    }
  }
  // Slicer keeps the geometry in the node (image origin 0, spacing 1); the filter reads it from
  // the image, as it does for a file.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(volume->GetImageData());
  image->SetOrigin(ijkToWorld->GetElement(0, 3), ijkToWorld->GetElement(1, 3), ijkToWorld->GetElement(2, 3));
  image->SetSpacing(spacing);
  image->SetDirectionMatrix(direction);
  return image;
}

bool vtkSlicerTopoReconReconstructionLogic::Apply(vtkMRMLTopoReconParametersNode* parameters)
{
  if (!parameters)
  {
    vtkErrorMacro("Apply: no parameter node");
    return false;
  }
  this->CancelRequested = false;
  auto fail = [parameters](const std::string& status, const std::string& message,
                const std::string& report) {
    const int wasModifying = parameters->StartModify();
    parameters->SetLastStatus(status);
    parameters->SetLastMessage(message);
    parameters->SetAchievedGenus(-1);
    parameters->SetLastReport(report);
    parameters->EndModify(wasModifying);
    return false;
  };

  vtkMRMLModelNode* model = parameters->GetOutputModelNode();
  if (!model)
  {
    return fail("invalid-input", "no output model: choose or create the model to write to", "");
  }
  if (model->GetParentTransformNode())
  {
    // The surface is in world coordinates; under a transform it would be moved a second time.
    return fail("invalid-input",
      std::string("the output model '") + (model->GetName() ? model->GetName() : "") +
        "' is under a transform: take it out of the transform (or choose another model)",
      "");
  }
  std::string error;
  vtkSmartPointer<vtkPolyData> curves = CurvesAsPolyData(parameters, error);
  if (!curves)
  {
    return fail("invalid-input", error, "");
  }
  vtkSmartPointer<vtkImageData> image;
  if (vtkMRMLScalarVolumeNode* volume = parameters->GetInputVolumeNode())
  {
    image = VolumeInWorld(volume, error);
    if (!image)
    {
      return fail("invalid-input", error, "");
    }
  }

  vtkNew<vtkTopologyConstrainedReconstruction> filter;
  filter->SetInputData(curves);
  filter->SetIntensityData(image);
  filter->SetTargetGenus(parameters->GetGenus());
  filter->SetBeta(parameters->GetBeta());
  filter->SetShapePriorBeta(parameters->GetShapePriorBeta());
  filter->SetCurveSmoothing(parameters->GetCurveSmoothing());
  filter->SetMeshDensity(parameters->GetMeshDensity());
  filter->SetSmoothingIterations(parameters->GetSmoothingIterations());
  filter->SetBeamWidth(parameters->GetBeamWidth());
  // The filter's progress becomes ours; a cancel request aborts it at its next check.
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(this);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* self, void* data) {
    auto* logic = static_cast<vtkSlicerTopoReconReconstructionLogic*>(self);
    // Observers first: a cancel asked for from one of them takes effect at once.
    logic->InvokeEvent(vtkCommand::ProgressEvent, data);
    if (logic->CancelRequested)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->SetCancelFlag(&this->CancelRequested); // read between cells too

  filter->Update();

  const std::string report = filter->GetReport();
  vtkPolyData* surface = filter->GetOutput();
  if (filter->GetAchievedGenus() < 0 || !surface || surface->GetNumberOfPolys() == 0)
  {
    const std::string status = this->CancelRequested ? "cancelled" : status_of(report);
    const std::string message = this->CancelRequested
      ? std::string("cancelled")
      : (*filter->GetLastError() ? filter->GetLastError() : "the reconstruction failed");
    return fail(status, message, report);
  }

  vtkNew<vtkPolyData> result;
  result->DeepCopy(surface);
  {
    const int wasModifying = model->StartModify();
    model->SetAndObservePolyData(result);
    if (!model->GetDisplayNode() && model->GetScene())
    {
      model->CreateDefaultDisplayNodes();
    }
    model->EndModify(wasModifying);
  }
  const int wasModifying = parameters->StartModify();
  parameters->SetLastStatus("success");
  parameters->SetLastMessage("");
  parameters->SetAchievedGenus(filter->GetAchievedGenus());
  parameters->SetLastReport(report);
  parameters->EndModify(wasModifying);
  return true;
}
