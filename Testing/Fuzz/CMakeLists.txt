# libFuzzer programs, one per fuzz target (Docs/Reliability.md). Only with clang and
# -DTOPORECON_FUZZ=ON, in a build whose C++ flags instrument the library too; the full
# configure, build and run commands are in Docs/Reliability.md. Debian's ITK 5.2 headers stop
# clang ("Unsupported compiler"): that build force-includes itk_clang_compiler_detection.h.
# The ordinary suite replays the same targets (Testing/Cxx/TestFuzzReplay.cxx).
foreach(target Contour Csl Markups Vtp Vtk Arrangement)
  set(name "Fuzz${target}")
  add_executable(${name} FuzzTarget.cxx fuzz_targets.cxx)
  target_compile_definitions(${name} PRIVATE TOPORECON_FUZZ_TARGET=${target})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE TopoRecon::Logic)
endforeach()
