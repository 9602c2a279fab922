// vtkTopologyConstrainedReconstruction: converts the inputs (curves polydata, optional volume),
// runs tcr::reconstruct with progress and abort wired to VTK, and converts the surface back.
#include "vtkTopologyConstrainedReconstruction.h"

#include "io/cross_section_polydata.h"
#include "core/image_sampling.h"
#include "pipeline/label_sets.h"
#include "pipeline/reconstruction.h"
#include "surfacing/surface_polydata.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <memory>

vtkStandardNewMacro(vtkTopologyConstrainedReconstruction);

vtkTopologyConstrainedReconstruction::vtkTopologyConstrainedReconstruction()
{
  this->SetNumberOfInputPorts(2);
}

void vtkTopologyConstrainedReconstruction::SetIntensityData(vtkDataObject* image)
{
  this->SetInputData(1, image);
}

void vtkTopologyConstrainedReconstruction::SetIntensityConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkTopologyConstrainedReconstruction::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkTopologyConstrainedReconstruction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->AchievedGenus = -1;
  this->Report.clear();
  this->LastError.clear();

  tcr::CrossSectionSet set;
  std::string error;
  std::vector<std::string> warnings;
  if (!tcr::from_polydata(curves, set, &error, &warnings, "input curves"))
  {
    this->LastError = "cannot read the curves: " + error;
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  if (this->Label > 0)
  {
    const std::vector<int> labels = tcr::material_labels(set);
    if (!std::binary_search(labels.begin(), labels.end(), this->Label))
    {
      this->LastError = "no curve has label " + std::to_string(this->Label) +
        " (the curves have labels " + tcr::labels_text(labels) + ")";
      vtkErrorMacro(<< this->LastError);
      return 0;
    }
    set = tcr::select_label(set, this->Label);
  }
  tcr::IntensitySampler intensity;
  if (image)
  {
    auto volume = std::make_shared<tcr::NormalisedVolume>();
    if (!tcr::normalised_volume(image, *volume, &error))
    {
      this->LastError = "intensity volume: " + error;
      vtkErrorMacro(<< this->LastError);
      return 0;
    }
    intensity = tcr::volume_sampler(volume);
  }

  tcr::ReconstructionOptions options;
  options.genus = this->TargetGenus;
  options.beta = this->Beta;
  options.priorBeta = this->ShapePriorBeta;
  options.beamWidth = this->BeamWidth;
  options.validation.crossingTolerance = this->CrossingTolerance;
  options.validation.curveSmoothing = this->CurveSmoothing;
  options.exploration.triangulation.density = this->MeshDensity;
  options.exploration.triangulation.curveSimplification = this->CurveSimplification;
  options.extraction.blendInset = this->LevelInset;
  options.exploration.exploration.mesh.maxVolumeFraction = this->TetVolumeFraction;
  options.fairing.iterations = this->SmoothingIterations;

  // The kernels call back from this thread only, so VTK events are safe here.
  tcr::ReconstructionResult result;
  try
  {
    if (this->CancelFlag)
    {
      options.cancelRequested = [flag = this->CancelFlag]() { return flag->load(); };
    }
    tcr::reconstruct(set, options, intensity, result, [this](double fraction) {
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute() && !(this->CancelFlag && this->CancelFlag->load());
    });
  }
  catch (const std::exception& e)
  {
    this->LastError = std::string("internal error: ") + e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  this->Report = tcr::reconstruction_report_json(result, options);
  for (const std::string& w : warnings)
  {
    vtkWarningMacro(<< w);
  }
  for (const std::string& w : result.warnings)
  {
    vtkWarningMacro(<< w); // repairs of the input and fairing notes: the user should know
  }
  switch (result.status)
  {
    case tcr::ReconstructionStatus::Success:
      break;
    case tcr::ReconstructionStatus::Cancelled:
      return 1; // aborted: empty output, no error
    default:
      this->LastError = result.message;
      vtkErrorMacro(<< result.message);
      return 0;
  }
  output->ShallowCopy(tcr::surface_to_polydata(result.surface));
  this->AchievedGenus = result.check.genus;
  return 1;
}

void vtkTopologyConstrainedReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetGenus: " << this->TargetGenus << "\n";
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "ShapePriorBeta: " << this->ShapePriorBeta << "\n";
  os << indent << "CurveSmoothing: " << this->CurveSmoothing << "\n";
  os << indent << "MeshDensity: " << this->MeshDensity << "\n";
  os << indent << "CurveSimplification: " << this->CurveSimplification << "\n";
  os << indent << "LevelInset: " << this->LevelInset << "\n";
  os << indent << "TetVolumeFraction: " << this->TetVolumeFraction << "\n";
  os << indent << "BeamWidth: " << this->BeamWidth << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "CrossingTolerance: " << this->CrossingTolerance << "\n";
  os << indent << "AchievedGenus: " << this->AchievedGenus << "\n";
}
