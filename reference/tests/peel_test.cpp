/// \file peel_test.cpp
/// The peel step (§2.2), the dihedral angle, and the PEEL loop on hand-built complexes.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/dihedral_angle.hpp>
#include <isopeel/reference/peel.hpp>
#include <isopeel/verify/closure.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

constexpr double kPi = std::numbers::pi;

PeelOptions with_order(PeelOrder order) {
  PeelOptions options;
  options.order = order;
  return options;
}

// Regular tetrahedron: every dihedral angle is acos(1/3) (textbook value, ≈ 70.53°).
TEST(DihedralAngle, RegularTetrahedron) {
  const Point3 a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1};
  EXPECT_NEAR(dihedral_angle(a, b, c, d), std::acos(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(dihedral_angle(c, d, a, b), std::acos(1.0 / 3.0), 1e-12);
}

// Corner tetrahedron 0, e_x, e_y, e_z: the faces on the x axis are the planes z=0 and y=0,
// at a right angle; coplanar points on both sides of the axis give π, on one side 0.
TEST(DihedralAngle, RightFlatAndZero) {
  EXPECT_NEAR(dihedral_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPi / 2, 1e-12);
  EXPECT_NEAR(dihedral_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, -1, 0}), kPi, 1e-12);
  EXPECT_NEAR(dihedral_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 2, 0}), 0.0, 1e-12);
}

