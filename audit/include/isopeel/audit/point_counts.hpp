#pragma once
/// \file point_counts.hpp
/// Point counts as users type them on the command line: `2k`, `10k`, `1.5M`, `50000`.

#include <cstddef>
#include <string_view>
#include <vector>

namespace isopeel::audit {

/// Parses one point count: a decimal number, optionally with a fractional part, followed by
/// an optional suffix k/K (× 10³) or m/M (× 10⁶). The value must be a whole number ≥ 4 after
/// scaling (`1.5k` = 1500 is fine, `1.0005k` is not). Examples: "2k" → 2000, "1.5M" → 1500000.
/// \throws InputError naming `option` and the text when it is not such a count.
/// Complexity: O(length).
[[nodiscard]] std::size_t parse_point_count(std::string_view text, std::string_view option);

/// Parses a comma-separated list of counts ("2k,10k,50k"), each as parse_point_count().
/// \throws InputError on an empty list or element.
[[nodiscard]] std::vector<std::size_t> parse_point_counts(std::string_view text,
                                                          std::string_view option);

}  // namespace isopeel::audit
