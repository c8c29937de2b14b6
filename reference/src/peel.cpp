/// \file peel.cpp
/// The peel step and the PEEL worklist.

#include <algorithm>
#include <queue>
#include <stdexcept>
#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/dihedral_angle.hpp>
#include <isopeel/reference/peel.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

// Local index (verify::edges_of() order) of edge e in tetrahedron s, or 6 if e is not an edge of s.
std::size_t local_edge_index(const PeelableComplex& k, SimplexId s, SimplexId e) {
  const auto& six = k.tetrahedron_edges(s);
  for (std::size_t i = 0; i < 6; ++i) {
    if (six[i] == e) return i;
  }
  return 6;
}

// The two triangles of tetrahedron s that contain its local edge i: those without one of
// the two vertices of the opposite edge (local edge 5 − i).
std::array<SimplexId, 2> triangles_on_edge(const PeelableComplex& k, SimplexId s, std::size_t i) {
  const auto& opposite = verify::kTetEdgeEnds[5 - i];
  const auto& faces = k.tetrahedron_triangles(s);
  return {faces[static_cast<std::size_t>(opposite[0])],
          faces[static_cast<std::size_t>(opposite[1])]};
}

double dihedral_of(const PeelableComplex& k, SimplexId s, std::size_t i,
                   const std::vector<Point3>& positions) {
  const Tetrahedron& tet = k.tetrahedra()[s];
  const Edge edge = verify::edges_of(tet)[i];
  const Edge other = verify::opposite_edge(tet, edge);
  return dihedral_angle(positions[edge[0]], positions[edge[1]], positions[other[0]],
                        positions[other[1]]);
}

struct Candidate {
  double dihedral;
  SimplexId tet;
  SimplexId edge;
  std::uint8_t local;
};

// "a goes after b" for std::priority_queue (which pops the greatest).
struct GoesAfter {
  PeelOrder order;
  bool operator()(const Candidate& a, const Candidate& b) const {
    switch (order) {
      case PeelOrder::TopDown:
        if (a.dihedral != b.dihedral) return a.dihedral < b.dihedral;
        break;
      case PeelOrder::BottomUp:
        if (a.dihedral != b.dihedral) return a.dihedral > b.dihedral;
        break;
      case PeelOrder::Any:
        if (a.tet != b.tet) return a.tet > b.tet;
        return a.local > b.local;
    }
    if (a.tet != b.tet) return a.tet > b.tet;
    return a.edge > b.edge;
  }
};

}  // namespace

bool is_peelable(const PeelableComplex& k, SimplexId s, SimplexId e) {
  if (s >= k.tetrahedra().size() || e >= k.edges().size()) return false;
  if (!k.tetrahedron_alive(s) || !k.edge_alive(e)) return false;
  const std::size_t i = local_edge_index(k, s, e);
  if (i == 6) return false;
  // s alive ⇒ its two triangles on e are alive; so "exactly 2 alive triangles" means these.
  return k.alive_triangle_count(e) == 2;
}

void peel_step(PeelableComplex& k, SimplexId s, SimplexId e) {
  if (!is_peelable(k, s, e)) {
    throw std::invalid_argument("peel_step: tetrahedron " + std::to_string(s) +
                                " is not peelable by edge " + std::to_string(e));
  }
  const auto pair = triangles_on_edge(k, s, local_edge_index(k, s, e));
  k.remove_tetrahedron(s);
  k.remove_triangle(pair[0]);
  k.remove_triangle(pair[1]);
  k.remove_edge(e);
}

std::string_view to_string(PeelOrder order) {
  switch (order) {
    case PeelOrder::TopDown:
      return "top-down";
    case PeelOrder::Any:
      return "any";
    case PeelOrder::BottomUp:
      return "bottom-up";
  }
  return "?";
}

PeelOrder parse_peel_order(std::string_view name) {
  for (const PeelOrder o : {PeelOrder::TopDown, PeelOrder::Any, PeelOrder::BottomUp}) {
    if (name == to_string(o)) return o;
  }
  throw InputError("peel order '" + std::string(name) +
                   "' is not one of: top-down, any, bottom-up");
}

