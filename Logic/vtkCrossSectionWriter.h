/**
 * @class   vtkCrossSectionWriter
 * @brief   writes cross-section polydata as .contour, .vtp, .vtk, .csl or .mrk.json
 *
 * The input is polydata in the cross-section layout of cross_section_polydata.h (as produced by
 * vtkCrossSectionReader), or any polydata of closed polylines or polygons, which are then
 * grouped onto planes by fitting. The format follows the extension of FileName. The file is
 * written through a temporary file in the same folder that is renamed into place, so a failed
 * write leaves no partial file (and keeps an existing one).
 *
 * @warning On failure Write() returns 0, sets the error code (vtkErrorCode::FileFormatError or
 * CannotOpenFileError), reports with vtkErrorMacro and keeps the message in GetLastError().
 *
 * @sa vtkCrossSectionReader
 */
#ifndef vtkCrossSectionWriter_h
#define vtkCrossSectionWriter_h

#include "vtkTopoReconLogicModule.h"
#include "vtkWriter.h"

#include <string>

class vtkPolyData;

class VTKTOPORECONLOGIC_EXPORT vtkCrossSectionWriter : public vtkWriter
{
public:
  ///@{
  /// Standard methods for instantiation, type information and printing.
  static vtkCrossSectionWriter* New();
  vtkTypeMacro(vtkCrossSectionWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /// The file to write; its extension chooses the format. No default.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The input polydata.
  vtkPolyData* GetInput();

  /// Writes the input; returns 1 on success, 0 on failure (see GetLastError()).
  int Write() override;

  /// The error of the last failed write, or "".
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkCrossSectionWriter();
  ~vtkCrossSectionWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  std::string LastError;

private:
  vtkCrossSectionWriter(const vtkCrossSectionWriter&) = delete;
  void operator=(const vtkCrossSectionWriter&) = delete;
};

#endif
