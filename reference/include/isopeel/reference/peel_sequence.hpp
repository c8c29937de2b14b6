#pragma once
/// \file peel_sequence.hpp
/// A peel sequence as data (paper §2.2): the ordered list of (tetrahedron, edge) peels that
/// takes a simplicial 3-complex K to a 2-complex, K --e1,e2,...,ek--> K'. Indices only: the
/// vertex ids are indices into the input point array P (file order, 0-based), so a sequence
/// is meaningful together with the points it was computed on (see sequence_io.hpp for the
/// file format, which records a hash of those points).

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// Index of a point of P (and of the vertex of K at that point).
using VertexId = verify::VertexId;

/// A tetrahedron as its 4 vertex ids, sorted strictly ascending.
using TetKey = std::array<VertexId, 4>;

/// An edge as its 2 vertex ids, sorted strictly ascending.
using EdgeKey = std::array<VertexId, 2>;

/// One peel K --e--> K' (paper §2.2): remove `tet`, its two triangles on `edge`, and `edge`.
struct PeelStep {
  TetKey tet{};    ///< the tetrahedron peeled, sorted ids
  EdgeKey edge{};  ///< the edge it is peeled by, sorted ids, an edge of `tet`
  /// Interior dihedral angle of `tet` at `edge` in radians, in [0, π]; NaN when unknown
  /// (not recorded). Informative only: validation recomputes it from the points.
  double dihedral = std::numeric_limits<double>::quiet_NaN();
};

/// The order names used by `isopeel peel --order` and stored in a sequence file. Free text
/// for sequences made elsewhere ("canonical", "hand-made", ...).
struct PeelSequence {
  std::size_t point_count = 0;  ///< |P|: every vertex id is < point_count
  std::string points_hash;      ///< points_hash(P) (isopeel/core/hash.hpp); empty = not recorded
  double alpha = 0.0;           ///< the α of C_α(P) the sequence peels; > 0, finite
  std::string order;            ///< how it was made: "top-down", "any", "bottom-up", "canonical"
  std::vector<PeelStep> steps;  ///< the peels, in order
};

/// Whether `edge` is one of the six edges of `tet`. O(1).
[[nodiscard]] inline bool is_edge_of(const TetKey& tet, const EdgeKey& edge) {
  int found = 0;
  for (const VertexId v : tet) found += (v == edge[0] || v == edge[1]) ? 1 : 0;
  return edge[0] != edge[1] && found == 2;
}

/// The six edges of a tetrahedron as pairs of vertex positions (0..3), in the fixed order
/// 01, 02, 03, 12, 13, 23. Edge i and edge 5 − i are opposite (vertex-disjoint).
inline constexpr std::array<std::array<int, 2>, 6> kTetEdgeEnds{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// The six edges of a sorted tet in the order of kTetEdgeEnds.
[[nodiscard]] inline std::array<EdgeKey, 6> edges_of(const TetKey& tet) {
  std::array<EdgeKey, 6> edges{};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    edges[i] = {tet[static_cast<std::size_t>(kTetEdgeEnds[i][0])],
                tet[static_cast<std::size_t>(kTetEdgeEnds[i][1])]};
  }
  return edges;
}

/// The edge opposite `edge` in `tet` (the one sharing no vertex with it).
/// \pre is_edge_of(tet, edge).
[[nodiscard]] inline EdgeKey opposite_edge(const TetKey& tet, const EdgeKey& edge) {
  EdgeKey other{};
  std::size_t n = 0;
  for (const VertexId v : tet) {
    if (v != edge[0] && v != edge[1] && n < 2) other[n++] = v;
  }
  return other;
}

}  // namespace isopeel::reference
