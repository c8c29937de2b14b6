/// \file closure.cpp
/// The closure of simplices: faces added, each dimension sorted by a counting sort on the
/// smallest vertex and small sorts inside each bucket.

#include <algorithm>
#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/closure.hpp>

namespace isopeel::verify {
namespace {

/// Sorts each tuple of `list` and throws InputError naming the first one that repeats a
/// vertex or names a vertex ≥ vertex_count.
template <std::size_t N>
void sort_and_check(std::vector<std::array<VertexId, N>>& list, std::size_t vertex_count,
                    const char* what) {
  for (std::size_t index = 0; index < list.size(); ++index) {
    auto& simplex = list[index];
    std::sort(simplex.begin(), simplex.end());
    for (std::size_t i = 0; i < N; ++i) {
      if (simplex[i] >= vertex_count) {
        throw InputError("simplicial complex: " + std::string(what) + " " + std::to_string(index) +
                         " names vertex " + std::to_string(simplex[i]) + ", but vertex_count is " +
                         std::to_string(vertex_count));
      }
      if (i > 0 && simplex[i] == simplex[i - 1]) {
        throw InputError("simplicial complex: " + std::string(what) + " " + std::to_string(index) +
                         " repeats vertex " + std::to_string(simplex[i]));
      }
    }
  }
}

/// Sorts `keys` (each a sorted tuple of vertices < vertex_count) lexicographically and
/// removes repeats: a counting sort on the first vertex, then std::sort inside each
/// first-vertex bucket. O(n + vertex_count + Σ_v b_v log b_v) for buckets of b_v keys,
/// against O(n log n) for one std::sort of all keys.
template <std::size_t N>
void sort_unique_by_smallest_vertex(std::vector<std::array<VertexId, N>>& keys,
                                    std::size_t vertex_count) {
  auto buckets = group_into_rows<std::array<VertexId, N>>(
      vertex_count, keys.size(), [&](std::size_t i, auto emit) { emit(keys[i][0], keys[i]); });
  keys.clear();
  keys.shrink_to_fit();
  // Compacts in place: a bucket's output starts at or before its input.
  auto& sorted = buckets.values;
  std::size_t out = 0;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto begin = sorted.begin() + static_cast<std::ptrdiff_t>(buckets.offsets[v]);
    const auto end = sorted.begin() + static_cast<std::ptrdiff_t>(buckets.offsets[v + 1]);
    const std::size_t bucket_out = out;
    std::sort(begin, end);
    for (auto it = begin; it != end; ++it) {
      if (out == bucket_out || sorted[out - 1] != *it) sorted[out++] = *it;
    }
  }
  sorted.resize(out);
  keys = std::move(sorted);
}

}  // namespace

SimplicialComplex3 closure(SimplicialComplex3 k) {
  const std::size_t n = k.vertex_count;
  sort_and_check(k.tetrahedra, n, "tetrahedron");
  sort_and_check(k.triangles, n, "triangle");
  sort_and_check(k.edges, n, "edge");
  for (const VertexId v : k.vertices) {
    if (v >= n) {
      throw InputError("simplicial complex: vertex " + std::to_string(v) +
                       " is not below vertex_count " + std::to_string(n));
    }
  }

  sort_unique_by_smallest_vertex(k.tetrahedra, n);
  k.triangles.reserve(k.triangles.size() + 4 * k.tetrahedra.size());
  for (const Tetrahedron& s : k.tetrahedra) {
    k.triangles.push_back({s[1], s[2], s[3]});
    k.triangles.push_back({s[0], s[2], s[3]});
    k.triangles.push_back({s[0], s[1], s[3]});
    k.triangles.push_back({s[0], s[1], s[2]});
  }
  sort_unique_by_smallest_vertex(k.triangles, n);
  k.edges.reserve(k.edges.size() + 3 * k.triangles.size());
  for (const Triangle& t : k.triangles) {
    k.edges.push_back({t[0], t[1]});
    k.edges.push_back({t[0], t[2]});
    k.edges.push_back({t[1], t[2]});
  }
  sort_unique_by_smallest_vertex(k.edges, n);

  // Vertex ids are below vertex_count: marking them sorts them in O(V + E).
  std::vector<std::uint8_t> is_vertex(n, 0);
  for (const VertexId v : k.vertices) is_vertex[v] = 1;
  for (const Edge& e : k.edges) is_vertex[e[0]] = is_vertex[e[1]] = 1;
  k.vertices.clear();
  for (std::size_t v = 0; v < n; ++v) {
    if (is_vertex[v] != 0) k.vertices.push_back(static_cast<VertexId>(v));
  }
  return k;
}

}  // namespace isopeel::verify
