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
