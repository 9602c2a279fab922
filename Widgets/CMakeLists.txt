# The parameters panel, plain Qt5 (Designer .ui): used by the Slicer module widget and the
# desktop viewer. Built when Qt5 Widgets is found.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON)
add_library(qTopoReconWidgets SHARED
  qTopoReconParametersWidget.h qTopoReconParametersWidget.cxx qTopoReconParametersWidget.ui)
include(GenerateExportHeader)
generate_export_header(qTopoReconWidgets
  EXPORT_MACRO_NAME QTOPORECON_WIDGETS_EXPORT
  EXPORT_FILE_NAME qTopoReconWidgetsExport.h)
target_include_directories(qTopoReconWidgets PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(qTopoReconWidgets PUBLIC Qt5::Widgets)
