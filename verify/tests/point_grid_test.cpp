/// \file point_grid_test.cpp
/// PointGrid's queries against brute force over the same points (the expected answers are
/// computed here by scanning every point).

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/verify/point_grid.hpp>

namespace isopeel::verify {
namespace {

using vector3::distance;

// 500 points uniform in a flat box (a thick surface sample), with two exact duplicates.
std::vector<Point3> scattered_points() {
  std::mt19937_64 engine(16);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<Point3> points;
  points.reserve(502);
  for (int i = 0; i < 500; ++i) {
    points.push_back({coordinate(engine), coordinate(engine), 0.05 * coordinate(engine)});
  }
  points.push_back(points[7]);
  points.push_back(points[300]);
  return points;
}

TEST(PointGrid, NearestMatchesBruteForce) {
  const auto points = scattered_points();
  const PointGrid grid(points);
  ASSERT_EQ(grid.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = INFINITY;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (j != i) best = std::min(best, distance(points[i], points[j]));
    }
    const std::size_t found = grid.nearest(points[i], i);
    ASSERT_NE(found, i);
    EXPECT_EQ(distance(points[i], points[found]), best) << i;
  }
  // A query far outside the points still finds the nearest one.
  const Point3 far{10.0, 10.0, 10.0};
  double best = INFINITY;
  for (const auto& p : points) best = std::min(best, distance(far, p));
  EXPECT_EQ(distance(far, points[grid.nearest(far)]), best);
}

TEST(PointGrid, RangeQueriesMatchBruteForce) {
  const auto points = scattered_points();
  PointGrid grid(0.1);
  for (const auto& p : points) grid.insert(p);
  for (const double radius : {0.05, 0.2, 3.0}) {
    for (std::size_t i = 0; i < points.size(); i += 37) {
      std::vector<std::size_t> expected;
      for (std::size_t j = 0; j < points.size(); ++j) {
        if (distance(points[i], points[j]) < radius) expected.push_back(j);
      }
      std::vector<std::size_t> found;
      grid.for_each_within(points[i], radius, [&](std::size_t j) { found.push_back(j); });
      std::sort(found.begin(), found.end());
      EXPECT_EQ(found, expected) << i << " r=" << radius;
      EXPECT_TRUE(grid.any_within(points[i], radius));  // the point itself, at distance 0
    }
  }
  EXPECT_FALSE(grid.any_within({5.0, 5.0, 5.0}, 1.0));
}

TEST(PointGrid, RejectsBadCellSizesAndNoPoints) {
  EXPECT_THROW(PointGrid(0.0), InputError);
  EXPECT_THROW(PointGrid(std::nan("")), InputError);
  EXPECT_THROW(PointGrid(std::vector<Point3>{}), InputError);
  EXPECT_EQ(PointGrid(1.0).nearest({0, 0, 0}), PointGrid::kNoPoint);
}

}  // namespace
}  // namespace isopeel::verify
