/// CGAL's reconstructors as wrapped in advancing_front.hpp and scale_space.hpp: on a well
/// spaced sample of the unit sphere they must give a closed surface with the sphere's
/// topology. Expected values: the sphere is connected, closed (no boundary), orientable, of
/// genus 0, so χ = 2 (classification of surfaces); every input point lies on it.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/advancing_front.hpp>
#include <isopeel/reference/scale_space.hpp>
#include <isopeel/verify/topology.hpp>

namespace {

using isopeel::Point3;

/// n points of the Fibonacci lattice on the unit sphere: z_i = 1 − (2i + 1)/n, longitude
/// i × golden angle. Nearly uniform spacing ≈ sqrt(4π/n), no four points co-circular in
/// practice (irrational angle), so the reconstructors see a clean ε-sample.
std::vector<Point3> fibonacci_sphere(std::size_t n) {
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Point3> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden_angle * static_cast<double>(i);
    points.push_back({r * std::cos(phi), r * std::sin(phi), z});
  }
  return points;
}

void expect_sphere(const isopeel::verify::TriangleMesh& mesh, std::size_t n) {
  EXPECT_EQ(mesh.positions.size(), n);
  EXPECT_EQ(mesh.complex.vertex_count, n);
  const auto t = isopeel::verify::topology(mesh.complex);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.boundary_edges, 0);  // closed
  EXPECT_EQ(t.boundary_loops, 0);
  EXPECT_TRUE(t.orientable);
  EXPECT_EQ(t.euler_characteristic, 2);
  // A closed triangulated surface has 3F = 2E; with χ = 2 and all n points used, F = 2n − 4.
  EXPECT_EQ(t.vertices, static_cast<long>(n));
  EXPECT_EQ(t.faces, 2 * static_cast<long>(n) - 4);
}

}  // namespace

TEST(Reconstructors, AdvancingFrontClosesASampledSphere) {
  const auto points = fibonacci_sphere(800);
  expect_sphere(isopeel::reference::advancing_front(points), points.size());
}

TEST(Reconstructors, ScaleSpaceClosesASampledSphere) {
  const auto points = fibonacci_sphere(800);
  expect_sphere(isopeel::reference::scale_space(points), points.size());
}

TEST(Reconstructors, RejectTooFewOrNonFinitePoints) {
  const std::vector<Point3> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW((void)isopeel::reference::advancing_front(three), isopeel::InputError);
  EXPECT_THROW((void)isopeel::reference::scale_space(three), isopeel::InputError);
  auto points = fibonacci_sphere(10);
  points[3][1] = std::nan("");
  EXPECT_THROW((void)isopeel::reference::advancing_front(points), isopeel::InputError);
  EXPECT_THROW((void)isopeel::reference::scale_space(points), isopeel::InputError);
}
