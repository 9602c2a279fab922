// The reconstructed surface as vtkPolyData, and surface files by extension. A VTK adapter (not
// a kernel): the CLI, the pipeline filter and the tests share it.
//
// Layout: triangles (outward), cell data "CellId" (the arrangement cell a triangle was cut in)
// and "ContourId" (the contour of that cell's tile), point data "CurveVertex" (1 on an input
// section curve, where the surface interpolates the curves exactly; 0 elsewhere).
#ifndef tcr_surface_polydata_h
#define tcr_surface_polydata_h

#include "surfacing/surface_checks.h"
#include "surfacing/tile_gluing.h"
#include "vtkTopoReconLogicModule.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

namespace tcr
{

inline constexpr const char* kSurfaceCellIdArray = "CellId";
inline constexpr const char* kSurfaceContourIdArray = "ContourId";
inline constexpr const char* kSurfaceCurveVertexArray = "CurveVertex";

VTKTOPORECONLOGIC_EXPORT vtkSmartPointer<vtkPolyData> surface_to_polydata(const GluedSurface& s);

/// The triangles of `polydata` (polygons with three points; others are an error) as plain data.
VTKTOPORECONLOGIC_EXPORT bool polydata_to_surface(
  vtkPolyData* polydata, TriangleSurface& surface, std::string* error = nullptr);

/// Whether `path` ends in .vtp, .vtk, .stl, .ply or .obj.
VTKTOPORECONLOGIC_EXPORT bool can_write_surface(const std::string& path);

/// Writes named surfaces as a VTK multi-block file (.vtm, with the blocks as .vtp files in the
/// folder of the same name beside it, as vtkXMLMultiBlockDataWriter lays them out; each block's
/// vtkCompositeDataSet::NAME() is its name). Everything is written into a temporary folder
/// first and moved into place, the .vtm last: a failure leaves no file and an earlier output
/// as it was. A folder of that name that is not an earlier output's blocks is an error, never
/// deleted.
VTKTOPORECONLOGIC_EXPORT bool write_surface_blocks(
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& blocks,
  const std::string& path, std::string* error = nullptr);

/// The folder of blocks beside a .vtm written by write_surface_blocks ("out.vtm" -> "out").
VTKTOPORECONLOGIC_EXPORT std::string surface_blocks_folder(const std::string& path);

/// The path of one label's surface beside `path`: "out.vtp" -> "out-label4.vtp".
VTKTOPORECONLOGIC_EXPORT std::string label_surface_path(const std::string& path, int label);

/// Writes a surface by extension (.vtp XML, .vtk legacy, .stl binary, .ply binary, .obj),
/// through a temporary file renamed into place: a failure leaves no file.
VTKTOPORECONLOGIC_EXPORT bool write_surface_file(
  vtkPolyData* polydata, const std::string& path, std::string* error = nullptr);

} // namespace tcr

#endif
