// Conversion between the cross-section data model and vtkPolyData, and .vtp/.vtk file access.
// This header depends on VTK (unlike the kernel headers); the filters, the CLI and the Slicer
// logic use it at their boundary.
//
// Layout written by to_polydata and understood by from_polydata:
// - points: every curve point (double precision);
// - lines: one closed polyline cell per curve, the first point id repeated at the end;
// - cell data, vtkIntArray: "PlaneId" (index of the curve's plane), "Label" (material on the
//   curve's left, i.e. its inside; curves run counter-clockwise about their plane's normal);
// - field data, vtkDoubleArray with 3 components and one tuple per plane: "PlaneOrigin",
//   "PlaneNormal" (so planes without curves survive), and vtkIntArray "LabelsExplicit" with one
//   tuple (CrossSectionSet::labelsExplicit).
//
// Polydata without "PlaneId" (drawn in another program): every polyline whose first and last
// points coincide (same id, or within 1e-6 of the bounding-box diagonal) and every polygon cell
// is a closed curve; an open polyline is an error naming the cell and the gap. The curves are
// grouped onto planes by fitting (group_curves_by_plane.h) and labelsExplicit is false.
// Vertex and triangle-strip cells are ignored with a warning.
#ifndef tcr_cross_section_polydata_h
#define tcr_cross_section_polydata_h

#include "io/group_curves_by_plane.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace tcr
{

/// Array names of the polydata layout (see above); defined once here.
inline constexpr const char* kPlaneIdArray = "PlaneId";
inline constexpr const char* kLabelArray = "Label";
inline constexpr const char* kPlaneOriginArray = "PlaneOrigin";
inline constexpr const char* kPlaneNormalArray = "PlaneNormal";
inline constexpr const char* kLabelsExplicitArray = "LabelsExplicit";

/// The set as polydata in the layout above.
VTKTOPORECONLOGIC_EXPORT vtkSmartPointer<vtkPolyData> to_polydata(const CrossSectionSet& set);

/// Whether `polydata` carries our layout (a "PlaneId" cell array).
VTKTOPORECONLOGIC_EXPORT bool has_cross_section_arrays(vtkPolyData* polydata);

/// The closed curves of `polydata` (polylines and polygons, in cell order), without planes.
/// @param[in]  source  names the data in messages ("sections.vtp")
/// @param[out] curves  appended; each curve's name is "source, cell k"
VTKTOPORECONLOGIC_EXPORT bool polydata_curves(vtkPolyData* polydata, const std::string& source,
  std::vector<LooseCurve>& curves, std::string* error = nullptr,
  std::vector<std::string>* warnings = nullptr);

/// Polydata to a set (replaced on success). With our arrays, planes and labels come from them
/// (planes without "PlaneOrigin"/"PlaneNormal" are fitted to their curves); without them, the
/// curves are grouped by plane fit (labelsExplicit = false).
VTKTOPORECONLOGIC_EXPORT bool from_polydata(vtkPolyData* polydata, CrossSectionSet& set,
  std::string* error = nullptr, std::vector<std::string>* warnings = nullptr,
  const std::string& source = "polydata",
  const PlaneGroupingOptions& options = PlaneGroupingOptions());

/// Reads a .vtp (XML) or .vtk (legacy, polydata only: legacy_vtk_format.h) file. VTK's own
/// error messages are captured into `error` instead of going to the VTK output window. Returns
/// null on failure.
VTKTOPORECONLOGIC_EXPORT vtkSmartPointer<vtkPolyData> read_polydata_file(
  const std::string& path, std::string* error = nullptr);

/// Writes a .vtp (XML, binary appended, compressed) or .vtk (legacy binary) file, atomically.
VTKTOPORECONLOGIC_EXPORT bool write_polydata_file(
  vtkPolyData* polydata, const std::string& path, std::string* error = nullptr);

} // namespace tcr

#endif
