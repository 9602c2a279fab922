/*
 * vtkCrossSectionReader: a thin VTK face on tcr::read_cross_sections and tcr::to_polydata.
 * All parsing lives in the format readers (contour_format, csl_format, markups_format,
 * cross_section_polydata) so that it is tested without a pipeline; this class only keeps the
 * file list, reports, and converts the merged set to polydata.
 */
#include "vtkCrossSectionReader.h"

#include "io/cross_section_io.h"
#include "io/cross_section_polydata.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkCrossSectionReader);

vtkCrossSectionReader::vtkCrossSectionReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkCrossSectionReader::~vtkCrossSectionReader() = default;

void vtkCrossSectionReader::SetFileName(const char* name)
{
  if (this->FileNames.size() == 1 && name && this->FileNames[0] == name)
  {
    return;
  }
  this->FileNames.clear();
  if (name)
  {
    this->FileNames.emplace_back(name);
  }
  this->Modified();
}

const char* vtkCrossSectionReader::GetFileName() const
{
  return this->FileNames.empty() ? nullptr : this->FileNames[0].c_str();
}

void vtkCrossSectionReader::AddFileName(const char* name)
{
  if (name)
  {
    this->FileNames.emplace_back(name);
    this->Modified();
  }
}

void vtkCrossSectionReader::RemoveAllFileNames()
{
  if (!this->FileNames.empty())
  {
    this->FileNames.clear();
    this->Modified();
  }
}

int vtkCrossSectionReader::GetNumberOfFileNames() const
{
  return static_cast<int>(this->FileNames.size());
}

const char* vtkCrossSectionReader::GetFileName(int i) const
{
  return i >= 0 && i < static_cast<int>(this->FileNames.size()) ? this->FileNames[i].c_str()
                                                                 : nullptr;
}

bool vtkCrossSectionReader::CanReadFile(const char* name)
{
  return name && tcr::can_read_cross_sections(name);
}

int vtkCrossSectionReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  this->LastWarnings.clear();
  if (this->FileNames.empty())
  {
    this->LastError = "no file name given";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  tcr::CrossSectionSet set;
  std::vector<std::string> warnings;
  if (!tcr::read_cross_sections(this->FileNames, set, &this->LastError, &warnings))
  {
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  for (const std::string& w : warnings)
  {
    this->LastWarnings += w + "\n";
    vtkWarningMacro(<< w);
  }
  output->ShallowCopy(tcr::to_polydata(set));
  vtkDebugMacro(<< "read " << set.planes.size() << " planes, " << set.curves.size()
                << " curves, " << set.vertex_count() << " vertices");
  return 1;
}

void vtkCrossSectionReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileNames (" << this->FileNames.size() << "):\n";
  for (const std::string& name : this->FileNames)
  {
    os << indent.GetNextIndent() << name << "\n";
  }
  os << indent << "LastError: " << this->LastError << "\n";
}
