# The module's MRML library (parameter node), on Slicer's MRMLCore and Markups MRML. Configured
# from the top level with a full Slicer (Slicer_DIR) or with the Slicer build kit's MRML
# libraries (SlicerMRML_DIR, found at the top level).
set(sources vtkMRMLTopoReconParametersNode.cxx)
if(Slicer_DIR)
  SlicerMacroBuildModuleMRML(
    NAME vtkSlicerTopoReconModuleMRML
    EXPORT_DIRECTIVE VTK_SLICER_TOPORECON_MODULE_MRML_EXPORT
    INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
    SRCS ${sources}
    TARGET_LIBRARIES vtkSlicerMarkupsModuleMRML)
else()
  add_library(vtkSlicerTopoReconModuleMRML SHARED ${sources})
  include(GenerateExportHeader)
  generate_export_header(vtkSlicerTopoReconModuleMRML
    EXPORT_MACRO_NAME VTK_SLICER_TOPORECON_MODULE_MRML_EXPORT
    EXPORT_FILE_NAME vtkSlicerTopoReconModuleMRMLExport.h)
  target_include_directories(vtkSlicerTopoReconModuleMRML PUBLIC
    "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries(vtkSlicerTopoReconModuleMRML PUBLIC MRMLCore vtkSlicerMarkupsModuleMRML)
endif()
