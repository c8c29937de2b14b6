/// Case planning: derived seeds (audit_case.hpp's definition) and the surface-list splitting.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/audit/audit_case.hpp>

namespace audit = isopeel::audit;

// derived_seed depends on the recipe and the index only (its documented definition), so
// adding recipes never changes the samples of the others.
TEST(AuditSeeds, DerivedSeedsDependOnlyOnTheRecipeAndIndex) {
  const audit::Recipe a{"moebius", 2000, "poisson", std::nullopt};
  const audit::Recipe b{"annulus", 2000, "poisson", std::nullopt};
  const auto alone = audit::expand_cases({b}, 3);
  const auto together = audit::expand_cases({a, b}, 3);
  ASSERT_EQ(together.size(), 6U);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(together[3 + i].seed, alone[i].seed);
  EXPECT_NE(together[0].seed, together[1].seed);
  EXPECT_NE(together[0].seed, together[3].seed);
  const audit::Recipe fixed{"disk", 100, "poisson", 7};
  const auto cases = audit::expand_cases({fixed}, 5);
  ASSERT_EQ(cases.size(), 1U);
  EXPECT_EQ(cases[0].seed, 7U);
}

TEST(AuditSurfaceList, CommasInsideASpecStayInTheSpec) {
  EXPECT_EQ(audit::split_surface_list("band:twists=3,scale=2,moebius,sphere-holes:holes=3"),
            (std::vector<std::string>{"band:twists=3,scale=2", "moebius", "sphere-holes:holes=3"}));
}
