/// \file compatibility.cpp
/// Compatibility of two peel sequences (see compatibility.hpp).

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include <isopeel/reference/compatibility.hpp>
#include <isopeel/verify/errors.hpp>

namespace isopeel::reference {
namespace {

std::string tet_text(const Tetrahedron& t) {
  return "[" + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]) +
         "," + std::to_string(t[3]) + "]";
}

// tet → index of the step that peels it.
std::map<Tetrahedron, std::size_t> steps_by_tet(const PeelSequence& s, const std::string& name) {
  std::map<Tetrahedron, std::size_t> by_tet;
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    const auto [it, inserted] = by_tet.emplace(s.steps[i].tet, i);
    if (!inserted) {
      throw InputError(name + ": steps " + std::to_string(it->second) + " and " +
                       std::to_string(i) + " both peel tet " + tet_text(s.steps[i].tet));
    }
  }
  return by_tet;
}

}  // namespace

CompatibilityReport compare_sequences(const PeelSequence& a, const PeelSequence& b,
                                      const std::string& name_a, const std::string& name_b) {
  CompatibilityReport r;
  r.same_complex =
      a.point_count == b.point_count && a.points_hash == b.points_hash && a.alpha == b.alpha;
  const auto in_a = steps_by_tet(a, name_a);
  const auto in_b = steps_by_tet(b, name_b);
  for (const auto& [tet, i] : in_a) {
    const auto found = in_b.find(tet);
    if (found == in_b.end()) {
      r.only_in_a.push_back(tet);
      continue;
    }
    ++r.peeled_by_both;
    const Edge& e = a.steps[i].edge;
    const Edge& g = b.steps[found->second].edge;
    if (e == g) {
      ++r.same_edge;
      continue;
    }
    IncompatibleTet w{tet, e, g, {}, i, found->second};
    for (const VertexId v : e) {
      if (v == g[0] || v == g[1]) w.shared.push_back(v);
    }
    if (w.shared.empty()) {
      ++r.opposite_edges;
    } else {
      r.witnesses.push_back(std::move(w));
    }
  }
  for (const auto& [tet, i] : in_b) {
    if (in_a.count(tet) == 0) r.only_in_b.push_back(tet);
  }
  r.compatible = r.witnesses.empty();
  return r;
}

bool same_topology(const verify::TopologyReport& a, const verify::TopologyReport& b) {
  auto invariants = [](const verify::ComponentTopology& c) {
    return std::make_tuple(c.euler_characteristic, c.boundary_loops, c.boundary_cycles,
                           c.orientable, c.manifold, c.non_manifold_edges, c.non_manifold_vertices,
                           c.genus, c.crosscaps, c.classification);
  };
  if (invariants(a) != invariants(b) || a.components != b.components ||
      a.per_component.size() != b.per_component.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.per_component.size(); ++i) {
    if (invariants(a.per_component[i]) != invariants(b.per_component[i])) return false;
  }
  return true;
}

OutputComparison compare_outputs(const verify::TriangleComplex& a,
                                 const verify::TriangleComplex& b) {
  OutputComparison c;
  c.a = verify::topology(a);
  c.b = verify::topology(b);
  auto triples = [](const verify::TriangleComplex& k) {
    std::set<std::array<verify::VertexId, 3>> s;
    for (auto t : k.triangles) {
      std::sort(t.begin(), t.end());
      s.insert(t);
    }
    return s;
  };
  if (triples(a) == triples(b)) {
    c.relation = OutputRelation::Identical;
  } else if (same_topology(c.a, c.b)) {
    c.relation = OutputRelation::TopologicallyEqual;
  } else {
    c.relation = OutputRelation::TopologicallyDifferent;
  }
  return c;
}

const char* to_string(OutputRelation relation) {
  switch (relation) {
    case OutputRelation::Identical:
      return "identical";
    case OutputRelation::TopologicallyEqual:
      return "topologically equal";
    case OutputRelation::TopologicallyDifferent:
      return "topologically different";
  }
  return "topologically different";
}

}  // namespace isopeel::reference
