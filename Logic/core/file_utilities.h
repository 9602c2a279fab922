// Small file helpers shared by the readers and writers: whole-file reads, atomic writes and
// locale-independent number formatting.
#ifndef tcr_file_utilities_h
#define tcr_file_utilities_h

#include "vtkTopoReconLogicModule.h"

#include <functional>
#include <iosfwd>
#include <string>

namespace tcr
{

/// Reads a whole file into `text`. On failure returns false with "path: reason" in `error`.
VTKTOPORECONLOGIC_EXPORT bool read_file_to_string(
  const std::string& path, std::string& text, std::string* error);

/// Reads the rest of a stream into `text`; on a read error returns false with "source: read
/// error" in `error`.
VTKTOPORECONLOGIC_EXPORT bool read_stream_to_string(
  std::istream& in, const std::string& source, std::string& text, std::string* error);

/// Writes `path` through a temporary file in the same folder that is renamed over `path` only
/// when `write` succeeded, so that a failure never leaves a half-written or missing file (an
/// existing `path` stays as it was). `write` receives the temporary path and returns false with
/// a message on failure; the temporary file is then removed.
VTKTOPORECONLOGIC_EXPORT bool write_file_atomically(const std::string& path,
  const std::function<bool(const std::string& temporaryPath, std::string* error)>& write,
  std::string* error);

/// The shortest decimal text that reads back as exactly `value` (std::to_chars), independent
/// of the process locale.
VTKTOPORECONLOGIC_EXPORT std::string format_double(double value);

/// write_file_atomically through a binary output stream: `write` fills `out` and returns false
/// with a message (without the path) when it finds a fault of its own. Every message names the
/// path: "path: cannot create the file (reason)", "path: <write's message>", "path: write error
/// (disk full?)".
VTKTOPORECONLOGIC_EXPORT bool write_stream_atomically(const std::string& path,
  const std::function<bool(std::ostream& out, std::string* error)>& write, std::string* error);

/// write_file_atomically of a text (a report): `text` and a final newline, or nothing.
VTKTOPORECONLOGIC_EXPORT bool write_text_atomically(
  const std::string& path, const std::string& text, std::string* error);

/// Lower-case file name extension including compound ones: ".contour", ".csl", ".mrk.json",
/// ".json", ".vtp", ".vtk"; "" when there is none.
VTKTOPORECONLOGIC_EXPORT std::string file_format_extension(const std::string& path);

} // namespace tcr

#endif
