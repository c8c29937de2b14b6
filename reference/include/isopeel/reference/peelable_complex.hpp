#pragma once
/// \file peelable_complex.hpp
/// A simplicial 3-complex K (paper §2.2) that can be peeled: verify's SimplicialComplex3 (the
/// simplices as sorted vertex-id tuples) with the incidences a peel needs (edge → triangles,
/// triangle → tetrahedra) and alive flags, so that peeling removes simplices in place.
/// Indices only: coordinates live beside the complex.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/compressed_rows.hpp>

namespace isopeel::reference {

/// Index of an edge, triangle or tetrahedron of a PeelableComplex (into edges(),
/// triangles(), tetrahedra()). Ids never change: removal only clears the alive flag.
using SimplexId = std::uint32_t;

/// Numbers of simplices of each dimension and χ = V − E + F − T.
struct ComplexCounts {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t triangles = 0;
  std::size_t tetrahedra = 0;
  long euler_characteristic = 0;  ///< V − E + F − T

  friend bool operator==(const ComplexCounts&, const ComplexCounts&) = default;
};

/// A finite simplicial 3-complex K with removable simplices.
///
/// Invariants: the simplices are those of a verify::SimplicialComplex3 (each stored once as
/// a sorted tuple; edges(), triangles() and tetrahedra() sorted lexicographically, so ids
/// follow the vertex ids, which makes every order derived from ids deterministic); the alive
/// simplices always form a complex (closed under faces): remove_* refuse to remove a face of
/// an alive simplex. Vertices are never removed (a peel deletes no vertex, §2.2).
class PeelableComplex {
 public:
  PeelableComplex() = default;

  /// The complex `k` with its incidences, every simplex alive.
  /// \pre `k` is a complex (verify/complex.hpp), as verify::closure() returns it;
  /// \throws std::invalid_argument when a tuple or a list is not sorted, or a face of a
  /// listed simplex is missing. Complexity: O(vertex_count + n log b) for n simplices, b the
  /// most simplices of one dimension sharing a smallest vertex (binary searches in buckets).
  explicit PeelableComplex(verify::SimplicialComplex3 k);

  /// The closure of the given tetrahedra (a pure 3-complex, verify::closure()), peelable.
  /// \throws InputError as verify::closure() does.
  [[nodiscard]] static PeelableComplex of_tetrahedra(std::size_t vertex_count,
                                                     std::vector<Tetrahedron> tetrahedra);

  /// All simplices of K, alive or not: ids index its lists.
  [[nodiscard]] const verify::SimplicialComplex3& simplices() const { return k_; }
  /// Size of the vertex id range (not the number of vertices of K; see counts()).
  [[nodiscard]] std::size_t vertex_count() const { return k_.vertex_count; }
  /// The vertices of K, sorted.
  [[nodiscard]] const std::vector<VertexId>& vertices() const { return k_.vertices; }
  [[nodiscard]] const std::vector<Edge>& edges() const { return k_.edges; }
  [[nodiscard]] const std::vector<Triangle>& triangles() const { return k_.triangles; }
  [[nodiscard]] const std::vector<Tetrahedron>& tetrahedra() const { return k_.tetrahedra; }

  /// Ids of the edges of triangle `t`, in the order {v0v1, v0v2, v1v2}.
  [[nodiscard]] const std::array<SimplexId, 3>& triangle_edges(SimplexId t) const {
    return triangle_edges_[t];
  }
  /// Ids of the triangles of tetrahedron `s`: entry i is the face without vertex i.
  [[nodiscard]] const std::array<SimplexId, 4>& tetrahedron_triangles(SimplexId s) const {
    return tetrahedron_triangles_[s];
  }
  /// Ids of the edges of tetrahedron `s`, in the order of verify::edges_of(): 01, 02, 03, 12,
  /// 13, 23.
  [[nodiscard]] const std::array<SimplexId, 6>& tetrahedron_edges(SimplexId s) const {
    return tetrahedron_edges_[s];
  }
  /// All triangles (alive or not) that contain edge `e`.
  [[nodiscard]] std::span<const SimplexId> edge_triangles(SimplexId e) const {
    return edge_triangles_.row(e);
  }
  /// All tetrahedra (alive or not) that contain triangle `t`.
  [[nodiscard]] std::span<const SimplexId> triangle_tetrahedra(SimplexId t) const {
    return triangle_tetrahedra_.row(t);
  }

  [[nodiscard]] bool edge_alive(SimplexId e) const { return edge_alive_[e] != 0; }
  [[nodiscard]] bool triangle_alive(SimplexId t) const { return triangle_alive_[t] != 0; }
  [[nodiscard]] bool tetrahedron_alive(SimplexId s) const { return tetrahedron_alive_[s] != 0; }
  /// Number of alive triangles containing edge `e`. O(1).
  [[nodiscard]] std::uint32_t alive_triangle_count(SimplexId e) const {
    return edge_alive_triangles_[e];
  }
  /// Number of alive tetrahedra containing triangle `t`. O(1).
  [[nodiscard]] std::uint32_t alive_tetrahedron_count(SimplexId t) const {
    return triangle_alive_tetrahedra_[t];
  }

  /// Id of a simplex given by its vertices in any order, if it is in K (alive or not).
  /// O(log b): binary search among the b simplices that share its smallest vertex.
  [[nodiscard]] std::optional<SimplexId> find_edge(VertexId a, VertexId b) const;
  [[nodiscard]] std::optional<SimplexId> find_triangle(Triangle t) const;
  [[nodiscard]] std::optional<SimplexId> find_tetrahedron(Tetrahedron s) const;

  /// Counts of the alive simplices and χ. O(1).
  [[nodiscard]] ComplexCounts counts() const;
  /// χ(K) = V − E + F − T over the alive simplices. O(1).
  [[nodiscard]] long euler_characteristic() const { return counts().euler_characteristic; }

  /// Removes an alive tetrahedron. \throws std::invalid_argument when it is not alive.
  void remove_tetrahedron(SimplexId s);
  /// Removes an alive triangle that is a face of no alive tetrahedron.
  /// \throws std::invalid_argument otherwise.
  void remove_triangle(SimplexId t);
  /// Removes an alive edge that is an edge of no alive triangle.
  /// \throws std::invalid_argument otherwise.
  void remove_edge(SimplexId e);

  /// The alive triangles as a verify::TriangleComplex (vertex_count kept, triangles in id
  /// order, vertices sorted inside each triangle). O(F).
  [[nodiscard]] verify::TriangleComplex alive_triangles() const;

 private:
  verify::SimplicialComplex3 k_;
  // The edges whose first (smallest) vertex is v are [edge_first_[v], edge_first_[v + 1]);
  // likewise for triangles and tetrahedra (size vertex_count + 1).
  std::vector<std::size_t> edge_first_, triangle_first_, tetrahedron_first_;
  std::vector<std::array<SimplexId, 3>> triangle_edges_;
  std::vector<std::array<SimplexId, 4>> tetrahedron_triangles_;
  std::vector<std::array<SimplexId, 6>> tetrahedron_edges_;
  verify::CompressedRows<SimplexId> edge_triangles_;       // row e: the triangles on edge e
  verify::CompressedRows<SimplexId> triangle_tetrahedra_;  // row t: the tetrahedra on t
  std::vector<std::uint8_t> edge_alive_, triangle_alive_, tetrahedron_alive_;
  std::vector<std::uint32_t> edge_alive_triangles_, triangle_alive_tetrahedra_;
  std::size_t alive_edges_ = 0, alive_triangles_ = 0, alive_tetrahedra_ = 0;
};

}  // namespace isopeel::reference
