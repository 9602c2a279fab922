// The subcommands of `toporecon`. Each takes the arguments after its name and returns the exit
// code: 0 done, 2 bad input or usage (message on stderr), 1 internal failure.
#ifndef toporecon_commands_h
#define toporecon_commands_h

#include <string>
#include <vector>

namespace toporecon
{
int inspect_command(const std::vector<std::string>& args);
int generate_command(const std::vector<std::string>& args);
int convert_command(const std::vector<std::string>& args);
int render_command(const std::vector<std::string>& args);
int reconstruct_command(const std::vector<std::string>& args);

extern const char* const kInspectUsage;
extern const char* const kGenerateUsage;
extern const char* const kConvertUsage;
extern const char* const kRenderUsage;
extern const char* const kReconstructUsage;
}

#endif
