/// \file polygon_word_test.cpp
/// Glued polygon words against hand counts.

#include <gtest/gtest.h>

#include <isopeel/generators/polygon_word.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::generators {
namespace {

// Word a b a' b' d e d' with 3 segments per side: 7 sides, 21 ring vertices. Identified ring
// vertices: all 4 corners of [a,b] and the corners shared with d's start and d''s end → one
// class; a's and b's two interior points pair up (2 + 2 classes); d's two interior points pair
// with d''s (2 classes); the corner between d and e and the one between e and d' are d's end
// = d''s start (1 class); e's two interior points stay (2). Ring: 1 + 4 + 2 + 1 + 2 = 10,
// plus 21 inner + 1 centre: V = 32. F = 3 × 21 = 63. E = ring edges after gluing
// (a, b, d sides glued pairwise: 3 × 3 + e's 3 = 12) + 21 spokes × 2 + 21 inner ring edges +
// 21 to the centre = 96. χ = 32 − 96 + 63 = −1: the punctured torus.
TEST(PolygonWord, PuncturedTorusCounts) {
  const auto s = polygon_word_surface(1, 0, 1, 3);
  EXPECT_EQ(s.word, "a b a' b' c d c'");
  const auto r = verify::topology(s.complex);
  EXPECT_EQ(r.vertices, 32);
  EXPECT_EQ(r.faces, 63);
  EXPECT_EQ(r.edges, 96);
  EXPECT_EQ(r.euler_characteristic, -1);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(s.truth.genus, 1);
}

// a a b b c d c': two crosscaps and a hole — the Klein bottle minus a disk: χ = 2 − 2 − 1.
TEST(PolygonWord, KleinMinusDisk) {
  const auto s = polygon_word_surface(0, 2, 1, 4, 3);
  const auto r = verify::topology(s.complex);
  EXPECT_EQ(r.euler_characteristic, -1);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_FALSE(r.orientable);
  EXPECT_EQ(r.crosscaps, 2);
  EXPECT_EQ(r.classification, "Klein bottle minus a disk");
  EXPECT_EQ(s.truth.classification, r.classification);
}

// a a': the sphere (χ = 2).
TEST(PolygonWord, Sphere) {
  const auto r = verify::topology(polygon_word_surface(0, 0, 0, 3).complex);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.boundary_loops, 0);
  EXPECT_TRUE(r.manifold);
}

}  // namespace
}  // namespace isopeel::generators
