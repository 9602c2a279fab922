# The Slicer CLI module TopoReconCLI (SlicerExecutionModel's GenerateCLP turns TopoReconCLI.xml
# into the argument parser and the --xml description Slicer reads). Configured with a full
# Slicer build (Slicer_DIR) or with SlicerExecutionModel alone (../shared/slicer's kit).
find_package(SlicerExecutionModel REQUIRED)
include(${SlicerExecutionModel_USE_FILE})

set(_toporecon_cli_dirs)
if(NOT Slicer_DIR)
  # Outside a Slicer extension build: beside the toporecon tool. Inside one, Slicer's defaults
  # put it where Slicer looks for CLI modules.
  set(_toporecon_cli_dirs
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
    ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_ARCHIVE_OUTPUT_DIRECTORY}"
    INSTALL_RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    INSTALL_LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endif()
SEMMacroBuildCLI(
  NAME TopoReconCLI
  TARGET_LIBRARIES TopoRecon::Logic
  ${_toporecon_cli_dirs})
# Its cells' TetGen runs in the helper (Logic/core/tetgen_process.h).
add_dependencies(TopoReconCLI toporecon-helper)
