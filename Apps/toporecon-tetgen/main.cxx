// toporecon-tetgen: the child process every cell's TetGen runs in (Logic/tetgen_process.h).
// Started by the library with posix_spawn, one request on standard input, the mesh on standard
// output; not meant to be run by hand.
#include "tetgen_process.h"

int main()
{
  return tcr::tetgen_helper_main();
}
