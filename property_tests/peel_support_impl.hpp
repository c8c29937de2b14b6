#pragma once
// Template part of peel_support.hpp.

#include <cmath>
#include <numbers>
#include <utility>

#include <isopeel/reference/flatness.hpp>

namespace isopeel::property_tests {

template <class AfterEach>
std::vector<reference::PeelStep> random_peel(reference::PeelableComplex& k,
                                             const std::vector<Point3>& positions,
                                             RandomOrder order, std::uint64_t seed,
                                             AfterEach&& after_each) {
  using reference::SimplexId;
  std::mt19937_64 engine(seed);
  std::vector<reference::PeelStep> steps;
  for (;;) {
    std::vector<std::pair<SimplexId, SimplexId>> all, top_down;
    for (SimplexId s = 0; s < k.tetrahedra().size(); ++s) {
      if (!k.tetrahedron_alive(s)) continue;
      for (const SimplexId e : k.tetrahedron_edges(s)) {
        if (!reference::is_peelable(k, s, e)) continue;
        all.emplace_back(s, e);
        const double angle =
            reference::dihedral_angle_at(positions, k.tetrahedra()[s], k.edges()[e]);
        if (reference::is_top_down(angle)) top_down.emplace_back(s, e);
      }
    }
    const auto& pool = order == RandomOrder::TopDownPreferred && !top_down.empty() ? top_down : all;
    if (pool.empty()) return steps;
    const auto [s, e] = pool[engine() % pool.size()];
    steps.push_back({k.tetrahedra()[s], k.edges()[e],
                     reference::dihedral_angle_at(positions, k.tetrahedra()[s], k.edges()[e])});
    reference::peel_step(k, s, e);
    after_each(k);
  }
}

}  // namespace isopeel::property_tests
