// toporecon-helper: the child process the library runs what may crash in (Logic/core/tetgen_process.h):
// every cell's TetGen (one request on standard input, the mesh on standard output) and VTK's
// legacy reader on a user's .vtk file (--read-polydata FILE). Not meant to be run by hand.
#include "io/cross_section_polydata.h"
#include "core/tetgen_process.h"

#include <string>

int main(int argc, char** argv)
{
  if (argc == 3 && std::string(argv[1]) == "--read-polydata")
  {
    return tcr::polydata_reader_main(argv[2]);
  }
  return tcr::tetgen_helper_main();
}
