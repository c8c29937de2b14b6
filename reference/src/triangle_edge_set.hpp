#pragma once
/// \file triangle_edge_set.hpp
/// Private to alpha_complex.cpp: the edges of a set of triangles, indexed by their smaller
/// vertex, which tells the edge pass that an edge lies on a triangle already in C_α.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <isopeel/reference/simplicial_complex.hpp>

namespace isopeel::reference::detail {

/// The set of edges of some triangles over vertex ids in [0, vertex_count), stored by smaller
/// vertex (compressed rows: for each vertex a, the larger ends b of the edges {a, b}, with
/// repeats). Built in O(vertex_count + F) for F triangles; lookup O(row length). Memory
/// 8·(vertex_count + 1) + 12F bytes. With spatially coherent vertex ids (ranks in a spatial
/// order) lookups from nearby simplices touch nearby rows, unlike a hash table.
class TriangleEdgeSet {
 public:
  TriangleEdgeSet(std::size_t vertex_count, const std::vector<TriangleKey>& triangles)
      : offsets_(vertex_count + 1, 0), ends_(3 * triangles.size()) {
    for (const TriangleKey& t : triangles) {
      for_each_edge(t, [&](VertexId a, VertexId) { ++offsets_[a + 1]; });
    }
    for (std::size_t v = 0; v < vertex_count; ++v) offsets_[v + 1] += offsets_[v];
    std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (const TriangleKey& t : triangles) {
      for_each_edge(t, [&](VertexId a, VertexId b) { ends_[fill[a]++] = b; });
    }
  }

  /// Whether {a, b} is an edge of one of the triangles. Precondition: a, b < vertex_count.
  [[nodiscard]] bool contains(VertexId a, VertexId b) const {
    if (b < a) std::swap(a, b);
    const auto begin = ends_.begin() + offsets_[a];
    const auto end = ends_.begin() + offsets_[a + 1];
    return std::find(begin, end, b) != end;
  }

 private:
  template <class Visit>
  static void for_each_edge(const TriangleKey& t, Visit visit) {
    const auto edge = [&](VertexId a, VertexId b) { a < b ? visit(a, b) : visit(b, a); };
    edge(t[0], t[1]);
    edge(t[0], t[2]);
    edge(t[1], t[2]);
  }

  std::vector<std::size_t> offsets_;
  std::vector<VertexId> ends_;
};

}  // namespace isopeel::reference::detail
