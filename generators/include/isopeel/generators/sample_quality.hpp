#pragma once
/// \file sample_quality.hpp
/// How good a sample of a known surface is, measured rather than assumed: its ε (paper §2.1:
/// P is an ε-sample of Σ when every x ∈ Σ has a point of P within ερ, ρ = inf lfs), its
/// nearest-neighbour spacing, PEEL's default α and whether α lies in the window of the
/// guarantees.
///
/// The window. Theorem 3 asks 6ερ < α ≤ 6ερ + O(ερ); Proposition 4 asks κε ≤ 1/2 for
/// α = κερ, i.e. α ≤ ρ/2. The paper leaves the O(ερ) constant open; we take it as 6ερ, so
/// α is in the window iff 6ερ < α ≤ min(12ερ, ρ/2).

#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

struct QualityOptions {
  /// Points of Σ at which the distance to the sample is evaluated: i.i.d. area-uniform
  /// points, this many (0: max(16 n, 20000)), from a fixed seed.
  std::size_t evaluation_points = 0;
  std::uint64_t evaluation_seed = 0x5eed;
  /// Also estimate ρ numerically (estimate_reach) and report ε with it.
  bool estimate_reach = false;
  /// α to judge; default PEEL's: verify::kDefaultAlphaFactor (6) × the largest
  /// nearest-neighbour distance.
  std::optional<double> alpha = std::nullopt;
};

struct SampleQuality {
  std::size_t points = 0;
  std::size_t evaluation_points = 0;
  double rho = 0.0;                    ///< Surface::reach_lower_bound()
  bool rho_proven = false;             ///< Surface::reach_bound_is_proven()
  std::optional<double> rho_estimate;  ///< estimate_reach, when asked
  /// max over the evaluation points of the distance to the nearest sample point: a lower
  /// estimate of sup over Σ (it converges from below as evaluation_points grows).
  double coverage_radius = 0.0;
  double epsilon = 0.0;                    ///< coverage_radius / rho
  std::optional<double> epsilon_estimate;  ///< coverage_radius / rho_estimate
  double max_nearest_neighbour = 0.0;
  double min_nearest_neighbour = 0.0;
  double nearest_neighbour_ratio = 0.0;  ///< max / min (+∞ with duplicate points)
  double alpha = 0.0;
  double six_epsilon_rho = 0.0;  ///< 6ερ = 6 × coverage_radius
  double window_upper = 0.0;     ///< min(12ερ, ρ/2)
  bool in_window = false;        ///< 6ερ < α ≤ window_upper
};

/// Measures `points` as a sample of `surface` (definitions in the fields above). The points
/// need not lie on Σ (noisy samples). \throws InputError with fewer than 2 points.
/// Complexity: O(n + m) expected, m the evaluation points (PointGrid queries), plus
/// estimate_reach when asked.
[[nodiscard]] SampleQuality measure_sample(const Surface& surface,
                                           const std::vector<Point3>& points,
                                           const QualityOptions& options = {});

/// The measured quality as JSON, one key per field of SampleQuality (the optional ones only
/// when set), as `isopeel sample --report --json` and `isopeel conditions --json` print it.
[[nodiscard]] nlohmann::json to_json(const SampleQuality& quality);

}  // namespace isopeel::generators
