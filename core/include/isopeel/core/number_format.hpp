#pragma once
/// \file number_format.hpp
/// Decimal text of doubles as isopeel writes them, by std::to_chars (locale-independent, no
/// allocation for the fixed-precision form).

#include <array>
#include <charconv>
#include <limits>
#include <string>
#include <string_view>

namespace isopeel {

/// Room for any double in either format below (at most 24 characters).
using NumberBuffer = std::array<char, 32>;

/// `value` with 17 significant digits (std::numeric_limits<double>::max_digits10,
/// std::chars_format::general), which parses back to the same double: 0.1 →
/// "0.10000000000000001", 2.0 → "2". The text lives in `buffer`. Complexity: O(1).
inline std::string_view format_max_digits(double value, NumberBuffer& buffer) {
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general,
                    std::numeric_limits<double>::max_digits10);
  return {buffer.data(), static_cast<std::size_t>(result.ptr - buffer.data())};
}

/// The shortest decimal that parses back to `value` (std::to_chars without a precision):
/// 0.1 → "0.1", 2.0 → "2", 1e-7 → "1e-07". Complexity: O(1).
inline std::string format_shortest(double value) {
  NumberBuffer buffer;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return {buffer.data(), result.ptr};
}

/// `value` with `digits` significant digits (std::chars_format::general), for messages:
/// format_significant(0.012345) → "0.01235". Complexity: O(1). \pre 1 ≤ digits ≤ 17.
inline std::string format_significant(double value, int digits = 4) {
  NumberBuffer buffer;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, digits);
  return {buffer.data(), result.ptr};
}

}  // namespace isopeel
