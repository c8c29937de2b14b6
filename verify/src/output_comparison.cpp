/// \file output_comparison.cpp
/// same_topology() and compare_outputs() (see output_comparison.hpp).

#include <algorithm>
#include <set>
#include <tuple>

#include <isopeel/verify/output_comparison.hpp>

namespace isopeel::verify {

bool same_topology(const TopologyReport& a, const TopologyReport& b) {
  auto invariants = [](const ComponentTopology& c) {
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

OutputComparison compare_outputs(const TriangleComplex& a, const TriangleComplex& b) {
  OutputComparison c;
  c.a = topology(a);
  c.b = topology(b);
  auto triples = [](const TriangleComplex& k) {
    std::set<Triangle> s;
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

std::string_view to_string(OutputRelation relation) {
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

}  // namespace isopeel::verify
