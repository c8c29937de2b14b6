#pragma once
/// \file tetrahedron.hpp
/// Combinatorics of one tetrahedron: its six edges in a fixed order, opposite edges, and
/// whether an edge belongs to it (paper §2.2: a peel removes a tetrahedron by one of its edges).

#include <array>
#include <cstddef>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// Whether `edge` is one of the six edges of `tet`. O(1).
[[nodiscard]] inline bool is_edge_of(const Tetrahedron& tet, const Edge& edge) {
  int found = 0;
  for (const VertexId v : tet) found += (v == edge[0] || v == edge[1]) ? 1 : 0;
  return edge[0] != edge[1] && found == 2;
}

/// The six edges of a tetrahedron as pairs of vertex positions (0..3), in the fixed order
/// 01, 02, 03, 12, 13, 23. Edge i and edge 5 − i are opposite (vertex-disjoint).
inline constexpr std::array<std::array<int, 2>, 6> kTetEdgeEnds{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// The six edges of a sorted tet in the order of kTetEdgeEnds.
[[nodiscard]] inline std::array<Edge, 6> edges_of(const Tetrahedron& tet) {
  std::array<Edge, 6> edges{};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    edges[i] = {tet[static_cast<std::size_t>(kTetEdgeEnds[i][0])],
                tet[static_cast<std::size_t>(kTetEdgeEnds[i][1])]};
  }
  return edges;
}

/// The edge opposite `edge` in `tet` (the one sharing no vertex with it).
/// \pre is_edge_of(tet, edge).
[[nodiscard]] inline Edge opposite_edge(const Tetrahedron& tet, const Edge& edge) {
  Edge other{};
  std::size_t n = 0;
  for (const VertexId v : tet) {
    if (v != edge[0] && v != edge[1] && n < 2) other[n++] = v;
  }
  return other;
}

}  // namespace isopeel::verify
