/// \file surface_truth_test.cpp
/// compare_to_truth() on reports of complexes whose topology is known by construction
/// (surface_builders.hpp: the band of m × n quads, a disjoint union), against truths written
/// out by hand from the classification theorem.

#include <gtest/gtest.h>

#include <isopeel/verify/surface_truth.hpp>
#include <isopeel/verify/topology.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using nlohmann::json;

// A Möbius band: χ = 0, one boundary loop, one crosscap (k = 2 − χ − b = 1).
SurfaceTruth moebius_truth() {
  SurfaceTruth truth;
  truth.euler_characteristic = 0;
  truth.boundary_loops = 1;
  truth.orientable = false;
  truth.crosscaps = 1;
  truth.classification = "Möbius band";
  return truth;
}

// band(2, 8, 1) has one half-twist: a Möbius band by construction.
TEST(SurfaceTruth, MatchingReportHasNoMismatch) {
  EXPECT_TRUE(compare_to_truth(topology(testing::band(2, 8, 1)), moebius_truth()).empty());
}

// band(2, 8, 2) has two half-twists: an annulus (χ = 0, b = 2, orientable). Against the
// Möbius band's truth the boundary loops and the orientability differ, in that order, and
// the values are the truth's (expected) and the report's (found).
TEST(SurfaceTruth, ListsEachDifferingInvariantInOrder) {
  const auto mismatches = compare_to_truth(topology(testing::band(2, 8, 2)), moebius_truth());
  ASSERT_EQ(mismatches.size(), 2u);
  EXPECT_EQ(mismatches[0].key, "boundary_loops");
  EXPECT_EQ(mismatches[0].expected, json(1));
  EXPECT_EQ(mismatches[0].found, json(2));
  EXPECT_EQ(mismatches[1].key, "orientable");
  EXPECT_EQ(mismatches[1].expected, json(false));
  EXPECT_EQ(mismatches[1].found, json(true));
  EXPECT_EQ(to_string(mismatches),
            "boundary_loops: expected 1, found 2; orientable: expected false, found true");
}

// Two disjoint Möbius bands: χ = 0 + 0, b = 1 + 1, two components; only χ agrees.
TEST(SurfaceTruth, ComponentsAreCompared) {
  const auto band = testing::band(2, 8, 1);
  const auto mismatches =
      compare_to_truth(topology(testing::disjoint_union(band, band)), moebius_truth());
  ASSERT_EQ(mismatches.size(), 2u);
  EXPECT_EQ(mismatches[0].key, "boundary_loops");
  EXPECT_EQ(mismatches[1].key, "components");
  EXPECT_EQ(mismatches[1].expected, json(1));
  EXPECT_EQ(mismatches[1].found, json(2));
}

// Three triangles on the edge 01: by the definitions in topology.hpp V = 5, E = 7, F = 3, so
// χ = 1; the six boundary edges form one connected graph (one loop); no edge is in exactly
// two faces, so nothing constrains the orientation (orientable); one component. Only the
// manifold condition, which every surface's truth requires, fails.
TEST(SurfaceTruth, NonManifoldReportIsAMismatch) {
  TriangleComplex k;
  k.vertex_count = 5;
  k.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  SurfaceTruth disk;
  disk.euler_characteristic = 1;
  disk.boundary_loops = 1;
  disk.genus = 0;
  disk.classification = "disk";
  const auto mismatches = compare_to_truth(topology(k), disk);
  ASSERT_EQ(mismatches.size(), 1u) << to_string(mismatches);
  EXPECT_EQ(mismatches[0].key, "manifold");
  EXPECT_EQ(mismatches[0].expected, json(true));
  EXPECT_EQ(mismatches[0].found, json(false));
}

}  // namespace
}  // namespace isopeel::verify
