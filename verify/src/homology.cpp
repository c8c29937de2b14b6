/// \file homology.cpp
/// Z/2 boundary-matrix ranks by column reduction with clearing.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/homology.hpp>

namespace isopeel::verify {
namespace {

using Column = std::vector<std::uint32_t>;  // sorted row indices (the 1 entries)

template <std::size_t N>
std::string tuple_text(const std::array<VertexId, N>& s) {
  std::string out = "(";
  for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + ")";
}

template <std::size_t N>
void check_sorted(const std::vector<std::array<VertexId, N>>& list, std::size_t vertex_count,
                  const char* what) {
  for (const auto& s : list) {
    for (std::size_t i = 0; i < N; ++i) {
      if (s[i] >= vertex_count || (i > 0 && s[i - 1] >= s[i])) {
        throw InputError(std::string("simplicial complex: ") + what + " " + tuple_text(s) +
                         " is not a sorted tuple of distinct vertices < " +
                         std::to_string(vertex_count));
      }
    }
  }
}

/// Index of each face (the simplex minus one vertex) of each simplex in `faces`.
template <std::size_t N>
std::vector<Column> boundary_columns(const std::vector<std::array<VertexId, N>>& simplices,
                                     const std::vector<std::array<VertexId, N - 1>>& faces,
                                     const char* what) {
  std::vector<std::uint32_t> order(faces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return faces[a] < faces[b]; });
  std::vector<Column> columns(simplices.size());
  for (std::size_t s = 0; s < simplices.size(); ++s) {
    Column& col = columns[s];
    col.reserve(N);
    for (std::size_t drop = 0; drop < N; ++drop) {
      std::array<VertexId, N - 1> face{};
      for (std::size_t i = 0, j = 0; i < N; ++i) {
        if (i != drop) face[j++] = simplices[s][i];
      }
      const auto it =
          std::lower_bound(order.begin(), order.end(), face,
                           [&](std::uint32_t a, const auto& f) { return faces[a] < f; });
      if (it == order.end() || faces[*it] != face) {
        throw InputError(std::string("simplicial complex: face ") + tuple_text(face) + " of " +
                         what + " " + tuple_text(simplices[s]) + " is not listed");
      }
      col.push_back(*it);
    }
    std::sort(col.begin(), col.end());
  }
  return columns;
}

/// Reduces the columns left to right (skipping `cleared` ones), returns the rank and marks
/// the pivot rows (for clearing the next lower matrix).
long reduce(std::vector<Column>& columns, std::size_t rows, const std::vector<bool>& cleared,
            std::vector<bool>& pivot_rows) {
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> column_of_low(rows, kNone);
  pivot_rows.assign(rows, false);
  Column scratch;
  long rank = 0;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (!cleared.empty() && cleared[j]) {
      columns[j].clear();
      continue;
    }
    Column& col = columns[j];
    while (!col.empty() && column_of_low[col.back()] != kNone) {
      const Column& other = columns[column_of_low[col.back()]];
      scratch.clear();
      std::set_symmetric_difference(col.begin(), col.end(), other.begin(), other.end(),
                                    std::back_inserter(scratch));
      col.swap(scratch);
    }
    if (!col.empty()) {
      column_of_low[col.back()] = static_cast<std::uint32_t>(j);
      pivot_rows[col.back()] = true;
      ++rank;
    }
  }
  return rank;
}

}  // namespace

Betti betti_numbers_mod2(const SimplicialComplex3& k) {
  const std::size_t n = k.vertex_count;
  std::vector<std::array<VertexId, 1>> vertices(k.vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) vertices[v] = {k.vertices[v]};
  check_sorted(vertices, n, "vertex");
  check_sorted(k.edges, n, "edge");
  check_sorted(k.triangles, n, "triangle");
  check_sorted(k.tetrahedra, n, "tetrahedron");
  auto no_repeats = [](auto list, const char* what) {
    std::sort(list.begin(), list.end());
    const auto it = std::adjacent_find(list.begin(), list.end());
    if (it != list.end()) {
      throw InputError(std::string("simplicial complex: ") + what + " " + tuple_text(*it) +
                       " is listed twice");
    }
  };
  no_repeats(vertices, "vertex");
  no_repeats(k.edges, "edge");
  no_repeats(k.triangles, "triangle");
  no_repeats(k.tetrahedra, "tetrahedron");

  auto d3 = boundary_columns(k.tetrahedra, k.triangles, "tetrahedron");
  auto d2 = boundary_columns(k.triangles, k.edges, "triangle");
  auto d1 = boundary_columns(k.edges, vertices, "edge");

  std::vector<bool> pivots3, pivots2, pivots1;
  const long r3 = reduce(d3, k.triangles.size(), {}, pivots3);
  const long r2 = reduce(d2, k.edges.size(), pivots3, pivots2);
  const long r1 = reduce(d1, vertices.size(), pivots2, pivots1);
  Betti b;
  b.b0 = static_cast<long>(vertices.size()) - r1;
  b.b1 = static_cast<long>(k.edges.size()) - r1 - r2;
  b.b2 = static_cast<long>(k.triangles.size()) - r2 - r3;
  b.b3 = static_cast<long>(k.tetrahedra.size()) - r3;
  return b;
}

}  // namespace isopeel::verify
