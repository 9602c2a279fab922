/**
 * @class   vtkCrossSectionArrangement
 * @brief   cells, faces, arcs and loops of planar cross-section curves (paper Sec. 3, 5)
 *
 * The input (port 0) is the section curves as vtkPolyData in the data model's layout
 * (cross_section_polydata.h: closed polylines with cell data "PlaneId", "Label", field data
 * "PlaneOrigin"/"PlaneNormal"; polydata without them is grouped onto planes by fitting). The
 * filter
 *  1. validates and repairs the curves (tcr::validate_cross_sections): every crossing point of
 *     two planes' curves becomes an exact shared vertex; errors stop the filter;
 *  2. cuts a box around the curves (margin `Margin` x diagonal on every side, outside
 *     everywhere) by every plane into convex cells (tcr::build_plane_arrangement);
 *  3. cuts the curves into arcs at the crossing points, puts each arc on its face, and builds the
 *     loops of every cell and the inside/outside regions of every face
 *     (tcr::build_curve_arrangement).
 * The complete result is a plain C++ structure, GetArrangement(), for the later stages (face
 * triangulation, exploration, selection: tcr::to_selection_problem).
 *
 * The output polydata is for viewing and checking:
 * - points: the arrangement's vertices, then the arcs' points;
 * - polygons: one per face of the arrangement (each shared face once), counter-clockwise about
 *   its plane's normal;
 * - lines: one polyline per arc, in its curve's direction (closed arcs repeat the first point);
 * - cell data (vtkIntArray): "CellId0" the cell on the negative side of the face's plane,
 *   "CellId1" the cell on its positive side (-1 on the box); "PlaneId" the input plane, or
 *   -1..-6 for the box sides x min, x max, y min, y max, z min, z max; "FaceId" (for an arc, its
 *   face); "ArcId" (-1 for faces); "CurveId" (-1 for faces); "Label": for a face 1 when all of it
 *   is inside, 0 when all outside, -1 when arcs cut it into regions of both labels; for an arc,
 *   its curve's label;
 * - field data: "CellVolume" (vtkDoubleArray, one tuple per arrangement cell).
 *
 * @warning Face triangulations are not built here (the next stage does it from each face's
 * polygon and its arcs, see Docs/Arrangement.md).
 * @sa tcr::build_arrangement tcr::validate_cross_sections
 */
#ifndef vtkCrossSectionArrangement_h
#define vtkCrossSectionArrangement_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkTopoReconLogicModule.h"

#include <memory>
#include <string>

namespace tcr
{
struct Arrangement;
}

class VTKTOPORECONLOGIC_EXPORT vtkCrossSectionArrangement : public vtkPolyDataAlgorithm
{
public:
  ///@{
  static vtkCrossSectionArrangement* New();
  vtkTypeMacro(vtkCrossSectionArrangement, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  /// Names of the output arrays.
  static constexpr const char* CellId0ArrayName = "CellId0";
  static constexpr const char* CellId1ArrayName = "CellId1";
  static constexpr const char* PlaneIdArrayName = "PlaneId";
  static constexpr const char* FaceIdArrayName = "FaceId";
  static constexpr const char* ArcIdArrayName = "ArcId";
  static constexpr const char* CurveIdArrayName = "CurveId";
  static constexpr const char* LabelArrayName = "Label";
  static constexpr const char* CellVolumeArrayName = "CellVolume";

  ///@{
  /**
   * Margin of the bounding box on every side, relative to the curves' bounding-box diagonal.
   * Default 0.05; clamped to [0.001, 10].
   */
  vtkSetClampMacro(Margin, double, 0.001, 10.0);
  vtkGetMacro(Margin, double);
  ///@}

  ///@{
  /**
   * ON-plane tolerance of the sign tests, relative to the box diagonal: a vertex this close to
   * a plane is never split off it. Default 1e-9; clamped to [1e-14, 1e-5].
   */
  vtkSetClampMacro(Tolerance, double, 1e-14, 1e-5);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * How far two crossing planes' curves may disagree on their common line before validation
   * refuses them, relative to the diagonal (tcr::ValidationOptions::crossingTolerance).
   * Default 0.02; clamped to [0, 0.5].
   */
  vtkSetClampMacro(CrossingTolerance, double, 0.0, 0.5);
  vtkGetMacro(CrossingTolerance, double);
  ///@}

  /// The arrangement of the last successful update; null before, or after a failure.
  const tcr::Arrangement* GetArrangement() const;

  /// The message of the last failure ("" after a success).
  const std::string& GetLastError() const { return this->LastError; }

protected:
  vtkCrossSectionArrangement();
  ~vtkCrossSectionArrangement() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Margin = 0.05;
  double Tolerance = 1e-9;
  double CrossingTolerance = 0.02;
  std::unique_ptr<tcr::Arrangement> Result;
  std::string LastError;

private:
  vtkCrossSectionArrangement(const vtkCrossSectionArrangement&) = delete;
  void operator=(const vtkCrossSectionArrangement&) = delete;
};

#endif
