/// \file nearest_neighbours.cpp
#include <algorithm>
#include <limits>
#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/nearest_neighbours.hpp>
#include <isopeel/verify/point_grid.hpp>

namespace isopeel::generators {

using vector3::distance;

std::vector<double> nearest_neighbour_distances(const std::vector<Point3>& points) {
  std::vector<double> result(points.size(), std::numeric_limits<double>::infinity());
  if (points.size() < 2) return result;
  const verify::PointGrid grid(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto j = grid.nearest(points[i], i);
    result[i] = distance(points[i], points[j]);
  }
  return result;
}

double max_nearest_neighbour_distance(const std::vector<Point3>& points) {
  if (points.size() < 2) {
    throw InputError("max_nearest_neighbour_distance: need at least 2 points, got " +
                     std::to_string(points.size()));
  }
  const auto d = nearest_neighbour_distances(points);
  return *std::max_element(d.begin(), d.end());
}

}  // namespace isopeel::generators
