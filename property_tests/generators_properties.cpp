/// \file generators_properties.cpp
/// The generators' truths hold: every recipe's reference triangulation, and every glued
/// polygon surface, verifies (verify::topology) to the truth known by construction.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <isopeel/generators/arbitrary.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::generators {
namespace {

void assert_matches(const verify::TopologyReport& report, const verify::SurfaceTruth& truth) {
  const auto mismatches = verify::compare_to_truth(report, truth);
  RC_LOG() << verify::to_string(mismatches) << '\n';
  RC_ASSERT(mismatches.empty());
  RC_ASSERT(report.genus == truth.genus);
  RC_ASSERT(report.crosscaps == truth.crosscaps);
  RC_ASSERT(report.classification == truth.classification);
  RC_ASSERT(report.degenerate_faces == 0);
  RC_ASSERT(report.duplicate_faces == 0);
}

// Truth by construction (docs/surfaces.md); the reference mesh is an independent
// triangulation whose topology verify computes from indices alone.
RC_GTEST_PROP(Generators, RecipeReferenceMeshVerifiesToTruth, (const SurfaceRecipe& recipe)) {
  const auto surface = make_surface(recipe.spec());
  const std::size_t resolution = recipe.kind == "genus-holes" ? 24 * recipe.genus + 12 : 48;
  const auto mesh = surface->reference_mesh(resolution);
  assert_matches(verify::topology(mesh.complex), surface->truth());
  // The recipe's sample is what it says: the requested count (or fewer for Poisson).
  const Sample s = sample(recipe);
  RC_ASSERT(s.written <= s.requested);
  RC_ASSERT(s.requested == recipe.points);
}

// Truth from the classification theorem (χ = 2 − 2g − b or 2 − k − b) for the normal-form
// word; topology() sees only the glued triangles.
RC_GTEST_PROP(Generators, PolygonWordSurfaceVerifiesToTruth, (const PolygonWordSurface& surface)) {
  assert_matches(verify::topology(surface.complex), surface.truth);
}

}  // namespace
}  // namespace isopeel::generators
