# The core library, TopoRecon::Logic: the VTK filters (vtk*.h/.cxx, one class a file) at the top,
# where a Slicer developer looks for them, and the plain C++ kernels in namespace tcr, one folder
# per stage of the paper, in the order the pipeline runs them. A file includes only its own
# stage and earlier ones (Testing/Layout checks it); Docs/Design.md maps the folders.
set(toporecon_stages core io validation arrangement exploration selection surfacing pipeline
  fixtures)
file(GLOB toporecon_vtk_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtk*.h")
set(toporecon_classes)
foreach(header IN LISTS toporecon_vtk_headers)
  get_filename_component(class "${header}" NAME_WE)
  if(NOT class MATCHES "Module$")
    list(APPEND toporecon_classes "${class}")
  endif()
endforeach()
# Globbed so that a new kernel is one new file pair; CONFIGURE_DEPENDS re-globs.
set(toporecon_kernel_sources)
set(toporecon_kernel_headers)
foreach(stage IN LISTS toporecon_stages)
  file(GLOB stage_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cxx")
  file(GLOB stage_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.h")
  list(APPEND toporecon_kernel_sources ${stage_sources})
  list(APPEND toporecon_kernel_headers ${stage_headers})
endforeach()

vtk_module_add_module(TopoRecon::Logic
  # Kernel headers keep their stage folder when installed ("exploration/cell_mesh.h").
  HEADER_DIRECTORIES
  CLASSES ${toporecon_classes}
  SOURCES ${toporecon_kernel_sources}
  # Kernel headers are plain C++ (Eigen, std::vector): installed, but not for the wrappers.
  NOWRAP_HEADERS ${toporecon_kernel_headers})
vtk_module_link(TopoRecon::Logic
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)

# CGAL (header-only, GPL parts compatible with our AGPL): exact-predicate geometry where it does
# the job better than hand-written code (self-intersection tests, 2D constrained triangulation).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE ON)
find_package(CGAL REQUIRED)
vtk_module_link(TopoRecon::Logic PRIVATE CGAL::CGAL)

# TetGen (Debian's libtet, built with TETLIBRARY so that errors throw instead of exit()): the
# per-cell tetrahedral meshes of the topology exploration (cell_mesh.cxx).
find_library(TETGEN_LIBRARY tet REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
vtk_module_link(TopoRecon::Logic PRIVATE ${TETGEN_LIBRARY})
vtk_module_include(TopoRecon::Logic PRIVATE ${TETGEN_INCLUDE_DIR})
vtk_module_definitions(TopoRecon::Logic PRIVATE TETLIBRARY)

# ITK (Debian's libinsighttoolkit5-dev), for the intensity volume formats only (volume_io.cxx:
# NRRD, NIfTI, MetaImage). Linked privately and its headers used in that one file; the IOs are
# created directly, so UseITK.cmake's factory registration is not needed.
find_package(ITK 5 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta)
vtk_module_link(TopoRecon::Logic PRIVATE ${ITK_LIBRARIES})
