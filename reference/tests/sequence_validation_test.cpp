/// \file sequence_validation_test.cpp
/// Replaying sequences on hand-built complexes (the paper's Figure 1, one tet), tampered
/// sequences caught at the right step, Proposition 2's output comparison, and the comparison
/// of a result with a mesh.

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include <isopeel/reference/compatibility.hpp>
#include <isopeel/reference/sequence_validation.hpp>
#include <isopeel/verify/output_comparison.hpp>

#include "figure_one.hpp"

namespace isopeel::reference {
namespace {

using namespace figure_one;  // Figure 1 of the paper (figure_one.hpp)

PeelableComplex figure_one() {
  return PeelableComplex::of_tetrahedra(5, {kSigma, kTau});
}

PeelSequence sequence(std::vector<PeelStep> steps) {
  PeelSequence s;
  s.point_count = 5;
  s.alpha = 1.0;
  s.steps = std::move(steps);
  return s;
}

std::set<Triangle> triples(const verify::TriangleComplex& k) {
  std::set<Triangle> s;
  for (auto t : k.triangles) {
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

TEST(SequenceValidation, FigureOneSequencesAreValidAndPeelEverything) {
  // By §2.2 by hand: in K, ab and ac lie on σ's two triangles only (peelable); de on τ's two
  // only; after σ is peeled at ab or ac, bc lies on bcd and bce only.
  for (const auto& s :
       {sequence({{kSigma, kE2}, {kTau, kE1}}), sequence({{kTau, kE3}, {kSigma, kE2}}),
        sequence({{kSigma, kE4}, {kTau, kE1}})}) {
    const auto v = replay_sequence(figure_one(), s);
    EXPECT_TRUE(v.valid()) << v.first_invalid->reason;
    EXPECT_TRUE(v.removes_all_tetrahedra);
    EXPECT_EQ(v.applied_steps, 2U);
    // Closure of two tets sharing a triangle: V=5, E=9, F=7, T=2, χ=1; two peels remove
    // 2 tets, 4 triangles, 2 edges: χ unchanged.
    EXPECT_EQ(v.before, (ComplexCounts{5, 9, 7, 2, 1}));
    EXPECT_EQ(v.after, (ComplexCounts{5, 7, 3, 0, 1}));
  }
}

TEST(SequenceValidation, FigureOneCompatibleOutputsAreTopologicallyEqual) {
  // {e2,e1} leaves acd, bde, cde; {e3,e2} leaves acd, bcd, bce (by hand): different
  // triangles, both a strip of three triangles, i.e. a disk (Proposition 2: isotopic).
  const auto a = replay_sequence(figure_one(), sequence({{kSigma, kE2}, {kTau, kE1}}));
  const auto b = replay_sequence(figure_one(), sequence({{kTau, kE3}, {kSigma, kE2}}));
  EXPECT_EQ(triples(a.result.alive_triangles()),
            (std::set<Triangle>{{0, 2, 3}, {1, 3, 4}, {2, 3, 4}}));
  EXPECT_EQ(triples(b.result.alive_triangles()),
            (std::set<Triangle>{{0, 2, 3}, {1, 2, 3}, {1, 2, 4}}));
  const auto c = compare_outputs(a.result.alive_triangles(), b.result.alive_triangles());
  EXPECT_EQ(c.relation, verify::OutputRelation::TopologicallyEqual);
  EXPECT_EQ(c.a.classification, "disk");
}

TEST(SequenceValidation, SingleTetOppositeAndAdjacentEdges) {
  // One tet: peel at 01 leaves 023, 123; at 23 leaves 012, 013 (by §2.2): two disks.
  const Tetrahedron t{0, 1, 2, 3};
  auto one = [&](Edge e) {
    return replay_sequence(PeelableComplex::of_tetrahedra(4, {t}), sequence({{t, e}}));
  };
  const auto a = one({0, 1});
  const auto b = one({2, 3});
  const auto c = one({0, 2});
  ASSERT_TRUE(a.removes_all_tetrahedra && b.removes_all_tetrahedra && c.removes_all_tetrahedra);
  EXPECT_EQ(triples(a.result.alive_triangles()), (std::set<Triangle>{{0, 2, 3}, {1, 2, 3}}));
  const auto opposite = compare_outputs(a.result.alive_triangles(), b.result.alive_triangles());
  EXPECT_EQ(opposite.relation, verify::OutputRelation::TopologicallyEqual);  // Prop 2, k = 1
  EXPECT_TRUE(compare_sequences(sequence({{t, {0, 1}}}), sequence({{t, {2, 3}}})).compatible);
  // Adjacent edges: incompatible by definition; the outputs are still both disks here —
  // Proposition 2 gives isotopy for compatible sequences, it does not say the converse.
  EXPECT_FALSE(compare_sequences(sequence({{t, {0, 1}}}), sequence({{t, {0, 2}}})).compatible);
  EXPECT_EQ(compare_outputs(a.result.alive_triangles(), c.result.alive_triangles()).relation,
            verify::OutputRelation::TopologicallyEqual);
}

TEST(SequenceValidation, TamperedStepsAreCaughtAtTheRightStep) {
  {  // τ at bc first: bc lies on abc (σ's), bcd and bce: 3 alive triangles.
    const auto v = replay_sequence(figure_one(), sequence({{kTau, kE1}, {kSigma, kE2}}));
    ASSERT_FALSE(v.valid());
    EXPECT_EQ(v.first_invalid->step, 0U);
    EXPECT_EQ(v.first_invalid->problem, StepProblem::NotPeelable);
    EXPECT_EQ(v.first_invalid->edge_triangles, 3U);
    EXPECT_EQ(v.first_invalid->reason,
              "step 0: tet [1,2,3,4] is not peelable by edge [1,2]: the edge has 3 alive "
              "triangles, peelable needs exactly the tet's 2");
    EXPECT_EQ(v.applied_steps, 0U);
    EXPECT_FALSE(v.removes_all_tetrahedra);
  }
  {  // A tet that is not in K (0124 is not a tet of the closure of σ, τ).
    const auto v = replay_sequence(figure_one(), sequence({{kSigma, kE2}, {{0, 1, 2, 4}, {1, 2}}}));
    ASSERT_FALSE(v.valid());
    EXPECT_EQ(v.first_invalid->step, 1U);
    EXPECT_EQ(v.first_invalid->problem, StepProblem::TetNotInComplex);
    EXPECT_EQ(v.applied_steps, 1U);
    EXPECT_EQ(v.after.tetrahedra, 1U);  // the valid prefix was applied
  }
  {  // σ twice: the second step finds it gone.
    const auto v = replay_sequence(figure_one(), sequence({{kSigma, kE2}, {kSigma, kE4}}));
    ASSERT_FALSE(v.valid());
    EXPECT_EQ(v.first_invalid->step, 1U);
    EXPECT_EQ(v.first_invalid->problem, StepProblem::TetAlreadyPeeled);
  }
  {  // An edge that is not an edge of its tet (only possible in memory: the parser refuses).
    const auto v = replay_sequence(figure_one(), sequence({{kSigma, {1, 4}}}));
    ASSERT_FALSE(v.valid());
    EXPECT_EQ(v.first_invalid->problem, StepProblem::EdgeNotInTet);
    EXPECT_EQ(v.first_invalid->reason,
              "step 0: tet [0,1,2,3]: edge [1,4] is not an edge of the tet");
  }
  {  // Valid but incomplete: τ is left.
    const auto v = replay_sequence(figure_one(), sequence({{kSigma, kE2}}));
    EXPECT_TRUE(v.valid());
    EXPECT_FALSE(v.removes_all_tetrahedra);
  }
}

TEST(SequenceValidation, ResultComparedWithAMeshByCoordinates) {
  const std::vector<Point3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                   {1, 1, 1}, {0, 0, 0}};  // point 5 repeats point 0's coordinates
  const verify::TriangleComplex result{6, {{0, 2, 3}, {1, 3, 4}, {2, 3, 4}}};
  // The same triangles with the mesh's own vertex numbering (reversed) and orientations;
  // mesh vertex 5 sits at point 0 = point 5 (one vertex of C_α(P)).
  const std::vector<Point3> mesh_positions{points[4], points[3], points[2],
                                           points[1], points[0], points[5]};
  verify::TriangleComplex mesh{
      6, {{5, 2, 1}, {3, 1, 0}, {0, 1, 2}}};  // point→mesh 0→5 1→3 2→2 3→1 4→0
  auto c = compare_with_mesh(result, points, mesh_positions, mesh);
  EXPECT_TRUE(c.equal);
  EXPECT_EQ(c.result_triangles, 3U);
  EXPECT_EQ(c.mesh_triangles, 3U);
  mesh.triangles[2] = {0, 1, 4};  // {4,3,0} instead of {4,3,2}
  c = compare_with_mesh(result, points, mesh_positions, mesh);
  EXPECT_FALSE(c.equal);
  EXPECT_EQ(c.only_in_result, (std::vector<Triangle>{{2, 3, 4}}));
  EXPECT_EQ(c.only_in_mesh, (std::vector<Triangle>{{0, 3, 4}}));
  auto moved = mesh_positions;
  moved[5] = {0.5, 0, 0};  // at no point
  c = compare_with_mesh(result, points, moved, mesh);
  EXPECT_FALSE(c.equal);
  EXPECT_EQ(c.unmatched_mesh_vertices, 1U);
  EXPECT_EQ(c.unmatched_mesh_triangles, 1U);
}

}  // namespace
}  // namespace isopeel::reference
