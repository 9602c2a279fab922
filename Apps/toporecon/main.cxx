// toporecon: the command-line face of the TopoRecon filters.
#include "cli_args.h"
#include "commands.h"

#include <vtkLogger.h>

#include <cstring>
#include <exception>
#include <iostream>

namespace
{
const char* const kUsage =
  "usage: toporecon COMMAND [ARGS]\n"
  "commands:\n"
  "  inspect FILE...            JSON summary of cross-sections and their validation\n"
  "  generate SHAPE --planes SPEC -o FILE\n"
  "                             slice a synthetic shape of known genus\n"
  "  convert FILE... -o FILE    validate, repair and write cross-sections (.contour, .vtp)\n"
  "  render FILE -o IMAGE.png   picture of curves or a surface (offscreen; use xvfb-run)\n"
  "  reconstruct CURVES... --genus G -o OUT\n"
  "                             closed surface of genus G through the curves\n"
  "run 'toporecon COMMAND --help' for a command's options\n";

struct Command
{
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const char* const* usage;
};

const Command kCommands[] = {
  { "inspect", toporecon::inspect_command, &toporecon::kInspectUsage },
  { "generate", toporecon::generate_command, &toporecon::kGenerateUsage },
  { "convert", toporecon::convert_command, &toporecon::kConvertUsage },
  { "render", toporecon::render_command, &toporecon::kRenderUsage },
  { "reconstruct", toporecon::reconstruct_command, &toporecon::kReconstructUsage },
};
}

int main(int argc, char* argv[])
{
  // VTK's readers report what our readers catch (and put into their error messages) and, from
  // objects nobody observes (a decompressor, an information key), also print it on standard
  // error as coloured log lines: the command line's messages are its own.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
  {
    (argc < 2 ? std::cerr : std::cout) << kUsage;
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : kCommands)
  {
    if (std::strcmp(argv[1], c.name) != 0)
    {
      continue;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    for (const std::string& a : args)
    {
      if (a == "--help" || a == "-h")
      {
        std::cout << *c.usage;
        return 0;
      }
    }
    try
    {
      return c.run(args);
    }
    catch (const toporecon::UsageError& e)
    {
      std::cerr << "toporecon " << c.name << ": " << e.what() << "\n" << *c.usage;
      return 2;
    }
    catch (const toporecon::InputError& e)
    {
      std::cerr << "toporecon " << c.name << ": " << e.what() << "\n";
      return 2;
    }
    catch (const std::exception& e)
    {
      std::cerr << "toporecon " << c.name << ": internal error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "toporecon: unknown command '" << argv[1] << "'\n" << kUsage;
  return 2;
}
