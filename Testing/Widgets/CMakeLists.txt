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
  set(viewer_properties TIMEOUT 120)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" viewer_build_type)
  if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${viewer_build_type}}" MATCHES "-fsanitize=[a-z,]*address")
    # The viewer draws through X and Mesa's GL driver, which leaks 112 bytes and is unloaded
    # before LeakSanitizer looks, so the leak has no module a suppression could name: leak
    # detection is off for the viewer (ASan's and UBSan's errors stay fatal); the library's
    # leaks are checked by every other test.
    set(viewer_properties TIMEOUT 1800 ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1")
  endif()
  gtest_discover_tests(TestViewerScreenshot DISCOVERY_TIMEOUT 60 PROPERTIES ${viewer_properties})
endif()