PeelResult peel(PeelableComplex k, const PeelOptions& options,
                const std::vector<Point3>& positions) {
  if (positions.size() < k.vertex_count()) {
    throw std::invalid_argument("peel: " + std::to_string(positions.size()) +
                                " positions for a complex over " +
                                std::to_string(k.vertex_count()) + " vertex ids");
  }
  PeelResult result;
  result.before = k.counts();
  result.sequence.order = std::string(to_string(options.order));

  std::priority_queue<Candidate, std::vector<Candidate>, GoesAfter> worklist(
      GoesAfter{options.order});
  auto push_if_peelable = [&](SimplexId s, std::size_t i) {
    const SimplexId e = k.tetrahedron_edges(s)[i];
    if (!is_peelable(k, s, e)) return;
    worklist.push(Candidate{dihedral_of(k, s, i, positions), s, e, static_cast<std::uint8_t>(i)});
  };
  for (SimplexId s = 0; s < k.tetrahedra().size(); ++s) {
    for (std::size_t i = 0; i < 6; ++i) push_if_peelable(s, i);
  }

  while (!worklist.empty()) {
    const Candidate c = worklist.top();
    worklist.pop();
    if (!k.tetrahedron_alive(c.tet)) continue;  // stale: its tet was peeled by another edge
    // A pushed pair stays peelable while its tet lives (triangle counts only decrease, and
    // the tet's own two triangles on the edge live as long as the tet).
    const auto pair = triangles_on_edge(k, c.tet, c.local);
    const std::array<SimplexId, 3> tri_edges0 = k.triangle_edges(pair[0]);
    const std::array<SimplexId, 3> tri_edges1 = k.triangle_edges(pair[1]);
    peel_step(k, c.tet, c.edge);
    const bool top_down = is_top_down(c.dihedral);
    ++(top_down ? result.top_down_peels : result.other_peels);
    if (!result.smallest_peel_dihedral || c.dihedral < *result.smallest_peel_dihedral) {
      result.smallest_peel_dihedral = c.dihedral;
    }
    if (options.record_sequence) {
      result.sequence.steps.push_back(
          PeelStep{k.tetrahedra()[c.tet], k.edges()[c.edge], c.dihedral});
    }
    // The edges whose triangle count dropped: the other two edges of each removed triangle.
    for (const auto* tri_edges : {&tri_edges0, &tri_edges1}) {
      for (const SimplexId f : *tri_edges) {
        if (f == c.edge || k.alive_triangle_count(f) != 2) continue;
        // The two alive triangles on f; if they bound one alive tet, it is peelable by f.
        for (const SimplexId t : k.edge_triangles(f)) {
          if (!k.triangle_alive(t)) continue;
          for (const SimplexId s : k.triangle_tetrahedra(t)) {
            if (!k.tetrahedron_alive(s)) continue;
            push_if_peelable(s, local_edge_index(k, s, f));
          }
          break;  // every alive tet on f contains both alive triangles: one is enough
        }
      }
    }
  }

  result.after = k.counts();
  if (result.after.euler_characteristic != result.before.euler_characteristic) {
    throw std::logic_error("peel: internal error: χ changed from " +
                           std::to_string(result.before.euler_characteristic) + " to " +
                           std::to_string(result.after.euler_characteristic));
  }

  for (SimplexId s = 0; s < k.tetrahedra().size(); ++s) {
    if (!k.tetrahedron_alive(s)) continue;
    StuckTetrahedron stuck;
    stuck.id = s;
    stuck.tet = k.tetrahedra()[s];
    stuck.edges = verify::edges_of(stuck.tet);
    for (std::size_t i = 0; i < 6; ++i) {
      stuck.edge_triangle_counts[i] = k.alive_triangle_count(k.tetrahedron_edges(s)[i]);
    }
    result.stuck.push_back(stuck);
  }
  std::vector<std::uint8_t> on_triangle(k.vertex_count(), 0);
  for (SimplexId t = 0; t < k.triangles().size(); ++t) {
    if (!k.triangle_alive(t)) continue;
    for (const VertexId v : k.triangles()[t]) on_triangle[v] = 1;
  }
  for (SimplexId e = 0; e < k.edges().size(); ++e) {
    if (k.edge_alive(e) && k.alive_triangle_count(e) == 0) {
      result.leftover_edges.push_back(k.edges()[e]);
    }
  }
  for (const VertexId v : k.vertices()) {
    if (on_triangle[v] == 0) result.leftover_vertices.push_back(v);
  }
  result.surface = k.alive_triangles();
  result.remaining = std::move(k);
  return result;
}

}  // namespace isopeel::reference
