# The TetGen child process (Logic/core/tetgen_process.h). It sits beside the command line tools, in
# the build tree's and the install's bin/, where the library looks for it (also ../bin from
# the library's folder); a Slicer package puts it beside the CLI module.
add_executable(toporecon-helper main.cxx)
target_link_libraries(toporecon-helper PRIVATE TopoRecon::Logic)
install(TARGETS toporecon-helper RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
