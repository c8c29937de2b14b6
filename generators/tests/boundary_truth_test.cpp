/// \file boundary_truth_test.cpp
/// The catalogue's boundary invariants (the truth, derived in docs/surfaces.md) against
/// verify::boundary_invariants() on each surface's reference mesh: the independent computation
/// from the mesh alone. Bands: T(2,k) has determinant |k| for odd k (knot tables), an even
/// band's two circles have lk = k/2 (derivation from the parametrisation); holes are unlinked
/// unknots.

#include <string>

#include <gtest/gtest.h>

#include <isopeel/generators/catalog.hpp>
#include <isopeel/verify/boundary_invariants.hpp>

namespace isopeel::generators {
namespace {

// Values written out from the knot tables and the derivation, not read from the truth.
TEST(BoundaryTruth, BandsByHalfTwists) {
  for (long k = 0; k <= 5; ++k) {
    SCOPED_TRACE("band:twists=" + std::to_string(k));
    const auto mesh = make_surface("band:twists=" + std::to_string(k))->reference_mesh(64);
    const auto r = verify::boundary_invariants(mesh);
    if (k % 2 != 0) {
      ASSERT_EQ(r.loops.size(), 1U);
      EXPECT_EQ(r.loops[0].knot_determinant, k);  // T(2,1) unknot, T(2,3) trefoil, T(2,5)
      EXPECT_TRUE(r.linking.empty());
    } else {
      ASSERT_EQ(r.loops.size(), 2U);
      EXPECT_EQ(r.loops[0].knot_determinant, 1);
      EXPECT_EQ(r.loops[1].knot_determinant, 1);
      ASSERT_EQ(r.linking.size(), 1U);
      EXPECT_EQ(r.linking[0].linking_number, k / 2);  // 0, 1, 2
      EXPECT_TRUE(r.linking[0].is_signed);
    }
  }
}

struct Case {
  std::string spec;
  std::size_t resolution;
};

class BoundaryTruthOfCatalogue : public ::testing::TestWithParam<Case> {};

TEST_P(BoundaryTruthOfCatalogue, ReferenceMeshHasTheTruthsInvariants) {
  const auto surface = make_surface(GetParam().spec);
  const auto r = verify::boundary_invariants(surface->reference_mesh(GetParam().resolution));
  EXPECT_TRUE(r.projection_found);
  EXPECT_EQ(verify::to_string(verify::compare_invariants_to_truth(r, surface->truth())), "");
}

INSTANTIATE_TEST_SUITE_P(
    Catalog, BoundaryTruthOfCatalogue,
    ::testing::Values(Case{"disk", 16}, Case{"cap", 16}, Case{"annulus", 16}, Case{"cylinder", 16},
                      Case{"moebius", 32}, Case{"band:twists=3", 48}, Case{"band:twists=2", 48},
                      Case{"band:twists=0", 32}, Case{"band:twists=-4", 64},
                      Case{"band:twists=7", 96}, Case{"sphere-holes:holes=3", 48},
                      Case{"sphere-holes:holes=1", 48}, Case{"sphere-holes:holes=8", 64},
                      Case{"torus-holes:holes=2", 64}, Case{"torus-holes:holes=1", 64},
                      Case{"genus-holes:genus=2,holes=1", 60},
                      Case{"genus-holes:genus=3,holes=2", 80}, Case{"klein-minus-disk", 32},
                      Case{"klein-minus-disk:hole=1.25", 64}, Case{"klein-minus-disk:hole=3", 16},
                      Case{"heightfield", 24}, Case{"sphere", 16}, Case{"torus", 24},
                      Case{"genus2", 60}));

// A Möbius band's boundary (the unknot) is not the trefoil a 3-twist band's truth asks for.
TEST(BoundaryTruth, WrongBandIsAMismatch) {
  const auto r = verify::boundary_invariants(make_surface("band:twists=1")->reference_mesh(48));
  const auto mismatches =
      verify::compare_invariants_to_truth(r, make_surface("band:twists=3")->truth());
  ASSERT_EQ(mismatches.size(), 1U);
  EXPECT_EQ(mismatches[0].key, "boundary_knot_determinants");
  // And an even band with the opposite twist has the opposite linking number.
  const auto minus =
      verify::boundary_invariants(make_surface("band:twists=-2")->reference_mesh(48));
  EXPECT_EQ(
      verify::compare_invariants_to_truth(minus, make_surface("band:twists=2")->truth()).size(),
      1U);
}

}  // namespace
}  // namespace isopeel::generators
