# toporecon-gui: the parameters panel beside a VTK render window (QVTKOpenGLNativeWidget from
# Debian's libvtk9-qt-dev). Built when Qt5 and VTK's GUISupportQt are found.
set(CMAKE_AUTOMOC ON)
add_executable(toporecon-gui main.cxx TopoReconViewerWindow.h TopoReconViewerWindow.cxx)
add_dependencies(toporecon-gui toporecon-helper)
target_link_libraries(toporecon-gui PRIVATE TopoRecon::Logic qTopoReconWidgets Qt5::Widgets
  VTK::GUISupportQt VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonDataModel)
vtk_module_autoinit(TARGETS toporecon-gui MODULES VTK::RenderingOpenGL2)
install(TARGETS toporecon-gui RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
