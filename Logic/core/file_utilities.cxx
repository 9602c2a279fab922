// File helpers; see file_utilities.h.
#include "core/file_utilities.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace fs = std::filesystem;

namespace tcr
{

bool read_file_to_string(const std::string& path, std::string& text, std::string* error)
{
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    if (error)
    {
      *error = path + ": is a folder, not a file";
    }
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    if (error)
    {
      *error = path + ": cannot open file (" + std::strerror(errno) + ")";
    }
    return false;
  }
  return read_stream_to_string(in, path, text, error);
}

bool read_stream_to_string(
  std::istream& in, const std::string& source, std::string& text, std::string* error)
{
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad())
  {
    if (error)
    {
      *error = source + ": read error";
    }
    return false;
  }
  text = s.str();
  return true;
}

bool write_file_atomically(const std::string& path,
  const std::function<bool(const std::string& temporaryPath, std::string* error)>& write,
  std::string* error)
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path target(path);
  if (target.filename().empty())
  {
    if (error)
    {
      *error = path + ": not a file name";
    }
    return false;
  }
  // Same folder as the target so that the final rename stays on one file system (atomic). The
  // name keeps the target's extension at its end: some writers add theirs otherwise (VTK's PLY
  // writer wrote "x.ply.tmp-1-0.ply" and the output was lost).
  const std::string name = target.filename().string();
  const std::size_t extension = name.size() - std::min(name.size(), file_format_extension(path).size());
  // A random part too: processes in two containers sharing a folder can have the same pid.
  std::random_device random;
  char token[9];
  std::snprintf(token, sizeof token, "%08x", static_cast<unsigned>(random()));
  fs::path temporary = target.parent_path() /
    ("." + name.substr(0, extension) + ".tmp-" + std::to_string(::getpid()) + "-" +
      std::to_string(counter++) + "-" + token + name.substr(extension));
  std::string message;
  bool ok = false;
  try
  {
    ok = write(temporary.string(), &message);
  }
  catch (const std::exception& e)
  {
    ok = false;
    message = path + ": " + e.what();
  }
  std::error_code ec;
  if (ok)
  {
    fs::rename(temporary, target, ec);
    if (ec)
    {
      ok = false;
      message = path + ": cannot rename the temporary file into place (" + ec.message() + ")";
    }
  }
  if (!ok)
  {
    fs::remove(temporary, ec);
    if (error)
    {
      *error = message.empty() ? path + ": write failed" : message;
    }
  }
  return ok;
}

std::string format_double(double value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string file_format_extension(const std::string& path)
{
  std::string name = fs::path(path).filename().string();
  for (char& c : name)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  auto ends_with = [&name](const std::string& suffix) {
    return name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".mrk.json"))
  {
    return ".mrk.json";
  }
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0)
  {
    return std::string();
  }
  return name.substr(dot);
}

bool write_stream_atomically(const std::string& path,
  const std::function<bool(std::ostream& out, std::string* error)>& write, std::string* error)
{
  return write_file_atomically(path,
    [&](const std::string& temporary, std::string* message) {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out)
      {
        *message = path + ": cannot create the file (" + std::strerror(errno) + ")";
        return false;
      }
      std::string inner;
      if (!write(out, &inner))
      {
        *message = path + ": " + inner;
        return false;
      }
      out.close();
      if (!out)
      {
        *message = path + ": write error (disk full?)";
        return false;
      }
      return true;
    },
    error);
}

bool write_text_atomically(const std::string& path, const std::string& text, std::string* error)
{
  return write_stream_atomically(path,
    [&](std::ostream& out, std::string*) {
      out << text << "\n";
      return true;
    },
    error);
}

} // namespace tcr
