# The core library, TopoRecon::Logic. Every source in this folder belongs to it: VTK filters
# (vtk*.h/.cxx, one class a file) and the plain C++ kernels in namespace tcr (snake_case files).
# The lists are globbed so that a new kernel is one new file pair; CONFIGURE_DEPENDS re-globs.
file(GLOB toporecon_vtk_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtk*.h")
set(toporecon_classes)
foreach(header IN LISTS toporecon_vtk_headers)
  get_filename_component(class "${header}" NAME_WE)
  if(NOT class MATCHES "Module$")
    list(APPEND toporecon_classes "${class}")
  endif()
endforeach()
file(GLOB toporecon_kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/[a-z]*.cxx")
list(FILTER toporecon_kernel_sources EXCLUDE REGEX "/vtk[^/]*\\.cxx$")
file(GLOB toporecon_kernel_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/[a-z]*.h")
list(FILTER toporecon_kernel_headers EXCLUDE REGEX "/vtk[^/]*\\.h$")

vtk_module_add_module(TopoRecon::Logic
  CLASSES ${toporecon_classes}
  SOURCES ${toporecon_kernel_sources}
  # Kernel headers are plain C++ (Eigen, std::vector): installed, but not for the wrappers.
  NOWRAP_HEADERS ${toporecon_kernel_headers})
vtk_module_link(TopoRecon::Logic
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
