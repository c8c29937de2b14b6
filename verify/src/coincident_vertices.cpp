#include "coincident_vertices.hpp"
#include <algorithm>
#include <numeric>

namespace isopeel::verify::detail {

CoincidentGroups group_coincident(const std::vector<Point3>& positions) {
  const std::size_t n = positions.size();
  std::vector<VertexId> order(n);
  std::iota(order.begin(), order.end(), VertexId{0});
  // Lexicographic order on (x, y, z), ties by record index: each group's first record comes
  // first within the group.
  std::sort(order.begin(), order.end(), [&](VertexId a, VertexId b) {
    if (positions[a] != positions[b]) return positions[a] < positions[b];
    return a < b;
  });
  // representative[i]: first record of i's group.
  std::vector<VertexId> representative(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool starts_group = k == 0 || positions[order[k]] != positions[order[k - 1]];
    representative[order[k]] = starts_group ? order[k] : representative[order[k - 1]];
  }
  CoincidentGroups groups;
  groups.new_id.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (representative[i] == i) {
      groups.new_id[i] = static_cast<VertexId>(groups.positions.size());
      groups.positions.push_back(positions[i]);
    } else {
      groups.new_id[i] = groups.new_id[representative[i]];
    }
  }
  groups.coincident = n - groups.positions.size();
  return groups;
}

}  // namespace isopeel::verify::detail
