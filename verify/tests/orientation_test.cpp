/// \file orientation_test.cpp
/// orient_consistently(): faces scrambled in orientation come back coherent on orientable
/// manifolds (checked by is_coherently_oriented, an independent sort of directed edges) and
/// are left alone elsewhere.

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include <isopeel/verify/orientation.hpp>
#include <isopeel/verify/topology.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using testing::Glue;
using testing::grid;

// grid() orients every quad's triangles the same way in the plane, so the grid disk and torus
// are coherent by construction; reversing random faces breaks that.
TEST(Orientation, GridsAreCoherentByConstruction) {
  EXPECT_TRUE(is_coherently_oriented(grid(3, 3, Glue::None, Glue::None)));
  EXPECT_TRUE(is_coherently_oriented(grid(3, 4, Glue::Straight, Glue::Straight)));
  auto k = grid(3, 3, Glue::None, Glue::None);
  std::swap(k.triangles[4][1], k.triangles[4][2]);
  EXPECT_FALSE(is_coherently_oriented(k));
}

// Scrambled orientations of orientable manifolds: orient_consistently makes them coherent,
// changes no face's vertex set, and leaves the topology as it was.
TEST(Orientation, RestoresCoherenceOnOrientableSurfaces) {
  std::mt19937 rng(20090615);
  for (const auto& base :
       {grid(3, 3, Glue::None, Glue::None), grid(3, 4, Glue::Straight, Glue::Straight),
        testing::genus_two(6, {{2, 2}, {4, 4}}), testing::band(2, 8, 2),
        testing::disjoint_union(grid(2, 2, Glue::None, Glue::None),
                                testing::suspension_sphere(6))}) {
    const auto k = testing::scrambled(base, rng, false, false, true);
    const auto o = orient_consistently(k);
    EXPECT_TRUE(o.all_oriented);
    EXPECT_EQ(o.faces_left_as_is, 0U);
    EXPECT_TRUE(is_coherently_oriented(o.complex));
    ASSERT_EQ(o.complex.triangles.size(), k.triangles.size());
    for (std::size_t f = 0; f < k.triangles.size(); ++f) {
      auto a = k.triangles[f], b = o.complex.triangles[f];
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b);
      EXPECT_EQ(o.flipped[f], k.triangles[f] != o.complex.triangles[f]);
    }
    EXPECT_EQ(topology(o.complex), topology(k));
    EXPECT_EQ(o.report, topology(k));  // the report from the same pass is topology()'s
  }
}

// band(2, 8, 2) is an annulus whose faces, as built, run inconsistently across the two
// twisted joins (the test's own is_coherently_oriented says so); it gets oriented. The Möbius
// band and the projective plane cannot be: every face is left as is and flagged.
TEST(Orientation, NonOrientableComponentsAreLeftAsTheyAre) {
  const auto annulus = testing::band(2, 8, 2);
  EXPECT_FALSE(is_coherently_oriented(annulus));
  EXPECT_TRUE(orient_consistently(annulus).all_oriented);

  const auto moebius = testing::band(2, 8, 1);
  const auto o = orient_consistently(moebius);
  EXPECT_FALSE(o.all_oriented);
  EXPECT_EQ(o.faces_left_as_is, moebius.triangles.size());
  EXPECT_EQ(o.flipped_faces, 0U);
  EXPECT_EQ(o.complex.triangles, moebius.triangles);
  EXPECT_EQ(o.report, topology(moebius));

  // Disk (8 faces) + Möbius band: the disk part is oriented, the band part flagged.
  const auto both = testing::disjoint_union(grid(2, 2, Glue::None, Glue::None), moebius);
  std::mt19937 rng(7);
  const auto p = orient_consistently(testing::scrambled(both, rng, false, false, true));
  EXPECT_EQ(p.faces_left_as_is, moebius.triangles.size());
  for (std::size_t f = 0; f < 8; ++f) EXPECT_FALSE(p.left_as_is[f]);
}

// Bowtie (non-manifold), plus a degenerate face: left as is.
TEST(Orientation, NonManifoldAndDegenerateFacesAreLeftAsTheyAre) {
  const TriangleComplex k{5, {{0, 1, 2}, {0, 4, 3}, {1, 1, 2}}};
  const auto o = orient_consistently(k);
  EXPECT_EQ(o.faces_left_as_is, 3U);
  EXPECT_EQ(o.complex.triangles, k.triangles);
  EXPECT_EQ(o.report, topology(k));
}

bool same_cyclic_order(const Triangle& x, const Triangle& y) {
  return x == y || x == Triangle{y[1], y[2], y[0]} || x == Triangle{y[2], y[0], y[1]};
}

// Two duplicates of face 3, one in its original order and one reversed and rotated, after
// face 3 itself was reversed: all three end up in the cyclic order coherent with face 0.
TEST(Orientation, DuplicatesFollowTheirOriginal) {
  auto k = grid(2, 2, Glue::None, Glue::None);
  const Triangle f3 = k.triangles[3];
  const std::size_t faces = k.triangles.size();
  k.triangles.push_back(f3);
  k.triangles.push_back({f3[2], f3[1], f3[0]});
  std::swap(k.triangles[3][1], k.triangles[3][2]);  // now incoherent with its neighbours
  const auto o = orient_consistently(k);
  EXPECT_TRUE(o.all_oriented);
  EXPECT_TRUE(same_cyclic_order(o.complex.triangles[3], f3));
  EXPECT_TRUE(same_cyclic_order(o.complex.triangles[faces], f3));
  EXPECT_TRUE(same_cyclic_order(o.complex.triangles[faces + 1], f3));
}

}  // namespace
}  // namespace isopeel::verify
