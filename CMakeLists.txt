# TopoRecon: topology-constrained surface reconstruction from cross-sections.
# The core (Logic/) is a VTK module of our own so that its filters can be wrapped for Python
# later; the Slicer layers (MRML/, Module/) are only configured when Slicer_DIR is given.
cmake_minimum_required(VERSION 3.16)
project(TopoRecon VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# compile_commands.json for tools (clang-tidy, a single file's syntax check).
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# VTK modules must be shared so that one copy of each class exists across the wrappers and apps.
set(BUILD_SHARED_LIBS ON)
# vtk_module_build reads the install directories from GNUInstallDirs.
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(TOPORECON_BUILD_TESTING "Build the test suite" ON)
option(TOPORECON_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)

# All components in one call: Debian's VTK config finds the dependencies of a component (X11,
# GLEW for rendering) only when that component is asked for by the first find_package.
set(toporecon_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc
  IOCore IOLegacy IOXML IOGeometry IOPLY IOImage
  FiltersCore FiltersGeneral FiltersGeometry
  RenderingCore RenderingOpenGL2)
if(SlicerMRML_DIR)
  # Slicer's MRML libraries (the kit's SlicerMRMLConfig.cmake) ask for more of VTK, and for the
  # reason above they must be asked for here, in the first call.
  list(APPEND toporecon_vtk_components CommonMath CommonSystem CommonTransforms
    FiltersExtraction FiltersModeling FiltersSources FiltersHybrid FiltersFlowPaths
    ImagingCore ImagingMath ImagingStencil ImagingStatistics ImagingGeneral ImagingSources
    ImagingMorphological ImagingColor IOExport IOXMLParser IOSQL RenderingFreeType
    InteractionStyle zlib eigen)
endif()
# GUISupportQt (QVTKOpenGLNativeWidget, Debian's libvtk9-qt-dev) only for the desktop viewer.
find_package(VTK 9 REQUIRED COMPONENTS ${toporecon_vtk_components} OPTIONAL_COMPONENTS GUISupportQt)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Logic/vtk.module"
  REQUEST_MODULES TopoRecon::Logic
  PROVIDES_MODULES toporecon_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${toporecon_modules}
  INSTALL_EXPORT TopoReconModules
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/TopoRecon")

# Python: the filters wrapped as the package `toporecon` (import vtk first, or vtkmodules), for
# Slicer's console and plain python3 with Debian's python3-vtk9. Debian's own interpreter is used:
# a python3 earlier on PATH (pyenv) may not be able to import Debian's VTK.
option(TOPORECON_WRAP_PYTHON "Wrap the Logic filters for Python" ON)
if(TOPORECON_WRAP_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(TOPORECON_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
  vtk_module_wrap_python(
    MODULES ${toporecon_modules}
    TARGET TopoRecon::Python
    PYTHON_PACKAGE toporecon
    MODULE_DESTINATION "${TOPORECON_PYTHON_SITE}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TopoRecon"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  # The package's __init__.py imports the wrapped module so `import toporecon` is enough.
  file(WRITE "${CMAKE_BINARY_DIR}/${TOPORECON_PYTHON_SITE}/toporecon/__init__.py"
    "\"\"\"TopoRecon: topology-constrained reconstruction from cross-sections (VTK filters).\"\"\"\n"
    "import vtkmodules.vtkCommonExecutionModel  # noqa: F401  (base classes first)\n"
    "from toporecon.vtkTopoReconLogic import *  # noqa: F401,F403\n")
endif()

add_subdirectory(Apps/toporecon-helper)
add_subdirectory(Apps/toporecon)

# The Qt parameters panel (plain Qt5; Debian's qtbase5-dev).
find_package(Qt5 5.12 COMPONENTS Widgets Test)
if(Qt5Widgets_FOUND)
  add_subdirectory(Widgets)
  if(TARGET VTK::GUISupportQt)
    add_subdirectory(Apps/toporecon-gui)
  endif()
else()
  message(STATUS "TopoRecon: Qt5 not found, the parameters panel is skipped")
endif()

# A full Slicer build (Slicer_DIR) brings its macros (SlicerMacroBuildModuleMRML, the CLI
# defaults) and libraries through its use file; the build kit brings Slicer's MRML libraries.
# Only the kit path is built and tested here (Docs/Slicer.md).
if(Slicer_DIR)
  find_package(Slicer REQUIRED)
  include(${Slicer_USE_FILE})
elseif(SlicerMRML_DIR)
  find_package(SlicerMRML REQUIRED)
endif()
if(Slicer_DIR OR SlicerMRML_DIR)
  add_subdirectory(MRML)
  add_subdirectory(Logic/Slicer)
endif()

# The Slicer CLI module needs only SlicerExecutionModel: a full Slicer build (Slicer_DIR) or the
# kit in ../shared/slicer (SlicerExecutionModel_DIR; Utilities/setup.sh builds it when present).
if(Slicer_DIR OR SlicerExecutionModel_DIR)
  add_subdirectory(Module/CLI)
endif()

if(Slicer_DIR)
  # The loadable module (Slicer's Qt libraries); see Module/README.md.
  add_subdirectory(Module)
endif()

if(TOPORECON_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif()
