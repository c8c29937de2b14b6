#pragma once
/// \file nearest_neighbours.hpp
/// Nearest-neighbour distances of a point set (with verify::PointGrid): the largest gives
/// PEEL's default α (paper §4: α = 6 × largest NN distance).

#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::generators {

/// For each point, the distance to its nearest other point (+∞ for a single point).
/// Complexity: O(n) expected with verify::PointGrid.
[[nodiscard]] std::vector<double> nearest_neighbour_distances(const std::vector<Point3>& points);

/// max over p ∈ P of min over q ∈ P \ {p} of |p − q|: PEEL's default α is 6 × this value.
/// Duplicate points have NN distance 0. \throws InputError if fewer than 2 points.
/// Complexity: O(n) expected.
[[nodiscard]] double max_nearest_neighbour_distance(const std::vector<Point3>& points);

}  // namespace isopeel::generators
