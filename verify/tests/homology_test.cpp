/// \file homology_test.cpp
/// Z/2 Betti numbers of complexes with known homology (standard results quoted per test), and
/// Euler–Poincaré (χ = Σ(−1)^k b_k) against topology()'s independent count.

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/closure.hpp>
#include <isopeel/verify/homology.hpp>
#include <isopeel/verify/topology.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using testing::Glue;
using testing::grid;

SimplicialComplex3 closure_of(const TriangleComplex& k) {
  return closure({.vertex_count = k.vertex_count, .triangles = k.triangles});
}

SimplicialComplex3 closure_of_tetrahedra(std::size_t vertex_count,
                                         std::vector<Tetrahedron> tetrahedra) {
  return closure({.vertex_count = vertex_count, .tetrahedra = std::move(tetrahedra)});
}

TEST(Homology, Point) {
  EXPECT_EQ(betti_numbers_mod2({1, {0}, {}, {}, {}}), (Betti{1, 0, 0, 0}));
}

// Disjoint points: b0 counts them.
TEST(Homology, ThreePoints) {
  EXPECT_EQ(betti_numbers_mod2({3, {0, 1, 2}, {}, {}, {}}), (Betti{3, 0, 0, 0}));
}

// A solid tetrahedron is contractible.
TEST(Homology, Tetrahedron) {
  EXPECT_EQ(betti_numbers_mod2(closure_of_tetrahedra(4, {{0, 1, 2, 3}})), (Betti{1, 0, 0, 0}));
}

// Its boundary is a 2-sphere: H_2 = Z/2.
TEST(Homology, BoundaryOfTetrahedron) {
  const auto k = closure_of({4, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}});
  EXPECT_EQ(k.edges.size(), 6U);
  EXPECT_EQ(betti_numbers_mod2(k), (Betti{1, 0, 1, 0}));
}

// The boundary of the 4-simplex (five tetrahedra) is a 3-sphere: b3 = 1.
TEST(Homology, BoundaryOfFourSimplex) {
  const auto k = closure_of_tetrahedra(
      5, {{1, 2, 3, 4}, {0, 2, 3, 4}, {0, 1, 3, 4}, {0, 1, 2, 4}, {0, 1, 2, 3}});
  EXPECT_EQ(betti_numbers_mod2(k), (Betti{1, 0, 0, 1}));
}

// Torus: H_1 = (Z/2)², H_2 = Z/2.
TEST(Homology, Torus) {
  EXPECT_EQ(betti_numbers_mod2(closure_of(grid(3, 4, Glue::Straight, Glue::Straight))),
            (Betti{1, 2, 1, 0}));
}

// RP²: H_1(RP²; Z/2) = Z/2 and H_2(RP²; Z/2) = Z/2 (over Z they are Z/2 and 0).
TEST(Homology, ProjectivePlane) {
  EXPECT_EQ(betti_numbers_mod2(closure_of(testing::projective_plane_6())), (Betti{1, 1, 1, 0}));
}

// Klein bottle over Z/2: (1, 2, 1).
TEST(Homology, KleinBottle) {
  EXPECT_EQ(betti_numbers_mod2(closure_of(grid(4, 4, Glue::Straight, Glue::Twisted))),
            (Betti{1, 2, 1, 0}));
}

// The Möbius band retracts onto its core circle: (1, 1, 0, 0), whatever the twists.
TEST(Homology, MoebiusBand) {
  EXPECT_EQ(betti_numbers_mod2(closure_of(testing::band(2, 6, 1))), (Betti{1, 1, 0, 0}));
  EXPECT_EQ(betti_numbers_mod2(closure_of(testing::band(2, 9, 3))), (Betti{1, 1, 0, 0}));
}

// Genus 2 with two holes: a wedge of 2g + b − 1 = 5 circles.
TEST(Homology, GenusTwoWithTwoHoles) {
  EXPECT_EQ(betti_numbers_mod2(closure_of(testing::genus_two(6, {{2, 2}, {4, 4}}))),
            (Betti{1, 5, 0, 0}));
}

// Peeling tetrahedron 0123 by edge 01 (paper §2.2: remove the tet, triangles 012 and 013,
// edge 01) leaves two triangles on edge 23: still contractible.
TEST(Homology, PeelKeepsTheHomotopyType) {
  const auto before = closure_of_tetrahedra(4, {{0, 1, 2, 3}});
  const auto after = closure_of({4, {{0, 2, 3}, {1, 2, 3}}});
  EXPECT_EQ(betti_numbers_mod2(before), betti_numbers_mod2(after));
}

// χ = b0 − b1 + b2 − b3 (Euler–Poincaré) against topology()'s V − E + F on several surfaces
// and a disjoint union.
TEST(Homology, EulerPoincareAgreesWithTopology) {
  for (const auto& k : {grid(3, 3, Glue::None, Glue::None), grid(3, 5, Glue::Twisted, Glue::None),
                        testing::genus_two(4),
                        testing::disjoint_union(testing::suspension_sphere(5),
                                                grid(3, 3, Glue::Straight, Glue::Straight))}) {
    const Betti b = betti_numbers_mod2(closure_of(k));
    EXPECT_EQ(b.b0 - b.b1 + b.b2 - b.b3, topology(k).euler_characteristic);
    EXPECT_EQ(b.b0, topology(k).components);
  }
}

TEST(Homology, NotAComplexIsAnInputError) {
  // Triangle 012 without its edge 12.
  EXPECT_THROW((void)betti_numbers_mod2({3, {0, 1, 2}, {{0, 1}, {0, 2}}, {{0, 1, 2}}, {}}),
               InputError);
  // Edge 01 without its vertex 1.
  EXPECT_THROW((void)betti_numbers_mod2({2, {0}, {{0, 1}}, {}, {}}), InputError);
  // Unsorted tuple, out of range, repeated.
  EXPECT_THROW((void)betti_numbers_mod2({3, {0, 1}, {{1, 0}}, {}, {}}), InputError);
  EXPECT_THROW((void)betti_numbers_mod2({2, {0, 1}, {{0, 2}}, {}, {}}), InputError);
  EXPECT_THROW((void)betti_numbers_mod2({2, {0, 1}, {{0, 1}, {0, 1}}, {}, {}}), InputError);
  EXPECT_THROW((void)betti_numbers_mod2({2, {0, 0}, {}, {}, {}}), InputError);
}

}  // namespace
}  // namespace isopeel::verify
