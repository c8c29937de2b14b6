#pragma once
/// \file surface_builders.hpp
/// (tests) Triangulated surfaces built from quad grids with identifications, whose counts
/// follow from the construction. A quad (i, j) of an m × n grid has corners (i, j),
/// (i+1, j), (i+1, j+1), (i, j+1) and is split along (i, j)–(i+1, j+1) into two triangles.

#include <algorithm>
#include <array>
#include <cstddef>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify::testing {

/// How one pair of opposite grid sides is glued: not at all, straight, or with a flip.
enum class Glue { None, Straight, Twisted };

/// Drops unused vertex indices, renumbering the rest in order of first use.
inline TriangleComplex compact(const TriangleComplex& k) {
  std::vector<VertexId> new_id(k.vertex_count, static_cast<VertexId>(-1));
  TriangleComplex out;
  for (const Triangle& t : k.triangles) {
    Triangle u{};
    for (int c = 0; c < 3; ++c) {
      if (new_id[t[c]] == static_cast<VertexId>(-1)) {
        new_id[t[c]] = static_cast<VertexId>(out.vertex_count++);
      }
      u[c] = new_id[t[c]];
    }
    out.triangles.push_back(u);
  }
  return out;
}

/// The m × n grid with sides j = 0 and j = n glued by `glue_j` ((i, n) ~ (i, 0) straight,
/// (i, n) ~ (m − i, 0) twisted) and sides i = 0 and i = m glued by `glue_i` ((m, j) ~ (0, j)
/// or (0, n − j)). Quads listed in `holes` (pairs (i, j)) are left out. Vertex (i, j) with
/// i < m, j < n keeps the id i(n + 1) + j; unused ids stay (see compact()). Needs m, n ≥ 3
/// where a side is glued, so that the result is simplicial.
inline TriangleComplex grid_uncompacted(int m, int n, Glue glue_j, Glue glue_i,
                                        const std::set<std::pair<int, int>>& holes = {}) {
  auto canonical = [&](int i, int j) {
    for (int step = 0; step < 4; ++step) {
      if (glue_j != Glue::None && j == n) {
        j = 0;
        if (glue_j == Glue::Twisted) i = m - i;
      } else if (glue_i != Glue::None && i == m) {
        i = 0;
        if (glue_i == Glue::Twisted) j = n - j;
      }
    }
    return static_cast<VertexId>(i * (n + 1) + j);
  };
  TriangleComplex k;
  k.vertex_count = (static_cast<std::size_t>(m) + 1) * (static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      if (holes.count({i, j}) != 0) continue;
      const VertexId a = canonical(i, j), b = canonical(i + 1, j), c = canonical(i + 1, j + 1),
                     d = canonical(i, j + 1);
      k.triangles.push_back({a, b, c});
      k.triangles.push_back({a, c, d});
    }
  }
  return k;
}

/// grid_uncompacted(), vertices compacted.
inline TriangleComplex grid(int m, int n, Glue glue_j, Glue glue_i,
                            const std::set<std::pair<int, int>>& holes = {}) {
  return compact(grid_uncompacted(m, n, glue_j, glue_i, holes));
}

/// A band of n columns of m + 1 vertices, column j joined to column j + 1 (mod n); at
/// `half_twists` evenly spread columns the join reverses the column ((j, i) to (j+1, m − i)).
/// By construction V = (m+1)n, E = (2m+1)n + mn, F = 2mn, so χ = 0; the two boundary rows
/// close into one loop of 2n edges when half_twists is odd (a Möbius band) and into two
/// loops of n edges each when it is even (an annulus). Needs n ≥ 3, m ≥ 1.
inline TriangleComplex band(int m, int n, int half_twists) {
  std::vector<bool> flip(static_cast<std::size_t>(n), false);
  for (int t = 0; t < half_twists; ++t) flip[static_cast<std::size_t>(t * n / half_twists)] = true;
  auto id = [&](int j, int i) { return static_cast<VertexId>((j % n) * (m + 1) + i); };
  TriangleComplex k;
  k.vertex_count = (static_cast<std::size_t>(m) + 1) * static_cast<std::size_t>(n);
  for (int j = 0; j < n; ++j) {
    auto sigma = [&](int i) { return flip[static_cast<std::size_t>(j)] ? m - i : i; };
    for (int i = 0; i < m; ++i) {
      const VertexId a = id(j, i), b = id(j, i + 1), c = id(j + 1, sigma(i + 1)),
                     d = id(j + 1, sigma(i));
      k.triangles.push_back({a, b, c});
      k.triangles.push_back({a, c, d});
    }
  }
  return k;
}

