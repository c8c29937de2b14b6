#pragma once
/// \file sampler.hpp
/// Point samples of a known surface, deterministic from a seed (std::mt19937_64 and the
/// distributions of random.hpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

enum class SamplerKind {
  Uniform,  ///< n i.i.d. points of the area measure
  Poisson,  ///< Poisson-disk: dart throwing, no two points closer than the spacing
  Noisy,    ///< Poisson-disk, then each point moved along its normal by N(0, noise²)
  Varying,  ///< i.i.d. with a smoothly varying density (paper §5, non-uniform samples)
};

/// "uniform", "poisson", "noisy", "varying".
[[nodiscard]] std::string_view to_string(SamplerKind kind);
/// Inverse of to_string. \throws InputError naming the valid kinds.
[[nodiscard]] SamplerKind parse_sampler_kind(std::string_view name);

struct SamplerOptions {
  std::size_t n = 1000;  ///< points requested, ≥ 4
  std::uint64_t seed = 1;
  SamplerKind kind = SamplerKind::Poisson;
  double noise = 0.0;  ///< Noisy: standard deviation σ of the normal offset
  /// Varying: ratio of the densest to the sparsest density, ≥ 1. The density is
  /// exp(ln(ratio) (1 + sin(2π s / L))/2) with s the coordinate along the bounding box's
  /// longest axis and L that side's length (one smooth period over the surface).
  double density_ratio = 4.0;
};

struct Sample {
  std::vector<Point3> points;
  std::vector<Point3> normals;  ///< unit normals of Σ at the (un-noised) points
  std::size_t requested = 0;
  std::size_t written = 0;  ///< = points.size(); Poisson may write fewer than requested
  /// Poisson/Noisy: the minimum spacing enforced, sqrt(2A/(πn)) (A the area: a saturated
  /// random packing of disks of diameter r covers ≈ 55% of the plane, ≈ 1.09 n points);
  /// 0 for Uniform and Varying.
  double spacing = 0.0;
};

/// Samples `surface` as `options` says. Poisson throws up to 40 n darts and stops at n
/// points. \throws InputError if n < 4, noise < 0 or not finite, or density_ratio < 1.
/// Complexity: O(n) expected (O(1) per dart with a PointGrid).
[[nodiscard]] Sample sample(const Surface& surface, const SamplerOptions& options);

}  // namespace isopeel::generators
