// toporecon-helper: the child process the library runs what may crash in (Logic/core/tetgen_process.h):
// every cell's TetGen (one request on standard input, the mesh on standard output) and VTK's
// legacy reader on a user's .vtk file (--read-polydata LIBRARY FILE). Not meant to be run by
// hand.
//
// It is started once per cell, so it links TetGen alone (the TetGen runner's source is built
// into it): a start then costs about 4 ms instead of the 40 ms of loading the library's VTK,
// ITK and CGAL dependencies. The .vtk mode loads the library it was given at run time.
#include "core/tetgen_process.h"

#include <cstdio>
#include <string>

#include <dlfcn.h>

namespace
{
int read_polydata(const char* library, const char* path)
{
  void* handle = ::dlopen(library, RTLD_NOW | RTLD_LOCAL);
  using Entry = int (*)(const char*);
  Entry entry = handle ? reinterpret_cast<Entry>(::dlsym(handle, "tcr_polydata_reader_main")) : nullptr;
  if (!entry)
  {
    const char* why = ::dlerror();
    std::printf("error\nthe helper could not load the TopoRecon library %s (%s)", library,
      why ? why : "no reader in it");
    return 1;
  }
  return entry(path);
}
} // namespace

int main(int argc, char** argv)
{
  if (argc == 4 && std::string(argv[1]) == "--read-polydata")
  {
    return read_polydata(argv[2], argv[3]);
  }
  return tcr::tetgen_helper_main();
}