const std::vector<Point3> kCorner{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// A lone tetrahedron is peelable by each of its 6 edges (each edge lies on exactly the
// tet's own 2 triangles); one peel leaves V=4, E=5, F=2, T=0: χ = 1 before and after.
TEST(PeelStep, LoneTetrahedronByEachEdge) {
  const PeelableComplex k0 = PeelableComplex::of_tetrahedra(4, {{0, 1, 2, 3}});
  for (SimplexId e = 0; e < 6; ++e) {
    PeelableComplex k = k0;
    ASSERT_TRUE(is_peelable(k, 0, e)) << "edge " << e;
    peel_step(k, 0, e);
    EXPECT_EQ(k.counts(), (ComplexCounts{4, 5, 2, 0, 1})) << "edge " << e;
    EXPECT_FALSE(k.edge_alive(e));
    // The two triangles left are those without the peeled edge: both contain the opposite.
    const Edge opposite = verify::opposite_edge(k.tetrahedra()[0], k.edges()[e]);
    for (const auto& t : k.alive_triangles().triangles) {
      EXPECT_TRUE(std::find(t.begin(), t.end(), opposite[0]) != t.end());
      EXPECT_TRUE(std::find(t.begin(), t.end(), opposite[1]) != t.end());
    }
  }
}

TEST(PeelStep, RefusesNonPeelableSteps) {
  PeelableComplex k = PeelableComplex::of_tetrahedra(5, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  const SimplexId shared_edge = *k.find_edge(0, 1);  // on triangles 012, 013, 014
  EXPECT_FALSE(is_peelable(k, 0, shared_edge));
  EXPECT_THROW(peel_step(k, 0, shared_edge), std::invalid_argument);
  EXPECT_EQ(k.counts().tetrahedra, 2u);  // nothing changed
  const SimplexId other_tets_edge = *k.find_edge(0, 4);
  EXPECT_FALSE(is_peelable(k, 0, other_tets_edge));  // not an edge of tet 0
  EXPECT_TRUE(is_peelable(k, 1, other_tets_edge));
}

// Two tets sharing triangle 012: only the 6 edges not on the shared triangle are peelable
// (they lie on 2 triangles, the shared-triangle edges on 3). PEEL removes both tets:
// before (5, 9, 7, 2), χ = 1; after (5, 7, 3, 0), χ = 5 − 7 + 3 = 1.
TEST(Peel, TwoTetrahedraSharingATriangle) {
  const std::vector<Point3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  const PeelableComplex k = PeelableComplex::of_tetrahedra(5, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  for (const PeelOrder order : {PeelOrder::TopDown, PeelOrder::Any, PeelOrder::BottomUp}) {
    const PeelResult r = peel(k, with_order(order), points);
    EXPECT_EQ(r.before, (ComplexCounts{5, 9, 7, 2, 1}));
    EXPECT_EQ(r.after, (ComplexCounts{5, 7, 3, 0, 1}));
    EXPECT_TRUE(r.stuck.empty());
    ASSERT_EQ(r.sequence.steps.size(), 2u);
    EXPECT_EQ(r.sequence.order, to_string(order));
    EXPECT_EQ(r.surface.triangles.size(), 3u);
    EXPECT_TRUE(r.leftover_edges.empty());
    EXPECT_TRUE(r.leftover_vertices.empty());
  }
}

// A 2-2-flat sliver (§3.3): 0 and 2 low on the y axis, 1 and 3 high on the x axis. Looking
// from above, the square 0,1,2,3 has diagonals 02 and 13: the sliver's dihedral angles are
// π − O(h) at 02 and 13 and O(h) at the 4 square sides. We lift 3 a bit more than 1 so the
// two diagonals' angles differ; then each order's choice follows from the definitions:
// top-down → the largest angle (one of the diagonals), bottom-up → the smallest (a side),
// any → edge 01, the first edge in verify::edges_of() order (every edge of a lone tet is peelable).
TEST(Peel, SliverOrders) {
  const double h = 0.05;
  const std::vector<Point3> p{{0, 1, -h}, {1, 0, h}, {0, -1, -h}, {-1, 0, 1.5 * h}};
  const PeelableComplex k = PeelableComplex::of_tetrahedra(4, {{0, 1, 2, 3}});
  const Tetrahedron tet{0, 1, 2, 3};
  std::array<double, 6> angles{};
  for (std::size_t i = 0; i < 6; ++i) {
    const Edge e = verify::edges_of(tet)[i];
    const Edge o = verify::opposite_edge(tet, e);
    angles[i] = dihedral_angle(p[e[0]], p[e[1]], p[o[0]], p[o[1]]);
  }
  // Independent check that this is 2-2-flat: exactly the diagonals 02 (index 1) and 13
  // (index 4) are large (≥ π − kFlatAngleThreshold = 150°).
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(is_top_down(angles[i]), i == 1 || i == 4) << i;
  const auto largest =
      static_cast<std::size_t>(std::max_element(angles.begin(), angles.end()) - angles.begin());
  const auto smallest =
      static_cast<std::size_t>(std::min_element(angles.begin(), angles.end()) - angles.begin());

  const PeelResult top = peel(k, with_order(PeelOrder::TopDown), p);
  ASSERT_EQ(top.sequence.steps.size(), 1u);
  EXPECT_EQ(top.sequence.steps[0].edge, verify::edges_of(tet)[largest]);
  EXPECT_DOUBLE_EQ(top.sequence.steps[0].dihedral, angles[largest]);
  EXPECT_EQ(top.top_down_peels, 1u);
  // One peel: the smallest peel angle is that peel's angle, computed above from the points.
  ASSERT_TRUE(top.smallest_peel_dihedral.has_value());
  EXPECT_DOUBLE_EQ(*top.smallest_peel_dihedral, angles[largest]);

  const PeelResult bottom = peel(k, with_order(PeelOrder::BottomUp), p);
  ASSERT_EQ(bottom.sequence.steps.size(), 1u);
  EXPECT_EQ(bottom.sequence.steps[0].edge, verify::edges_of(tet)[smallest]);
  EXPECT_EQ(bottom.other_peels, 1u);
  ASSERT_TRUE(bottom.smallest_peel_dihedral.has_value());
  EXPECT_DOUBLE_EQ(*bottom.smallest_peel_dihedral, angles[smallest]);

  const PeelResult any = peel(k, with_order(PeelOrder::Any), p);
  ASSERT_EQ(any.sequence.steps.size(), 1u);
  EXPECT_EQ(any.sequence.steps[0].edge, (Edge{0, 1}));
}

// A tie: the symmetric sliver has equal angles at both diagonals 02 and 13 (mirror symmetry
// x ↔ y maps one onto the other); the documented tie-break takes the smaller edge, 02.
TEST(Peel, TopDownTieTakesSmallerEdge) {
  const double h = 0.05;
  const std::vector<Point3> p{{0, 1, -h}, {1, 0, h}, {0, -1, -h}, {-1, 0, h}};
  const PeelableComplex k = PeelableComplex::of_tetrahedra(4, {{0, 1, 2, 3}});
  ASSERT_EQ(dihedral_angle(p[0], p[2], p[1], p[3]), dihedral_angle(p[1], p[3], p[0], p[2]));
  const PeelResult r = peel(k, PeelOptions{}, p);
  ASSERT_EQ(r.sequence.steps.size(), 1u);
  EXPECT_EQ(r.sequence.steps[0].edge, (Edge{0, 2}));
}

// Stuck: a tetrahedron 0123 with one extra triangle hung on each of its 6 edges (apex
// vertices 4..9). Every edge of the tet then lies on 3 triangles, so no peel is possible
// (§2.2). V = 10, E = 6 + 12 = 18, F = 4 + 6 = 10, T = 1: χ = 1.
TEST(Peel, StuckTetrahedronIsReported) {
  verify::SimplicialComplex3 lists;
  lists.vertex_count = 10;
  lists.tetrahedra = {{0, 1, 2, 3}};
  VertexId apex = 4;
  for (const Edge& e : verify::edges_of(Tetrahedron{0, 1, 2, 3})) {
    lists.triangles.push_back({e[0], e[1], apex++});
  }
  std::vector<Point3> p(10, Point3{0, 0, 0});
  p[1] = {1, 0, 0};
  p[2] = {0, 1, 0};
  p[3] = {0, 0, 1};
  const PeelResult r = peel(PeelableComplex(verify::closure(lists)), PeelOptions{}, p);
  EXPECT_TRUE(r.sequence.steps.empty());
  EXPECT_EQ(r.before, (ComplexCounts{10, 18, 10, 1, 1}));
  EXPECT_EQ(r.after, r.before);
  ASSERT_EQ(r.stuck.size(), 1u);
  EXPECT_EQ(r.stuck[0].tet, (Tetrahedron{0, 1, 2, 3}));
  for (const auto count : r.stuck[0].edge_triangle_counts) EXPECT_EQ(count, 3u);
  EXPECT_FALSE(r.smallest_peel_dihedral.has_value());  // nothing was peeled
}

// A strip of 3 tets 0123, 1234, 2345, each sharing a triangle with the next. Edges 01, 14
// and 45 lie only on the two triangles of their own tet, so each tet stays peelable until it
// is peeled: every order must peel all 3 (no stuck). Counted by hand: V = 6, E = 12 (01 02 03
// 12 13 23 14 24 34 25 35 45), F = 4 + 3 + 3 = 10, T = 3: χ = 1, kept by each peel.
TEST(Peel, StripOfThreeTetrahedra) {
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, 2}};
  const PeelableComplex k =
      PeelableComplex::of_tetrahedra(6, {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}});
  EXPECT_EQ(k.counts(), (ComplexCounts{6, 12, 10, 3, 1}));
  for (const PeelOrder order : {PeelOrder::TopDown, PeelOrder::Any, PeelOrder::BottomUp}) {
    const PeelResult r = peel(k, with_order(order), p);
    EXPECT_TRUE(r.stuck.empty()) << to_string(order);
    EXPECT_EQ(r.sequence.steps.size(), 3u);
    // 3 peels remove 3 edges and 6 triangles: E = 9, F = 4, χ = 6 − 9 + 4 = 1.
    EXPECT_EQ(r.after, (ComplexCounts{6, 9, 4, 0, 1})) << to_string(order);
  }
}

TEST(PeelOrder, NamesRoundTrip) {
  for (const PeelOrder order : {PeelOrder::TopDown, PeelOrder::Any, PeelOrder::BottomUp}) {
    EXPECT_EQ(parse_peel_order(to_string(order)), order);
  }
  EXPECT_THROW((void)parse_peel_order("sideways"), InputError);
}

}  // namespace
}  // namespace isopeel::reference
