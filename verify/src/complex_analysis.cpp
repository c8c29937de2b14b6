/// \file complex_analysis.cpp
/// One pass over the vertices of a triangle complex: duplicates, edges, links, orientation
/// double cover and components. See topology.hpp for the definitions.

#include "complex_analysis.hpp"
#include <algorithm>
#include <memory>
#include <numeric>
#include <string>
#include <tuple>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/classification.hpp>

#include "large_array.hpp"
#include "union_find.hpp"

namespace isopeel::verify::detail {
namespace {

constexpr std::size_t kMaxFaces = std::size_t{1} << 30;  // 2F double-cover nodes fit in 31 bits

/// A face of a vertex's star whose smallest vertex is that vertex: the other two, sorted.
struct StarKey {
  VertexId b, c;
  std::uint32_t face;
  friend bool operator<(const StarKey& x, const StarKey& y) {
    return std::tie(x.b, x.c, x.face) < std::tie(y.b, y.c, y.face);
  }
};

/// One end of a boundary edge: the edge (face·3 + local index of the opposite corner), the
/// vertex it was seen from and the fan (link component) of that vertex it lies in.
struct BoundaryEnd {
  std::uint64_t edge;
  VertexId vertex;
  std::uint32_t fan;
  bool operator<(const BoundaryEnd& y) const { return edge < y.edge; }
};

/// Dense numbering of a small sorted-unique key set.
template <class Key>
std::uint32_t index_of(const std::vector<Key>& keys, const Key& key) {
  return static_cast<std::uint32_t>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
}

template <class It>
void sort_small(It first, It last) {
  // Stars are small (about 6 faces): insertion sort beats std::sort's set-up there.
  if (last - first > 24) {
    std::sort(first, last);
    return;
  }
  for (It i = first + 1; i < last; ++i) {
    auto value = *i;
    It j = i;
    while (j > first && value < *(j - 1)) {
      *j = *(j - 1);
      --j;
    }
    *j = value;
  }
}

std::uint32_t local_find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// The canonical order of components: larger first, then by every other field, so that
/// equal-looking components are interchangeable and the list is label-independent.
bool canonical_before(const ComponentTopology& x, const ComponentTopology& y) {
  return std::make_tuple(-x.faces, -x.vertices, -x.edges, -x.boundary_edges, -x.boundary_loops,
                         -x.boundary_cycles, !x.orientable, !x.manifold, -x.non_manifold_edges,
                         -x.non_manifold_vertices) <
         std::make_tuple(-y.faces, -y.vertices, -y.edges, -y.boundary_edges, -y.boundary_loops,
                         -y.boundary_cycles, !y.orientable, !y.manifold, -y.non_manifold_edges,
                         -y.non_manifold_vertices);
}

void classify(ComponentTopology& c) {
  c.euler_characteristic = c.vertices - c.edges + c.faces;
  c.manifold = c.non_manifold_edges == 0 && c.non_manifold_vertices == 0;
  if (!c.manifold) {
    c.classification = "non-manifold";
    return;
  }
  const long two_minus = 2 - c.euler_characteristic - c.boundary_loops;
  if (c.orientable) {
    c.genus = two_minus / 2;
    c.classification = surface_name(true, *c.genus, c.boundary_loops);
  } else {
    c.crosscaps = two_minus;
    c.classification = surface_name(false, *c.crosscaps, c.boundary_loops);
  }
}

}  // namespace

ComplexAnalysis analyse(const TriangleComplex& complex, bool with_face_data) {
  const std::size_t n = complex.vertex_count;
  const auto& tris = complex.triangles;
  const std::size_t face_count = tris.size();
  if (face_count >= kMaxFaces || n >= (std::size_t{1} << 31)) {
    throw InputError("triangle complex: " + std::to_string(face_count) + " faces and " +
                     std::to_string(n) +
                     " vertices, more than the 2^30 faces or 2^31 vertices the topology code "
                     "handles");
  }

  ComplexAnalysis out;
  TopologyReport& report = out.report;
  std::vector<FaceStatus> status(face_count, FaceStatus::Kept);
  if (with_face_data) out.duplicate_of.assign(face_count, kNoIndex);

  // Corners grouped by vertex (counting sort, faces in increasing order within a vertex).
  // After the scatter, vertex v's corners are corners[offset[v], offset[v + 1]).
  LargeArray<std::uint32_t> offset(n + 2);
  offset.fill(0);
  for (std::size_t f = 0; f < face_count; ++f) {
    const Triangle& t = tris[f];
    if (t[0] >= n || t[1] >= n || t[2] >= n) {
      const VertexId bad = t[0] >= n ? t[0] : (t[1] >= n ? t[1] : t[2]);
      throw InputError("triangle complex: face " + std::to_string(f) + " references vertex " +
                       std::to_string(bad) + ", but there are " + std::to_string(n) + " vertices");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      status[f] = FaceStatus::Degenerate;
      ++report.degenerate_faces;
      continue;
    }
    ++offset[t[0] + 2];
    ++offset[t[1] + 2];
    ++offset[t[2] + 2];
  }
  for (std::size_t v = 2; v < n + 2; ++v) offset[v] += offset[v - 1];
  const std::size_t corner_count = offset[n + 1];
  LargeArray<std::uint32_t> corners(corner_count);
  for (std::size_t f = 0; f < face_count; ++f) {
    if (status[f] == FaceStatus::Degenerate) continue;
    for (const VertexId v : tris[f]) corners[offset[v + 1]++] = static_cast<std::uint32_t>(f);
  }

  // Per vertex, once its star is done: offset[v] becomes 1 + the number of edges vw with
  // w > v (0: v is in no kept face), incidences[v] the number of (edge vw, face) pairs with
  // w > v — over all vertices 3F, every face counted at its two edges' smaller ends.
  LargeArray<std::uint32_t> incidences(n);
  UnionFind component_sets(n);
  ParityUnionFind cover(face_count);  // parity(f): f reversed relative to its set's root
  std::vector<VertexId> non_manifold_vertices, non_manifold_edge_ends, odd_cycle_vertices;
  std::vector<BoundaryEnd> boundary_ends;

  std::vector<StarKey> star_keys;
  std::vector<std::uint64_t> link;  // (w << 32) | (local face << 1) | (v→w runs along f)
  std::vector<std::uint32_t> star, parent, fan_of_root;
  std::vector<std::pair<std::uint32_t, std::uint64_t>> pending_ends;  // (local face, edge)

  auto build_link = [&](std::uint32_t begin, std::uint32_t end, VertexId v) {
    star.clear();
    link.clear();
    for (std::uint32_t c = begin; c < end; ++c) {
      const std::uint32_t f = corners[c];
      if (status[f] != FaceStatus::Kept) continue;
      const Triangle& t = tris[f];
      const int p = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      const auto local = static_cast<std::uint64_t>(star.size()) << 1;
      star.push_back(f);
      link.push_back((std::uint64_t{t[(p + 1) % 3]} << 32) | local | 1U);  // f runs v→w
      link.push_back((std::uint64_t{t[(p + 2) % 3]} << 32) | local);       // f runs w→v
    }
  };

  for (std::size_t vi = 0; vi < n; ++vi) {
    const auto v = static_cast<VertexId>(vi);
    const std::uint32_t begin = offset[v];
    const std::uint32_t end = offset[v + 1];
    if (begin == end) {
      offset[v] = 0;  // in no face
      continue;
    }

    // 1. The link of v (an edge w1w2 per kept face v w1 w2), and the faces whose smallest
    //    vertex is v, among which duplicates are decided now: every other face of v's star
    //    has a smaller smallest vertex and was decided earlier.
    star_keys.clear();
    star.clear();
    link.clear();
    for (std::uint32_t c = begin; c < end; ++c) {
      const std::uint32_t f = corners[c];
      if (status[f] != FaceStatus::Kept) continue;
      const Triangle& t = tris[f];
      const int p = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      const VertexId w1 = t[(p + 1) % 3];
      const VertexId w2 = t[(p + 2) % 3];
      if (w1 > v && w2 > v) star_keys.push_back({std::min(w1, w2), std::max(w1, w2), f});
      const auto local = static_cast<std::uint64_t>(star.size()) << 1;
      star.push_back(f);
      link.push_back((std::uint64_t{w1} << 32) | local | 1U);  // f runs v→w1
      link.push_back((std::uint64_t{w2} << 32) | local);       // f runs w2→v
    }
    if (star_keys.size() > 1) {
      sort_small(star_keys.begin(), star_keys.end());
      bool found = false;
      for (std::size_t i = 1; i < star_keys.size(); ++i) {
        if (star_keys[i].b == star_keys[i - 1].b && star_keys[i].c == star_keys[i - 1].c) {
          status[star_keys[i].face] = FaceStatus::Duplicate;
          ++report.duplicate_faces;
          found = true;
          if (with_face_data) {
            const std::uint32_t previous = star_keys[i - 1].face;
            out.duplicate_of[star_keys[i].face] =
                out.duplicate_of[previous] == kNoIndex ? previous : out.duplicate_of[previous];
          }
        }
      }
      if (found) build_link(begin, end, v);  // rare: without the duplicates
    }
    if (star.empty()) {
      offset[v] = 0;  // only left-out faces: unreferenced
      continue;
    }
    sort_small(link.begin(), link.end());
    parent.resize(star.size());
    std::iota(parent.begin(), parent.end(), std::uint32_t{0});
    pending_ends.clear();
    std::uint32_t edges_up = 0;
    std::uint32_t incidences_up = 0;
    bool non_manifold = false;
    std::uint32_t v_root = component_sets.find(v);

    for (std::size_t g = 0; g < link.size();) {
      const auto w = static_cast<VertexId>(link[g] >> 32);
      std::size_t h = g + 1;
      while (h < link.size() && static_cast<VertexId>(link[h] >> 32) == w) ++h;
      const std::size_t k = h - g;  // faces on the edge vw = degree of w in the link
      const auto first = static_cast<std::uint32_t>((link[g] & 0xffffffffU) >> 1);
      for (std::size_t e = g + 1; e < h; ++e) {
        const auto other = static_cast<std::uint32_t>((link[e] & 0xffffffffU) >> 1);
        const std::uint32_t a = local_find(parent, first);
        const std::uint32_t b = local_find(parent, other);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
      if (k > 2) non_manifold = true;
      if (k == 1) {
        const std::uint32_t f = star[first];
        const Triangle& t = tris[f];
        const int p = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        const int opposite = (link[g] & 1U) != 0 ? (p + 2) % 3 : (p + 1) % 3;
        pending_ends.emplace_back(first,
                                  std::uint64_t{f} * 3 + static_cast<std::uint64_t>(opposite));
      }
      if (w > v) {
        ++edges_up;
        incidences_up += static_cast<std::uint32_t>(k);
        const std::uint32_t w_root = component_sets.find(w);
        if (w_root != v_root) {
          component_sets.unite(v_root, w_root);
          v_root = std::min(v_root, w_root);
        }
        if (k == 2) {
          const std::uint32_t f1 = star[first];
          const auto f2 = star[static_cast<std::uint32_t>((link[g + 1] & 0xffffffffU) >> 1)];
          // Coherent (the faces run the edge in opposite directions): same sheet.
          const std::uint32_t reversed = (link[g] & 1U) == (link[g + 1] & 1U) ? 1U : 0U;
          if (!cover.unite(f1, f2, reversed)) odd_cycle_vertices.push_back(v);
        } else if (k > 2) {
          non_manifold_edge_ends.push_back(v);
        }
      }
      g = h;
    }

    // Fans: the connected components of the link.
    fan_of_root.assign(star.size(), kNoIndex);
    std::uint32_t fans = 0;
    for (std::uint32_t i = 0; i < star.size(); ++i) {
      const std::uint32_t r = local_find(parent, i);
      if (fan_of_root[r] == kNoIndex) fan_of_root[r] = fans++;
    }
    if (fans > 1) non_manifold = true;
    if (non_manifold) non_manifold_vertices.push_back(v);
    for (const auto& [local, edge] : pending_ends) {
      boundary_ends.push_back({edge, v, fan_of_root[local_find(parent, local)]});
    }
    offset[v] = 1 + edges_up;
    incidences[v] = incidences_up;
  }
  offset[n] = 0;  // (the end sentinel of the last vertex: not a vertex)
  corners = LargeArray<std::uint32_t>();

  // Components, numbered in order of their smallest vertex.
  const std::uint32_t component_count =
      component_sets.label_sets([&](std::size_t v) { return offset[v] != 0; });
  std::vector<ComponentTopology> components(component_count);
  for (std::size_t vi = 0; vi < n; ++vi) {
    if (offset[vi] == 0) continue;
    ComponentTopology& comp = components[component_sets.label(static_cast<VertexId>(vi))];
    ++comp.vertices;
    comp.edges += offset[vi] - 1;
    comp.faces += incidences[vi];  // 3F, divided below
  }
  for (ComponentTopology& comp : components) comp.faces /= 3;
  auto component_of = [&](VertexId v) -> ComponentTopology& {
    return components[component_sets.label(v)];
  };
  for (const VertexId v : non_manifold_vertices) ++component_of(v).non_manifold_vertices;
  for (const VertexId v : non_manifold_edge_ends) ++component_of(v).non_manifold_edges;
  for (const VertexId v : odd_cycle_vertices) component_of(v).orientable = false;

  // Boundary: each boundary edge was seen from both ends; loops join vertices, cycles join
  // fans (vertex, link component).
  std::sort(boundary_ends.begin(), boundary_ends.end());
  std::vector<VertexId> boundary_vertices;
  std::vector<std::uint64_t> boundary_fans;
  auto fan_key = [](const BoundaryEnd& e) { return (std::uint64_t{e.vertex} << 32) | e.fan; };
  for (const BoundaryEnd& e : boundary_ends) {
    boundary_vertices.push_back(e.vertex);
    boundary_fans.push_back(fan_key(e));
  }
  std::sort(boundary_vertices.begin(), boundary_vertices.end());
  boundary_vertices.erase(std::unique(boundary_vertices.begin(), boundary_vertices.end()),
                          boundary_vertices.end());
  std::sort(boundary_fans.begin(), boundary_fans.end());
  boundary_fans.erase(std::unique(boundary_fans.begin(), boundary_fans.end()), boundary_fans.end());
  UnionFind loop_sets(boundary_vertices.size());
  UnionFind cycle_sets(boundary_fans.size());
  for (std::size_t i = 0; i + 1 < boundary_ends.size(); i += 2) {
    const BoundaryEnd& a = boundary_ends[i];
    const BoundaryEnd& b = boundary_ends[i + 1];
    ++component_of(std::min(a.vertex, b.vertex)).boundary_edges;
    loop_sets.unite(index_of(boundary_vertices, a.vertex), index_of(boundary_vertices, b.vertex));
    cycle_sets.unite(index_of(boundary_fans, fan_key(a)), index_of(boundary_fans, fan_key(b)));
  }
  for (std::size_t i = 0; i < boundary_vertices.size(); ++i) {
    if (loop_sets.find(static_cast<std::uint32_t>(i)) == i) {
      ++component_of(boundary_vertices[i]).boundary_loops;
    }
  }
  for (std::size_t i = 0; i < boundary_fans.size(); ++i) {
    if (cycle_sets.find(static_cast<std::uint32_t>(i)) == i) {
      ++component_of(static_cast<VertexId>(boundary_fans[i] >> 32)).boundary_cycles;
    }
  }
  for (ComponentTopology& comp : components) classify(comp);

  // Canonical order, and the whole-complex totals.
  std::vector<std::uint32_t> order(components.size());
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return canonical_before(components[a], components[b]);
  });
  std::vector<std::uint32_t> rank(components.size());
  report.per_component.reserve(components.size());
  bool all_manifold = true;
  bool any_orientable = false;
  bool any_non_orientable = false;
  long genus = 0;
  long crosscaps = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<std::uint32_t>(i);
    const ComponentTopology& c = components[order[i]];
    report.vertices += c.vertices;
    report.edges += c.edges;
    report.faces += c.faces;
    report.boundary_edges += c.boundary_edges;
    report.boundary_loops += c.boundary_loops;
    report.boundary_cycles += c.boundary_cycles;
    report.non_manifold_edges += c.non_manifold_edges;
    report.non_manifold_vertices += c.non_manifold_vertices;
    report.orientable = report.orientable && c.orientable;
    all_manifold = all_manifold && c.manifold;
    any_orientable = any_orientable || c.orientable;
    any_non_orientable = any_non_orientable || !c.orientable;
    genus += c.genus.value_or(0);
    crosscaps += c.crosscaps.value_or(0);
    if (i > 0) report.classification += " + ";
    report.classification += c.classification;
    report.per_component.push_back(c);
  }
  report.components = static_cast<long>(components.size());
  report.euler_characteristic = report.vertices - report.edges + report.faces;
  report.manifold = all_manifold;
  report.unreferenced_vertices = static_cast<long>(n) - report.vertices;
  if (components.empty()) report.classification = "empty";
  if (all_manifold && (any_orientable || components.empty())) report.genus = genus;
  if (all_manifold && any_non_orientable) report.crosscaps = crosscaps;

  if (with_face_data) {
    out.face_component.assign(face_count, kNoIndex);
    out.opposite_to_seed.assign(face_count, false);
    std::vector<std::uint32_t> seed_parity(components.size(), kNoIndex);
    for (std::size_t fi = 0; fi < face_count; ++fi) {
      if (status[fi] == FaceStatus::Degenerate) continue;
      const auto f = static_cast<std::uint32_t>(fi);
      const std::uint32_t c = component_sets.label(tris[f][0]);
      out.face_component[f] = rank[c];
      if (status[f] != FaceStatus::Kept) continue;
      // In an orientable manifold component all kept faces share one set (edge-connected).
      const std::uint32_t parity = cover.find(f).parity;
      if (seed_parity[c] == kNoIndex) seed_parity[c] = parity;
      out.opposite_to_seed[f] = parity != seed_parity[c];
    }
    out.face_status = std::move(status);
  }
  return out;
}

}  // namespace isopeel::verify::detail
