/// \file simplicial_complex.cpp
/// Closure, incidences and removal for SimplicialComplex3.

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/simplicial_complex.hpp>

namespace isopeel::reference {
namespace {

template <std::size_t N>
void sort_and_check(std::array<VertexId, N>& simplex, std::size_t vertex_count, const char* what,
                    std::size_t index) {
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

/// Sorts `keys` (each a sorted vertex tuple below vertex_count) lexicographically and removes
/// repeats: a counting sort on the first vertex, then std::sort inside each first-vertex
/// bucket. Fills `first` so that the keys whose first vertex is v are
/// [first[v], first[v + 1]). O(n + vertex_count + Σ_v b_v log b_v) for buckets of b_v keys,
/// against O(n log n) for one std::sort of all keys.
template <std::size_t N>
void sort_unique_by_first(std::vector<std::array<VertexId, N>>& keys, std::size_t vertex_count,
                          std::vector<SimplexId>& first) {
  first.assign(vertex_count + 1, 0);
  for (const auto& k : keys) ++first[k[0] + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) first[v + 1] += first[v];
  std::vector<std::array<VertexId, N>> sorted(keys.size());
  {
    std::vector<SimplexId> fill(first.begin(), first.end() - 1);
    for (const auto& k : keys) sorted[fill[k[0]]++] = k;
  }
  keys.clear();
  keys.shrink_to_fit();
  // Compacts in place: a bucket's output starts at or before its input, so first[v] can be
  // overwritten once the bucket's bounds are read.
  std::size_t out = 0;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto begin = sorted.begin() + first[v];
    const auto end = sorted.begin() + first[v + 1];
    first[v] = static_cast<SimplexId>(out);
    std::sort(begin, end);
    for (auto it = begin; it != end; ++it) {
      if (out == first[v] || sorted[out - 1] != *it) sorted[out++] = *it;
    }
  }
  first[vertex_count] = static_cast<SimplexId>(out);
  sorted.resize(out);
  keys = std::move(sorted);
}

/// Id of `key` in keys sorted by sort_unique_by_first, if present. O(log b) for the b keys
/// that share its first vertex.
template <std::size_t N>
std::optional<SimplexId> find_in(const std::vector<std::array<VertexId, N>>& keys,
                                 const std::vector<SimplexId>& first,
                                 const std::array<VertexId, N>& key) {
  if (key[0] + std::size_t{1} >= first.size()) return std::nullopt;
  const auto begin = keys.begin() + first[key[0]];
  const auto end = keys.begin() + first[key[0] + 1];
  const auto it = std::lower_bound(begin, end, key);
  if (it == end || *it != key) return std::nullopt;
  return static_cast<SimplexId>(it - keys.begin());
}

/// Id of a key known to be present (a face of a simplex of the complex).
template <std::size_t N>
SimplexId id_of(const std::vector<std::array<VertexId, N>>& keys,
                const std::vector<SimplexId>& first, const std::array<VertexId, N>& key) {
  return *find_in(keys, first, key);
}

// Compressed incidence lists: for each "owner" (edge or triangle) the ids of the simplices
// that contain it, from a list of (simplex → its faces) rows.
template <std::size_t N>
void build_csr(std::size_t owner_count, const std::vector<std::array<SimplexId, N>>& faces_of,
               std::vector<SimplexId>& offsets, std::vector<SimplexId>& ids) {
  offsets.assign(owner_count + 1, 0);
  for (const auto& row : faces_of) {
    for (const SimplexId f : row) ++offsets[f + 1];
  }
  for (std::size_t i = 0; i < owner_count; ++i) offsets[i + 1] += offsets[i];
  ids.resize(offsets[owner_count]);
  std::vector<SimplexId> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t s = 0; s < faces_of.size(); ++s) {
    for (const SimplexId f : faces_of[s]) ids[fill[f]++] = static_cast<SimplexId>(s);
  }
}

}  // namespace

