/// \file peelable_complex.cpp
/// Incidences and removal for PeelableComplex.

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include <isopeel/reference/peelable_complex.hpp>
#include <isopeel/verify/closure.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

/// Throws std::invalid_argument unless every tuple of `list` is strictly ascending and below
/// vertex_count and the list is strictly ascending (sorted, no repeats).
template <std::size_t N>
void require_sorted(const std::vector<std::array<VertexId, N>>& list, std::size_t vertex_count,
                    const char* what) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    const bool tuple_sorted =
        std::adjacent_find(list[i].begin(), list[i].end(), std::greater_equal<>()) == list[i].end();
    if (!tuple_sorted || list[i][N - 1] >= vertex_count || (i > 0 && !(list[i - 1] < list[i]))) {
      throw std::invalid_argument("PeelableComplex: " + std::string(what) + " " +
                                  std::to_string(i) +
                                  " is not sorted, repeated or out of range (not a complex)");
    }
  }
}

/// Id of `key` in keys sorted lexicographically, with `first` from
/// verify::offsets_by_smallest_vertex, if present. O(log b) for the b keys that share its
/// first vertex.
template <std::size_t N>
std::optional<SimplexId> find_in(const std::vector<std::array<VertexId, N>>& keys,
                                 const std::vector<std::size_t>& first,
                                 const std::array<VertexId, N>& key) {
  if (key[0] + std::size_t{1} >= first.size()) return std::nullopt;
  const auto begin = keys.begin() + static_cast<std::ptrdiff_t>(first[key[0]]);
  const auto end = keys.begin() + static_cast<std::ptrdiff_t>(first[key[0] + 1]);
  const auto it = std::lower_bound(begin, end, key);
  if (it == end || *it != key) return std::nullopt;
  return static_cast<SimplexId>(it - keys.begin());
}

/// Id of `key`, a face of a simplex of the complex. \throws std::invalid_argument when it is
/// missing (the lists are not closed under faces).
template <std::size_t N>
SimplexId id_of(const std::vector<std::array<VertexId, N>>& keys,
                const std::vector<std::size_t>& first, const std::array<VertexId, N>& key) {
  const auto id = find_in(keys, first, key);
  if (!id) throw std::invalid_argument("PeelableComplex: a face is missing (not a complex)");
  return *id;
}

/// For each face f, the simplices s with f in faces_of[s], in increasing s (a counting sort).
template <std::size_t N>
verify::CompressedRows<SimplexId> cofaces(std::size_t face_count,
                                          const std::vector<std::array<SimplexId, N>>& faces_of) {
  return verify::group_into_rows<SimplexId>(face_count, faces_of.size(),
                                            [&](std::size_t s, auto emit) {
                                              for (const SimplexId f : faces_of[s]) {
                                                emit(f, static_cast<SimplexId>(s));
                                              }
                                            });
}

}  // namespace

PeelableComplex::PeelableComplex(verify::SimplicialComplex3 k) : k_(std::move(k)) {
  const std::size_t n = k_.vertex_count;
  require_sorted(k_.edges, n, "edge");
  require_sorted(k_.triangles, n, "triangle");
  require_sorted(k_.tetrahedra, n, "tetrahedron");
  edge_first_ = verify::offsets_by_smallest_vertex(k_.edges, n);
  triangle_first_ = verify::offsets_by_smallest_vertex(k_.triangles, n);
  tetrahedron_first_ = verify::offsets_by_smallest_vertex(k_.tetrahedra, n);
  const auto& edges = k_.edges;
  const auto& triangles = k_.triangles;
  const auto& tetrahedra = k_.tetrahedra;

  triangle_edges_.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& f = triangles[t];
    triangle_edges_[t] = {id_of(edges, edge_first_, Edge{f[0], f[1]}),
                          id_of(edges, edge_first_, Edge{f[0], f[2]}),
                          id_of(edges, edge_first_, Edge{f[1], f[2]})};
  }
  tetrahedron_triangles_.resize(tetrahedra.size());
  tetrahedron_edges_.resize(tetrahedra.size());
  for (std::size_t s = 0; s < tetrahedra.size(); ++s) {
    const Tetrahedron& c = tetrahedra[s];
    tetrahedron_triangles_[s] = {
        id_of(triangles, triangle_first_, Triangle{c[1], c[2], c[3]}),
        id_of(triangles, triangle_first_, Triangle{c[0], c[2], c[3]}),
        id_of(triangles, triangle_first_, Triangle{c[0], c[1], c[3]}),
        id_of(triangles, triangle_first_, Triangle{c[0], c[1], c[2]}),
    };
    const auto six = verify::edges_of(c);
    for (std::size_t i = 0; i < 6; ++i)
      tetrahedron_edges_[s][i] = id_of(edges, edge_first_, six[i]);
  }
  edge_triangles_ = cofaces(edges.size(), triangle_edges_);
  triangle_tetrahedra_ = cofaces(triangles.size(), tetrahedron_triangles_);

  edge_alive_.assign(edges.size(), 1);
  triangle_alive_.assign(triangles.size(), 1);
  tetrahedron_alive_.assign(tetrahedra.size(), 1);
  edge_alive_triangles_.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    edge_alive_triangles_[e] = static_cast<std::uint32_t>(edge_triangles_.row(e).size());
  }
  triangle_alive_tetrahedra_.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    triangle_alive_tetrahedra_[t] = static_cast<std::uint32_t>(triangle_tetrahedra_.row(t).size());
  }
  alive_edges_ = edges.size();
  alive_triangles_ = triangles.size();
  alive_tetrahedra_ = tetrahedra.size();
}

