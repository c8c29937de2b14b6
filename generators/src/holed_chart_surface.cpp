/// \file holed_chart_surface.cpp
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/holed_chart_surface.hpp>
#include <isopeel/generators/nearest_neighbours.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/verify/point_grid.hpp>

#include "clip_mesh.hpp"
#include "gauss_legendre.hpp"

namespace isopeel::generators {

using namespace detail;
using namespace vector3;
using std::numbers::pi;

namespace {

constexpr std::size_t kGuessU = 192;
constexpr std::size_t kGuessV = 96;
constexpr std::size_t kRimSamples = 256;

struct Interval {
  double lo, hi;
};

/// n + 1 uniform lines from lo to hi, those strictly inside a band replaced by n_band + 1
/// uniform lines across it; sorted, lines closer than 1e-12 (hi − lo) merged.
std::vector<double> grid_lines(double lo, double hi, std::size_t n,
                               const std::vector<Interval>& bands, std::size_t n_band) {
  std::vector<double> lines;
  const auto in_band = [&](double x) {
    return std::any_of(bands.begin(), bands.end(),
                       [x](const Interval& b) { return x > b.lo && x < b.hi; });
  };
  for (std::size_t k = 0; k <= n; ++k) {
    const double x = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(n);
    if (!in_band(x)) lines.push_back(x);
  }
  for (const auto& b : bands) {
    for (std::size_t k = 0; k <= n_band; ++k) {
      lines.push_back(b.lo + (b.hi - b.lo) * static_cast<double>(k) / static_cast<double>(n_band));
    }
  }
  std::sort(lines.begin(), lines.end());
  const double merge = 1e-12 * (hi - lo);
  lines.erase(std::unique(lines.begin(), lines.end(),
                          [merge](double a, double b) { return b - a < merge; }),
              lines.end());
  lines.front() = lo;
  lines.back() = hi;
  return lines;
}

}  // namespace

double ParameterEllipse::level(const ChartParameters& p) const {
  const double x = (p.u - center_u) / semi_u;
  const double y = (p.v - center_v) / semi_v;
  return x * x + y * y - 1.0;
}

ChartParameters ParameterEllipse::rim(double theta) const {
  return {center_u + semi_u * std::cos(theta), center_v + semi_v * std::sin(theta)};
}

HoledChartSurface::HoledChartSurface(HoledChartDefinition definition)
    : def_(std::move(definition)) {
  if (!def_.chart) throw InputError(def_.name + ": no chart");
  const auto& d = def_.chart->domain();
  const auto& e = def_.hole;
  if (!(e.semi_u > 0.0 && e.semi_v > 0.0)) {
    throw InputError(def_.name + ": the hole's semi-axes must be positive");
  }
  if (!(e.center_u - 2.0 * e.semi_u > d.u0 && e.center_u + 2.0 * e.semi_u < d.u1 &&
        e.center_v - 2.0 * e.semi_v > d.v0 && e.center_v + 2.0 * e.semi_v < d.v1)) {
    throw InputError(def_.name + ": the hole with its band must lie inside the chart");
  }
  std::vector<Point3> points;
  for (std::size_t i = 0; i <= kGuessU; ++i) {
    for (std::size_t j = 0; j <= kGuessV; ++j) {
      const ChartParameters p{d.u0 + (d.u1 - d.u0) * static_cast<double>(i) / kGuessU,
                              d.v0 + (d.v1 - d.v0) * static_cast<double>(j) / kGuessV};
      if (e.level(p) < 0.0) continue;
      guess_parameters_.push_back(p);
      points.push_back(def_.chart->evaluate(p.u, p.v));
    }
  }
  for (std::size_t k = 0; k < kRimSamples; ++k) {
    const ChartParameters p = e.rim(2.0 * pi * static_cast<double>(k) / kRimSamples);
    guess_parameters_.push_back(p);
    points.push_back(def_.chart->evaluate(p.u, p.v));
  }
  guess_grid_ = std::make_shared<const verify::PointGrid>(points);
}

double HoledChartSurface::rim_angle(const Point3& query) const {
  const auto at = [&](double theta) {
    const ChartParameters p = def_.hole.rim(theta);
    return def_.chart->evaluate(p.u, p.v);
  };
  // Derivative of |S(rim θ) − q|²/2 (central difference of the rim point).
  const auto slope = [&](double theta) {
    constexpr double kH = 1e-6;
    return dot(at(theta) - query, (1.0 / (2.0 * kH)) * (at(theta + kH) - at(theta - kH)));
  };
  const double step = 2.0 * pi / kRimSamples;
  double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < kRimSamples; ++k) {
    const double theta = step * static_cast<double>(k);
    const Point3 r = at(theta) - query;
    if (dot(r, r) < best_cost) {
      best_cost = dot(r, r);
      best = theta;
    }
  }
  // Bisection on the slope, which changes sign from − to + across the sampled minimum.
  double lo = best - step, hi = best + step;
  if (!(slope(lo) < 0.0 && slope(hi) > 0.0)) return best;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ClosestPoint HoledChartSurface::closest_point(const Point3& query) const {
  const ChartParameters p =
      def_.chart->descend(query, guess_parameters_[guess_grid_->nearest(query)]);
  if (def_.hole.level(p) >= 0.0) return def_.chart->foot(query, p);
  ClosestPoint result = def_.chart->foot(query, def_.hole.rim(rim_angle(query)));
  result.on_boundary = true;
  return result;
}

double HoledChartSurface::compute_area() const {
  const auto& e = def_.hole;
  // The hole's area in polar coordinates u = u_c + a_u r cos φ, v = v_c + a_v r sin φ.
  constexpr std::size_t kRadial = 16, kAngular = 64;
  const double hr = 1.0 / kRadial, hp = 2.0 * pi / kAngular;
  double hole_area = 0.0;
  for (std::size_t i = 0; i < kRadial; ++i) {
    for (std::size_t j = 0; j < kAngular; ++j) {
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) {
          const double r = hr * (static_cast<double>(i) + 0.5 + 0.5 * kGaussNodes[a]);
          const double phi = hp * (static_cast<double>(j) + 0.5 + 0.5 * kGaussNodes[b]);
          const double u = e.center_u + e.semi_u * r * std::cos(phi);
          const double v = e.center_v + e.semi_v * r * std::sin(phi);
          hole_area += kGaussWeights[a] * kGaussWeights[b] * def_.chart->area_element(u, v) * r;
        }
      }
    }
  }
  return def_.chart->area() - hole_area * e.semi_u * e.semi_v * hr * hp / 4.0;
}

