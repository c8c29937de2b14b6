/// \file classification_test.cpp
/// surface_name(): the names fixed by the specification of classification.hpp (common names
/// from the classification of compact surfaces), and the general rule.

#include <stdexcept>

#include <gtest/gtest.h>

#include <isopeel/verify/classification.hpp>

namespace isopeel::verify {
namespace {

TEST(Classification, OrientableCommonNames) {
  EXPECT_EQ(surface_name(true, 0, 0), "sphere");
  EXPECT_EQ(surface_name(true, 0, 1), "disk");
  EXPECT_EQ(surface_name(true, 0, 2), "annulus");
  EXPECT_EQ(surface_name(true, 0, 3), "pair of pants");
  EXPECT_EQ(surface_name(true, 0, 4), "sphere with 4 holes");
  EXPECT_EQ(surface_name(true, 1, 0), "torus");
  EXPECT_EQ(surface_name(true, 1, 1), "punctured torus");
  EXPECT_EQ(surface_name(true, 1, 2), "torus with 2 holes");
  EXPECT_EQ(surface_name(true, 2, 0), "genus-2 surface");
  EXPECT_EQ(surface_name(true, 2, 1), "genus-2 surface with 1 hole");
  EXPECT_EQ(surface_name(true, 2, 3), "genus-2 surface with 3 holes");
}

TEST(Classification, NonOrientableCommonNames) {
  EXPECT_EQ(surface_name(false, 1, 0), "projective plane");
  EXPECT_EQ(surface_name(false, 1, 1), "Möbius band");
  EXPECT_EQ(surface_name(false, 2, 0), "Klein bottle");
  EXPECT_EQ(surface_name(false, 2, 1), "Klein bottle minus a disk");
  EXPECT_EQ(surface_name(false, 1, 2), "non-orientable surface with 1 crosscap and 2 holes");
  EXPECT_EQ(surface_name(false, 3, 0), "non-orientable surface with 3 crosscaps");
  EXPECT_EQ(surface_name(false, 3, 1), "non-orientable surface with 3 crosscaps and 1 hole");
}

// No surface has negative genus, negative boundary, or is non-orientable with 0 crosscaps.
TEST(Classification, ImpossibleInvariantsThrow) {
  EXPECT_THROW((void)surface_name(true, -1, 0), std::invalid_argument);
  EXPECT_THROW((void)surface_name(true, 0, -1), std::invalid_argument);
  EXPECT_THROW((void)surface_name(false, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace isopeel::verify
