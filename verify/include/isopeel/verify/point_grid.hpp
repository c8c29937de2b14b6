#pragma once
/// \file point_grid.hpp
/// Nearest-neighbour and range queries on points in R³ with a uniform hash grid (no CGAL):
/// the generators' sample measures and samplers, and the reference's canonical sequence.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// A uniform grid of cubic cells (hashed, so only occupied cells cost memory) over a growing
/// set of points. Queries look at cells in shells of growing Chebyshev radius around the
/// query cell and stop once the shell is farther than the best candidate.
class PointGrid {
 public:
  static constexpr std::size_t kNoPoint = std::numeric_limits<std::size_t>::max();

  /// An empty grid with cubic cells of side `cell_size`. \pre cell_size > 0 and finite.
  explicit PointGrid(double cell_size);

  /// A grid over `points` with a cell size suited to a sample of a surface: the larger
  /// bounding-box side × sqrt(2/n) (≈ the spacing of n points on the box's faces).
  /// \pre points is not empty.
  explicit PointGrid(const std::vector<Point3>& points);

  /// Adds a point; its index is the number of points added before. Complexity: O(1) expected.
  std::size_t insert(const Point3& point);

  [[nodiscard]] std::size_t size() const { return points_.size(); }
  [[nodiscard]] const Point3& point(std::size_t index) const { return points_[index]; }
  [[nodiscard]] double cell_size() const { return cell_size_; }

  /// Index of the point nearest to `query` other than `skip` (kNoPoint when the grid has no
  /// other point). Complexity: O(1) expected for queries near points of a well-spread set;
  /// O(n) (a scan) for a query more than two cells outside the occupied cells.
  [[nodiscard]] std::size_t nearest(const Point3& query, std::size_t skip = kNoPoint) const;

  /// Whether some point lies strictly closer than `radius` to `query`. O(1) when
  /// radius ≤ a few cell sizes.
  [[nodiscard]] bool any_within(const Point3& query, double radius) const;

  /// Calls `visit(index)` for every point strictly closer than `radius` to `query`.
  /// Complexity: O((radius / cell_size)³ + matches).
  void for_each_within(const Point3& query, double radius,
                       const std::function<void(std::size_t)>& visit) const;

 private:
  using CellKey = std::uint64_t;
  [[nodiscard]] std::array<std::int64_t, 3> cell_of(const Point3& p) const;
  [[nodiscard]] static CellKey key(std::int64_t i, std::int64_t j, std::int64_t k);

  double cell_size_;
  std::vector<Point3> points_;
  std::unordered_map<CellKey, std::vector<std::uint32_t>> cells_;
  std::array<std::int64_t, 3> min_cell_{};
  std::array<std::int64_t, 3> max_cell_{};
};

}  // namespace isopeel::verify
