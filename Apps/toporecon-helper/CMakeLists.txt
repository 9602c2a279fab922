# The TetGen child process (Logic/core/tetgen_process.h). It sits beside the command line tools, in
# the build tree's and the install's bin/, where the library looks for it (also ../bin from
# the library's folder); a Slicer package puts it beside the CLI module.
#
# Built from the TetGen runner's own source and linked with TetGen only (see main.cxx: it starts
# once per cell).
add_executable(toporecon-helper main.cxx "${PROJECT_SOURCE_DIR}/Logic/core/tetgen_process.cxx")
target_include_directories(toporecon-helper PRIVATE "${PROJECT_SOURCE_DIR}/Logic"
  "${PROJECT_BINARY_DIR}/Logic" "${TETGEN_INCLUDE_DIR}")
target_compile_definitions(toporecon-helper PRIVATE TETLIBRARY)
target_link_libraries(toporecon-helper PRIVATE "${TETGEN_LIBRARY}" ${CMAKE_DL_LIBS})
install(TARGETS toporecon-helper RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
