/// \file sample_quality.cpp
#include <algorithm>
#include <limits>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/nearest_neighbours.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/generators/sample_quality.hpp>
#include <isopeel/verify/alpha_rule.hpp>
#include <isopeel/verify/point_grid.hpp>

namespace isopeel::generators {

SampleQuality measure_sample(const Surface& surface, const std::vector<Point3>& points,
                             const QualityOptions& options) {
  if (points.size() < 2) {
    throw InputError("sample of " + surface.name() + ": need at least 2 points to measure, got " +
                     std::to_string(points.size()));
  }
  SampleQuality q;
  q.points = points.size();
  q.rho = surface.reach_lower_bound();
  q.rho_proven = surface.reach_bound_is_proven();

  const auto nn = nearest_neighbour_distances(points);
  q.max_nearest_neighbour = *std::max_element(nn.begin(), nn.end());
  q.min_nearest_neighbour = *std::min_element(nn.begin(), nn.end());
  q.nearest_neighbour_ratio = q.min_nearest_neighbour > 0.0
                                  ? q.max_nearest_neighbour / q.min_nearest_neighbour
                                  : std::numeric_limits<double>::infinity();

  q.evaluation_points = options.evaluation_points != 0
                            ? options.evaluation_points
                            : std::max<std::size_t>(16 * points.size(), 20000);
  const verify::PointGrid grid(points);
  Engine engine(options.evaluation_seed);
  for (std::size_t i = 0; i < q.evaluation_points; ++i) {
    const Point3 x = surface.random_point(engine).point;
    q.coverage_radius =
        std::max(q.coverage_radius, vector3::distance(x, grid.point(grid.nearest(x))));
  }
  q.epsilon = q.coverage_radius / q.rho;
  if (options.estimate_reach) {
    q.rho_estimate = estimate_reach(surface);
    q.epsilon_estimate = q.coverage_radius / *q.rho_estimate;
  }
  q.alpha = options.alpha.value_or(verify::kDefaultAlphaFactor * q.max_nearest_neighbour);
  q.six_epsilon_rho = 6.0 * q.coverage_radius;
  q.window_upper = std::min(12.0 * q.coverage_radius, q.rho / 2.0);
  q.in_window = q.six_epsilon_rho < q.alpha && q.alpha <= q.window_upper;
  return q;
}

nlohmann::json to_json(const SampleQuality& q) {
  nlohmann::json j = {{"points", q.points},
                      {"evaluation_points", q.evaluation_points},
                      {"rho", q.rho},
                      {"rho_proven", q.rho_proven},
                      {"coverage_radius", q.coverage_radius},
                      {"epsilon", q.epsilon},
                      {"max_nearest_neighbour", q.max_nearest_neighbour},
                      {"min_nearest_neighbour", q.min_nearest_neighbour},
                      {"nearest_neighbour_ratio", q.nearest_neighbour_ratio},
                      {"alpha", q.alpha},
                      {"six_epsilon_rho", q.six_epsilon_rho},
                      {"window_upper", q.window_upper},
                      {"in_window", q.in_window}};
  if (q.rho_estimate) j["rho_estimate"] = *q.rho_estimate;
  if (q.epsilon_estimate) j["epsilon_estimate"] = *q.epsilon_estimate;
  return j;
}

}  // namespace isopeel::generators
