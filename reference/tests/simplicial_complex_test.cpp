/// \file simplicial_complex_test.cpp
/// SimplicialComplex3: closure, counts, incidences, removal rules.

#include <stdexcept>

#include <gtest/gtest.h>

#include <isopeel/reference/simplicial_complex.hpp>
#include <isopeel/verify/errors.hpp>

namespace isopeel::reference {
namespace {

// One tetrahedron: its closure has C(4,1)=4 vertices, C(4,2)=6 edges, C(4,3)=4 triangles,
// 1 tetrahedron; χ = 4 − 6 + 4 − 1 = 1 (a ball), by counting faces.
TEST(SimplicialComplex3, ClosureOfOneTetrahedron) {
  const SimplicialComplex3 k = SimplicialComplex3::of_tetrahedra(4, {{3, 1, 2, 0}});
  const ComplexCounts c = k.counts();
  EXPECT_EQ(c.vertices, 4u);
  EXPECT_EQ(c.edges, 6u);
  EXPECT_EQ(c.triangles, 4u);
  EXPECT_EQ(c.tetrahedra, 1u);
  EXPECT_EQ(c.euler_characteristic, 1);
  // Stored sorted (the input listed 3, 1, 2, 0).
  EXPECT_EQ(k.tetrahedra()[0], (TetKey{0, 1, 2, 3}));
  // Each edge of a lone tetrahedron lies on exactly its 2 triangles; each triangle on 1 tet.
  for (SimplexId e = 0; e < 6; ++e) EXPECT_EQ(k.alive_triangle_count(e), 2u);
  for (SimplexId t = 0; t < 4; ++t) EXPECT_EQ(k.alive_tetrahedron_count(t), 1u);
  // Face i of the tet is the one without vertex i, by the documented convention.
  const auto faces = k.tetrahedron_triangles(0);
  EXPECT_EQ(k.triangles()[faces[0]], (TriangleKey{1, 2, 3}));
  EXPECT_EQ(k.triangles()[faces[3]], (TriangleKey{0, 1, 2}));
}

// Two tetrahedra sharing triangle 012: V=5, E=9 (6+6−3 shared), F=7 (4+4−1), T=2;
// χ = 5 − 9 + 7 − 2 = 1. Edges 01, 02, 12 lie on 3 triangles (the shared one and one per tet).
TEST(SimplicialComplex3, TwoTetrahedraSharingATriangle) {
  const SimplicialComplex3 k = SimplicialComplex3::of_tetrahedra(5, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  const ComplexCounts c = k.counts();
  EXPECT_EQ(c, (ComplexCounts{5, 9, 7, 2, 1}));
  EXPECT_EQ(k.alive_triangle_count(*k.find_edge(1, 0)), 3u);
  EXPECT_EQ(k.alive_triangle_count(*k.find_edge(0, 3)), 2u);
  EXPECT_EQ(k.alive_tetrahedron_count(*k.find_triangle({2, 0, 1})), 2u);
  EXPECT_EQ(k.triangle_tetrahedra(*k.find_triangle({0, 1, 2})).size(), 2u);
  EXPECT_FALSE(k.find_edge(3, 4).has_value());  // 3 and 4 are in no common simplex
}

// Extra lower-dimensional simplices are kept: an isolated vertex and a dangling edge.
// V = 3 (0, 1, 5), E = 1, χ = 3 − 1 = 2 (two components, both contractible).
TEST(SimplicialComplex3, KeepsIsolatedVerticesAndEdges) {
  SimplexLists lists;
  lists.vertex_count = 6;
  lists.vertices = {5};
  lists.edges = {{1, 0}};
  const SimplicialComplex3 k(lists);
  EXPECT_EQ(k.counts(), (ComplexCounts{3, 1, 0, 0, 2}));
  EXPECT_EQ(k.vertices(), (std::vector<VertexId>{0, 1, 5}));
}

TEST(SimplicialComplex3, RejectsBadSimplices) {
  EXPECT_THROW((void)SimplicialComplex3::of_tetrahedra(4, {{0, 1, 1, 2}}), InputError);
  EXPECT_THROW((void)SimplicialComplex3::of_tetrahedra(3, {{0, 1, 2, 3}}), InputError);
}

// Removal keeps a complex: a triangle of an alive tet and an edge of an alive triangle
// cannot go; after the tet goes, its face can.
TEST(SimplicialComplex3, RemovalKeepsClosure) {
  SimplicialComplex3 k = SimplicialComplex3::of_tetrahedra(4, {{0, 1, 2, 3}});
  const SimplexId t = *k.find_triangle({0, 1, 2});
  const SimplexId e = *k.find_edge(0, 1);
  EXPECT_THROW(k.remove_triangle(t), std::invalid_argument);
  EXPECT_THROW(k.remove_edge(e), std::invalid_argument);
  k.remove_tetrahedron(0);
  EXPECT_THROW(k.remove_tetrahedron(0), std::invalid_argument);
  k.remove_triangle(t);
  EXPECT_EQ(k.alive_triangle_count(e), 1u);
  // 4 − 6 + 3 − 0 = 1.
  EXPECT_EQ(k.euler_characteristic(), 1);
  EXPECT_EQ(k.alive_triangles().triangles.size(), 3u);
}

}  // namespace
}  // namespace isopeel::reference
