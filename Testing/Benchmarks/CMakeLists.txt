# Speed is measured here, never asserted in a test. Each Benchmark*.cxx is one Google Benchmark
# program; run them from the build tree (bin/Benchmark...) and report figures in Docs/.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks are not built")
  return()
endif()
file(GLOB toporecon_benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmark*.cxx")
foreach(source IN LISTS toporecon_benchmark_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  add_dependencies(${name} toporecon-helper)
  target_link_libraries(${name} PRIVATE TopoRecon::Logic benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    TOPORECON_PAPER_DATA_DIR="${TOPORECON_PAPER_DATA_DIR}")
endforeach()
