/// parse_point_count(s): the suffix rules of point_counts.hpp.

#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/audit/point_counts.hpp>
#include <isopeel/core/errors.hpp>

namespace audit = isopeel::audit;

TEST(AuditPointCounts, SuffixesScaleByPowersOfTen) {
  EXPECT_EQ(audit::parse_point_count("2k", "--n"), 2000U);
  EXPECT_EQ(audit::parse_point_count("10K", "--n"), 10000U);
  EXPECT_EQ(audit::parse_point_count("1.5M", "--n"), 1500000U);
  EXPECT_EQ(audit::parse_point_count("50000", "--n"), 50000U);
  EXPECT_EQ(audit::parse_point_counts("2k,10k,50k", "--n"),
            (std::vector<std::size_t>{2000, 10000, 50000}));
  for (const char* bad : {"", "k", "1.2.3k", "1e3", "-5", "3", "1.0005k", "2k,", "inf"}) {
    EXPECT_THROW((void)audit::parse_point_counts(bad, "--n"), isopeel::InputError) << bad;
  }
}
