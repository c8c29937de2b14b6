#pragma once
/// \file complex.hpp
/// The combinatorial 2-complex every checker works on: indexed triangles, no geometry.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace isopeel {

/// A point of R³. Coordinates live beside complexes, never inside them.
using Point3 = std::array<double, 3>;

}  // namespace isopeel

namespace isopeel::verify {

/// Index of a vertex in a complex's vertex range [0, vertex_count).
using VertexId = std::uint32_t;

/// A triangle as three vertex indices; the order gives its orientation.
using Triangle = std::array<VertexId, 3>;

/// A pure 2-dimensional simplicial complex given by indexed triangles (indices only).
/// Vertices in [0, vertex_count) that no triangle references are allowed and are reported
/// as unreferenced by the topology code; they never count in V.
struct TriangleComplex {
  std::size_t vertex_count = 0;     ///< size of the vertex index range
  std::vector<Triangle> triangles;  ///< each index < vertex_count
};

}  // namespace isopeel::verify
