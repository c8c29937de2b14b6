/// \file sampler_test.cpp
/// Samplers: determinism, Poisson spacing, ε scaling, nearest neighbours.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/generators/catalog.hpp>
#include <isopeel/generators/nearest_neighbours.hpp>
#include <isopeel/generators/sample_quality.hpp>
#include <isopeel/generators/sampler.hpp>

namespace isopeel::generators {
namespace {

double dist(const Point3& a, const Point3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(Sampler, SameSeedSamePointsDifferentSeedDifferentPoints) {
  const auto s = make_surface("moebius");
  for (const auto kind :
       {SamplerKind::Uniform, SamplerKind::Poisson, SamplerKind::Noisy, SamplerKind::Varying}) {
    SamplerOptions o{.n = 300, .seed = 11, .kind = kind, .noise = 0.01};
    const Sample a = sample(*s, o);
    const Sample b = sample(*s, o);
    o.seed = 12;
    const Sample c = sample(*s, o);
    EXPECT_EQ(a.points, b.points) << to_string(kind);
    EXPECT_NE(a.points, c.points) << to_string(kind);
    EXPECT_EQ(a.written, a.points.size());
    EXPECT_EQ(a.requested, 300u);
  }
}

// Poisson-disk: by construction no two points are closer than the reported spacing; checked
// here by brute force over all pairs.
TEST(Sampler, PoissonSpacingHolds) {
  const auto s = make_surface("sphere-holes:holes=3");
  const Sample p = sample(*s, {.n = 800, .seed = 3, .kind = SamplerKind::Poisson});
  ASSERT_GT(p.spacing, 0.0);
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    for (std::size_t j = i + 1; j < p.points.size(); ++j) {
      smallest = std::min(smallest, dist(p.points[i], p.points[j]));
    }
  }
  EXPECT_GE(smallest, p.spacing);
  EXPECT_LE(p.written, p.requested);
  // sqrt(2A/(πn)) was chosen so that a saturated packing holds ≈ 1.09 n points; 40 n darts
  // reach n on this surface (most of the packing fills early).
  EXPECT_EQ(p.written, p.requested);
}

// Every sampled point lies on the surface (closest_point distance ~ 0), except Noisy.
TEST(Sampler, PointsLieOnTheSurface) {
  const auto s = make_surface("torus-holes:holes=2");
  const Sample p = sample(*s, {.n = 200, .seed = 5, .kind = SamplerKind::Uniform});
  for (const auto& x : p.points) EXPECT_LT(s->closest_point(x).distance, 1e-9);
}

TEST(Sampler, BadOptionsAreInputErrors) {
  const auto s = make_surface("disk");
  EXPECT_THROW((void)sample(*s, {.n = 3}), InputError);
  EXPECT_THROW((void)sample(*s, {.n = 10, .kind = SamplerKind::Noisy, .noise = -1.0}), InputError);
  EXPECT_THROW((void)parse_sampler_kind("grid"), InputError);
}

// max NN distance against brute force on the same points.
TEST(NearestNeighbours, MaxMatchesBruteForce) {
  const auto s = make_surface("band:twists=3");
  const Sample p = sample(*s, {.n = 700, .seed = 9, .kind = SamplerKind::Uniform});
  double brute = 0.0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < p.points.size(); ++j) {
      if (j != i) nearest = std::min(nearest, dist(p.points[i], p.points[j]));
    }
    brute = std::max(brute, nearest);
  }
  EXPECT_EQ(max_nearest_neighbour_distance(p.points), brute);
  EXPECT_THROW((void)max_nearest_neighbour_distance({Point3{}}), InputError);
}

// ε of Poisson samples scales like n^(−1/2): the coverage radius is sandwiched between
// spacing/2 (two points are ≥ spacing apart, so their midpoint region is ≥ spacing/2 from
// both... more precisely the largest empty disk has radius ≥ half the NN spacing) and a small
// multiple of the spacing ∝ n^(−1/2). Over n = 1k → 16k (a factor 16, log 16 = 2.77) a
// ratio coverage/spacing that stays within a factor 2 moves the slope by at most
// log 2 / log 16 = 0.25, so the fitted slope must lie in [−0.75, −0.25].
TEST(SampleQuality, EpsilonDecreasesLikeInverseSquareRoot) {
  const auto s = make_surface("torus");
  std::vector<double> log_n, log_eps;
  for (const std::size_t n : {1000u, 4000u, 16000u}) {
    const Sample p = sample(*s, {.n = n, .seed = 1, .kind = SamplerKind::Poisson});
    const auto q = measure_sample(*s, p.points, {.evaluation_points = 60000});
    log_n.push_back(std::log(static_cast<double>(n)));
    log_eps.push_back(std::log(q.epsilon));
    EXPECT_GE(q.coverage_radius, p.spacing / 2.0);
  }
  const double mx = (log_n[0] + log_n[1] + log_n[2]) / 3.0;
  const double my = (log_eps[0] + log_eps[1] + log_eps[2]) / 3.0;
  double sxy = 0.0, sxx = 0.0;
  for (int i = 0; i < 3; ++i) {
    sxy += (log_n[i] - mx) * (log_eps[i] - my);
    sxx += (log_n[i] - mx) * (log_n[i] - mx);
  }
  const double slope = sxy / sxx;
  EXPECT_GE(slope, -0.75);
  EXPECT_LE(slope, -0.25);
}

// The window verdict follows its definition: 6ερ < α ≤ min(12ερ, ρ/2).
TEST(SampleQuality, WindowFollowsDefinition) {
  const auto s = make_surface("sphere");
  const Sample p = sample(*s, {.n = 4000, .seed = 2, .kind = SamplerKind::Poisson});
  const auto q = measure_sample(*s, p.points);
  EXPECT_DOUBLE_EQ(q.alpha, 6.0 * max_nearest_neighbour_distance(p.points));
  EXPECT_DOUBLE_EQ(q.six_epsilon_rho, 6.0 * q.epsilon * q.rho);
  EXPECT_DOUBLE_EQ(q.window_upper, std::min(12.0 * q.epsilon * q.rho, q.rho / 2.0));
  EXPECT_EQ(q.in_window, q.six_epsilon_rho < q.alpha && q.alpha <= q.window_upper);
  // NN max ≥ coverage radius would contradict nothing; but every point's NN is at most twice
  // the coverage radius for a sample of a connected surface is not guaranteed — only check
  // the orderings that hold by definition.
  EXPECT_LE(q.min_nearest_neighbour, q.max_nearest_neighbour);
  EXPECT_GE(q.nearest_neighbour_ratio, 1.0);
}

}  // namespace
}  // namespace isopeel::generators
