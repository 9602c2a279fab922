// vtkRandomWalkIndicator: converts the grid to the kernel's arrays (tet_mesh_edges,
// random_walk), samples the optional volume through image_sampling, and attaches the result.
#include "vtkRandomWalkIndicator.h"

#include "core/image_sampling.h"
#include "exploration/random_walk.h"
#include "exploration/tet_mesh.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkRandomWalkIndicator);

vtkRandomWalkIndicator::vtkRandomWalkIndicator()
{
  this->SetNumberOfInputPorts(2);
}

void vtkRandomWalkIndicator::SetIntensityData(vtkDataObject* image)
{
  this->SetInputData(1, image);
}

void vtkRandomWalkIndicator::SetIntensityConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkRandomWalkIndicator::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkRandomWalkIndicator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkImageData* image = vtkImageData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input)
  {
    vtkErrorMacro(<< "no input mesh");
    return 0;
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  const vtkIdType nCells = input->GetNumberOfCells();
  vtkDataArray* seeds = input->GetPointData()->GetArray(SeedLabelArrayName);
  if (!seeds || seeds->GetNumberOfTuples() != nPoints || seeds->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "the input needs a one-component point array \"" << SeedLabelArrayName
                  << "\" (1 inside, 0 outside, -1 unknown) with one value per point");
    return 0;
  }

  std::vector<std::array<int, 4>> tets(static_cast<std::size_t>(nCells));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    if (input->GetCellType(c) != VTK_TETRA)
    {
      vtkErrorMacro(<< "cell " << c << " is not a tetrahedron (type " << input->GetCellType(c)
                    << "); the indicator is defined on tetrahedral meshes");
      return 0;
    }
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
    {
      tets[c][k] = static_cast<int>(ids->GetId(k));
    }
  }
  std::vector<int> seed(static_cast<std::size_t>(nPoints));
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    const double s = seeds->GetComponent(i, 0);
    if (s != 0.0 && s != 1.0 && s != -1.0)
    {
      vtkErrorMacro(<< "point " << i << " has seed label " << s << "; use 1, 0 or -1");
      return 0;
    }
    seed[i] = static_cast<int>(s);
  }

  std::vector<double> intensity;
  if (image)
  {
    tcr::NormalisedVolume volume;
    std::string error;
    if (!tcr::normalised_volume(image, volume, &error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    intensity.resize(static_cast<std::size_t>(nPoints));
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      intensity[i] = volume.sample({ p[0], p[1], p[2] });
    }
  }

  std::vector<std::array<int, 2>> edges;
  tcr::tet_mesh_edges(tets, edges);
  tcr::RandomWalkOptions options;
  options.beta = this->Beta;
  options.residualTolerance = this->ResidualTolerance;
  std::vector<double> probability;
  tcr::RandomWalkReport report;
  if (!tcr::random_walk(static_cast<int>(nPoints), edges, seed, intensity, options, probability,
        report))
  {
    vtkErrorMacro(<< "random walk failed: " << report.message);
    return 0;
  }

  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> f;
  f->SetName(ProbabilityArrayName);
  f->SetNumberOfTuples(nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    f->SetValue(i, probability[i]);
  }
  output->GetPointData()->AddArray(f);
  output->GetPointData()->SetActiveScalars(ProbabilityArrayName);
  if (!intensity.empty())
  {
    vtkNew<vtkDoubleArray> in;
    in->SetName(IntensityArrayName);
    in->SetNumberOfTuples(nPoints);
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      in->SetValue(i, intensity[i]);
    }
    output->GetPointData()->AddArray(in);
  }
  vtkDebugMacro(<< report.unknowns << " unknowns, " << report.edges << " edges, residual "
                << report.relativeResidual);
  return 1;
}

void vtkRandomWalkIndicator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "ResidualTolerance: " << this->ResidualTolerance << "\n";
}
