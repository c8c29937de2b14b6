/// \file theorem_properties.cpp
/// Theorems 1 and 3 as properties, and the conditions they need shown by what happens
/// without them: PEEL's output on samples inside the window has the surface's topology;
/// outside it the diagnosis (measured ε, α and the window of sample_quality.hpp — what
/// `isopeel conditions` prints) says so; and the counter-examples the paper's conditions
/// exclude (no top-down preference, off-surface noise) keep showing.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <isopeel/generators/catalog.hpp>
#include <isopeel/generators/sample_quality.hpp>
#include <isopeel/generators/sampler.hpp>
#include <isopeel/reference/reconstruction.hpp>
#include <isopeel/verify/surface_truth.hpp>

#include "peel_support.hpp"

namespace isopeel::property_tests {
namespace {

reference::PeelReconstruction reconstruct(const std::vector<Point3>& points,
                                          reference::PeelOrder order,
                                          std::optional<double> alpha = std::nullopt) {
  reference::ReconstructionOptions options;
  options.alpha_complex.alpha = alpha;
  options.peel = {order, false};
  return reference::reconstruct_with_peel(points, options);
}

/// No stuck tetrahedron, and the output has Σ's invariants (verify::compare_to_truth).
bool is_right(const reference::PeelReconstruction& r, const verify::SurfaceTruth& truth) {
  return r.peel.stuck.empty() && verify::compare_to_truth(r.oriented.report, truth).empty();
}

void assert_matches_truth(const reference::PeelReconstruction& r,
                          const verify::SurfaceTruth& truth) {
  RC_ASSERT(r.peel.stuck.empty());
  const auto mismatches = verify::compare_to_truth(r.oriented.report, truth);
  RC_LOG() << verify::to_string(mismatches) << '\n';
  RC_ASSERT(mismatches.empty());
}

// Theorem 1 (closed Σ, 6ερ ≤ α ≤ 6ερ + O(ερ)): PEEL's output is a manifold isotopic to Σ —
// we check what isotopy implies and verify can see: no stuck tetrahedra, a manifold with
// Σ's components, χ, boundary loops (none) and orientability. The hypothesis is checked on
// the measured sample (RC_PRE on the window), so the property never passes vacuously on a
// sample the theorem says nothing about.
RC_GTEST_PROP(Theorem1, ClosedSurfaceInWindowIsReconstructed, ()) {
  const auto recipe = *dense_recipe(/*with_boundary=*/false, /*closed=*/true);
  RC_LOG() << recipe << '\n';
  const auto m = measure(recipe);
  RC_PRE(m.quality.in_window);
  assert_matches_truth(reconstruct(m.points, reference::PeelOrder::TopDown), m.truth);
}

// Theorem 3 (Σ with boundary, 6ερ < α ≤ 6ερ + O(ερ), ε small): PEEL(P, α) is isotopic to Σ,
// non-orientable Σ (Möbius band, 3-twisted band) included.
RC_GTEST_PROP(Theorem3, SurfaceWithBoundaryInWindowIsReconstructed, ()) {
  const auto recipe = *dense_recipe(/*with_boundary=*/true, /*closed=*/false);
  RC_LOG() << recipe << '\n';
  const auto m = measure(recipe);
  RC_PRE(m.quality.in_window);
  assert_matches_truth(reconstruct(m.points, reference::PeelOrder::TopDown), m.truth);
}

// Outside the window the theorems promise nothing; what must hold is the diagnosis. With α
// scaled below 6ερ (factor < 1 of the measured 6ερ) or above ρ/2, the measured verdict is
// "outside"; what PEEL then does is recorded (classified), not asserted.
RC_GTEST_PROP(Theorem3, OutsideWindowIsDiagnosedAndOutcomeRecorded, (bool too_large)) {
  const auto recipe = *dense_recipe(/*with_boundary=*/true, /*closed=*/false);
  const auto surface = generators::make_surface(recipe.spec);
  generators::SamplerOptions sampler;
  sampler.n = recipe.points / 4;  // also sparser than the dense recipe
  sampler.seed = recipe.seed;
  const auto points = generators::sample(*surface, sampler).points;
  const auto at_default = generators::measure_sample(*surface, points);
  generators::QualityOptions options;
  options.alpha =
      too_large ? 0.75 * surface->reach_lower_bound() : 0.5 * at_default.six_epsilon_rho;
  const auto q = generators::measure_sample(*surface, points, options);
  RC_ASSERT(!q.in_window);
  const auto r = reconstruct(points, reference::PeelOrder::TopDown, q.alpha);
  const bool correct = is_right(r, surface->truth());
  RC_CLASSIFY(too_large, "alpha above rho/2");
  RC_CLASSIFY(correct, "topology right anyway");
  RC_CLASSIFY(!r.peel.stuck.empty(), "stuck");
}

// Counter-example the top-down rule exists for (§3.3, and measured by the prototype of the
// PEEL issue: 1–6 non-manifold edges on Möbius samples of 10k–1M points): peeling by the
// first peelable edge ("any" order) instead of top-down. A search, not a property: among a
// few dense Möbius samples inside the window, at least one where top-down is right and "any"
// is not. Fails if the phenomenon disappears (then this no longer tests the condition).
TEST(CounterExamples, PeelingWithoutTopDownPreferenceCanBreakTheManifold) {
  const auto surface = generators::make_surface("moebius");
  const auto truth = surface->truth();
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 6 && found == 0; ++seed) {
    generators::SamplerOptions sampler;
    sampler.n = 12000;
    sampler.seed = seed;
    const auto points = generators::sample(*surface, sampler).points;
    const auto top_down = reconstruct(points, reference::PeelOrder::TopDown);
    const auto any = reconstruct(points, reference::PeelOrder::Any);
    if (is_right(top_down, truth) && !is_right(any, truth)) ++found;
  }
  EXPECT_GT(found, 0) << "no Möbius sample where the 'any' order fails and top-down does not";
}

// Counter-example for the noise-free sampling condition (the paper: "Our algorithm is not
// geared to handle noise"; the prototype: jitter of 0.05 × spacing left 600 stuck tets at
// 100k points): off-surface noise of a few percent of the spacing leaves stuck tetrahedra.
TEST(CounterExamples, OffSurfaceNoiseLeavesStuckTetrahedra) {
  const auto surface = generators::make_surface("annulus");
  generators::SamplerOptions clean;
  clean.n = 20000;
  clean.seed = 3;
  const auto spacing = generators::sample(*surface, clean).spacing;
  generators::SamplerOptions noisy = clean;
  noisy.kind = generators::SamplerKind::Noisy;
  noisy.noise = 0.05 * spacing;
  const auto r =
      reconstruct(generators::sample(*surface, noisy).points, reference::PeelOrder::TopDown);
  EXPECT_GT(r.peel.stuck.size(), 0u);
}

}  // namespace
}  // namespace isopeel::property_tests
