/// \file complex_analysis.cpp
/// One pass over the vertices of a triangle complex: duplicates, edges, links, orientation
/// double cover and components. See topology.hpp for the definitions.

#include "complex_analysis.hpp"
#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

#include <isopeel/verify/classification.hpp>
#include <isopeel/verify/errors.hpp>

#include "union_find.hpp"

namespace isopeel::verify::detail {
namespace {

constexpr std::size_t kMaxFaces = std::size_t{1} << 30;  // 2F double-cover nodes fit in 31 bits

/// What the vertex pass learns about one vertex v. Edges are counted at their smaller end.
struct VertexStats {
  std::uint32_t edges = 0;               ///< edges vw with w > v
  std::uint32_t boundary_edges = 0;      ///< of those, in exactly one face
  std::uint32_t non_manifold_edges = 0;  ///< of those, in more than two faces
  bool referenced = false;               ///< in a kept face
  bool non_manifold = false;             ///< link not a single path or cycle
  bool on_boundary = false;              ///< has a boundary edge (either end)
};

/// A face of a vertex's star whose smallest vertex is that vertex: the other two, sorted.
struct StarKey {
  VertexId b, c;
  std::uint32_t face;
  friend bool operator<(const StarKey& x, const StarKey& y) {
    return std::tie(x.b, x.c, x.face) < std::tie(y.b, y.c, y.face);
  }
};

/// One end of a boundary edge: the edge (face·3 + local index of the opposite corner) and
/// the fan (link component) of the vertex it was seen from.
struct BoundaryEnd {
  std::uint64_t edge;
  std::uint32_t fan;
  friend bool operator<(const BoundaryEnd& x, const BoundaryEnd& y) { return x.edge < y.edge; }
};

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
  if (face_count >= kMaxFaces) {
    throw InputError("triangle complex: " + std::to_string(face_count) +
                     " faces, more than the 2^30 - 1 the topology code handles");
  }

  ComplexAnalysis out;
  TopologyReport& report = out.report;
  std::vector<FaceStatus> status(face_count, FaceStatus::Kept);
  if (with_face_data) out.duplicate_of.assign(face_count, kNoIndex);

