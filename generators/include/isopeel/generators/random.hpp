#pragma once
/// \file random.hpp
/// Distributions of our own on std::mt19937_64, so that a seed gives the same points with
/// every standard library (std:: distributions are implementation-defined).

#include <cmath>
#include <cstdint>
#include <numbers>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

/// Uniform double in [0, 1): the top 53 bits of one engine draw. Complexity: O(1).
[[nodiscard]] inline double uniform01(Engine& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

/// Uniform double in [lo, hi).
[[nodiscard]] inline double uniform(Engine& engine, double lo, double hi) {
  return lo + (hi - lo) * uniform01(engine);
}

/// Uniform index in [0, n) by rejection (no modulo bias). \pre n > 0.
[[nodiscard]] inline std::uint64_t uniform_index(Engine& engine, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x = engine();
  while (x >= limit) x = engine();
  return x % n;
}

/// Standard normal N(0, 1) by the Box-Muller transform (two uniforms per draw; the second
/// variate is discarded so that every draw consumes the same number of engine outputs).
[[nodiscard]] inline double standard_normal(Engine& engine) {
  const double u1 = 1.0 - uniform01(engine);  // (0, 1]: log is finite
  const double u2 = uniform01(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace isopeel::generators