SimplicialComplex3::SimplicialComplex3(SimplexLists lists) : vertex_count_(lists.vertex_count) {
  for (std::size_t i = 0; i < lists.tetrahedra.size(); ++i) {
    sort_and_check(lists.tetrahedra[i], vertex_count_, "tetrahedron", i);
  }
  for (std::size_t i = 0; i < lists.triangles.size(); ++i) {
    sort_and_check(lists.triangles[i], vertex_count_, "triangle", i);
  }
  for (std::size_t i = 0; i < lists.edges.size(); ++i) {
    sort_and_check(lists.edges[i], vertex_count_, "edge", i);
  }
  for (std::size_t i = 0; i < lists.vertices.size(); ++i) {
    if (lists.vertices[i] >= vertex_count_) {
      throw InputError("simplicial complex: vertex " + std::to_string(lists.vertices[i]) +
                       " is not below vertex_count " + std::to_string(vertex_count_));
    }
  }

  tetrahedra_ = std::move(lists.tetrahedra);
  sort_unique_by_first(tetrahedra_, vertex_count_, tetrahedron_first_);

  triangles_ = std::move(lists.triangles);
  triangles_.reserve(triangles_.size() + 4 * tetrahedra_.size());
  for (const TetKey& s : tetrahedra_) {
    triangles_.push_back({s[1], s[2], s[3]});
    triangles_.push_back({s[0], s[2], s[3]});
    triangles_.push_back({s[0], s[1], s[3]});
    triangles_.push_back({s[0], s[1], s[2]});
  }
  sort_unique_by_first(triangles_, vertex_count_, triangle_first_);

  edges_ = std::move(lists.edges);
  edges_.reserve(edges_.size() + 3 * triangles_.size());
  for (const TriangleKey& t : triangles_) {
    edges_.push_back({t[0], t[1]});
    edges_.push_back({t[0], t[2]});
    edges_.push_back({t[1], t[2]});
  }
  sort_unique_by_first(edges_, vertex_count_, edge_first_);

  // Vertex ids are below vertex_count: marking them sorts them in O(V + E).
  std::vector<std::uint8_t> is_vertex(vertex_count_, 0);
  for (const VertexId v : lists.vertices) is_vertex[v] = 1;
  for (const EdgeKey& e : edges_) is_vertex[e[0]] = is_vertex[e[1]] = 1;
  vertices_ = std::move(lists.vertices);
  vertices_.clear();
  for (std::size_t v = 0; v < vertex_count_; ++v) {
    if (is_vertex[v] != 0) vertices_.push_back(static_cast<VertexId>(v));
  }

  triangle_edges_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const TriangleKey& k = triangles_[t];
    triangle_edges_[t] = {id_of(edges_, edge_first_, EdgeKey{k[0], k[1]}),
                          id_of(edges_, edge_first_, EdgeKey{k[0], k[2]}),
                          id_of(edges_, edge_first_, EdgeKey{k[1], k[2]})};
  }
  tetrahedron_triangles_.resize(tetrahedra_.size());
  tetrahedron_edges_.resize(tetrahedra_.size());
  for (std::size_t s = 0; s < tetrahedra_.size(); ++s) {
    const TetKey& k = tetrahedra_[s];
    tetrahedron_triangles_[s] = {
        id_of(triangles_, triangle_first_, TriangleKey{k[1], k[2], k[3]}),
        id_of(triangles_, triangle_first_, TriangleKey{k[0], k[2], k[3]}),
        id_of(triangles_, triangle_first_, TriangleKey{k[0], k[1], k[3]}),
        id_of(triangles_, triangle_first_, TriangleKey{k[0], k[1], k[2]}),
    };
    const auto six = edges_of(k);
    for (std::size_t i = 0; i < 6; ++i)
      tetrahedron_edges_[s][i] = id_of(edges_, edge_first_, six[i]);
  }

  build_csr(edges_.size(), triangle_edges_, edge_triangle_offsets_, edge_triangle_ids_);
  build_csr(triangles_.size(), tetrahedron_triangles_, triangle_tet_offsets_, triangle_tet_ids_);

  edge_alive_.assign(edges_.size(), 1);
  triangle_alive_.assign(triangles_.size(), 1);
  tetrahedron_alive_.assign(tetrahedra_.size(), 1);
  edge_alive_triangles_.resize(edges_.size());
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    edge_alive_triangles_[e] = edge_triangle_offsets_[e + 1] - edge_triangle_offsets_[e];
  }
  triangle_alive_tetrahedra_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    triangle_alive_tetrahedra_[t] = triangle_tet_offsets_[t + 1] - triangle_tet_offsets_[t];
  }
  alive_edges_ = edges_.size();
  alive_triangles_ = triangles_.size();
  alive_tetrahedra_ = tetrahedra_.size();
}

