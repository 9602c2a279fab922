# The loadable module; configured only when Slicer_DIR is given (it needs Slicer's Qt
# libraries). The CLI module in CLI/ is configured from the top level whenever
# SlicerExecutionModel is found. Not written yet: see Docs/Slicer.md.
message(STATUS "TopoRecon: Slicer loadable module not built yet (placeholder)")
