/// \file geometry_test.cpp
/// Areas, closest points and reach estimates of catalogue surfaces against closed forms.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <isopeel/generators/catalog.hpp>
#include <isopeel/generators/random.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/generators/trimmed_surface.hpp>

namespace isopeel::generators {
namespace {

using std::numbers::pi;

double dist(const Point3& a, const Point3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Closed forms: disk πR²; open cylinder 2πrH; spherical cap 2πR²(1 − cos a); torus 4π²Rr;
// sphere 4πR²; flat annulus π(r2² − r1²). Quadrature of the exact area element is accurate
// far below 1e-8 relative on these smooth integrands.
TEST(Area, ChartsMatchClosedForms) {
  EXPECT_NEAR(make_surface("disk:radius=2")->area(), 4.0 * pi, 4.0 * pi * 1e-8);
  EXPECT_NEAR(make_surface("cylinder:radius=1,height=2")->area(), 4.0 * pi, 4.0 * pi * 1e-8);
  const double cap = 2.0 * pi * (1.0 - std::cos(1.2));
  EXPECT_NEAR(make_surface("cap:radius=1,angle=1.2")->area(), cap, cap * 1e-8);
  const double torus = 4.0 * pi * pi * 1.0 * 0.4;
  EXPECT_NEAR(make_surface("torus:major=1,minor=0.4")->area(), torus, torus * 1e-8);
  EXPECT_NEAR(make_surface("sphere")->area(), 4.0 * pi, 4.0 * pi * 1e-8);
  EXPECT_NEAR(make_surface("annulus")->area(), pi * 0.75, pi * 0.75 * 1e-8);
}

// The sphere-with-holes area is a closed form (4πR² − h 2πR²(1 − cos a)); compare it with the
// area of its clipped reference mesh, an independent computation (inscribed triangles: the
// mesh area is below the true one by O(h²), here < 0.2%).
TEST(Area, SphereHolesClosedFormMatchesClippedMesh) {
  const auto s = make_surface("sphere-holes:holes=3");
  const auto mesh = s->reference_mesh(192);
  double area = 0.0;
  for (const auto& t : mesh.complex.triangles) {
    const auto& a = mesh.positions[t[0]];
    const auto& b = mesh.positions[t[1]];
    const auto& c = mesh.positions[t[2]];
    const Point3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    area += 0.5 * std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]);
  }
  EXPECT_NEAR(area, s->area(), 2e-3 * s->area());
  EXPECT_LT(area, s->area());
}

// A point of Σ pushed along its normal by δ below the reach has that point as its unique
// nearest point of Σ (definition of the reach / medial axis), at distance δ.
class PushedOff : public ::testing::TestWithParam<const char*> {};

TEST_P(PushedOff, ClosestPointReturnsTheOriginalPoint) {
  const auto s = make_surface(GetParam());
  const double delta = 0.3 * s->reach_lower_bound();
  Engine engine(7);
  for (int i = 0; i < 100; ++i) {
    const SurfacePoint p = s->random_point(engine);
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    const Point3 q{p.point[0] + sign * delta * p.normal[0], p.point[1] + sign * delta * p.normal[1],
                   p.point[2] + sign * delta * p.normal[2]};
    const ClosestPoint c = s->closest_point(q);
    EXPECT_LT(dist(c.point, p.point), 1e-6) << GetParam() << " point " << i;
    EXPECT_NEAR(c.distance, delta, 1e-6) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Catalog, PushedOff,
                         ::testing::Values("disk", "cap", "annulus", "cylinder", "moebius",
                                           "band:twists=3", "sphere", "torus", "heightfield",
                                           "sphere-holes:holes=3", "torus-holes:holes=2",
                                           "genus2"));

// Boundary: a point of the unit disk's rim pushed outward in the plane projects back onto the
// rim (the nearest point of a disk to an outside point in its plane is radial).
TEST(ClosestPoint, DiskRimIsClamped) {
  const auto s = make_surface("disk");
  for (int k = 0; k < 12; ++k) {
    const double t = 0.5 + k * 2.0 * pi / 12.0;
    const ClosestPoint c = s->closest_point({1.5 * std::cos(t), 1.5 * std::sin(t), 0.2});
    EXPECT_LT(dist(c.point, {std::cos(t), std::sin(t), 0.0}), 1e-9);
    EXPECT_TRUE(c.on_boundary);
  }
  EXPECT_FALSE(s->closest_point({0.2, 0.3, 0.5}).on_boundary);
}

// Hole rims of a sphere with holes: the rim point x = R(cos a d + sin a e) pushed along the
// sphere's tangent into the hole; by the symmetry of the cap about its axis the nearest point
// of Σ is x itself.
TEST(ClosestPoint, SphereHoleRimIsClamped) {
  const auto s = make_surface("sphere-holes:holes=3");
  const auto* trimmed = dynamic_cast<const TrimmedSurface*>(s.get());
  ASSERT_NE(trimmed, nullptr);
  for (const Hole& h : trimmed->holes()) {
    const Point3& d = h.center;  // unit sphere: the centre is the direction
    const double a = 2.0 * std::asin(h.radius / 2.0);
    Point3 e{-d[1], d[0], 0.0};
    const double ne = std::hypot(e[0], e[1], e[2]);
    for (auto& x : e) x /= ne;
    const Point3 x{std::cos(a) * d[0] + std::sin(a) * e[0], std::cos(a) * d[1] + std::sin(a) * e[1],
                   std::cos(a) * d[2] + std::sin(a) * e[2]};
    // Tangent at x pointing into the hole: d(cos θ d + sin θ e)/dθ at θ = a, reversed.
    const Point3 t{std::sin(a) * d[0] - std::cos(a) * e[0], std::sin(a) * d[1] - std::cos(a) * e[1],
                   std::sin(a) * d[2] - std::cos(a) * e[2]};
    const Point3 q{x[0] + 0.05 * t[0], x[1] + 0.05 * t[1], x[2] + 0.05 * t[2]};
    const ClosestPoint c = s->closest_point(q);
    EXPECT_LT(dist(c.point, x), 1e-6);
    EXPECT_TRUE(c.on_boundary);
  }
}

// Reach: ρ = min{reach Σ, reach ∂Σ / 2} (reach.hpp). Closed forms (docs/surfaces.md): disk
// R/2; cylinder min(r/2, H/4); cap R sin a / 2; annulus min(r1/2, (r2 − r1)/4); torus
// min(r, R − r); sphere R. The estimate is an infimum over a finite set of pairs, so it is at
// least ρ up to O(h²) discretisation (allow 1e-3 below) and, with pairs at spacing h ≈ 2π/96,
// within 5% above.
struct ReachCase {
  const char* spec;
  double rho;
};
class ReachClosedForm : public ::testing::TestWithParam<ReachCase> {};

TEST_P(ReachClosedForm, EstimateMatches) {
  const auto s = make_surface(GetParam().spec);
  const double rho = GetParam().rho;
  EXPECT_NEAR(s->reach_lower_bound(), rho, 1e-12);
  const double estimate = estimate_reach(*s, {.resolution = 96});
  EXPECT_GE(estimate, rho * (1.0 - 1e-3)) << GetParam().spec;
  EXPECT_LE(estimate, rho * 1.05) << GetParam().spec;
}

INSTANTIATE_TEST_SUITE_P(Catalog, ReachClosedForm,
                         ::testing::Values(ReachCase{"disk:radius=1", 0.5},
                                           ReachCase{"cylinder:radius=1,height=2", 0.5},
                                           ReachCase{"cylinder:radius=1,height=1", 0.25},
                                           ReachCase{"cap:radius=1,angle=1.2", std::sin(1.2) / 2.0},
                                           ReachCase{"annulus:inner=0.5,outer=1", 0.125},
                                           ReachCase{"annulus:inner=0.2,outer=1", 0.1},
                                           ReachCase{"torus:major=1,minor=0.4", 0.4},
                                           ReachCase{"torus:major=1,minor=0.7", 0.3},
                                           ReachCase{"sphere", 1.0}));

// Trimmed surfaces with a proven bound: sphere-holes, (R/2) min(sin a, sin((δ − 2a)/2))
// (docs/surfaces.md). For h ≥ 2 the bound is ρ itself: the nearest points of two rims lie on
// the great circle through both centres and form a double normal of ∂Σ, so reach(∂Σ) ≤
// R sin((δ − 2a)/2), and each rim is a circle of radius R sin a. The estimate on the clipped
// mesh must therefore agree with the bound as the closed forms do: ≥ bound up to O(h²)
// (1e-3) and ≤ 1.05 × bound. Cases: the default (bound from the rim gap), a = 0.2 (rims near
// the chart's poles: cut vertices there come from closest_point at a pole), a = 0.15 with 5
// holes and 12 holes on the Fibonacci spiral, radius 2, and genus-holes with g = 0.
class ReachTrimmedProven : public ::testing::TestWithParam<const char*> {};

TEST_P(ReachTrimmedProven, EstimateAgreesWithTheProvenBound) {
  const auto s = make_surface(GetParam());
  ASSERT_TRUE(s->reach_bound_is_proven()) << GetParam();
  const double bound = s->reach_lower_bound();
  const double estimate = estimate_reach(*s, {.resolution = 96});
  EXPECT_GE(estimate, bound * (1.0 - 1e-3)) << GetParam();
  EXPECT_LE(estimate, bound * 1.05) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Catalog, ReachTrimmedProven,
                         ::testing::Values("sphere-holes:holes=3", "sphere-holes:holes=3,angle=0.2",
                                           "sphere-holes:holes=5,angle=0.15",
                                           "sphere-holes:holes=12",
                                           "sphere-holes:holes=4,angle=0.6,radius=2",
                                           "genus-holes:genus=0,holes=2"));

// A query next to a chart's pole projects onto Σ near the pole, not onto the pole itself
// (the guess grid used to contain the pole, where Levenberg-Marquardt cannot move u). On the
// unit sphere the nearest point of q is q/|q|.
TEST(ClosestPoint, NearAPoleOfTheSphereChart) {
  const auto s = make_surface("sphere");
  for (int k = 0; k < 8; ++k) {
    const double t = 0.3 + k * pi / 4.0;
    for (const double z : {1.1, -0.9}) {
      const Point3 q{0.01 * std::cos(t), 0.01 * std::sin(t), z};
      const double n = std::hypot(q[0], q[1], q[2]);
      const ClosestPoint c = s->closest_point(q);
      EXPECT_LT(dist(c.point, {q[0] / n, q[1] / n, q[2] / n}), 1e-9) << k << " " << z;
    }
  }
}

}  // namespace
}  // namespace isopeel::generators
