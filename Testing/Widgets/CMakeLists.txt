# The Qt panel's tests (QtTest), offscreen: no display needed.
if(NOT TARGET qTopoReconWidgets)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_executable(TestTopoReconParametersWidget TestTopoReconParametersWidget.cxx)
target_link_libraries(TestTopoReconParametersWidget PRIVATE qTopoReconWidgets Qt5::Test)
add_test(NAME Widgets.ParametersWidget COMMAND TestTopoReconParametersWidget
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(Widgets.ParametersWidget PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 60)

if(TARGET toporecon-gui)
  add_executable(TestViewerScreenshot TestViewerScreenshot.cxx)
  target_link_libraries(TestViewerScreenshot PRIVATE VTK::IOImage VTK::CommonDataModel
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(TestViewerScreenshot PRIVATE
    TOPORECON_GUI="$<TARGET_FILE:toporecon-gui>"
    TOPORECON_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/Resources")
  add_dependencies(TestViewerScreenshot toporecon-gui)
  gtest_discover_tests(TestViewerScreenshot DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
