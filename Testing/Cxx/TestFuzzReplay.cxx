// The fuzz targets (Testing/Fuzz/fuzz_targets.h) replayed deterministically in the ordinary
// suite: every target over its seeds (small valid files from our writers, hostile ones with
// billions of declared points, deep nesting, non-numbers) and a fixed number of mutations of
// each. Passing means no crash, no uncaught exception and (under SANITIZE=1) no sanitizer
// report; the valid seeds must still be read, so the replay reaches past the parsers.
#include "fuzz_targets.h"

#include "io/cross_section_io.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <chrono>


namespace
{
class FuzzReplay : public ::testing::TestWithParam<tcr_fuzz::Target>
{
};
} // namespace

TEST_P(FuzzReplay, EveryInputReturnsAndTheValidSeedsAreRead)
{
  const tcr_fuzz::Target target = GetParam();
  const std::string folder = tcr_test::temporary_folder();
  const std::vector<std::string> seeds = tcr_fuzz::seeds(target, folder);
  ASSERT_GE(seeds.size(), 4u);
  // The first three seeds are valid files written by our writers.
  for (std::size_t s = 0; s < 3; ++s)
  {
    const std::string path =
      tcr_test::write_text(folder + "/check" + tcr_fuzz::extension(target), seeds[s]);
    tcr::CrossSectionSet set;
    std::string error;
    EXPECT_TRUE(tcr::read_cross_sections({ path }, set, &error)) << "seed " << s << ": " << error;
  }
  // The arrangement's inputs take longest (validation, repair and the arrangement each).
  const int mutations = target == tcr_fuzz::Target::Arrangement ? 60 : 250;
  int runs = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < seeds.size(); ++s)
  {
    const std::string& seed = seeds[s];
    tcr_fuzz::run(target, reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size(), folder);
    std::string input = seed;
    for (int m = 0; m < mutations; ++m)
    {
      // Half the mutations start again from the seed, half build on the last one.
      input = tcr_fuzz::mutate(m % 2 == 0 ? seed : input, 1000003ull * s + static_cast<std::uint64_t>(m));
      SCOPED_TRACE("seed " + std::to_string(s) + ", mutation " + std::to_string(m));
      tcr_fuzz::run(target, reinterpret_cast<const std::uint8_t*>(input.data()), input.size(), folder);
      ++runs;
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("runs", runs);
  std::printf("%s: %d mutated inputs in %.2f s\n", tcr_fuzz::name(target), runs, seconds);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(tcr_fuzz::all_targets()),
  [](const auto& info) { return std::string(tcr_fuzz::name(info.param)); });

namespace
{
// Reads a finding (Testing/Fuzz/findings) and returns the error; the read must fail.
std::string refusal_of(const std::string& name)
{
  const std::string path = std::string(TOPORECON_TEST_FUZZ_FINDINGS) + "/" + name;
  tcr::CrossSectionSet set;
  std::string error;
  EXPECT_FALSE(tcr::read_cross_sections({ path }, set, &error)) << name;
  return error;
}

// refusal_of for the findings that took gigabytes: the process's peak resident size may not
// grow by more than 256 MB while the file is read.
std::string refusal_in_bounded_memory(const std::string& name)
{
  const double before = tcr_test::peak_resident_megabytes();
  const std::string error = refusal_of(name);
  EXPECT_LT(tcr_test::peak_resident_megabytes() - before, 256.0) << name;
  return error;
}
} // namespace

TEST(FuzzFindings, AFieldArrayWithoutTuplesIsRefusedWithoutGigabytes)
{
  // libFuzzer's out-of-memory input (Testing/Fuzz/findings): VTK 9.1 allocated 2.3 GB for this
  // 5 kB .vtp, whose PlaneNormal field array lacks NumberOfTuples. Now refused before VTK reads.
  const std::string error = refusal_of("vtp-field-array-without-tuples.vtp");
  EXPECT_NE(error.find("a field-data array without NumberOfTuples"), std::string::npos) << error;
}

TEST(FuzzFindings, ABillionDeclaredPointsAreRefusedBeforeVtkAllocates)
{
  // libFuzzer's out-of-memory input (Testing/Fuzz/findings, the replay's own hostile seed):
  // VTK 9.1 allocated 12 GB for the 10^9 points this 229-byte .vtp declares. Now refused
  // before VTK reads it: no file holds more values than 8 a byte times its compression ratio.
  const std::string error = refusal_of("vtp-billion-points-declared.vtp");
  EXPECT_NE(error.find("a piece whose NumberOfPoints (1000000000) is more than a file of 229 "
                       "bytes can hold"),
    std::string::npos)
    << error;
}

TEST(FuzzFindings, AnArrayWithAnOffsetIsCheckedAsAppendedWhateverItsFormat)
{
  // libFuzzer's out-of-memory input (Testing/Fuzz/findings): in this 4 kB .vtp a mutation
  // turned format="appended" into formata="ppended". The appended-data check passed the array
  // over, but VTK 9.1 reads any array with an offset from the appended data and took its bytes
  // for a header of 3.9 * 10^9 blocks (15.6 GB in a Release build, 88 s). Now its header is
  // checked like the others'. The bound is on memory, not time: the process's peak resident
  // size may not grow by more than 256 MB (the old read filled gigabytes).
  const std::string error = refusal_in_bounded_memory("vtp-offset-without-appended-format.vtp");
  EXPECT_NE(error.find("an appended array's compression header is corrupt"), std::string::npos)
    << error;
}

TEST(FuzzFindings, AFieldDataElementOfAnyNameIsCheckedAsAnArray)
{
  // libFuzzer's SIGSEGV (minimised by hand to Testing/Fuzz/findings): VTK 9.1 takes every
  // element inside FieldData for an array whatever its name, and dereferences the null array
  // it makes for one without a type (vtkXMLReader::ReadXMLInformation). The check passed over
  // "<DataArryta>"; now it checks every element there, and in PointData, CellData, Points and
  // the cell sections.
  const std::string error = refusal_of("vtp-field-element-misnamed-without-type.vtp");
  EXPECT_NE(error.find("a data array without a type (<DataArryta> in <FieldData>)"),
    std::string::npos)
    << error;
}

TEST(FuzzFindings, CellOffsetsBeyondTheConnectivityAreAnError)
{
  // libFuzzer's two inputs on which VTK 9.1's ReadCellArray sizes the connectivity by the
  // offsets' last value (3 * 10^18 bytes, and 2.3 GB): open, VTK's. A Release build fails the
  // first allocation and never touches the second; either way the read must end in an error.
  for (const char* name : { "vtp-offsets-impossible-vtk-allocation.vtp",
         "vtp-offsets-beyond-connectivity-vtk-allocation.vtp" })
  {
    EXPECT_FALSE(refusal_of(name).empty()) << name;
  }
}

TEST(FuzzFindings, APlaneIdFarBeyondTheCurvesIsAnErrorWithoutGigabytes)
{
  // libFuzzer's out-of-memory input on the .vtk target (minimised by hand to
  // Testing/Fuzz/findings): a curve whose PlaneId is 5 * 10^8 in a file without PlaneOrigin
  // made from_polydata allocate a point list for every plane up to it (12 GB) before it found
  // plane 0 without curves. Any format with our arrays reached it.
  const std::string error = refusal_in_bounded_memory("vtk-plane-id-far-beyond-the-curves.vtk");
  EXPECT_NE(error.find("plane 0 has no curves"), std::string::npos) << error;
}

TEST(FuzzFindings, ACompressedHeaderOfNoBlocksButAPartialOneIsAnError)
{
  // libFuzzer's SIGSEGV on the .vtp target (Testing/Fuzz/findings): an offset changed from 0 to
  // 1 made the first array's header read as 0 blocks with a partial last block of 184 MB; VTK
  // 9.1 then reads the sizes of blocks that do not exist (vtkXMLDataParser::ReadBlock), in a
  // Release build too. The same header in an inline base64 array (made by hand from the
  // bundled sphere's base64 .vtp) crashed it the same way and was not checked at all.
  EXPECT_NE(refusal_of("vtp-appended-no-blocks-but-a-partial-one.vtp")
              .find("an appended array's compression header is corrupt"),
    std::string::npos);
  EXPECT_NE(refusal_of("vtp-inline-no-blocks-but-a-partial-one.vtp")
              .find("an inline binary array's compression header is corrupt"),
    std::string::npos);
}

TEST(FuzzFindings, AppendedDataStartsWhereVtkStartsIt)
{
  // libFuzzer's out-of-memory input on the .vtp target (Testing/Fuzz/findings): bytes inserted
  // before the '_' that opens the appended data. VTK 9.1 then starts the data at them and read
  // a header of 3.2 * 10^9 blocks (12.6 GB and 52 s in a Release build), while this check
  // looked for the '_' and read the real, sound headers. It now starts where VTK starts.
  const std::string error = refusal_in_bounded_memory("vtp-bytes-before-the-appended-underscore.vtp");
  EXPECT_NE(error.find("an appended array's compression header is corrupt"), std::string::npos)
    << error;
}

TEST(FuzzFindings, TwoCellDataArraysOfOneNameAreAnError)
{
  // libFuzzer's SIGSEGV on the .vtp target, in a Release build too (Testing/Fuzz/findings): a
  // mutation left CellData with two arrays named "Label", and VTK 9.1 dereferences a null array
  // for the second (vtkXMLPolyDataReader::ReadArrayForCells).
  EXPECT_NE(refusal_of("vtp-two-cell-arrays-of-one-name.vtp").find("two cell-data arrays named 'Label'"),
    std::string::npos);
}