SimplicialComplex3 SimplicialComplex3::of_tetrahedra(std::size_t vertex_count,
                                                     std::vector<TetKey> tetrahedra) {
  SimplexLists lists;
  lists.vertex_count = vertex_count;
  lists.tetrahedra = std::move(tetrahedra);
  return SimplicialComplex3(std::move(lists));
}

std::span<const SimplexId> SimplicialComplex3::edge_triangles(SimplexId e) const {
  return {edge_triangle_ids_.data() + edge_triangle_offsets_[e],
          edge_triangle_ids_.data() + edge_triangle_offsets_[e + 1]};
}

std::span<const SimplexId> SimplicialComplex3::triangle_tetrahedra(SimplexId t) const {
  return {triangle_tet_ids_.data() + triangle_tet_offsets_[t],
          triangle_tet_ids_.data() + triangle_tet_offsets_[t + 1]};
}

std::optional<SimplexId> SimplicialComplex3::find_edge(VertexId a, VertexId b) const {
  return find_in(edges_, edge_first_, EdgeKey{std::min(a, b), std::max(a, b)});
}

std::optional<SimplexId> SimplicialComplex3::find_triangle(TriangleKey t) const {
  std::sort(t.begin(), t.end());
  return find_in(triangles_, triangle_first_, t);
}

std::optional<SimplexId> SimplicialComplex3::find_tetrahedron(TetKey s) const {
  std::sort(s.begin(), s.end());
  return find_in(tetrahedra_, tetrahedron_first_, s);
}

ComplexCounts SimplicialComplex3::counts() const {
  ComplexCounts c;
  c.vertices = vertices_.size();
  c.edges = alive_edges_;
  c.triangles = alive_triangles_;
  c.tetrahedra = alive_tetrahedra_;
  c.euler_characteristic = static_cast<long>(c.vertices) - static_cast<long>(c.edges) +
                           static_cast<long>(c.triangles) - static_cast<long>(c.tetrahedra);
  return c;
}

void SimplicialComplex3::remove_tetrahedron(SimplexId s) {
  if (s >= tetrahedra_.size() || tetrahedron_alive_[s] == 0) {
    throw std::invalid_argument("remove_tetrahedron: tetrahedron " + std::to_string(s) +
                                " is not alive");
  }
  tetrahedron_alive_[s] = 0;
  --alive_tetrahedra_;
  for (const SimplexId t : tetrahedron_triangles_[s]) --triangle_alive_tetrahedra_[t];
}

void SimplicialComplex3::remove_triangle(SimplexId t) {
  if (t >= triangles_.size() || triangle_alive_[t] == 0) {
    throw std::invalid_argument("remove_triangle: triangle " + std::to_string(t) + " is not alive");
  }
  if (triangle_alive_tetrahedra_[t] != 0) {
    throw std::invalid_argument("remove_triangle: triangle " + std::to_string(t) +
                                " is a face of an alive tetrahedron");
  }
  triangle_alive_[t] = 0;
  --alive_triangles_;
  for (const SimplexId e : triangle_edges_[t]) --edge_alive_triangles_[e];
}

void SimplicialComplex3::remove_edge(SimplexId e) {
  if (e >= edges_.size() || edge_alive_[e] == 0) {
    throw std::invalid_argument("remove_edge: edge " + std::to_string(e) + " is not alive");
  }
  if (edge_alive_triangles_[e] != 0) {
    throw std::invalid_argument("remove_edge: edge " + std::to_string(e) +
                                " is an edge of an alive triangle");
  }
  edge_alive_[e] = 0;
  --alive_edges_;
}

verify::TriangleComplex SimplicialComplex3::alive_triangles() const {
  verify::TriangleComplex out;
  out.vertex_count = vertex_count_;
  out.triangles.reserve(alive_triangles_);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    if (triangle_alive_[t] != 0) out.triangles.push_back(triangles_[t]);
  }
  return out;
}

}  // namespace isopeel::reference
