// Whitespace-separated tokens of a small text file, with line numbers, for the .contour and
// .csl readers. Numbers are parsed with std::from_chars so that reading does not depend on the
// process locale (Qt and Slicer may set LC_NUMERIC to one with a decimal comma).
#ifndef tcr_text_tokens_h
#define tcr_text_tokens_h

#include "vtkTopoReconLogicModule.h"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tcr
{

/// Thrown by TextTokens on malformed input; the message already names the source and line.
/// Readers catch it at their entry point and return it as their error string.
class VTKTOPORECONLOGIC_EXPORT ParseError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class VTKTOPORECONLOGIC_EXPORT TextTokens
{
public:
  /// `source` names the input in messages ("hip.contour").
  TextTokens(std::string text, std::string source);

  /// Skips whitespace; true when nothing but whitespace is left.
  bool at_end();
  /// The next token, or false at the end of the text.
  bool next(std::string_view& token);
  /// 1-based line of the last token read (or of the current position before any token).
  int line() const { return this->TokenLine; }
  /// Bytes not yet consumed: bounds how many tokens can still follow, so that a huge count in
  /// a small file is refused before anything is allocated.
  std::size_t remaining_bytes() const { return this->Text.size() - this->Pos; }
  /// Throws a ParseError unless `tokens` more tokens fit into the remaining bytes (each token
  /// takes at least one character and one separator). `what` describes the declared count.
  void require_tokens(std::uint64_t tokens, const std::string& what);

  /// A finite floating-point number; `what` names it in messages ("x of vertex 3").
  double read_double(const std::string& what);
  /// An integer in [minimum, maximum] (a leading '+' allowed).
  long long read_integer(const std::string& what, long long minimum, long long maximum);
  /// A non-negative integer up to `maximum`, for unsigned 64-bit values.
  unsigned long long read_unsigned(const std::string& what, unsigned long long maximum);
  /// The next token; a ParseError naming `what` at the end of the text.
  std::string_view read_token(const std::string& what);
  /// The next token, which must be exactly `word`.
  void expect_word(const std::string& word);
  /// The next token without consuming it; false at the end of the text.
  bool peek(std::string_view& token);

  /// Line-based and raw access, for formats that mix text and binary (legacy .vtk).
  /// The rest of the current line without its newline (nor a trailing '\r'), consumed with the
  /// newline; false at the end of the text.
  bool read_line(std::string_view& line);
  /// Consumes the rest of the current line, its newline included.
  void skip_line();
  /// The next `count` bytes as they are; a ParseError naming `what` when fewer are left.
  std::string_view take_bytes(std::uint64_t count, const std::string& what);

  /// "source:line: message" as a ParseError.
  [[noreturn]] void fail(const std::string& message) const;
  /// "source:line: message" for warnings at the current line.
  std::string where(const std::string& message) const;
  const std::string& source() const { return this->Source; }

private:
  std::string Text;
  std::string Source;
  std::size_t Pos = 0;
  int Line = 1;      // line of Pos
  int TokenLine = 1; // line of the last token
};

/// A text reader's entry point: runs `parse`, which reads the input and collects warnings and
/// throws ParseError at the first fault. Returns false with that message (or "source: out of
/// memory") in `error`; on success appends the warnings to `warnings` (either may be null).
VTKTOPORECONLOGIC_EXPORT bool run_parser(const std::string& source,
  const std::function<void(std::vector<std::string>& warnings)>& parse, std::string* error,
  std::vector<std::string>* warnings);

} // namespace tcr

#endif
