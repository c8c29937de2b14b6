/// \file point_grid.cpp
/// PointGrid: cells hashed by their integer coordinates, queries by shells of cells.

#include <algorithm>
#include <cmath>
#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/verify/point_grid.hpp>

namespace isopeel::verify {

using vector3::distance;

PointGrid::PointGrid(double cell_size) : cell_size_(cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw InputError("PointGrid: cell size must be positive and finite, got " +
                     std::to_string(cell_size));
  }
}

namespace {
double surface_cell_size(const std::vector<Point3>& points) {
  if (points.empty()) throw InputError("PointGrid: no points");
  Point3 lo = points.front();
  Point3 hi = points.front();
  for (const auto& p : points) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const double cell = side * std::sqrt(2.0 / static_cast<double>(points.size()));
  return cell > 0.0 && std::isfinite(cell) ? cell : 1.0;
}
}  // namespace

PointGrid::PointGrid(const std::vector<Point3>& points) : PointGrid(surface_cell_size(points)) {
  points_.reserve(points.size());
  cells_.reserve(points.size());
  for (const auto& p : points) insert(p);
}

std::array<std::int64_t, 3> PointGrid::cell_of(const Point3& p) const {
  return {static_cast<std::int64_t>(std::floor(p[0] / cell_size_)),
          static_cast<std::int64_t>(std::floor(p[1] / cell_size_)),
          static_cast<std::int64_t>(std::floor(p[2] / cell_size_))};
}

PointGrid::CellKey PointGrid::key(std::int64_t i, std::int64_t j, std::int64_t k) {
  // 21 bits per axis (offset to be non-negative); cells beyond ±2^20 alias, which only costs
  // time (candidates are always compared by their true distance).
  const auto part = [](std::int64_t x) {
    return static_cast<std::uint64_t>(x + (std::int64_t{1} << 20)) & ((1u << 21) - 1u);
  };
  return (part(i) << 42) | (part(j) << 21) | part(k);
}

std::size_t PointGrid::insert(const Point3& point) {
  const auto c = cell_of(point);
  if (points_.empty()) {
    min_cell_ = c;
    max_cell_ = c;
  }
  for (int d = 0; d < 3; ++d) {
    min_cell_[d] = std::min(min_cell_[d], c[d]);
    max_cell_[d] = std::max(max_cell_[d], c[d]);
  }
  points_.push_back(point);
  cells_[key(c[0], c[1], c[2])].push_back(static_cast<std::uint32_t>(points_.size() - 1));
  return points_.size() - 1;
}

std::size_t PointGrid::nearest(const Point3& query, std::size_t skip) const {
  if (points_.empty()) return kNoPoint;
  const auto c = cell_of(query);
  std::int64_t reach_needed = 0;  // shells needed to cover every occupied cell
  std::int64_t outside = 0;       // shells before the first occupied cell can be met
  for (int d = 0; d < 3; ++d) {
    reach_needed = std::max({reach_needed, c[d] - min_cell_[d], max_cell_[d] - c[d]});
    outside = std::max({outside, min_cell_[d] - c[d], c[d] - max_cell_[d]});
  }
  std::size_t best = kNoPoint;
  double best_distance = std::numeric_limits<double>::infinity();
  // Far outside the occupied cells the shells grow as r² before meeting a point: a scan of
  // the points is cheaper.
  if (outside > 2) {
    for (std::size_t index = 0; index < points_.size(); ++index) {
      const double dist = distance(points_[index], query);
      if (index != skip && dist < best_distance) {
        best_distance = dist;
        best = index;
      }
    }
    return best;
  }
  for (std::int64_t r = 0; r <= reach_needed; ++r) {
    // Every point in shell r or beyond is at least (r − 1) cells away.
    if (best != kNoPoint && static_cast<double>(r - 1) * cell_size_ > best_distance) break;
    for (std::int64_t i = -r; i <= r; ++i) {
      for (std::int64_t j = -r; j <= r; ++j) {
        const bool inner = std::abs(i) < r && std::abs(j) < r;
        for (std::int64_t k = -r; k <= r; k += (inner ? 2 * r : 1)) {
          const auto it = cells_.find(key(c[0] + i, c[1] + j, c[2] + k));
          if (it != cells_.end()) {
            for (const auto index : it->second) {
              if (index == skip) continue;
              const double dist = distance(points_[index], query);
              if (dist < best_distance) {
                best_distance = dist;
                best = index;
              }
            }
          }
          if (r == 0) break;
        }
      }
    }
  }
  return best;
}

bool PointGrid::any_within(const Point3& query, double radius) const {
  const auto c = cell_of(query);
  const auto r = static_cast<std::int64_t>(std::ceil(radius / cell_size_));
  for (std::int64_t i = -r; i <= r; ++i) {
    for (std::int64_t j = -r; j <= r; ++j) {
      for (std::int64_t k = -r; k <= r; ++k) {
        const auto it = cells_.find(key(c[0] + i, c[1] + j, c[2] + k));
        if (it == cells_.end()) continue;
        for (const auto index : it->second) {
          if (distance(points_[index], query) < radius) return true;
        }
      }
    }
  }
  return false;
}

void PointGrid::for_each_within(const Point3& query, double radius,
                                const std::function<void(std::size_t)>& visit) const {
  const auto c = cell_of(query);
  const auto r = static_cast<std::int64_t>(std::ceil(radius / cell_size_));
  // Clip the cube of cells to the occupied range: a huge radius costs no more than a scan.
  std::array<std::int64_t, 3> lo{}, hi{};
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::max(c[d] - r, min_cell_[d]);
    hi[d] = std::min(c[d] + r, max_cell_[d]);
  }
  const double cells = static_cast<double>(hi[0] - lo[0] + 1) *
                       static_cast<double>(hi[1] - lo[1] + 1) *
                       static_cast<double>(hi[2] - lo[2] + 1);
  if (cells > 4.0 * static_cast<double>(points_.size())) {
    for (std::size_t index = 0; index < points_.size(); ++index) {
      if (distance(points_[index], query) < radius) visit(index);
    }
    return;
  }
  for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
        const auto it = cells_.find(key(i, j, k));
        if (it == cells_.end()) continue;
        for (const auto index : it->second) {
          if (distance(points_[index], query) < radius) visit(index);
        }
      }
    }
  }
}

}  // namespace isopeel::verify
