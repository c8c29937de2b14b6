/// \file closure_test.cpp
/// closure(): faces added, tuples and lists sorted, repeats merged, bad simplices refused.
/// Expected counts are those of the faces of a simplex: a k-simplex has C(k+1, j+1) j-faces.

#include <vector>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/closure.hpp>

namespace isopeel::verify {
namespace {

// One tetrahedron, listed unsorted: C(4,1)=4 vertices, C(4,2)=6 edges, C(4,3)=4 triangles.
TEST(Closure, OneTetrahedron) {
  const SimplicialComplex3 k = closure({.vertex_count = 4, .tetrahedra = {{3, 1, 2, 0}}});
  EXPECT_EQ(k.vertices, (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_EQ(k.edges, (std::vector<Edge>{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(k.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}));
  EXPECT_EQ(k.tetrahedra, (std::vector<Tetrahedron>{{0, 1, 2, 3}}));
}

// Two tetrahedra sharing triangle 012, the shared triangle also listed twice by hand:
// E = 6 + 6 − 3 = 9, F = 4 + 4 − 1 = 7 (repeats merged).
TEST(Closure, MergesSharedFacesAndRepeats) {
  const SimplicialComplex3 k = closure({.vertex_count = 5,
                                        .triangles = {{2, 1, 0}, {0, 1, 2}},
                                        .tetrahedra = {{0, 1, 2, 3}, {4, 2, 1, 0}}});
  EXPECT_EQ(k.vertices.size(), 5u);
  EXPECT_EQ(k.edges.size(), 9u);
  EXPECT_EQ(k.triangles.size(), 7u);
  EXPECT_EQ(k.tetrahedra.size(), 2u);
}

// Listed vertices and edges are kept; ids of the range in no simplex are not vertices.
TEST(Closure, KeepsIsolatedVerticesAndEdges) {
  const SimplicialComplex3 k = closure({.vertex_count = 6, .vertices = {5}, .edges = {{1, 0}}});
  EXPECT_EQ(k.vertices, (std::vector<VertexId>{0, 1, 5}));
  EXPECT_EQ(k.edges, (std::vector<Edge>{{0, 1}}));
}

TEST(Closure, RejectsBadSimplices) {
  EXPECT_THROW((void)closure({.vertex_count = 4, .tetrahedra = {{0, 1, 1, 2}}}), InputError);
  EXPECT_THROW((void)closure({.vertex_count = 3, .tetrahedra = {{0, 1, 2, 3}}}), InputError);
  EXPECT_THROW((void)closure({.vertex_count = 3, .vertices = {3}}), InputError);
}

}  // namespace
}  // namespace isopeel::verify
