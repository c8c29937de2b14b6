#pragma once
/// \file closure.hpp
/// The closure of a set of simplices (paper §2.1: a simplicial complex contains every face of
/// each of its simplices), as a SimplicialComplex3 with sorted simplex lists.

#include <array>
#include <cstddef>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/compressed_rows.hpp>

namespace isopeel::verify {

/// The closure of `simplices`: every listed vertex, edge, triangle and tetrahedron and every
/// face of each, as a SimplicialComplex3 whose tuples are sorted, whose lists are sorted
/// lexicographically without repeats, and whose vertices are those of the simplices plus
/// the listed ones. The input tuples may be in any order and lists may repeat, so listing
/// the tetrahedra alone is enough for a pure 3-complex. Example: vertex_count 4 and the one
/// tetrahedron (3, 1, 2, 0) → 4 vertices, 6 edges, 4 triangles, 1 tetrahedron (χ = 1).
/// \throws InputError when a simplex repeats a vertex or names a vertex ≥ vertex_count.
/// Complexity: O(vertex_count + n log b) for n simplices, b the most simplices of one
/// dimension sharing a smallest vertex (a counting sort by smallest vertex, then small sorts).
[[nodiscard]] SimplicialComplex3 closure(SimplicialComplex3 simplices);

/// For `simplices` sorted lexicographically with vertices < vertex_count (as closure() returns
/// them): first[v], first[v + 1] bound those whose smallest vertex is v. O(vertex_count + n).
template <std::size_t N>
[[nodiscard]] std::vector<std::size_t> offsets_by_smallest_vertex(
    const std::vector<std::array<VertexId, N>>& simplices, std::size_t vertex_count) {
  return row_offsets(vertex_count, simplices.size(),
                     [&](std::size_t i, auto emit) { emit(simplices[i][0], simplices[i]); });
}

}  // namespace isopeel::verify
