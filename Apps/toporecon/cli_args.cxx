#include "cli_args.h"

#include <cmath>
#include <cstdlib>

namespace toporecon
{

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
  const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < argv.size(); ++i)
  {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string name = a.substr(2), value;
      const std::size_t eq = name.find('=');
      const bool inlineValue = eq != std::string::npos;
      if (inlineValue)
      {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (flags.count(name) && !inlineValue)
      {
        Flags.insert(name);
        continue;
      }
      if (!valued.count(name))
      {
        throw UsageError("unknown option --" + name);
      }
      if (!inlineValue)
      {
        if (i + 1 >= argv.size())
        {
          throw UsageError("option --" + name + " needs a value");
        }
        value = argv[++i];
      }
      Values[name] = value;
    }
    else if (a == "-o")
    {
      if (!valued.count("output"))
      {
        throw UsageError("this command writes no output file (-o)");
      }
      if (i + 1 >= argv.size())
      {
        throw UsageError("option -o needs a file name");
      }
      Values["output"] = argv[++i];
    }
    else
    {
      Positional.push_back(a);
    }
  }
}

bool Args::has(const std::string& name) const
{
  return Values.count(name) || Flags.count(name);
}

std::string Args::get(const std::string& name, const std::string& fallback) const
{
  const auto it = Values.find(name);
  return it == Values.end() ? fallback : it->second;
}

std::string Args::require(const std::string& name) const
{
  const auto it = Values.find(name);
  if (it == Values.end())
  {
    throw UsageError(name == "output" ? "an output file is required (-o FILE)"
                                      : "option --" + name + " is required");
  }
  return it->second;
}

double Args::get_double(const std::string& name, double fallback) const
{
  const auto it = Values.find(name);
  if (it == Values.end())
  {
    return fallback;
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v))
  {
    throw UsageError("option --" + name + " needs a number, not '" + it->second + "'");
  }
  return v;
}

int Args::get_int(const std::string& name, int fallback) const
{
  const double v = get_double(name, fallback);
  if (v != std::floor(v) || std::abs(v) > 1e9)
  {
    throw UsageError("option --" + name + " needs a whole number");
  }
  return static_cast<int>(v);
}

}
