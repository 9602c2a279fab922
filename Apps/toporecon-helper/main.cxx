// toporecon-helper: the child process the library runs every cell's TetGen in
// (Logic/core/tetgen_process.h): one request on standard input, the mesh on standard output.
// Not meant to be run by hand.
//
// It is started once per cell, so it links TetGen alone (the TetGen runner's source is built
// into it): a start then costs about 4 ms instead of the 40 ms of loading the library's VTK,
// ITK and CGAL dependencies.
#include "core/tetgen_process.h"

int main()
{
  return tcr::tetgen_helper_main();
}