SurfacePoint HoledChartSurface::random_point(Engine& engine) const {
  for (;;) {
    const ChartParameters p = def_.chart->random_parameters(engine);
    if (def_.hole.level(p) >= 0.0) {
      return {def_.chart->evaluate(p.u, p.v), def_.chart->normal(p.u, p.v)};
    }
  }
}

verify::TriangleMesh HoledChartSurface::reference_mesh(std::size_t resolution) const {
  if (resolution < 8) {
    throw InputError(def_.name + ": reference mesh resolution must be at least 8, got " +
                     std::to_string(resolution));
  }
  const auto& d = def_.chart->domain();
  const auto& e = def_.hole;
  const std::size_t n_band = resolution / 2;
  const std::vector<Interval> u_band = {{e.center_u - 2.0 * e.semi_u, e.center_u + 2.0 * e.semi_u}};
  std::vector<Interval> v_bands = {{e.center_v - 2.0 * e.semi_v, e.center_v + 2.0 * e.semi_v}};
  if (d.u_sides == USides::Twisted) {
    // The seam identifies v with v0 + v1 − v: the rows must be symmetric under that map.
    const double mirror = d.v0 + d.v1;
    v_bands.push_back({mirror - v_bands[0].hi, mirror - v_bands[0].lo});
  }
  const auto us = grid_lines(d.u0, d.u1, resolution, u_band, n_band);
  const auto vs = grid_lines(d.v0, d.v1, resolution / 2, v_bands, n_band);
  ChartMesh grid = def_.chart->grid_mesh(us, vs);
  std::vector<double> level(grid.parameters.size());
  for (std::size_t i = 0; i < level.size(); ++i) level[i] = e.level(grid.parameters[i]);
  clip_mesh(grid.mesh, level, [&](verify::VertexId inside, verify::VertexId outside) {
    // The crossing of the parameter segment with the ellipse, in coordinates where the
    // ellipse is the unit circle: |a + t (b − a)| = 1, a inside.
    const ChartParameters& p = grid.parameters[inside];
    const ChartParameters& q = grid.parameters[outside];
    const double ax = (p.u - e.center_u) / e.semi_u, ay = (p.v - e.center_v) / e.semi_v;
    const double dx = (q.u - p.u) / e.semi_u, dy = (q.v - p.v) / e.semi_v;
    const double dd = dx * dx + dy * dy, ad = ax * dx + ay * dy, aa = ax * ax + ay * ay;
    const double t = (-ad + std::sqrt(ad * ad - dd * (aa - 1.0))) / dd;
    return def_.chart->evaluate(p.u + t * (q.u - p.u), p.v + t * (q.v - p.v));
  });
  return grid.mesh;
}

}  // namespace isopeel::generators
