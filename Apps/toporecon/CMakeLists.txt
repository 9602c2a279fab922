# The command-line tool: one executable with subcommands (inspect, generate, convert, render;
# later reconstruct). Rendering is offscreen through VTK's OpenGL2 backend (run under xvfb-run).
file(GLOB toporecon_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
add_executable(toporecon ${toporecon_cli_sources})
target_link_libraries(toporecon PRIVATE TopoRecon::Logic nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage
  VTK::IOGeometry VTK::IOPLY VTK::FiltersGeometry)
# Registers the OpenGL2 render window factory so vtkRenderWindow::New() is not abstract.
vtk_module_autoinit(TARGETS toporecon MODULES VTK::RenderingOpenGL2)
# Every cell's TetGen runs in the helper (Logic/core/tetgen_process.h): built with the tool.
add_dependencies(toporecon toporecon-helper)
install(TARGETS toporecon RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