PeelableComplex PeelableComplex::of_tetrahedra(std::size_t vertex_count,
                                               std::vector<Tetrahedron> tetrahedra) {
  return PeelableComplex(
      verify::closure({.vertex_count = vertex_count, .tetrahedra = std::move(tetrahedra)}));
}

std::optional<SimplexId> PeelableComplex::find_edge(VertexId a, VertexId b) const {
  return find_in(k_.edges, edge_first_, Edge{std::min(a, b), std::max(a, b)});
}

std::optional<SimplexId> PeelableComplex::find_triangle(Triangle t) const {
  std::sort(t.begin(), t.end());
  return find_in(k_.triangles, triangle_first_, t);
}

std::optional<SimplexId> PeelableComplex::find_tetrahedron(Tetrahedron s) const {
  std::sort(s.begin(), s.end());
  return find_in(k_.tetrahedra, tetrahedron_first_, s);
}

ComplexCounts PeelableComplex::counts() const {
  ComplexCounts c;
  c.vertices = k_.vertices.size();
  c.edges = alive_edges_;
  c.triangles = alive_triangles_;
  c.tetrahedra = alive_tetrahedra_;
  c.euler_characteristic = static_cast<long>(c.vertices) - static_cast<long>(c.edges) +
                           static_cast<long>(c.triangles) - static_cast<long>(c.tetrahedra);
  return c;
}

void PeelableComplex::remove_tetrahedron(SimplexId s) {
  if (s >= k_.tetrahedra.size() || tetrahedron_alive_[s] == 0) {
    throw std::invalid_argument("remove_tetrahedron: tetrahedron " + std::to_string(s) +
                                " is not alive");
  }
  tetrahedron_alive_[s] = 0;
  --alive_tetrahedra_;
  for (const SimplexId t : tetrahedron_triangles_[s]) --triangle_alive_tetrahedra_[t];
}

void PeelableComplex::remove_triangle(SimplexId t) {
  if (t >= k_.triangles.size() || triangle_alive_[t] == 0) {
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

void PeelableComplex::remove_edge(SimplexId e) {
  if (e >= k_.edges.size() || edge_alive_[e] == 0) {
    throw std::invalid_argument("remove_edge: edge " + std::to_string(e) + " is not alive");
  }
  if (edge_alive_triangles_[e] != 0) {
    throw std::invalid_argument("remove_edge: edge " + std::to_string(e) +
                                " is an edge of an alive triangle");
  }
  edge_alive_[e] = 0;
  --alive_edges_;
}

verify::TriangleComplex PeelableComplex::alive_triangles() const {
  verify::TriangleComplex out;
  out.vertex_count = k_.vertex_count;
  out.triangles.reserve(alive_triangles_);
  for (std::size_t t = 0; t < k_.triangles.size(); ++t) {
    if (triangle_alive_[t] != 0) out.triangles.push_back(k_.triangles[t]);
  }
  return out;
}

}  // namespace isopeel::reference
