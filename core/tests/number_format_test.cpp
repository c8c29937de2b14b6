/// \file number_format_test.cpp
/// format_max_digits and format_shortest: the texts std::to_chars documents, and round trips.

#include <charconv>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/number_format.hpp>

namespace isopeel {
namespace {

double parse(std::string_view text) {
  double x = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), x);
  return x;
}

TEST(NumberFormat, MaxDigitsHasSeventeenSignificantDigits) {
  NumberBuffer buffer;
  // 0.1 is 0.1000000000000000055511151231257827… in binary64: 17 digits round it to …01.
  EXPECT_EQ(format_max_digits(0.1, buffer), "0.10000000000000001");
  EXPECT_EQ(format_max_digits(2.0, buffer), "2");  // general format drops trailing zeros
  const double tricky = 0.1 + 0.2;                 // 0.30000000000000004
  EXPECT_EQ(parse(format_max_digits(tricky, buffer)), tricky);
  const double lowest = std::numeric_limits<double>::lowest();
  EXPECT_EQ(parse(format_max_digits(lowest, buffer)), lowest);  // the longest text fits
}

TEST(NumberFormat, ShortestRoundTrips) {
  EXPECT_EQ(format_shortest(0.1), "0.1");
  EXPECT_EQ(format_shortest(2.0), "2");
  EXPECT_EQ(format_shortest(1e-7), "1e-07");
  const double tricky = 0.1 + 0.2;
  EXPECT_EQ(format_shortest(tricky), "0.30000000000000004");
  EXPECT_EQ(parse(format_shortest(tricky)), tricky);
}

}  // namespace
}  // namespace isopeel
