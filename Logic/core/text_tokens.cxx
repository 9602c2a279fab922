// Tokenizer for the text formats; see text_tokens.h.
#include "core/text_tokens.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <new>

namespace tcr
{

namespace
{
bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// from_chars refuses a leading '+', which other tools write before numbers.
std::string_view without_plus(std::string_view token)
{
  return !token.empty() && token[0] == '+' ? token.substr(1) : token;
}

// Tokens are echoed in messages; keep a runaway token (binary data) from flooding them.
std::string quoted(std::string_view token)
{
  std::string s(token.substr(0, 40));
  if (token.size() > 40)
  {
    s += "...";
  }
  return "'" + s + "'";
}
}

TextTokens::TextTokens(std::string text, std::string source)
  : Text(std::move(text))
  , Source(std::move(source))
{
}

bool TextTokens::at_end()
{
  while (this->Pos < this->Text.size() && is_space(this->Text[this->Pos]))
  {
    if (this->Text[this->Pos] == '\n')
    {
      ++this->Line;
    }
    ++this->Pos;
  }
  return this->Pos >= this->Text.size();
}

bool TextTokens::next(std::string_view& token)
{
  if (this->at_end())
  {
    this->TokenLine = this->Line;
    return false;
  }
  const std::size_t begin = this->Pos;
  while (this->Pos < this->Text.size() && !is_space(this->Text[this->Pos]))
  {
    ++this->Pos;
  }
  this->TokenLine = this->Line;
  token = std::string_view(this->Text).substr(begin, this->Pos - begin);
  return true;
}

void TextTokens::require_tokens(std::uint64_t tokens, const std::string& what)
{
  this->at_end();
  const std::uint64_t remaining = this->remaining_bytes();
  // n tokens need at least 2n - 1 bytes; compare without overflow.
  if (tokens > 0 && tokens > (remaining + 1) / 2)
  {
    this->fail(what + " needs at least " + std::to_string(tokens) + " more numbers, but only " +
      std::to_string(remaining) + " bytes are left in the file (wrong count or truncated file)");
  }
}

std::string_view TextTokens::read_token(const std::string& what)
{
  std::string_view token;
  if (!this->next(token))
  {
    this->fail("unexpected end of file while reading " + what +
      " (the file is truncated or a count is wrong)");
  }
  return token;
}

double TextTokens::read_double(const std::string& what)
{
  std::string_view token = this->read_token(what);
  const std::string_view digits = without_plus(token);
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto result = std::from_chars(digits.data(), end, value);
  if (result.ec == std::errc::result_out_of_range)
  {
    this->fail(what + " is out of the range of double: " + quoted(token));
  }
  if (result.ec != std::errc() || result.ptr != end)
  {
    this->fail("expected a number for " + what + ", found " + quoted(token));
  }
  if (!std::isfinite(value))
  {
    this->fail(what + " is not a finite number: " + quoted(token));
  }
  return value;
}

long long TextTokens::read_integer(const std::string& what, long long minimum, long long maximum)
{
  std::string_view token = this->read_token(what);
  const std::string_view digits = without_plus(token);
  long long value = 0;
  const char* end = digits.data() + digits.size();
  const auto result = std::from_chars(digits.data(), end, value);
  if (result.ec == std::errc::result_out_of_range)
  {
    this->fail(what + " is too large: " + quoted(token));
  }
  if (result.ec != std::errc() || result.ptr != end)
  {
    this->fail("expected an integer for " + what + ", found " + quoted(token));
  }
  if (value < minimum || value > maximum)
  {
    this->fail(what + " is " + std::to_string(value) + ", outside [" + std::to_string(minimum) +
      ", " + std::to_string(maximum) + "]");
  }
  return value;
}

unsigned long long TextTokens::read_unsigned(const std::string& what, unsigned long long maximum)
{
  std::string_view token = this->read_token(what);
  const std::string_view digits = without_plus(token);
  unsigned long long value = 0;
  const char* end = digits.data() + digits.size();
  const auto result = std::from_chars(digits.data(), end, value);
  if (result.ec == std::errc::result_out_of_range || (result.ec == std::errc() && value > maximum))
  {
    this->fail(what + " is too large: " + quoted(token));
  }
  if (result.ec != std::errc() || result.ptr != end)
  {
    this->fail("expected a non-negative integer for " + what + ", found " + quoted(token));
  }
  return value;
}

void TextTokens::expect_word(const std::string& word)
{
  std::string_view token = this->read_token("'" + word + "'");
  if (token != word)
  {
    this->fail("expected '" + word + "', found " + quoted(token));
  }
}

bool TextTokens::peek(std::string_view& token)
{
  const std::size_t pos = this->Pos;
  const int line = this->Line, tokenLine = this->TokenLine;
  const bool found = this->next(token);
  this->Pos = pos;
  this->Line = line;
  this->TokenLine = tokenLine;
  return found;
}

bool TextTokens::read_line(std::string_view& line)
{
  if (this->Pos >= this->Text.size())
  {
    return false;
  }
  const std::size_t end = std::min(this->Text.find('\n', this->Pos), this->Text.size());
  line = std::string_view(this->Text).substr(this->Pos, end - this->Pos);
  if (!line.empty() && line.back() == '\r')
  {
    line.remove_suffix(1);
  }
  this->TokenLine = this->Line;
  this->Pos = std::min(end + 1, this->Text.size());
  if (end < this->Text.size())
  {
    ++this->Line;
  }
  return true;
}

void TextTokens::skip_line()
{
  std::string_view line;
  this->read_line(line);
}

std::string_view TextTokens::take_bytes(std::uint64_t count, const std::string& what)
{
  if (count > this->remaining_bytes())
  {
    this->fail(what + " needs " + std::to_string(count) + " bytes, but only " +
      std::to_string(this->remaining_bytes()) + " are left in the file (wrong count or truncated file)");
  }
  const std::string_view bytes = std::string_view(this->Text).substr(this->Pos, count);
  this->Line += static_cast<int>(std::count(bytes.begin(), bytes.end(), '\n'));
  this->Pos += count;
  return bytes;
}

void TextTokens::fail(const std::string& message) const
{
  throw ParseError(this->where(message));
}

std::string TextTokens::where(const std::string& message) const
{
  return this->Source + ":" + std::to_string(this->TokenLine) + ": " + message;
}

bool run_parser(const std::string& source,
  const std::function<void(std::vector<std::string>& warnings)>& parse, std::string* error,
  std::vector<std::string>* warnings)
{
  std::vector<std::string> found;
  try
  {
    parse(found);
  }
  catch (const ParseError& e)
  {
    if (error)
    {
      *error = e.what();
    }
    return false;
  }
  catch (const std::bad_alloc&)
  {
    if (error)
    {
      *error = source + ": out of memory";
    }
    return false;
  }
  if (warnings)
  {
    warnings->insert(warnings->end(), found.begin(), found.end());
  }
  return true;
}

} // namespace tcr
