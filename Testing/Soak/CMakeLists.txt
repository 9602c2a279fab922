# The randomized soak test (SoakReconstruction.cxx): a short fixed-seed run is part of the test
# suite; longer runs (--cases 500) are made by hand and reported in Docs/Robustness.md.
add_executable(SoakReconstruction SoakReconstruction.cxx)
target_link_libraries(SoakReconstruction PRIVATE TopoRecon::Logic VTK::CommonCore
  VTK::CommonDataModel VTK::IOXML)
add_dependencies(SoakReconstruction toporecon)
add_test(NAME Soak.FixedSeed
  COMMAND SoakReconstruction --toporecon "$<TARGET_FILE:toporecon>"
    --out "${CMAKE_CURRENT_BINARY_DIR}/soak-fixed-seed" --cases 8 --seed 1
    --min-resolution 0.004 --threads-check 4 --timeout 300)
set_tests_properties(Soak.FixedSeed PROPERTIES TIMEOUT 1200)
