/// \file peel_properties.cpp
/// The paper's claims about peeling (§2.2, Propositions 2, 3, 6, 7) as properties on
/// α-complexes of sampled surfaces. Each property names the claim and the condition it
/// relies on; samples are generated from recipes (see peel_support.hpp) so that failures
/// shrink to the simplest surface and print a command line that replays them.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <isopeel/generators/arbitrary.hpp>
#include <isopeel/reference/compatibility.hpp>
#include <isopeel/reference/flatness.hpp>
#include <isopeel/verify/homology.hpp>
#include <isopeel/verify/output_comparison.hpp>

#include "peel_support.hpp"

namespace isopeel::property_tests {
namespace {

reference::AlphaComplex complex_of(const std::vector<Point3>& points) {
  return reference::alpha_complex(points);  // default α = 6 × largest NN distance (§5)
}

// §2.2: "Each peel keeps V − E + F − T and the homotopy type." No condition on K: any peel
// sequence of any α-complex. Checked after every single peel of a random sequence: χ, and
// the Betti numbers over Z/2 (ranks of the boundary matrices, verify/homology.hpp) — equal
// homology is implied by equal homotopy type, so a change refutes the claim.
RC_GTEST_PROP(Peeling, EverySinglePeelKeepsEulerCharacteristicAndHomology,
              (generators::SurfaceRecipe recipe, std::uint64_t order_seed)) {
  recipe = curved(recipe);
  recipe.points = std::min<std::size_t>(recipe.points, 200);  // Betti after every peel
  const auto sample = generators::sample(recipe);
  RC_PRE(sample.points.size() >= 20);
  const auto k = complex_of(sample.points);
  const long chi = k.complex.euler_characteristic();
  const auto betti = verify::betti_numbers_mod2(alive_simplices(k.complex));
  auto peeled = k.complex;
  std::size_t peels = 0;
  random_peel(peeled, sample.points, RandomOrder::Anything, order_seed,
              [&](const reference::PeelableComplex& now) {
                ++peels;
                RC_ASSERT(now.euler_characteristic() == chi);
                RC_ASSERT(verify::betti_numbers_mod2(alive_simplices(now)) == betti);
              });
  RC_CLASSIFY(peels == 0, "no tetrahedra");
}

// Proposition 2: two compatible sequences that both remove all tetrahedra give isotopic
// (so topologically equal) 2-complexes — for any simplicial 3-complex. The sequences are
// random with a top-down preference and different seeds; when they happen to be
// compatible and complete, the outputs must be topologically equal (Identical or
// TopologicallyEqual). Incompatible pairs are classified, not asserted (Prop 2 says nothing).
RC_GTEST_PROP(Proposition2, CompatibleCompleteSequencesGiveTopologicallyEqualOutputs,
              (generators::SurfaceRecipe recipe, std::uint64_t seed_a, std::uint64_t seed_b)) {
  recipe = curved(recipe);
  recipe.points = std::min<std::size_t>(recipe.points, 1200);
  const auto sample = generators::sample(recipe);
  RC_PRE(sample.points.size() >= 20);
  const auto k = complex_of(sample.points);
  const auto none = [](const reference::PeelableComplex&) {};
  auto ka = k.complex;
  auto kb = k.complex;
  const auto a = as_sequence(
      k, random_peel(ka, sample.points, RandomOrder::TopDownPreferred, seed_a, none), "random");
  const auto b = as_sequence(
      k, random_peel(kb, sample.points, RandomOrder::TopDownPreferred, seed_b, none), "random");
  const bool complete = ka.counts().tetrahedra == 0 && kb.counts().tetrahedra == 0;
  const auto verdict = reference::compare_sequences(a, b);
  RC_ASSERT(verdict.same_complex);
  RC_CLASSIFY(verdict.compatible, "compatible");
  RC_CLASSIFY(complete, "both complete");
  if (verdict.compatible && complete) {
    const auto outputs = verify::compare_outputs(ka.alive_triangles(), kb.alive_triangles());
    RC_ASSERT(outputs.relation != verify::OutputRelation::TopologicallyDifferent);
  }
}

// Proposition 6 (α = O(ε)ρ, inside the window): every tetrahedron of C_α(P) is 2-2-flat.
// Proposition 7: then any two top-down sequences are compatible — here PEEL's greedy
// top-down sequence against a random top-down one. The window is checked on the measured
// ε, ρ and α of each sample (cases outside it are discarded). Flatness uses the default
// threshold of reference/flatness.hpp.
RC_GTEST_PROP(Proposition6and7, InWindowTetsAreTwoTwoFlatAndTopDownSequencesCompatible, ()) {
  const auto recipe = *dense_recipe(/*with_boundary=*/true, /*closed=*/true);
  RC_LOG() << recipe << '\n';
  const auto m = measure(recipe);
  RC_PRE(m.quality.in_window);
  const auto k = complex_of(m.points);
  const auto flatness = reference::classify_tets(m.points, k.complex.tetrahedra());
  RC_ASSERT(flatness.one_three_flat == 0);
  RC_ASSERT(flatness.not_flat == 0);
  RC_ASSERT(flatness.two_two_flat == k.complex.tetrahedra().size());

  const auto greedy = reference::peel(k.complex, {}, m.points);
  auto kr = k.complex;
  const auto random =
      as_sequence(k,
                  random_peel(kr, m.points, RandomOrder::TopDownPreferred, recipe.seed,
                              [](const reference::PeelableComplex&) {}),
                  "random top-down");
  auto greedy_sequence = greedy.sequence;
  greedy_sequence.point_count = k.point_count;
  greedy_sequence.alpha = k.alpha;
  RC_ASSERT(reference::top_down_steps(m.points, greedy_sequence).all_top_down());
  RC_ASSERT(reference::top_down_steps(m.points, random).all_top_down());
  RC_ASSERT(reference::compare_sequences(greedy_sequence, random).compatible);
}

}  // namespace
}  // namespace isopeel::property_tests