  // Corners grouped by vertex (counting sort, faces in increasing order within a vertex).
  // After the scatter, vertex v's corners are corners[offset[v], offset[v + 1]).
  std::vector<std::uint32_t> offset(n + 2, 0);
  for (std::size_t f = 0; f < face_count; ++f) {
    const Triangle& t = tris[f];
    for (const VertexId v : t) {
      if (v >= n) {
        throw InputError("triangle complex: face " + std::to_string(f) + " references vertex " +
                         std::to_string(v) + ", but there are " + std::to_string(n) + " vertices");
      }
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
  std::vector<std::uint32_t> corners(offset[n + 1]);
  for (std::size_t f = 0; f < face_count; ++f) {
    if (status[f] == FaceStatus::Degenerate) continue;
    for (const VertexId v : tris[f]) corners[offset[v + 1]++] = static_cast<std::uint32_t>(f);
  }

  UnionFind component_sets(n);
  UnionFind boundary_sets(n);
  UnionFind cover(2 * face_count);  // node 2f: face f as given; 2f + 1: f reversed
  std::vector<VertexStats> stats(n);
  std::vector<VertexId> fan_vertex;  // the vertex of each fan (link component)
  fan_vertex.reserve(n);
  std::vector<BoundaryEnd> boundary_ends;

  std::vector<StarKey> star_keys;
  std::vector<std::uint64_t> link;  // (w << 32) | (local face << 1) | (v→w runs along f)
  std::vector<std::uint32_t> star, parent, fan_of_root;
  std::vector<std::pair<std::uint32_t, std::uint64_t>> pending_ends;  // (local face, edge)

  for (std::size_t vi = 0; vi < n; ++vi) {
    const auto v = static_cast<VertexId>(vi);
    const std::uint32_t begin = offset[v];
    const std::uint32_t end = offset[v + 1];
    if (begin == end) continue;

    // 1. Duplicates among the faces whose smallest vertex is v: every other face of v's star
    //    has a smaller smallest vertex and was decided earlier.
    star_keys.clear();
    for (std::uint32_t c = begin; c < end; ++c) {
      const std::uint32_t f = corners[c];
      const Triangle& t = tris[f];
      const VertexId lo = std::min({t[0], t[1], t[2]});
      if (lo != v) continue;
      const VertexId hi = std::max({t[0], t[1], t[2]});
      star_keys.push_back({t[0] ^ t[1] ^ t[2] ^ lo ^ hi, hi, f});
    }
    if (star_keys.size() > 1) {
      sort_small(star_keys.begin(), star_keys.end());
      for (std::size_t i = 1; i < star_keys.size(); ++i) {
        if (star_keys[i].b == star_keys[i - 1].b && star_keys[i].c == star_keys[i - 1].c) {
          status[star_keys[i].face] = FaceStatus::Duplicate;
          ++report.duplicate_faces;
          if (with_face_data) {
            out.duplicate_of[star_keys[i].face] =
                out.duplicate_of[star_keys[i - 1].face] == kNoIndex
                    ? star_keys[i - 1].face
                    : out.duplicate_of[star_keys[i - 1].face];
          }
        }
      }
    }

    // 2. The link of v: an edge w1w2 per kept face v w1 w2.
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
    if (star.empty()) continue;  // only left-out faces: unreferenced
    VertexStats& s = stats[v];
    s.referenced = true;
    sort_small(link.begin(), link.end());
    parent.resize(star.size());
    std::iota(parent.begin(), parent.end(), std::uint32_t{0});
    pending_ends.clear();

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
      if (k > 2) s.non_manifold = true;
      if (k == 1) {
        s.on_boundary = true;
        const std::uint32_t f = star[first];
        const Triangle& t = tris[f];
        const int p = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        const int opposite = (link[g] & 1U) != 0 ? (p + 2) % 3 : (p + 1) % 3;
        pending_ends.emplace_back(first,
                                  std::uint64_t{f} * 3 + static_cast<std::uint64_t>(opposite));
      }
      if (w > v) {
        ++s.edges;
        component_sets.unite(v, w);
        if (k == 1) {
          ++s.boundary_edges;
          boundary_sets.unite(v, w);
        } else if (k == 2) {
          const std::uint32_t f1 = star[first];
          const auto f2 = star[static_cast<std::uint32_t>((link[g + 1] & 0xffffffffU) >> 1)];
          const bool coherent = (link[g] & 1U) != (link[g + 1] & 1U);  // opposite directions
          cover.unite(2 * f1, 2 * f2 + (coherent ? 0U : 1U));
          cover.unite(2 * f1 + 1, 2 * f2 + (coherent ? 1U : 0U));
        } else {
          ++s.non_manifold_edges;
        }
      }
      g = h;
    }

    // Fans: the connected components of the link, numbered globally.
    fan_of_root.assign(star.size(), kNoIndex);
    std::size_t fans_here = 0;
    for (std::uint32_t i = 0; i < star.size(); ++i) {
      const std::uint32_t r = local_find(parent, i);
      if (fan_of_root[r] == kNoIndex) {
        fan_of_root[r] = static_cast<std::uint32_t>(fan_vertex.size());
        fan_vertex.push_back(v);
        ++fans_here;
      }
    }
    if (fans_here > 1) s.non_manifold = true;
    for (const auto& [local, edge] : pending_ends) {
      boundary_ends.push_back({edge, fan_of_root[local_find(parent, local)]});
    }
  }

  // Boundary cycles: the two ends of each boundary edge join their fans.
  std::sort(boundary_ends.begin(), boundary_ends.end());
  UnionFind fan_sets(fan_vertex.size());
  std::vector<bool> fan_on_boundary(fan_vertex.size(), false);
  for (std::size_t i = 0; i + 1 < boundary_ends.size(); i += 2) {
    fan_sets.unite(boundary_ends[i].fan, boundary_ends[i + 1].fan);
    fan_on_boundary[boundary_ends[i].fan] = true;
    fan_on_boundary[boundary_ends[i + 1].fan] = true;
  }

  // Components, numbered in order of their smallest vertex.
  std::vector<std::uint32_t> component_of(n, kNoIndex);
  std::vector<ComponentTopology> components;
  for (std::size_t vi = 0; vi < n; ++vi) {
    const auto v = static_cast<VertexId>(vi);
    const VertexStats& s = stats[v];
    if (!s.referenced) continue;
    const std::uint32_t root = component_sets.find(v);
    if (component_of[root] == kNoIndex) {
      component_of[root] = static_cast<std::uint32_t>(components.size());
      components.emplace_back();
    }
    const std::uint32_t c = component_of[root];
    component_of[v] = c;
    ComponentTopology& comp = components[c];
    ++comp.vertices;
    comp.edges += s.edges;
    comp.boundary_edges += s.boundary_edges;
    comp.non_manifold_edges += s.non_manifold_edges;
    comp.non_manifold_vertices += s.non_manifold ? 1 : 0;
    if (s.on_boundary && boundary_sets.find(v) == v) ++comp.boundary_loops;
  }
  for (std::size_t fan = 0; fan < fan_vertex.size(); ++fan) {
    const auto id = static_cast<std::uint32_t>(fan);
    if (fan_on_boundary[fan] && fan_sets.find(id) == id) {
      ++components[component_of[fan_vertex[fan]]].boundary_cycles;
    }
  }
  std::vector<std::uint32_t> seed(components.size(), kNoIndex);
  for (std::size_t fi = 0; fi < face_count; ++fi) {
    if (status[fi] != FaceStatus::Kept) continue;
    const auto f = static_cast<std::uint32_t>(fi);
    const std::uint32_t c = component_of[tris[f][0]];
    ComponentTopology& comp = components[c];
    ++comp.faces;
    if (seed[c] == kNoIndex) seed[c] = f;
    if (comp.orientable && cover.find(2 * f) == cover.find(2 * f + 1)) comp.orientable = false;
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
    for (std::size_t fi = 0; fi < face_count; ++fi) {
      if (status[fi] == FaceStatus::Degenerate) continue;
      const auto f = static_cast<std::uint32_t>(fi);
      const std::uint32_t c = component_of[tris[f][0]];
      out.face_component[f] = rank[c];
      if (status[f] == FaceStatus::Kept) {
        out.opposite_to_seed[f] = cover.find(2 * f) != cover.find(2 * seed[c]);
      }
    }
    out.face_status = std::move(status);
  }
  return out;
}

}  // namespace isopeel::verify::detail
