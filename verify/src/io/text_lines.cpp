#include "io/text_lines.hpp"
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace isopeel::verify::detail {

namespace {

std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    return token.substr(1);
  }
  return token;
}

}  // namespace

NumberStatus parse_double(std::string_view token, double& value) {
  token = without_plus(token);
  const char* const end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == end) {
    // from_chars reports subnormal results as out of range; strtod tells them apart from
    // overflow (rare path, so the copy does not matter).
    const std::string copy(token);
    char* stop = nullptr;
    const double v = std::strtod(copy.c_str(), &stop);
    if (stop != copy.c_str() + copy.size()) return NumberStatus::NotANumber;
    if (!std::isfinite(v)) return NumberStatus::OutOfRange;
    value = v;
    return NumberStatus::Ok;
  }
  if (ec != std::errc() || ptr != end) return NumberStatus::NotANumber;
  if (!std::isfinite(value)) return NumberStatus::NotFinite;
  return NumberStatus::Ok;
}

NumberStatus parse_integer(std::string_view token, std::int64_t& value) {
  token = without_plus(token);
  const char* const end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec == std::errc::result_out_of_range && ptr == end) return NumberStatus::OutOfRange;
  if (ec != std::errc() || ptr != end) return NumberStatus::NotANumber;
  return NumberStatus::Ok;
}

std::string quote(std::string_view token) {
  constexpr std::size_t kMaxShown = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

std::string describe(NumberStatus status, std::string_view token) {
  switch (status) {
    case NumberStatus::NotFinite:
      return quote(token) + " is not a finite number (NaN/inf)";
    case NumberStatus::OutOfRange:
      return quote(token) + " is out of range";
    case NumberStatus::NotANumber:
    case NumberStatus::Ok:
      break;
  }
  return quote(token) + " is not a number";
}

}  // namespace isopeel::verify::detail
