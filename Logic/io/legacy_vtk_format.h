// Our reader of VTK's legacy file format (.vtk), polydata only, ASCII and binary, versions up
// to 5.1 (cells as counts and ids before 5, as offsets and connectivity from 5 on).
//
// Why not vtkPolyDataReader: VTK 9.1's legacy reader trusts the file. A corrupt binary file
// crashes it (vtkPolyDataReader::ReadMeshSimple, vtkDataReader::ReadString), and a count of a
// billion makes it allocate gigabytes before it notices the file is 100 bytes long. This reader
// checks every count against the bytes left before it allocates, every cell against the points,
// and every attribute against its section, and reports the first fault with its line.
//
// What it reads, as VTK's reader does: the dataset's FIELD arrays; POINTS; VERTICES, LINES,
// POLYGONS and TRIANGLE_STRIPS; and in POINT_DATA and CELL_DATA the attributes SCALARS,
// COLOR_SCALARS, VECTORS, NORMALS, TENSORS, TENSORS6, TEXTURE_COORDINATES, GLOBAL_IDS,
// PEDIGREE_IDS, EDGE_FLAGS and FIELD arrays: the first of each kind the section's active
// attribute, every other one kept as a named array too (VTK keeps only the first of a kind).
// Values of every numeric type, bit and string arrays; METADATA blocks give the component
// names, their information keys are read past. Keywords are case-insensitive.
// Stricter than VTK: non-finite point coordinates, attributes whose length is not their
// section's, and cells that name missing points are errors. Read past and not kept (nothing
// here uses them): variant arrays, lookup tables, and string arrays of more than 65,536 values
// (a string costs some 60 bytes of memory for a byte of the file).
#ifndef tcr_legacy_vtk_format_h
#define tcr_legacy_vtk_format_h

#include "vtkTopoReconLogicModule.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace tcr
{

/// Parses the legacy .vtk file held in `bytes`; `source` names it in messages
/// ("sections.vtk:12: ..."). Null with the first fault in `error` when it is not a valid legacy
/// polydata file.
VTKTOPORECONLOGIC_EXPORT vtkSmartPointer<vtkPolyData> parse_legacy_vtk_polydata(
  std::string bytes, const std::string& source, std::string* error = nullptr);

} // namespace tcr

#endif
