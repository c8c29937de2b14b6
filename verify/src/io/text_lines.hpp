#pragma once
/// \file text_lines.hpp
/// Private helpers of the strict text readers: a line cursor that counts lines, a token
/// cursor over one line, and number parsing with std::from_chars (no allocation per token).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace isopeel::verify::detail {

/// Whether `c` separates tokens: space, tab, '\r' (CRLF files), '\v', '\f'.
[[nodiscard]] inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// The lines of a text, one at a time, with their 1-based numbers. A line excludes its '\n';
/// a '\r' before it stays and is treated as a blank by the token cursor.
/// Complexity: O(length of the line) per call (memchr).
class TextLines {
 public:
  explicit TextLines(std::string_view text, std::size_t offset = 0) : text_(text), pos_(offset) {}

  /// Moves to the next line; false (and `line` untouched) at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const char* begin = text_.data() + pos_;
    const std::size_t rest = text_.size() - pos_;
    const void* newline = std::memchr(begin, '\n', rest);
    const std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : rest;
    line = std::string_view(begin, length);
    pos_ += newline ? length + 1 : length;
    ++line_number_;
    return true;
  }

  /// Number of the line last returned by next() (0 before the first call).
  [[nodiscard]] std::size_t line_number() const { return line_number_; }
  /// Byte offset just after the line last returned (after its '\n').
  [[nodiscard]] std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

/// The part of `line` before the first `comment` character (the whole line if none).
[[nodiscard]] inline std::string_view strip_comment(std::string_view line, char comment) {
  const auto at = line.find(comment);
  return at == std::string_view::npos ? line : line.substr(0, at);
}

/// Whether `line` holds only blanks.
[[nodiscard]] inline bool is_blank_line(std::string_view line) {
  for (const char c : line) {
    if (!is_blank(c)) return false;
  }
  return true;
}

/// Whitespace-separated tokens of one line.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}

  /// Moves to the next token; false at the end of the line.
  bool next(std::string_view& token) {
    while (pos_ < line_.size() && is_blank(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const std::size_t begin = pos_;
    while (pos_ < line_.size() && !is_blank(line_[pos_])) ++pos_;
    token = line_.substr(begin, pos_ - begin);
    return true;
  }

  /// Whether only blanks are left.
  [[nodiscard]] bool at_end() {
    while (pos_ < line_.size() && is_blank(line_[pos_])) ++pos_;
    return pos_ >= line_.size();
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

/// Why a token is not an acceptable number.
enum class NumberStatus { Ok, NotANumber, NotFinite, OutOfRange };

/// Parses a whole token as a finite double (a leading '+' is allowed; "nan", "inf" give
/// NotFinite; subnormal values are accepted). Complexity: O(token length).
[[nodiscard]] NumberStatus parse_double(std::string_view token, double& value);

/// Parses a whole token as a decimal integer (a leading '+' is allowed).
[[nodiscard]] NumberStatus parse_integer(std::string_view token, std::int64_t& value);

/// `token` quoted for an error message: at most 24 characters, non-printable bytes as '?'.
[[nodiscard]] std::string quote(std::string_view token);

/// The message fragment for a failed number parse, e.g. "'abc' is not a number".
[[nodiscard]] std::string describe(NumberStatus status, std::string_view token);

}  // namespace isopeel::verify::detail
