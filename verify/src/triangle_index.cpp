/// \file triangle_index.cpp
/// Ericson's closest point on a triangle and a Boost.Geometry R-tree over triangle boxes.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <isopeel/core/vector3.hpp>
#include <isopeel/verify/triangle_index.hpp>

namespace isopeel::verify {
using namespace isopeel::vector3;

namespace {

TriangleFoot foot(const Point3& q, const Point3& p, std::array<double, 3> barycentric) {
  return {p, barycentric, 0, distance(q, p)};
}

/// The nearest point of segment ab to q, as the weight t of b (p = a + t(b − a)).
double segment_parameter(const Point3& q, const Point3& a, const Point3& b) {
  const Point3 ab = b - a;
  const double length2 = dot(ab, ab);
  if (!(length2 > 0.0)) return 0.0;
  return std::clamp(dot(q - a, ab) / length2, 0.0, 1.0);
}

/// Degenerate triangle (zero area): the nearest point of its three edges.
TriangleFoot closest_on_edges(const Point3& q, const Point3& a, const Point3& b, const Point3& c) {
  const double t_ab = segment_parameter(q, a, b);
  const double t_bc = segment_parameter(q, b, c);
  const double t_ca = segment_parameter(q, c, a);
  const TriangleFoot candidates[] = {
      foot(q, a + t_ab * (b - a), {1.0 - t_ab, t_ab, 0.0}),
      foot(q, b + t_bc * (c - b), {0.0, 1.0 - t_bc, t_bc}),
      foot(q, c + t_ca * (a - c), {t_ca, 0.0, 1.0 - t_ca}),
  };
  return *std::min_element(std::begin(candidates), std::end(candidates),
                           [](const auto& x, const auto& y) { return x.distance < y.distance; });
}

}  // namespace

TriangleFoot closest_point_on_triangle(const Point3& q, const Point3& a, const Point3& b,
                                       const Point3& c) {
  const Point3 ab = b - a, ac = c - a, ap = q - a;
  if (!(norm(cross(ab, ac)) > 0.0)) return closest_on_edges(q, a, b, c);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return foot(q, a, {1.0, 0.0, 0.0});
  const Point3 bp = q - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return foot(q, b, {0.0, 1.0, 0.0});
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 / (d1 - d3);
    return foot(q, a + t * ab, {1.0 - t, t, 0.0});
  }
  const Point3 cp = q - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return foot(q, c, {0.0, 0.0, 1.0});
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 / (d2 - d6);
    return foot(q, a + t * ac, {1.0 - t, 0.0, t});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return foot(q, b + t * (c - b), {0.0, 1.0 - t, t});
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return foot(q, a + v * ab + w * ac, {1.0 - v - w, v, w});
}

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

struct TriangleIndex::Impl {
  using BoxPoint = bg::model::point<double, 3, bg::cs::cartesian>;
  using Box = bg::model::box<BoxPoint>;
  using Value = std::pair<Box, std::size_t>;

  std::vector<std::array<Point3, 3>> corners;
  bgi::rtree<Value, bgi::rstar<16>> tree;

  explicit Impl(const TriangleMesh& mesh) {
    corners.reserve(mesh.complex.triangles.size());
    std::vector<Value> boxes;
    boxes.reserve(mesh.complex.triangles.size());
    for (const Triangle& t : mesh.complex.triangles) {
      const std::array<Point3, 3> c{mesh.positions[t[0]], mesh.positions[t[1]],
                                    mesh.positions[t[2]]};
      BoxPoint low, high;
      for (int axis = 0; axis < 3; ++axis) {
        const auto [lo, hi] = std::minmax({c[0][axis], c[1][axis], c[2][axis]});
        set_coordinate(low, axis, lo);
        set_coordinate(high, axis, hi);
      }
      boxes.emplace_back(Box(low, high), corners.size());
      corners.push_back(c);
    }
    tree = decltype(tree)(boxes.begin(), boxes.end());  // packing (bulk) construction
  }

  static void set_coordinate(BoxPoint& p, int axis, double value) {
    if (axis == 0) bg::set<0>(p, value);
    if (axis == 1) bg::set<1>(p, value);
    if (axis == 2) bg::set<2>(p, value);
  }
};

TriangleIndex::TriangleIndex(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
TriangleIndex::~TriangleIndex() = default;
TriangleIndex::TriangleIndex(TriangleIndex&&) noexcept = default;
TriangleIndex& TriangleIndex::operator=(TriangleIndex&&) noexcept = default;

std::size_t TriangleIndex::size() const {
  return impl_->corners.size();
}

TriangleFoot TriangleIndex::closest_point(const Point3& q) const {
  const Impl::BoxPoint query(q[0], q[1], q[2]);
  TriangleFoot best;
  best.distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Impl::Value& value) {
    const auto& c = impl_->corners[value.second];
    TriangleFoot candidate = closest_point_on_triangle(q, c[0], c[1], c[2]);
    if (candidate.distance < best.distance) {
      candidate.triangle = value.second;
      best = candidate;
    }
  };
  // Near the mesh, the 8 nearest boxes almost always settle it: once the best triangle point
  // among them is no farther than the farthest of them, every other box is beaten.
  std::vector<Impl::Value> found;
  impl_->tree.query(bgi::nearest(query, 8u), std::back_inserter(found));
  double farthest_box = 0.0;
  for (const Impl::Value& value : found) {
    farthest_box = std::max(farthest_box, bg::distance(query, value.first));
    consider(value);
  }
  if (best.distance <= farthest_box || found.size() >= size()) return best;
  // Else (far queries, where many boxes are about equally far) visit the boxes in increasing
  // distance until the next is farther than the best point found.
  for (auto it = impl_->tree.qbegin(bgi::nearest(query, static_cast<unsigned>(size())));
       it != impl_->tree.qend(); ++it) {
    if (bg::distance(query, it->first) > best.distance) break;
    consider(*it);
  }
  return best;
}

}  // namespace isopeel::verify