/// Disjoint union: the faces of `b` after those of `a`, b's indices shifted.
inline TriangleComplex disjoint_union(const TriangleComplex& a, const TriangleComplex& b) {
  TriangleComplex out = a;
  const auto shift = static_cast<VertexId>(a.vertex_count);
  for (const Triangle& t : b.triangles)
    out.triangles.push_back({t[0] + shift, t[1] + shift, t[2] + shift});
  out.vertex_count = a.vertex_count + b.vertex_count;
  return out;
}

/// Two copies of the n × n torus grid, each without quad (0, 0), glued along the 4-cycles
/// around the missing quads, then without the quads listed in `holes` in the second copy:
/// a closed genus-2 surface when `holes` is empty (χ = −1 − 1 − 0 = −2), and each listed
/// quad (vertex-disjoint from the other holes) adds a boundary loop and lowers χ by 1.
inline TriangleComplex genus_two(int n, const std::set<std::pair<int, int>>& holes = {}) {
  const TriangleComplex a = grid_uncompacted(n, n, Glue::Straight, Glue::Straight, {{0, 0}});
  std::set<std::pair<int, int>> b_holes = holes;
  b_holes.insert({0, 0});
  const TriangleComplex b = grid_uncompacted(n, n, Glue::Straight, Glue::Straight, b_holes);
  const auto id = [n](int i, int j) { return static_cast<VertexId>(i * (n + 1) + j); };
  const std::array<VertexId, 4> cycle{id(0, 0), id(1, 0), id(1, 1), id(0, 1)};
  TriangleComplex glued = a;
  const auto shift = static_cast<VertexId>(a.vertex_count);
  for (const Triangle& t : b.triangles) {
    Triangle u{};
    for (int c = 0; c < 3; ++c) {
      const bool on_cycle = std::find(cycle.begin(), cycle.end(), t[c]) != cycle.end();
      u[c] = on_cycle ? t[c] : t[c] + shift;
    }
    glued.triangles.push_back(u);
  }
  glued.vertex_count = a.vertex_count + b.vertex_count;
  return compact(glued);
}

/// The boundary of the cone over an n-cycle with two apexes (a suspension): a sphere with
/// V = n + 2, E = 3n, F = 2n, χ = 2.
inline TriangleComplex suspension_sphere(int n) {
  TriangleComplex k;
  k.vertex_count = static_cast<std::size_t>(n) + 2;
  const auto north = static_cast<VertexId>(n), south = static_cast<VertexId>(n + 1);
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<VertexId>(i), b = static_cast<VertexId>((i + 1) % n);
    k.triangles.push_back({a, b, north});
    k.triangles.push_back({b, a, south});
  }
  return k;
}

/// The 6-vertex real projective plane (the antipodal quotient of the icosahedron):
/// V = 6, E = 15, F = 10, χ = 1, every edge in two faces, non-orientable.
inline TriangleComplex projective_plane_6() {
  return {6,
          {{0, 1, 2},
           {0, 2, 3},
           {0, 3, 4},
           {0, 4, 5},
           {0, 5, 1},
           {1, 2, 4},
           {2, 3, 5},
           {3, 4, 1},
           {4, 5, 2},
           {5, 1, 3}}};
}

/// `k` with vertex labels permuted, faces permuted and each face's orientation reversed with
/// probability 1/2 — none of which changes the topology.
inline TriangleComplex scrambled(const TriangleComplex& k, std::mt19937& rng, bool relabel,
                                 bool permute_faces, bool flip_faces) {
  std::vector<VertexId> label(k.vertex_count);
  for (std::size_t v = 0; v < label.size(); ++v) label[v] = static_cast<VertexId>(v);
  if (relabel) std::shuffle(label.begin(), label.end(), rng);
  TriangleComplex out{k.vertex_count, {}};
  for (const Triangle& t : k.triangles) {
    Triangle u{label[t[0]], label[t[1]], label[t[2]]};
    if (flip_faces && (rng() & 1U) != 0) std::swap(u[1], u[2]);
    out.triangles.push_back(u);
  }
  if (permute_faces) std::shuffle(out.triangles.begin(), out.triangles.end(), rng);
  return out;
}

}  // namespace isopeel::verify::testing
