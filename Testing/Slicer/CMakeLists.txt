# Slicer-side tests, against real Slicer libraries (../shared/slicer's kit, or a full Slicer):
# the CLI module's when it is built (SlicerExecutionModel found), the scene tests when Slicer's
# MRML libraries are (SlicerMRML_DIR from the kit, or Slicer_DIR).
if(TARGET TopoReconCLI)
  find_package(SlicerExecutionModel REQUIRED)
  include(${SlicerExecutionModel_USE_FILE})
  add_executable(TestTopoReconCLIDescription TestTopoReconCLIDescription.cxx)
  target_include_directories(TestTopoReconCLIDescription PRIVATE ${ModuleDescriptionParser_INCLUDE_DIRS})
  target_link_libraries(TestTopoReconCLIDescription PRIVATE ModuleDescriptionParser
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(TestTopoReconCLIDescription PRIVATE
    TOPORECON_SLICER_CLI="$<TARGET_FILE:TopoReconCLI>")
  add_dependencies(TestTopoReconCLIDescription TopoReconCLI)
  gtest_discover_tests(TestTopoReconCLIDescription DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
else()
  message(STATUS "TopoRecon: Slicer CLI tests skipped (no SlicerExecutionModel_DIR or Slicer_DIR)")
endif()

if(NOT TARGET vtkSlicerTopoReconModuleMRML)
  message(STATUS "TopoRecon: Slicer scene tests skipped (no SlicerMRML_DIR or Slicer_DIR)")
  return()
endif()
if(TARGET TopoReconCLI)
  add_executable(TestTopoReconCLIModule TestTopoReconCLIModule.cxx)
  target_include_directories(TestTopoReconCLIModule PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
  target_link_libraries(TestTopoReconCLIModule PRIVATE TopoRecon::Logic vtkSlicerMarkupsModuleMRML
    MRMLCore MRMLLogic ITKFactoryRegistration GTest::gtest GTest::gtest_main VTK::IOLegacy)
  target_compile_definitions(TestTopoReconCLIModule PRIVATE
    TOPORECON_SLICER_CLI="$<TARGET_FILE:TopoReconCLI>"
    TOPORECON_CLI="$<TARGET_FILE:toporecon>")
  add_dependencies(TestTopoReconCLIModule TopoReconCLI toporecon)
  gtest_discover_tests(TestTopoReconCLIModule DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${TOPORECON_TEST_TIMEOUT})
endif()

add_executable(TestTopoReconParametersNode TestTopoReconParametersNode.cxx)
target_link_libraries(TestTopoReconParametersNode PRIVATE vtkSlicerTopoReconModuleMRML
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(TestTopoReconParametersNode DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

add_executable(TestTopoReconReconstructionLogic TestTopoReconReconstructionLogic.cxx)
add_dependencies(TestTopoReconReconstructionLogic toporecon-helper)
target_link_libraries(TestTopoReconReconstructionLogic PRIVATE vtkSlicerTopoReconModuleLogic
  TopoRecon::Logic vtkSlicerMarkupsModuleMRML MRMLLogic GTest::gtest GTest::gtest_main VTK::IOLegacy
  VTK::FiltersCore)
target_compile_definitions(TestTopoReconReconstructionLogic PRIVATE
  TOPORECON_CLI="$<TARGET_FILE:toporecon>"
  TOPORECON_PAPER_DATA_DIR="${TOPORECON_PAPER_DATA_DIR}")
add_dependencies(TestTopoReconReconstructionLogic toporecon)
gtest_discover_tests(TestTopoReconReconstructionLogic DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${TOPORECON_TEST_TIMEOUT})
