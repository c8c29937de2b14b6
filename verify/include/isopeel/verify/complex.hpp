#pragma once
/// \file complex.hpp
/// The combinatorial 2-complex every checker works on: indexed triangles, no geometry.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <isopeel/core/point3.hpp>

namespace isopeel::verify {

/// Index of a vertex in a complex's vertex range [0, vertex_count).
using VertexId = std::uint32_t;

/// A triangle as three vertex indices; the order gives its orientation.
using Triangle = std::array<VertexId, 3>;

/// An edge as two vertex indices (unordered as a simplex; sorted where a function says so).
using Edge = std::array<VertexId, 2>;

/// A tetrahedron as four vertex indices (sorted where a function says so).
using Tetrahedron = std::array<VertexId, 4>;

/// A pure 2-dimensional simplicial complex given by indexed triangles (indices only).
/// Vertices in [0, vertex_count) that no triangle references are allowed and are reported
/// as unreferenced by the topology code; they never count in V.
struct TriangleComplex {
  std::size_t vertex_count = 0;     ///< size of the vertex index range
  std::vector<Triangle> triangles;  ///< each index < vertex_count
};

/// A simplicial complex of dimension ≤ 3 given by explicit simplex lists (paper §2.1: the
/// α-complex and its peeled subcomplexes, §2.2), over vertex ids in [0, vertex_count). As a
/// complex (what closure() in closure.hpp returns, and what the functions taking one
/// require): every simplex is a sorted vertex tuple, each list is sorted lexicographically
/// without repeats, and every face of a listed simplex is listed too (closed under faces).
/// Ids in the range that are not in `vertices` are not vertices of the complex (e.g. points
/// merged into an earlier copy).
struct SimplicialComplex3 {
  std::size_t vertex_count = 0;  ///< size of the vertex id range
  // The {} let designated initializers name only some lists (-Wmissing-field-initializers).
  std::vector<VertexId> vertices{};       ///< the 0-simplices, ascending
  std::vector<Edge> edges{};              ///< sorted pairs, no repeats
  std::vector<Triangle> triangles{};      ///< sorted triples, no repeats
  std::vector<Tetrahedron> tetrahedra{};  ///< sorted quadruples, no repeats
};

}  // namespace isopeel::verify
