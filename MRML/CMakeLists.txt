# Configured only when Slicer_DIR is given (see the top-level CMakeLists.txt). The parameter node
# arrives with the pipeline filter; until then this folder builds nothing.
message(STATUS "TopoRecon: MRML parameter node not built yet (placeholder)")
