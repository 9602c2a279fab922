# The loadable module TopoRecon: its logic (vtkSlicerTopoReconLogic, on Slicer's
# vtkSlicerModuleLogic) and its Qt module and widget, which need Slicer's Base and Qt libraries,
# so a full Slicer build (Slicer_DIR). The top level adds this directory only then; the CLI
# module in CLI/ is configured from the top level whenever SlicerExecutionModel is found.
# Written against Slicer's loadable module template and never configured here (Docs/Slicer.md).
if(NOT Slicer_DIR)
  message(STATUS "TopoRecon: the Slicer loadable module needs -DSlicer_DIR; skipped")
  return()
endif()
if(NOT TARGET qTopoReconWidgets)
  message(FATAL_ERROR "TopoRecon: the loadable module embeds the parameters panel (Widgets/, Qt5 Widgets), which was not configured")
endif()

set(MODULE_NAME TopoRecon)
set(MODULE_TITLE ${MODULE_NAME})
string(TOUPPER ${MODULE_NAME} MODULE_NAME_UPPER)

# The module logic. Its name is not the template's vtkSlicer${MODULE_NAME}ModuleLogic because
# that is the MRML-only library built in Logic/Slicer (the one that does the work, also built
# without Slicer); it must still match vtkSlicer*ModuleLogic, the pattern Slicer's
# qSlicerLoadableModule::setup imports Python-wrapped logics by. The source sits in Logic/Slicer
# beside the logic it delegates to, but only this file builds it.
set(_toporecon_logic_dir "${PROJECT_SOURCE_DIR}/Logic/Slicer")
SlicerMacroBuildModuleLogic(
  NAME vtkSlicer${MODULE_NAME}LoadableModuleLogic
  EXPORT_DIRECTIVE VTK_SLICER_${MODULE_NAME_UPPER}_LOADABLE_MODULE_LOGIC_EXPORT
  INCLUDE_DIRECTORIES "${_toporecon_logic_dir}"
  SRCS
    "${_toporecon_logic_dir}/vtkSlicerTopoReconLogic.cxx"
    "${_toporecon_logic_dir}/vtkSlicerTopoReconLogic.h"
  # No PUBLIC/PRIVATE keywords: the macro appends Slicer's libraries to this list and links
  # them with the plain target_link_libraries signature.
  TARGET_LIBRARIES vtkSlicerTopoReconModuleLogic vtkSlicerTopoReconModuleMRML)

set(MODULE_EXPORT_DIRECTIVE "Q_SLICER_QTMODULES_${MODULE_NAME_UPPER}_EXPORT")
set(MODULE_INCLUDE_DIRECTORIES "${_toporecon_logic_dir}")
set(MODULE_SRCS
  qSlicer${MODULE_NAME}Module.cxx
  qSlicer${MODULE_NAME}Module.h
  qSlicer${MODULE_NAME}ModuleWidget.cxx
  qSlicer${MODULE_NAME}ModuleWidget.h)
set(MODULE_MOC_SRCS
  qSlicer${MODULE_NAME}Module.h
  qSlicer${MODULE_NAME}ModuleWidget.h)
set(MODULE_UI_SRCS
  Resources/UI/qSlicer${MODULE_NAME}ModuleWidget.ui)
set(MODULE_TARGET_LIBRARIES
  vtkSlicer${MODULE_NAME}LoadableModuleLogic
  vtkSlicerTopoReconModuleLogic
  vtkSlicerTopoReconModuleMRML
  qTopoReconWidgets)

# Python: slicer.modules.toporecon is added by Slicer for every loadable module and its
# logic() is usable because the logic library above is VTK-wrapped by SlicerMacroBuildModuleLogic
# (this macro has no Python keyword of its own). No RESOURCES: no icon of our own yet.
slicerMacroBuildLoadableModule(
  NAME ${MODULE_NAME}
  TITLE ${MODULE_TITLE}
  EXPORT_DIRECTIVE ${MODULE_EXPORT_DIRECTIVE}
  INCLUDE_DIRECTORIES ${MODULE_INCLUDE_DIRECTORIES}
  SRCS ${MODULE_SRCS}
  MOC_SRCS ${MODULE_MOC_SRCS}
  UI_SRCS ${MODULE_UI_SRCS}
  TARGET_LIBRARIES ${MODULE_TARGET_LIBRARIES}
  WITH_GENERIC_TESTS)
