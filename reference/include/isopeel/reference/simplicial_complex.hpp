#pragma once
/// \file simplicial_complex.hpp
/// An explicit simplicial 3-complex K (paper §2.2): vertices, edges, triangles and
/// tetrahedra as sorted vertex-id tuples, with the incidences a peel needs
/// (edge → triangles, triangle → tetrahedra) and alive flags, so that peeling removes
/// simplices in place. Indices only: coordinates live beside the complex.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// Index of an edge, triangle or tetrahedron of a SimplicialComplex3 (into edges(),
/// triangles(), tetrahedra()). Ids never change: removal only clears the alive flag.
using SimplexId = std::uint32_t;

/// A triangle as its 3 vertex ids, sorted strictly ascending.
using TriangleKey = std::array<VertexId, 3>;

/// Numbers of simplices of each dimension and χ = V − E + F − T.
struct ComplexCounts {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t triangles = 0;
  std::size_t tetrahedra = 0;
  long euler_characteristic = 0;  ///< V − E + F − T

  friend bool operator==(const ComplexCounts&, const ComplexCounts&) = default;
};

/// The simplices a complex is built from. Every simplex is given by its vertex ids in any
/// order; the complex is the closure (every face of every listed simplex is added), so
/// listing the tetrahedra alone is enough for a pure 3-complex.
struct SimplexLists {
  std::size_t vertex_count = 0;        ///< size of the vertex id range [0, vertex_count)
  std::vector<VertexId> vertices;      ///< extra vertices (e.g. isolated ones)
  std::vector<EdgeKey> edges;          ///< extra edges
  std::vector<TriangleKey> triangles;  ///< extra triangles
  std::vector<TetKey> tetrahedra;      ///< the tetrahedra
};

/// A finite simplicial 3-complex K with removable simplices.
///
/// Invariants: each simplex is stored once as a sorted tuple; edges(), triangles() and
/// tetrahedra() are sorted lexicographically (so ids follow the vertex ids, which makes
/// every order derived from ids deterministic); the alive simplices always form a complex
/// (closed under faces): remove_* refuse to remove a face of an alive simplex.
/// Vertices are never removed (a peel deletes no vertex, §2.2).
class SimplicialComplex3 {
 public:
  SimplicialComplex3() = default;

  /// The closure of `lists`: all listed simplices and all their faces, all alive.
  /// \throws InputError when a simplex repeats a vertex or names a vertex ≥ vertex_count.
  /// Complexity: O(vertex_count + n log b) for n simplices, b the most simplices of one
  /// dimension sharing a smallest vertex (a counting sort by smallest vertex, then small sorts).
  explicit SimplicialComplex3(SimplexLists lists);

  /// The closure of the given tetrahedra (a pure 3-complex): shorthand for the constructor.
  [[nodiscard]] static SimplicialComplex3 of_tetrahedra(std::size_t vertex_count,
                                                        std::vector<TetKey> tetrahedra);

  /// Size of the vertex id range (not the number of vertices of K; see counts()).
  [[nodiscard]] std::size_t vertex_count() const { return vertex_count_; }
  /// The vertices of K, sorted.
  [[nodiscard]] const std::vector<VertexId>& vertices() const { return vertices_; }
  [[nodiscard]] const std::vector<EdgeKey>& edges() const { return edges_; }
  [[nodiscard]] const std::vector<TriangleKey>& triangles() const { return triangles_; }
  [[nodiscard]] const std::vector<TetKey>& tetrahedra() const { return tetrahedra_; }

  /// Ids of the edges of triangle `t`, in the order {v0v1, v0v2, v1v2}.
  [[nodiscard]] const std::array<SimplexId, 3>& triangle_edges(SimplexId t) const {
    return triangle_edges_[t];
  }
  /// Ids of the triangles of tetrahedron `s`: entry i is the face without vertex i.
  [[nodiscard]] const std::array<SimplexId, 4>& tetrahedron_triangles(SimplexId s) const {
    return tetrahedron_triangles_[s];
  }
  /// Ids of the edges of tetrahedron `s`, in the order of edges_of(): 01, 02, 03, 12, 13, 23.
  [[nodiscard]] const std::array<SimplexId, 6>& tetrahedron_edges(SimplexId s) const {
    return tetrahedron_edges_[s];
  }
  /// All triangles (alive or not) that contain edge `e`.
  [[nodiscard]] std::span<const SimplexId> edge_triangles(SimplexId e) const;
  /// All tetrahedra (alive or not) that contain triangle `t`.
  [[nodiscard]] std::span<const SimplexId> triangle_tetrahedra(SimplexId t) const;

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
  [[nodiscard]] std::optional<SimplexId> find_triangle(TriangleKey t) const;
  [[nodiscard]] std::optional<SimplexId> find_tetrahedron(TetKey s) const;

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
  std::size_t vertex_count_ = 0;
  std::vector<VertexId> vertices_;
  std::vector<EdgeKey> edges_;
  std::vector<TriangleKey> triangles_;
  std::vector<TetKey> tetrahedra_;
  // The edges whose first (smallest) vertex is v are [edge_first_[v], edge_first_[v + 1]);
  // likewise for triangles and tetrahedra (size vertex_count_ + 1).
  std::vector<SimplexId> edge_first_, triangle_first_, tetrahedron_first_;
  std::vector<std::array<SimplexId, 3>> triangle_edges_;
  std::vector<std::array<SimplexId, 4>> tetrahedron_triangles_;
  std::vector<std::array<SimplexId, 6>> tetrahedron_edges_;
  std::vector<SimplexId> edge_triangle_offsets_, edge_triangle_ids_;  // CSR
  std::vector<SimplexId> triangle_tet_offsets_, triangle_tet_ids_;    // CSR
  std::vector<std::uint8_t> edge_alive_, triangle_alive_, tetrahedron_alive_;
  std::vector<std::uint32_t> edge_alive_triangles_, triangle_alive_tetrahedra_;
  std::size_t alive_edges_ = 0, alive_triangles_ = 0, alive_tetrahedra_ = 0;
};

}  // namespace isopeel::reference
