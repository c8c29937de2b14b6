#pragma once
/// \file triangle_edge_set.hpp
/// Private to alpha_complex.cpp: the edges of a set of triangles, indexed by their smaller
/// vertex, which tells the edge pass that an edge lies on a triangle already in C_α.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/compressed_rows.hpp>

namespace isopeel::reference::detail {

/// The set of edges of some triangles over vertex ids in [0, vertex_count), stored by smaller
/// vertex (compressed rows: for each vertex a, the larger ends b of the edges {a, b}, with
/// repeats, verify::group_into_rows). Built in O(vertex_count + F) for F triangles; lookup
/// O(row length). Memory 8·(vertex_count + 1) + 12F bytes. With spatially coherent vertex ids
/// (ranks in a spatial order) lookups from nearby simplices touch nearby rows, unlike a hash table.
class TriangleEdgeSet {
 public:
  TriangleEdgeSet(std::size_t vertex_count, const std::vector<verify::Triangle>& triangles)
      : larger_ends_(verify::group_into_rows<verify::VertexId>(
            vertex_count, triangles.size(), [&](std::size_t i, auto emit) {
              const verify::Triangle& t = triangles[i];
              const auto edge = [&](verify::VertexId a, verify::VertexId b) {
                a < b ? emit(a, b) : emit(b, a);
              };
              edge(t[0], t[1]);
              edge(t[0], t[2]);
              edge(t[1], t[2]);
            })) {}

  /// Whether {a, b} is an edge of one of the triangles. Precondition: a, b < vertex_count.
  [[nodiscard]] bool contains(verify::VertexId a, verify::VertexId b) const {
    if (b < a) std::swap(a, b);
    const auto row = larger_ends_.row(a);
    return std::find(row.begin(), row.end(), b) != row.end();
  }

 private:
  verify::CompressedRows<verify::VertexId> larger_ends_;  // row a: the b of the edges {a, b}, a < b
};

}  // namespace isopeel::reference::detail
