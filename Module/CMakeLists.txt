# Configured only when Slicer_DIR is given. The module arrives with the pipeline filter; until
# then this folder builds nothing.
message(STATUS "TopoRecon: Slicer module not built yet (placeholder)")
