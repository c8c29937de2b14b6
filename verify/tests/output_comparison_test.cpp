/// \file output_comparison_test.cpp
/// compare_outputs / same_topology on hand-built complexes, and to_surface_mesh on bands
/// (surface_builders.hpp gives their counts by construction).

#include <vector>

#include <gtest/gtest.h>

#include <isopeel/verify/output_comparison.hpp>
#include <isopeel/verify/surface_mesh.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

TEST(OutputComparison, Relations) {
  const TriangleComplex one{6, {{0, 1, 2}}};
  const TriangleComplex one_reordered{6, {{2, 0, 1}}};
  const TriangleComplex other_one{6, {{3, 4, 5}}};
  const TriangleComplex two{6, {{0, 1, 2}, {3, 4, 5}}};
  EXPECT_EQ(compare_outputs(one, one_reordered).relation, OutputRelation::Identical);
  // Two different triangles: each one disk (χ = 1, one boundary loop), so equal invariants.
  EXPECT_EQ(compare_outputs(one, other_one).relation, OutputRelation::TopologicallyEqual);
  // One disk vs two disjoint disks: 1 vs 2 components (and χ 1 vs 2).
  EXPECT_EQ(compare_outputs(one, two).relation, OutputRelation::TopologicallyDifferent);
  EXPECT_FALSE(same_topology(topology(one), topology(two)));
  EXPECT_EQ(to_string(OutputRelation::TopologicallyEqual), "topologically equal");
}

// Annulus (band with 0 half-twists, 3 × 8 grid): orientable and manifold, so a halfedge mesh
// holds it, with every vertex id kept (V = (m+1)n = 32) and every face (F = 2mn = 48).
TEST(SurfaceMesh, AnnulusKeepsVerticesAndFaces) {
  const TriangleComplex annulus = testing::band(3, 8, 0);
  const std::vector<Point3> positions(annulus.vertex_count, Point3{0.0, 0.0, 0.0});
  const auto mesh = to_surface_mesh(annulus, positions);
  ASSERT_TRUE(mesh.has_value());
  EXPECT_EQ(mesh->n_vertices(), 32U);
  EXPECT_EQ(mesh->n_faces(), 48U);
}

// Möbius band (1 half-twist): non-orientable, which no halfedge mesh can hold.
TEST(SurfaceMesh, MoebiusBandIsRefused) {
  const TriangleComplex moebius = testing::band(3, 8, 1);
  const std::vector<Point3> positions(moebius.vertex_count, Point3{0.0, 0.0, 0.0});
  EXPECT_FALSE(to_surface_mesh(moebius, positions).has_value());
}

TEST(SurfaceMesh, TooFewPositionsIsAPreconditionError) {
  const TriangleComplex annulus = testing::band(3, 8, 0);
  EXPECT_THROW((void)to_surface_mesh(annulus, std::vector<Point3>(3)), std::invalid_argument);
}

}  // namespace
}  // namespace isopeel::verify
