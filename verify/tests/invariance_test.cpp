/// \file invariance_test.cpp
/// Topology does not depend on labels: relabelling vertices, permuting faces and reversing
/// faces (each alone and all together) leave the whole report unchanged, including the
/// canonical per_component order. Fixed std::mt19937 seeds; the shrinking RapidCheck
/// versions belong in property_tests/.

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/verify/topology.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using testing::Glue;
using testing::grid;

struct Case {
  std::string name;
  TriangleComplex complex;
};

std::vector<Case> cases() {
  const TriangleComplex bowtie{5, {{0, 1, 2}, {0, 3, 4}}};
  const TriangleComplex three_on_edge{5, {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}}};
  auto with_defects = grid(3, 3, Glue::None, Glue::None);
  with_defects.vertex_count += 2;                               // unreferenced
  with_defects.triangles.push_back(with_defects.triangles[2]);  // duplicate
  with_defects.triangles.push_back({1, 1, 5});                  // degenerate
  return {
      {"disk", grid(3, 4, Glue::None, Glue::None)},
      {"moebius", testing::band(2, 9, 3)},
      {"annulus_two_twists", testing::band(2, 8, 2)},
      {"klein_minus_disk", grid(4, 4, Glue::Straight, Glue::Twisted, {{1, 1}})},
      {"genus_two_two_holes", testing::genus_two(6, {{2, 2}, {4, 4}})},
      {"projective_plane", testing::projective_plane_6()},
      {"union",
       testing::disjoint_union(testing::disjoint_union(grid(2, 2, Glue::None, Glue::None),
                                                       grid(3, 3, Glue::Straight, Glue::Straight)),
                               testing::disjoint_union(testing::band(2, 6, 1), bowtie))},
      {"three_on_edge", three_on_edge},
      {"defects", with_defects},
  };
}

void check_invariance(bool relabel, bool permute, bool flip) {
  std::mt19937 rng(1234);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const TopologyReport original = topology(c.complex);
    for (int trial = 0; trial < 5; ++trial) {
      const auto changed = testing::scrambled(c.complex, rng, relabel, permute, flip);
      const TopologyReport r = topology(changed);
      EXPECT_EQ(r, original);
      EXPECT_EQ(to_json(r), to_json(original));
    }
  }
}

TEST(Invariance, RelabellingVertices) {
  check_invariance(true, false, false);
}
TEST(Invariance, PermutingFaces) {
  check_invariance(false, true, false);
}
TEST(Invariance, FlippingFaceOrientations) {
  check_invariance(false, false, true);
}
TEST(Invariance, AllTogether) {
  check_invariance(true, true, true);
}

// The scrambles really change the input (otherwise the tests above could not fail).
TEST(Invariance, ScramblesChangeTheInput) {
  std::mt19937 rng(1234);
  const auto k = testing::band(2, 9, 3);
  EXPECT_NE(testing::scrambled(k, rng, true, false, false).triangles, k.triangles);
  EXPECT_NE(testing::scrambled(k, rng, false, true, false).triangles, k.triangles);
  EXPECT_NE(testing::scrambled(k, rng, false, false, true).triangles, k.triangles);
}

}  // namespace
}  // namespace isopeel::verify
