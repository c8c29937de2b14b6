/// \file flatness_test.cpp
/// Dihedral angles against closed forms and an independent acos formula; the §3.3 flatness
/// types of hand-built tets; top-down peels.

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <isopeel/reference/flatness.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

constexpr double kPi = std::numbers::pi;

// Independent formula: acos of the normalised dot product of the components of r − p and
// s − p orthogonal to the edge pq (well-conditioned away from 0 and π).
double dihedral_by_acos(const Point3& p, const Point3& q, const Point3& r, const Point3& s) {
  auto sub = [](const Point3& a, const Point3& b) {
    return Point3{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto dot = [](const Point3& a, const Point3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const Point3 e = sub(q, p);
  auto perp = [&](Point3 v) {
    const double k = dot(v, e) / dot(e, e);
    return Point3{v[0] - k * e[0], v[1] - k * e[1], v[2] - k * e[2]};
  };
  const Point3 a = perp(sub(r, p));
  const Point3 b = perp(sub(s, p));
  return std::acos(dot(a, b) / std::sqrt(dot(a, a) * dot(b, b)));
}

TEST(Flatness, RegularTetrahedronHasAcosOneThirdEverywhere) {
  // Regular tet on alternate cube corners; closed form: dihedral = acos(1/3) ≈ 70.53°.
  const std::vector<Point3> p{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (const double a : dihedral_angles(p, {0, 1, 2, 3}))
    EXPECT_NEAR(a, std::acos(1.0 / 3.0), 1e-15);
  EXPECT_EQ(classify_tet(p, {0, 1, 2, 3}).type, Flatness::NotFlat);
}

TEST(Flatness, CornerTetrahedronClosedForms) {
  // Corner of the unit cube: the three coordinate edges at the origin have 90°, the three
  // edges of the slanted face x+y+z=1 have acos(1/√3) (angle between normals z and (1,1,1)).
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto a = dihedral_angles(p, {0, 1, 2, 3});  // edges 01 02 03 12 13 23
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], kPi / 2, 1e-15);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(a[i], std::acos(1.0 / std::sqrt(3.0)), 1e-15);
}

TEST(Flatness, AgreesWithAcosFormulaOnRandomTets) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    std::vector<Point3> p(4);
    for (auto& x : p) x = {u(rng), u(rng), u(rng)};
    const Tetrahedron t{0, 1, 2, 3};
    const auto a = dihedral_angles(p, t);
    const auto edges = verify::edges_of(t);
    for (std::size_t i = 0; i < 6; ++i) {
      const Edge o = verify::opposite_edge(t, edges[i]);
      const double ref = dihedral_by_acos(p[edges[i][0]], p[edges[i][1]], p[o[0]], p[o[1]]);
      if (ref > 1e-3 && ref < kPi - 1e-3) {
        EXPECT_NEAR(a[i], ref, 1e-9);
      }
      EXPECT_NEAR(dihedral_angle_at(p, t, edges[i]), a[i], 0.0);
    }
  }
}

// Sliver: a square's diagonal pairs lifted by ±h, a=(1,0,h) b=(−1,0,h) c=(0,1,−h)
// d=(0,−1,−h). By construction the diagonals ab and cd are opposite edges, and in the plane
// x = 0 the dihedral at ab is the angle between (1, −2h) and (−1, −2h): π − 2·atan(2h).
std::vector<Point3> sliver(double h) {
  return {{1, 0, h}, {-1, 0, h}, {0, 1, -h}, {0, -1, -h}};
}

TEST(Flatness, SliverIsTwoTwoFlatWithLargeAnglesAtTheDiagonals) {
  const auto p = sliver(0.05);
  const Tetrahedron t{0, 1, 2, 3};
  const auto f = classify_tet(p, t);
  EXPECT_EQ(f.type, Flatness::TwoTwoFlat);
  EXPECT_NEAR(f.dihedral[0], kPi - 2 * std::atan(0.1), 1e-14);  // edge 01 = ab
  EXPECT_NEAR(f.dihedral[5], kPi - 2 * std::atan(0.1), 1e-14);  // edge 23 = cd
  EXPECT_TRUE(f.large[0] && f.large[5]);
  for (int i = 1; i < 5; ++i) EXPECT_FALSE(f.large[static_cast<std::size_t>(i)]);
  EXPECT_TRUE(is_top_down_peel(p, t, {0, 1}));
  EXPECT_TRUE(is_top_down_peel(p, t, {2, 3}));
  EXPECT_FALSE(is_top_down_peel(p, t, {0, 2}));  // a side of the square: small angle
}

TEST(Flatness, ThresholdDecidesFlatness) {
  // Large angle π − 2·atan(0.1) ≈ 168.6°: large under θ = 30° but not under θ = 5°.
  const auto p = sliver(0.05);
  EXPECT_EQ(classify_tet(p, {0, 1, 2, 3}, {5.0 * kPi / 180}).type, Flatness::NotFlat);
  EXPECT_EQ(classify_tet(p, {0, 1, 2, 3}, {30.0 * kPi / 180}).type, Flatness::TwoTwoFlat);
}

TEST(Flatness, VertexOverTriangleInteriorIsOneThreeFlat) {
  // d slightly above the interior of triangle abc: the edges at d separate the other two
  // vertices (≈ π), the edges of abc see both on one side (≈ 0).
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.25, 0.01}};
  const auto f = classify_tet(p, {0, 1, 2, 3});
  EXPECT_EQ(f.type, Flatness::OneThreeFlat);
  EXPECT_TRUE(f.large[2] && f.large[4] && f.large[5]);  // edges 03, 13, 23: those at d
  // The same d above a point outside the triangle makes a 2-2-flat tet instead.
  const std::vector<Point3> q{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.7, 0.7, 0.01}};
  EXPECT_EQ(classify_tet(q, {0, 1, 2, 3}).type, Flatness::TwoTwoFlat);
}

TEST(Flatness, ReportCountsAndSequenceTopDown) {
  auto p = sliver(0.05);
  p.push_back({0, 0, 3});  // with 0,1,2 a fat tet
  const auto r = classify_tets(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  EXPECT_EQ(r.two_two_flat, 1U);
  EXPECT_EQ(r.not_flat, 1U);
  EXPECT_EQ(r.one_three_flat, 0U);
  PeelSequence s;
  s.steps = {{{0, 1, 2, 3}, {2, 3}}, {{0, 1, 2, 3}, {1, 3}}};
  const auto td = top_down_steps(p, s);
  EXPECT_EQ(td.top_down, 1U);
  EXPECT_EQ(td.not_top_down_steps, std::vector<std::size_t>{1});
  EXPECT_EQ(to_string(Flatness::OneThreeFlat), "1-3-flat");
}

TEST(Flatness, DegenerateIsZeroNotNan) {
  // The third vertex on the line of the edge: no half-plane, documented as 0.
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(dihedral_angle(p[0], p[1], p[2], p[3]), 0.0);
}

}  // namespace
}  // namespace isopeel::reference
