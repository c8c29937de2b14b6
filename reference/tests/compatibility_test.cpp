/// \file compatibility_test.cpp
/// Compatibility of peel sequences (§2.2) on the paper's Figure 1 situation and on one tet,
/// as data. (Replaying these sequences on the complex, and the outputs' topology, are in
/// sequence_validation_test.cpp.)

#include <cmath>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/compatibility.hpp>

#include "figure_one.hpp"

namespace isopeel::reference {
namespace {

// Figure 1 (figure_one.hpp). Sequences: {e2, e1} peels σ at e2 then τ at e1;
// {e3, e2} peels τ at e3 then σ at e2; {e4, e1} peels σ at e4 then τ at e1. By the
// definition: {e2,e1} and {e3,e2} agree on σ (e2) and use vertex-disjoint edges on τ
// (e1, e3): compatible. {e4,e1} peels σ at e4, which shares a with e2: compatible with
// neither.
using namespace figure_one;

PeelSequence sequence(std::vector<PeelStep> steps) {
  PeelSequence s;
  s.point_count = 5;
  s.points_hash = "fnv1a64:figure-1";
  s.alpha = 1.0;
  s.order = "hand-made";
  s.steps = std::move(steps);
  return s;
}

TEST(Compatibility, FigureOneE2E1AndE3E2AreCompatible) {
  const auto r = compare_sequences(sequence({{kSigma, kE2}, {kTau, kE1}}),
                                   sequence({{kTau, kE3}, {kSigma, kE2}}));
  EXPECT_TRUE(r.same_complex);
  EXPECT_TRUE(r.compatible);
  EXPECT_TRUE(r.witnesses.empty());
  EXPECT_EQ(r.peeled_by_both, 2U);
  EXPECT_EQ(r.same_edge, 1U);       // σ at e2 in both
  EXPECT_EQ(r.opposite_edges, 1U);  // τ at e1 and e3
  EXPECT_TRUE(r.only_in_a.empty());
  EXPECT_TRUE(r.only_in_b.empty());
}

TEST(Compatibility, FigureOneE4E1IsCompatibleWithNeither) {
  const auto e4e1 = sequence({{kSigma, kE4}, {kTau, kE1}});
  for (const auto& other :
       {sequence({{kSigma, kE2}, {kTau, kE1}}), sequence({{kTau, kE3}, {kSigma, kE2}})}) {
    const auto r = compare_sequences(e4e1, other);
    EXPECT_FALSE(r.compatible);
    ASSERT_EQ(r.witnesses.size(), 1U);
    const auto& w = r.witnesses[0];
    EXPECT_EQ(w.tet, kSigma);
    EXPECT_EQ(w.edge_a, kE4);
    EXPECT_EQ(w.edge_b, kE2);
    EXPECT_EQ(w.shared, std::vector<VertexId>{0});  // e2 = ab and e4 = ac share a
    EXPECT_EQ(w.step_a, 0U);
  }
}

TEST(Compatibility, SingleTetOppositeEdgesCompatibleAdjacentNot) {
  // One tet 0123: 01 and 23 are vertex-disjoint, 01 and 02 share vertex 0 (by definition).
  const Tetrahedron t{0, 1, 2, 3};
  EXPECT_TRUE(compare_sequences(sequence({{t, {0, 1}}}), sequence({{t, {2, 3}}})).compatible);
  const auto r = compare_sequences(sequence({{t, {0, 1}}}), sequence({{t, {0, 2}}}));
  EXPECT_FALSE(r.compatible);
  ASSERT_EQ(r.witnesses.size(), 1U);
  EXPECT_EQ(r.witnesses[0].shared, std::vector<VertexId>{0});
}

TEST(Compatibility, TetsPeeledByOnlyOneAreListedAndDoNotMatter) {
  // Compatibility only constrains tets peeled by both (§2.2: "may differ in length").
  const auto r =
      compare_sequences(sequence({{kSigma, kE2}, {kTau, kE1}}), sequence({{kSigma, kE2}}));
  EXPECT_TRUE(r.compatible);
  EXPECT_EQ(r.only_in_a, std::vector<Tetrahedron>{kTau});
  EXPECT_TRUE(r.only_in_b.empty());
}

TEST(Compatibility, DifferentComplexesAreFlagged) {
  auto b = sequence({{kSigma, kE2}});
  b.alpha = std::nextafter(1.0, 2.0);  // one ulp: a different α-complex in general
  EXPECT_FALSE(compare_sequences(sequence({{kSigma, kE2}}), b).same_complex);
}

TEST(Compatibility, ATetPeeledTwiceIsBadInput) {
  try {
    (void)compare_sequences(sequence({{kSigma, kE2}, {kSigma, kE4}}), sequence({}), "a.json");
    ADD_FAILURE() << "not rejected";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "a.json: steps 0 and 1 both peel tet [0,1,2,3]");
  }
}

}  // namespace
}  // namespace isopeel::reference
