# The Slicer-side module logic that needs only MRML (vtkSlicerTopoReconReconstructionLogic): built
# with the Slicer build kit's MRML libraries or a full Slicer. The loadable module's own logic
# (on vtkSlicerModuleLogic, Slicer's Base libraries) delegates to it.
add_library(vtkSlicerTopoReconModuleLogic SHARED vtkSlicerTopoReconReconstructionLogic.cxx)
include(GenerateExportHeader)
generate_export_header(vtkSlicerTopoReconModuleLogic
  EXPORT_MACRO_NAME VTK_SLICER_TOPORECON_MODULE_LOGIC_EXPORT
  EXPORT_FILE_NAME vtkSlicerTopoReconModuleLogicExport.h)
target_include_directories(vtkSlicerTopoReconModuleLogic PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(vtkSlicerTopoReconModuleLogic
  PUBLIC vtkSlicerTopoReconModuleMRML MRMLLogic
  PRIVATE TopoRecon::Logic nlohmann_json::nlohmann_json)
