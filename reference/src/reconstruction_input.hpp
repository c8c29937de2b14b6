#pragma once
/// \file reconstruction_input.hpp
/// Private to advancing_front.cpp and scale_space.cpp: the input check both CGAL wrappers share.

#include <cmath>
#include <string>
#include <vector>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference::detail {

/// Throws InputError naming `algorithm` when `points` has fewer than 4 points or a non-finite
/// coordinate (CGAL's reconstructors assume neither happens). O(n).
inline void check_reconstruction_input(const std::vector<Point3>& points, const char* algorithm) {
  if (points.size() < 4) {
    throw InputError(std::string(algorithm) + ": needs at least 4 points, got " +
                     std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (const double c : points[i]) {
      if (!std::isfinite(c)) {
        throw InputError(std::string(algorithm) + ": point " + std::to_string(i) +
                         " has a non-finite coordinate");
      }
    }
  }
}

}  // namespace isopeel::reference::detail
