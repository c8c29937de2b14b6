/// \file geometry_test.cpp
/// Areas, closest points and reach estimates of catalogue surfaces against closed forms.

#include <cmath>
#include <numbers>
#include <ostream>

#include <gtest/gtest.h>

#include <isopeel/generators/catalog.hpp>
#include <isopeel/generators/holed_chart_surface.hpp>
#include <isopeel/generators/random.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/generators/trimmed_surface.hpp>
#include <isopeel/verify/point_grid.hpp>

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
double mesh_area(const verify::TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.complex.triangles) {
    const auto& a = mesh.positions[t[0]];
    const auto& b = mesh.positions[t[1]];
    const auto& c = mesh.positions[t[2]];
    const Point3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    area += 0.5 * std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]);
  }
  return area;
}

TEST(Area, SphereHolesClosedFormMatchesClippedMesh) {
  const auto s = make_surface("sphere-holes:holes=3");
  const double area = mesh_area(s->reference_mesh(192));
  EXPECT_NEAR(area, s->area(), 2e-3 * s->area());
  EXPECT_LT(area, s->area());
}

// Klein bottle minus a disk: chart quadrature minus the hole's polar quadrature against the
// clipped mesh (inscribed triangles, O(h²) below: measured 24.040 at 96, 24.058 at 192 vs
// 24.064; Richardson from the two meshes gives 24.0643). 1e-3 relative at resolution 192.
TEST(Area, KleinMinusDiskQuadratureMatchesClippedMesh) {
  const auto s = make_surface("klein-minus-disk");
  const double area = mesh_area(s->reference_mesh(192));
  EXPECT_NEAR(area, s->area(), 1e-3 * s->area());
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
                                           "sphere-holes:holes=3", "torus-holes:holes=2", "genus2",
                                           "klein-minus-disk"));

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

// The rim of the Klein bottle's hole: a rim point x pushed by δ along the outward conormal c
// (in the tangent plane, orthogonal to the rim, towards the hole) has x as its nearest point
// of Σ for δ below ρ (first-order condition at ∂Σ, and nothing else of Σ within ρ).
TEST(ClosestPoint, KleinHoleRimIsClamped) {
  const auto s = make_surface("klein-minus-disk");
  const auto* holed = dynamic_cast<const HoledChartSurface*>(s.get());
  ASSERT_NE(holed, nullptr);
  const auto& chart = holed->chart();
  const auto& hole = holed->hole();
  const double delta = 0.3 * s->reach_lower_bound();
  for (int k = 0; k < 16; ++k) {
    const double theta = 0.1 + k * pi / 8.0;
    const auto at = [&](double t, double scale) {
      return chart.evaluate(hole.center_u + scale * hole.semi_u * std::cos(t),
                            hole.center_v + scale * hole.semi_v * std::sin(t));
    };
    const Point3 x = at(theta, 1.0);
    const Point3 a = at(theta + 1e-6, 1.0), b = at(theta - 1e-6, 1.0), in = at(theta, 0.9);
    const Point3 tangent{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    const Point3 n = chart.normal(hole.center_u + hole.semi_u * std::cos(theta),
                                  hole.center_v + hole.semi_v * std::sin(theta));
    Point3 c{n[1] * tangent[2] - n[2] * tangent[1], n[2] * tangent[0] - n[0] * tangent[2],
             n[0] * tangent[1] - n[1] * tangent[0]};
    const double length = std::hypot(c[0], c[1], c[2]);
    const double side = c[0] * (in[0] - x[0]) + c[1] * (in[1] - x[1]) + c[2] * (in[2] - x[2]);
    for (auto& e : c) e *= (side > 0.0 ? 1.0 : -1.0) / length;
    const Point3 q{x[0] + delta * c[0], x[1] + delta * c[1], x[2] + delta * c[2]};
    const ClosestPoint foot = s->closest_point(q);
    EXPECT_LT(dist(foot.point, x), 1e-6) << k;
    EXPECT_NEAR(foot.distance, delta, 1e-6) << k;
    EXPECT_TRUE(foot.on_boundary) << k;
  }
}

// Embeddedness of klein-minus-disk: on a dense parameter grid outside the hole (800 × 400,
// spacing ≤ 0.02 in R³), no two points closer than 0.02 in R³ are far apart in parameters
// (parameter distance ≥ 0.5, with the twisted seam (u, v) ≡ (u + π, π − v) and v periodic;
// near points of one sheet are within 0.02 / min |S_v| ≈ 0.3 of each other, |S_v| ≥ 0.067 the
// narrowest tube radius). The same check on the whole chart (the immersed Klein bottle) finds
// the self-intersection circle, so it can fail.
std::size_t far_apart_close_pairs(const HoledChartSurface& s, bool with_hole) {
  const auto& chart = s.chart();
  const auto& d = chart.domain();
  std::vector<Point3> points;
  std::vector<ChartParameters> parameters;
  constexpr int kU = 800, kV = 400;
  for (int i = 0; i < kU; ++i) {
    for (int j = 0; j < kV; ++j) {
      const ChartParameters p{d.u0 + (d.u1 - d.u0) * (i + 0.5) / kU,
                              d.v0 + (d.v1 - d.v0) * (j + 0.5) / kV};
      if (with_hole && s.hole().level(p) < 0.0) continue;
      parameters.push_back(p);
      points.push_back(chart.evaluate(p.u, p.v));
    }
  }
  const auto periodic = [&](double a) {
    const double period = d.v1 - d.v0;
    a = std::fmod(std::abs(a), period);
    return std::min(a, period - a);
  };
  const auto parameter_distance = [&](const ChartParameters& a, const ChartParameters& b) {
    const double direct = std::abs(a.u - b.u) + periodic(a.v - b.v);
    const double twisted = (pi - std::abs(a.u - b.u)) + periodic(a.v - (pi - b.v));
    return std::min(direct, twisted);
  };
  const verify::PointGrid grid(points);
  std::size_t found = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    grid.for_each_within(points[i], 0.02, [&](std::size_t j) {
      if (j > i && parameter_distance(parameters[i], parameters[j]) >= 0.5) ++found;
    });
  }
  return found;
}

TEST(Embedding, KleinMinusDiskHasNoSelfIntersection) {
  for (const char* spec :
       {"klein-minus-disk:hole=1.25", "klein-minus-disk", "klein-minus-disk:hole=3"}) {
    const auto s = make_surface(spec);
    const auto* holed = dynamic_cast<const HoledChartSurface*>(s.get());
    ASSERT_NE(holed, nullptr);
    EXPECT_EQ(far_apart_close_pairs(*holed, true), 0U) << spec;
  }
  const auto s = make_surface("klein-minus-disk");
  EXPECT_GT(far_apart_close_pairs(dynamic_cast<const HoledChartSurface&>(*s), false), 0U);
}

// The Klein bottle's bound is numerical: half the estimate, and not claimed as proven.
TEST(Reach, KleinMinusDiskBoundIsHalfTheEstimate) {
  const auto s = make_surface("klein-minus-disk");
  EXPECT_FALSE(s->reach_bound_is_proven());
  EXPECT_DOUBLE_EQ(s->reach_lower_bound(), 0.5 * estimate_reach(*s));
  EXPECT_GT(s->reach_lower_bound(), 0.0);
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
// NOLINTNEXTLINE(readability-identifier-naming): GoogleTest looks this name up.
void PrintTo(const ReachCase& c, std::ostream* os) {
  *os << c.spec << " (rho " << c.rho << ")";
}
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
