// `toporecon convert FILE... -o FILE`: read, validate with repair, write. The written set has
// its crossing points inserted and its orientation fixed, so it validates again unchanged.
#include "cli_args.h"
#include "cli_io.h"
#include "commands.h"

#include <iostream>

namespace toporecon
{

const char* const kConvertUsage =
  "usage: toporecon convert FILE... -o OUT [--plane-tolerance T] [--crossing-tolerance T]\n"
  "                        [--smooth-curves S]\n"
  "  Reads and merges cross-sections (.contour, .csl, .mrk.json, .vtp, .vtk), validates and\n"
  "  repairs them, and writes OUT (.contour or .vtp). Nothing is written when invalid.\n"
  "  --smooth-curves S as for inspect.\n";

int convert_command(const std::vector<std::string>& argv)
{
  const Args args(argv, { "output", "plane-tolerance", "crossing-tolerance", "smooth-curves" }, {});
  if (args.positional().empty())
  {
    throw UsageError("no input file");
  }
  const std::string output = args.require("output");
  tcr::CrossSectionSet set = read_input(args.positional());
  validate_or_throw(set, validation_options(args));
  write_output(set, output);
  return 0;
}

}
