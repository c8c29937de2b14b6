/// \file peelable_complex_test.cpp
/// PeelableComplex: counts, ids and incidences of closures, removal rules.

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/peelable_complex.hpp>
#include <isopeel/verify/closure.hpp>

namespace isopeel::reference {
namespace {

// One tetrahedron: its closure has C(4,1)=4 vertices, C(4,2)=6 edges, C(4,3)=4 triangles,
// 1 tetrahedron; χ = 4 − 6 + 4 − 1 = 1 (a ball), by counting faces.
TEST(PeelableComplex, ClosureOfOneTetrahedron) {
  const PeelableComplex k = PeelableComplex::of_tetrahedra(4, {{3, 1, 2, 0}});
  const ComplexCounts c = k.counts();
  EXPECT_EQ(c.vertices, 4u);
  EXPECT_EQ(c.edges, 6u);
  EXPECT_EQ(c.triangles, 4u);
  EXPECT_EQ(c.tetrahedra, 1u);
  EXPECT_EQ(c.euler_characteristic, 1);
  // Stored sorted (the input listed 3, 1, 2, 0).
  EXPECT_EQ(k.tetrahedra()[0], (Tetrahedron{0, 1, 2, 3}));
  // Each edge of a lone tetrahedron lies on exactly its 2 triangles; each triangle on 1 tet.
  for (SimplexId e = 0; e < 6; ++e) EXPECT_EQ(k.alive_triangle_count(e), 2u);
  for (SimplexId t = 0; t < 4; ++t) EXPECT_EQ(k.alive_tetrahedron_count(t), 1u);
  // Face i of the tet is the one without vertex i, by the documented convention.
  const auto faces = k.tetrahedron_triangles(0);
  EXPECT_EQ(k.triangles()[faces[0]], (Triangle{1, 2, 3}));
  EXPECT_EQ(k.triangles()[faces[3]], (Triangle{0, 1, 2}));
}

// Two tetrahedra sharing triangle 012: V=5, E=9 (6+6−3 shared), F=7 (4+4−1), T=2;
// χ = 5 − 9 + 7 − 2 = 1. Edges 01, 02, 12 lie on 3 triangles (the shared one and one per tet).
TEST(PeelableComplex, TwoTetrahedraSharingATriangle) {
  const PeelableComplex k = PeelableComplex::of_tetrahedra(5, {{0, 1, 2, 3}, {0, 1, 2, 4}});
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
TEST(PeelableComplex, KeepsIsolatedVerticesAndEdges) {
  verify::SimplicialComplex3 lists;
  lists.vertex_count = 6;
  lists.vertices = {5};
  lists.edges = {{1, 0}};
  const PeelableComplex k(verify::closure(lists));
  EXPECT_EQ(k.counts(), (ComplexCounts{3, 1, 0, 0, 2}));
  EXPECT_EQ(k.vertices(), (std::vector<VertexId>{0, 1, 5}));
}

// The stored simplices and ids against an independent construction: std::set of every face
// of random tetrahedra, triangles and edges over scattered vertex labels (repeats included).
// Ids are positions in the lexicographic order; find_* returns them for every face and
// nothing for random non-faces, including vertex ids beyond the range.
TEST(PeelableComplex, SimplicesAndIdsMatchAnIndependentClosure) {
  std::mt19937 rng(2009);
  constexpr VertexId kRange = 60;
  std::uniform_int_distribution<VertexId> vertex(0, kRange - 1);
  const auto distinct = [&](std::size_t n) {
    std::vector<VertexId> v;
    while (v.size() < n) {
      const VertexId x = vertex(rng);
      if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
    }
    return v;
  };
  verify::SimplicialComplex3 lists;
  lists.vertex_count = kRange;
  std::set<Tetrahedron> tets;
  std::set<Triangle> triangles;
  std::set<Edge> edges;
  const auto add_triangle = [&](std::vector<VertexId> v) {
    std::sort(v.begin(), v.end());
    triangles.insert({v[0], v[1], v[2]});
    edges.insert({v[0], v[1]});
    edges.insert({v[0], v[2]});
    edges.insert({v[1], v[2]});
  };
  for (int i = 0; i < 40; ++i) {
    auto v = distinct(4);
    lists.tetrahedra.push_back({v[0], v[1], v[2], v[3]});
    std::sort(v.begin(), v.end());
    tets.insert({v[0], v[1], v[2], v[3]});
    for (int skip = 0; skip < 4; ++skip) {
      std::vector<VertexId> t;
      for (int j = 0; j < 4; ++j) {
        if (j != skip) t.push_back(v[static_cast<std::size_t>(j)]);
      }
      add_triangle(t);
    }
  }
  for (int i = 0; i < 40; ++i) {
    const auto v = distinct(3);
    lists.triangles.push_back({v[0], v[1], v[2]});
    add_triangle(v);
  }
  for (int i = 0; i < 20; ++i) {
    const auto v = distinct(2);
    lists.edges.push_back({v[0], v[1]});
    edges.insert({std::min(v[0], v[1]), std::max(v[0], v[1])});
  }
  const PeelableComplex k(verify::closure(lists));
  EXPECT_EQ(k.tetrahedra(), std::vector<Tetrahedron>(tets.begin(), tets.end()));
  EXPECT_EQ(k.triangles(), std::vector<Triangle>(triangles.begin(), triangles.end()));
  EXPECT_EQ(k.edges(), std::vector<Edge>(edges.begin(), edges.end()));
  for (SimplexId e = 0; e < k.edges().size(); ++e) {
    EXPECT_EQ(k.find_edge(k.edges()[e][1], k.edges()[e][0]), e);
  }
  for (SimplexId t = 0; t < k.triangles().size(); ++t) {
    const Triangle& key = k.triangles()[t];
    EXPECT_EQ(k.find_triangle({key[2], key[0], key[1]}), t);
    // The triangle's edges, in the documented order {v0v1, v0v2, v1v2}.
    EXPECT_EQ(k.triangle_edges(t),
              (std::array<SimplexId, 3>{*k.find_edge(key[0], key[1]), *k.find_edge(key[0], key[2]),
                                        *k.find_edge(key[1], key[2])}));
  }
  for (SimplexId s = 0; s < k.tetrahedra().size(); ++s) {
    const Tetrahedron& key = k.tetrahedra()[s];
    EXPECT_EQ(k.find_tetrahedron({key[3], key[1], key[0], key[2]}), s);
  }
  for (int i = 0; i < 200; ++i) {
    const auto v = distinct(4);
    EXPECT_EQ(k.find_edge(v[0], v[1]).has_value(),
              edges.count({std::min(v[0], v[1]), std::max(v[0], v[1])}) == 1);
    auto t = std::vector<VertexId>(v.begin(), v.begin() + 3);
    std::sort(t.begin(), t.end());
    EXPECT_EQ(k.find_triangle({v[0], v[1], v[2]}).has_value(),
              triangles.count({t[0], t[1], t[2]}) == 1);
  }
  EXPECT_FALSE(k.find_edge(3, kRange + 5).has_value());
  EXPECT_FALSE(k.find_edge(kRange + 5, kRange + 7).has_value());
  EXPECT_FALSE(k.find_triangle({kRange, kRange + 1, kRange + 2}).has_value());
}

// Bad simplices are verify::closure's to refuse (verify/tests/closure_test.cpp); the
// constructor refuses lists that are not sorted or not closed under faces.
TEST(PeelableComplex, RejectsListsThatAreNotAComplex) {
  // Edge (1, 0) unsorted.
  EXPECT_THROW(PeelableComplex({.vertex_count = 2, .vertices = {0, 1}, .edges = {{1, 0}}}),
               std::invalid_argument);
  // Triangle 012 without its edge 12.
  EXPECT_THROW(PeelableComplex({.vertex_count = 3,
                                .vertices = {0, 1, 2},
                                .edges = {{0, 1}, {0, 2}},
                                .triangles = {{0, 1, 2}}}),
               std::invalid_argument);
}

// Removal keeps a complex: a triangle of an alive tet and an edge of an alive triangle
// cannot go; after the tet goes, its face can.
TEST(PeelableComplex, RemovalKeepsClosure) {
  PeelableComplex k = PeelableComplex::of_tetrahedra(4, {{0, 1, 2, 3}});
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
