#pragma once
/// \file coincident_vertices.hpp
/// Private: grouping of vertex records with exactly equal coordinates.

#include <cstddef>
#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify::detail {

/// Records grouped by exactly equal coordinates (operator== on doubles, so 0.0 == −0.0).
struct CoincidentGroups {
  /// new_id[i]: the group of record i; groups are numbered by their first record's position.
  std::vector<VertexId> new_id;
  std::vector<Point3> positions;  ///< one position per group (its first record's)
  std::size_t coincident = 0;     ///< records − groups: records equal to an earlier one
};

/// Groups `positions`. \pre no NaN coordinate. Complexity: O(n log n) (a sort of indices).
[[nodiscard]] CoincidentGroups group_coincident(const std::vector<Point3>& positions);

}  // namespace isopeel::verify::detail
