/*
 * vtkCrossSectionWriter: converts its input with tcr::from_polydata and writes it with
 * tcr::write_cross_sections (atomic, by extension). Keeping the work in those functions lets
 * the CLI and the tests write without a pipeline.
 */
#include "vtkCrossSectionWriter.h"

#include "io/cross_section_io.h"
#include "io/cross_section_polydata.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkCrossSectionWriter);

vtkCrossSectionWriter::vtkCrossSectionWriter() = default;

vtkCrossSectionWriter::~vtkCrossSectionWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkCrossSectionWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkCrossSectionWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCrossSectionWriter::Write()
{
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const int ok = this->Superclass::Write();
  return ok && this->GetErrorCode() == vtkErrorCode::NoError && this->LastError.empty() ? 1 : 0;
}

void vtkCrossSectionWriter::WriteData()
{
  if (!this->FileName || !*this->FileName)
  {
    this->LastError = "no file name given";
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    vtkErrorMacro(<< this->LastError);
    return;
  }
  tcr::CrossSectionSet set;
  std::vector<std::string> warnings;
  std::string error;
  if (!tcr::from_polydata(this->GetInput(), set, &error, &warnings, "input"))
  {
    this->LastError = error;
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro(<< error);
    return;
  }
  for (const std::string& w : warnings)
  {
    vtkWarningMacro(<< w);
  }
  if (!tcr::write_cross_sections(set, this->FileName, &error))
  {
    this->LastError = error;
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro(<< error);
  }
}

void vtkCrossSectionWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
