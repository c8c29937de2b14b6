/// \file compatibility.cpp
/// Compatibility of two peel sequences (see compatibility.hpp).

#include <algorithm>
#include <map>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/compatibility.hpp>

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

}  // namespace isopeel::reference
