// The fuzz targets (Docs/Reliability.md): each reader as a user reaches it, and validation +
// arrangement on what the .contour reader accepts. One function runs one input; any input must
// return normally (a crash, a hang or a sanitizer report is the finding). Shared by the
// libFuzzer programs (FuzzTarget.cxx, clang builds with TOPORECON_FUZZ=ON) and the replay test
// of the ordinary suite (Testing/Cxx/TestFuzzReplay.cxx), so CI keeps the property without a
// fuzzer.
#ifndef toporecon_fuzz_targets_h
#define toporecon_fuzz_targets_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tcr_fuzz
{
enum class Target
{
  Contour,    // .contour (the paper's format)
  Csl,        // .csl (with holes and labels)
  Markups,    // Slicer .mrk.json
  Vtp,        // VTK XML polydata
  Vtk,        // VTK legacy polydata
  Arrangement // .contour, then validation with repair and the arrangement (small sets)
};

std::vector<Target> all_targets();
const char* name(Target target);
const char* extension(Target target); // of the files the target reads: ".contour", ".vtp", ...

/// Runs `target` on one input. The readers take it as a file with the target's extension in
/// `scratchFolder` (the path every user takes: read_cross_sections).
void run(Target target, const std::uint8_t* data, std::size_t size, const std::string& scratchFolder);

/// Seed inputs: small valid files of the target's format (written by our writers) and hostile
/// ones (huge declared counts, deep nesting, non-numbers).
std::vector<std::string> seeds(Target target, const std::string& scratchFolder);

/// Deterministic mutation of `input` (byte changes, insertions from a dictionary of the text
/// formats' tokens, deletions, truncation, duplication), from `seed`.
std::string mutate(const std::string& input, std::uint64_t seed);
} // namespace tcr_fuzz

#endif
