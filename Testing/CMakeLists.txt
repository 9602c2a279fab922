# Unit, property and end-to-end tests (GoogleTest through CTest), and benchmarks.
find_package(GTest REQUIRED)
include(GoogleTest)

# The paper's examples live outside the repository (../shared/data/cyclegrouping); tests that
# need them skip when the folder is absent. TOPORECON_DATA_DIR overrides the location.
set(TOPORECON_PAPER_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/cyclegrouping"
  CACHE PATH "Folder with the paper's .contour examples")

# Per-test time limit; the sanitizer build (Utilities/setup.sh SANITIZE=1) raises it.
set(TOPORECON_TEST_TIMEOUT 300 CACHE STRING "Seconds each GoogleTest test may take")

# Each Testing/Cxx/Test*.cxx is one GoogleTest program named after its file.
file(GLOB toporecon_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/Test*.cxx")
foreach(source IN LISTS toporecon_test_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}" "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/test_support.cxx")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
  target_link_libraries(${name} PRIVATE TopoRecon::Logic GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy
    VTK::IOGeometry VTK::IOPLY)
  target_compile_definitions(${name} PRIVATE
    TOPORECON_PAPER_DATA_DIR="${TOPORECON_PAPER_DATA_DIR}"
    TOPORECON_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/Resources"
    TOPORECON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Data"
    TOPORECON_CLI="$<TARGET_FILE:toporecon>")
  add_dependencies(${name} toporecon)
  if(name STREQUAL "TestFuzzReplay")
    # The fuzz targets themselves, replayed (Testing/Fuzz/).
    target_sources(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/fuzz_targets.cxx")
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz")
    target_compile_definitions(${name} PRIVATE
      TOPORECON_TEST_FUZZ_FINDINGS="${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/findings")
  endif()
  set(test_properties TIMEOUT ${TOPORECON_TEST_TIMEOUT})
  if(name STREQUAL "TestFuzzReplay" AND
     "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELWITHDEBINFO}" MATCHES "-fsanitize=[a-z,]*address")
    # VTK's XML reader leaks on malformed .vtp files (Testing/Sanitizers/lsan.supp): its
    # libraries have no frame pointers, so only the slow unwinder sees the reader in the leak's
    # stack. Allocations over 1 GB fail as the libFuzzer campaign has them fail
    # (Docs/Reliability.md): VTK sizes a fuzzed connectivity by its offsets and ASan would
    # otherwise spend its time filling gigabytes that a Release build never touches.
    list(APPEND test_properties ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1:fast_unwind_on_malloc=0:max_allocation_size_mb=1024")
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES ${test_properties})
endforeach()

# Python: the wrapped filters from Debian's python3 (the package `toporecon` in the build tree).
if(TOPORECON_WRAP_PYTHON)
  add_test(NAME Python.Wrapping
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_python_wrapping.py")
  set(python_test_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/${TOPORECON_PYTHON_SITE}"
    "TOPORECON_EXAMPLES=${PROJECT_SOURCE_DIR}/Resources/Examples")
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}" MATCHES "-fsanitize=[a-z,]*address")
    # An uninstrumented python loading our instrumented module needs ASan's runtime first;
    # the interpreter's own allocations at exit are not leaks of ours.
    # (libstdc++ too, or ASan's exception interceptor finds no __cxa_throw to forward to).
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libstdc++.so
      OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime}:${cxx_runtime}"
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1")
  endif()
  set_tests_properties(Python.Wrapping PROPERTIES
    ENVIRONMENT "${python_test_environment}"
    TIMEOUT 120)
endif()

# The house rules of Logic/ (stage order, no include cycles, no function over 150 lines), and a
# made-up tree that breaks each rule once, so that the check cannot pass by finding nothing.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Layout.Logic COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Layout/check_logic_layout.py" "${PROJECT_SOURCE_DIR}/Logic")
  add_test(NAME Layout.CheckFindsEveryKindOfBreach COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Layout/check_logic_layout.py" --self-test)
endif()

add_subdirectory(Soak)
option(TOPORECON_FUZZ "libFuzzer programs of the fuzz targets (clang only)" OFF)
if(TOPORECON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TOPORECON_FUZZ needs clang (CXX=clang++)")
  endif()
  add_subdirectory(Fuzz)
endif()
add_subdirectory(Slicer)
add_subdirectory(Widgets)

if(TOPORECON_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
