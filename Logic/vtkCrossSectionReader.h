/**
 * @class   vtkCrossSectionReader
 * @brief   reads planar cross-section curves from .contour, .csl, .mrk.json, .vtp or .vtk files
 *
 * vtkCrossSectionReader reads one or more files (SetFileName / AddFileName), chosen by
 * extension, merges them (tcr::read_cross_sections: markups and foreign polylines are grouped
 * onto planes by fitting) and outputs the curves as vtkPolyData in the cross-section layout of
 * cross_section_polydata.h:
 * - one closed polyline cell per curve (first point id repeated at the end), running
 *   counter-clockwise about its plane's normal around the inside;
 * - cell data "PlaneId" and "Label" (vtkIntArray);
 * - field data "PlaneOrigin" and "PlaneNormal" (3-component vtkDoubleArray, one tuple per
 *   plane, including planes without curves) and "LabelsExplicit" (one int).
 *
 * The file formats and their conventions are described in Docs/Formats.md.
 *
 * @warning A failure (missing file, malformed content) is reported with vtkErrorMacro, leaves
 * the output empty and is kept in GetLastError(); non-fatal findings are vtkWarningMacro
 * messages and are kept in GetLastWarnings().
 *
 * @sa vtkCrossSectionWriter
 */
#ifndef vtkCrossSectionReader_h
#define vtkCrossSectionReader_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkTopoReconLogicModule.h"

#include <string>
#include <vector>

class VTKTOPORECONLOGIC_EXPORT vtkCrossSectionReader : public vtkPolyDataAlgorithm
{
public:
  ///@{
  /// Standard methods for instantiation, type information and printing.
  static vtkCrossSectionReader* New();
  vtkTypeMacro(vtkCrossSectionReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * The files to read. SetFileName replaces the list with one file (nullptr clears it);
   * AddFileName appends one. Several files are merged into one set of planes. No default.
   */
  void SetFileName(const char* name);
  const char* GetFileName() const; // the first file, or nullptr
  void AddFileName(const char* name);
  void RemoveAllFileNames();
  int GetNumberOfFileNames() const;
  const char* GetFileName(int i) const;
  ///@}

  /// The error of the last failed read, or "" after a successful one.
  const char* GetLastError() const { return this->LastError.c_str(); }
  /// Warnings of the last read, one per line.
  const char* GetLastWarnings() const { return this->LastWarnings.c_str(); }

  /// Whether the extension of `name` is one this reader understands.
  static bool CanReadFile(const char* name);

protected:
  vtkCrossSectionReader();
  ~vtkCrossSectionReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::vector<std::string> FileNames;
  std::string LastError;
  std::string LastWarnings;

private:
  vtkCrossSectionReader(const vtkCrossSectionReader&) = delete;
  void operator=(const vtkCrossSectionReader&) = delete;
};

#endif
