/// \file sampler.cpp
#include <cmath>
#include <numbers>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/nearest_neighbours.hpp>
#include <isopeel/generators/random.hpp>
#include <isopeel/generators/sampler.hpp>
#include <isopeel/verify/point_grid.hpp>

namespace isopeel::generators {

using namespace vector3;

std::string_view to_string(SamplerKind kind) {
  switch (kind) {
    case SamplerKind::Uniform:
      return "uniform";
    case SamplerKind::Poisson:
      return "poisson";
    case SamplerKind::Noisy:
      return "noisy";
    case SamplerKind::Varying:
      return "varying";
  }
  return "poisson";
}

SamplerKind parse_sampler_kind(std::string_view name) {
  for (const auto kind :
       {SamplerKind::Uniform, SamplerKind::Poisson, SamplerKind::Noisy, SamplerKind::Varying}) {
    if (name == to_string(kind)) return kind;
  }
  throw InputError("unknown sampler '" + std::string(name) +
                   "' (valid: uniform, poisson, noisy, varying)");
}

namespace {

Sample poisson(const Surface& surface, const SamplerOptions& options, Engine& engine) {
  Sample s;
  s.spacing = std::sqrt(2.0 * surface.area() / (std::numbers::pi * static_cast<double>(options.n)));
  verify::PointGrid grid(s.spacing);
  const std::size_t darts = 40 * options.n;
  for (std::size_t dart = 0; dart < darts && s.points.size() < options.n; ++dart) {
    const SurfacePoint p = surface.random_point(engine);
    if (grid.any_within(p.point, s.spacing)) continue;
    grid.insert(p.point);
    s.points.push_back(p.point);
    s.normals.push_back(p.normal);
  }
  return s;
}

}  // namespace

Sample sample(const Surface& surface, const SamplerOptions& options) {
  const std::string where = "sample of " + surface.name();
  if (options.n < 4) {
    throw InputError(where + ": need at least 4 points, got " + std::to_string(options.n));
  }
  if (!(options.noise >= 0.0) || !std::isfinite(options.noise)) {
    throw InputError(where + ": noise must be finite and ≥ 0");
  }
  if (!(options.density_ratio >= 1.0) || !std::isfinite(options.density_ratio)) {
    throw InputError(where + ": density ratio must be finite and ≥ 1");
  }
  Engine engine(options.seed);
  Sample s;
  switch (options.kind) {
    case SamplerKind::Uniform:
      for (std::size_t i = 0; i < options.n; ++i) {
        const SurfacePoint p = surface.random_point(engine);
        s.points.push_back(p.point);
        s.normals.push_back(p.normal);
      }
      break;
    case SamplerKind::Poisson:
      s = poisson(surface, options, engine);
      break;
    case SamplerKind::Noisy:
      s = poisson(surface, options, engine);
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        s.points[i] = s.points[i] + (options.noise * standard_normal(engine)) * s.normals[i];
      }
      break;
    case SamplerKind::Varying: {
      const auto box = surface.bounding_box();
      int axis = 0;
      for (int d = 1; d < 3; ++d) {
        if (box[1][d] - box[0][d] > box[1][axis] - box[0][axis]) axis = d;
      }
      const double length = box[1][axis] - box[0][axis];
      const double log_ratio = std::log(options.density_ratio);
      while (s.points.size() < options.n) {
        const SurfacePoint p = surface.random_point(engine);
        const double phase = 2.0 * std::numbers::pi * (p.point[axis] - box[0][axis]) / length;
        const double density = std::exp(log_ratio * (0.5 + 0.5 * std::sin(phase)));
        if (uniform01(engine) * options.density_ratio < density) {
          s.points.push_back(p.point);
          s.normals.push_back(p.normal);
        }
      }
      break;
    }
  }
  s.requested = options.n;
  s.written = s.points.size();
  return s;
}

}  // namespace isopeel::generators
