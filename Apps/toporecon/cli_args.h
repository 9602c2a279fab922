// A small, strict command-line parser shared by the subcommands: `--name value` options,
// `--flag` booleans and positional arguments. Unknown options are errors, so a typo never
// silently falls back to a default.
#ifndef toporecon_cli_args_h
#define toporecon_cli_args_h

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace toporecon
{

/// Thrown for bad usage; main() prints it with the subcommand's usage and exits 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Thrown for bad input data (unreadable or invalid file); main() prints it and exits 2.
struct InputError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

class Args
{
public:
  /// `valued` lists options that take a value, `flags` those that do not (names without --).
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
    const std::set<std::string>& flags);

  const std::vector<std::string>& positional() const { return Positional; }
  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback = std::string()) const;
  double get_double(const std::string& name, double fallback) const;
  int get_int(const std::string& name, int fallback) const;
  /// The value of a required option; a UsageError names it when missing.
  std::string require(const std::string& name) const;

private:
  std::vector<std::string> Positional;
  std::map<std::string, std::string> Values;
  std::set<std::string> Flags;
};

}

#endif
