#include <cmath>
#include <string>

#include <isopeel/audit/point_counts.hpp>
#include <isopeel/core/errors.hpp>

namespace isopeel::audit {

std::size_t parse_point_count(std::string_view text, std::string_view option) {
  const auto fail = [&](const std::string& why) -> std::size_t {
    throw InputError(std::string(option) + ": '" + std::string(text) + "' " + why);
  };
  if (text.empty()) return fail("is not a point count (empty)");
  double scale = 1.0;
  std::string_view digits = text;
  switch (text.back()) {
    case 'k':
    case 'K':
      scale = 1e3;
      digits.remove_suffix(1);
      break;
    case 'm':
    case 'M':
      scale = 1e6;
      digits.remove_suffix(1);
      break;
    default:
      break;
  }
  // Digits with at most one decimal point; std::stod would accept "1e3", " 4", "inf".
  std::size_t points_seen = 0;
  for (const char c : digits) {
    if (c == '.') {
      ++points_seen;
    } else if (c < '0' || c > '9') {
      return fail("is not a point count (expected e.g. 2000, 2k, 1.5M)");
    }
  }
  if (digits.empty() || points_seen > 1 || digits == ".") {
    return fail("is not a point count (expected e.g. 2000, 2k, 1.5M)");
  }
  const double value = std::stod(std::string(digits)) * scale;
  const double rounded = std::round(value);
  if (std::abs(value - rounded) > 1e-6 * std::max(1.0, value)) {
    return fail("is not a whole number of points");
  }
  if (rounded < 4.0) return fail("is too small (at least 4 points)");
  if (rounded > 1e9) return fail("is too large (at most 10^9 points)");
  return static_cast<std::size_t>(rounded);
}

std::vector<std::size_t> parse_point_counts(std::string_view text, std::string_view option) {
  std::vector<std::size_t> counts;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const auto piece = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    counts.push_back(parse_point_count(piece, option));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return counts;
}

}  // namespace isopeel::audit
