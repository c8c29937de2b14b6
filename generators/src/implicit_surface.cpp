/// \file implicit_surface.cpp
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/implicit_surface.hpp>
#include <isopeel/generators/random.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/verify/point_grid.hpp>

#include "mesh_area.hpp"

namespace isopeel::generators {

using namespace detail;
using namespace vector3;

ImplicitSurface::ImplicitSurface(ImplicitDefinition definition) : def_(std::move(definition)) {
  sampling_mesh_ = reference_mesh(def_.sampling_resolution);
  if (sampling_mesh_.complex.triangles.empty()) {
    throw InputError(def_.name + ": the implicit function has no zero set in its box");
  }
  double total = 0.0;
  for (const auto& t : sampling_mesh_.complex.triangles) {
    total += triangle_area(sampling_mesh_.positions[t[0]], sampling_mesh_.positions[t[1]],
                           sampling_mesh_.positions[t[2]]);
    cumulative_area_.push_back(total);
  }
  vertex_grid_ = std::make_shared<const verify::PointGrid>(sampling_mesh_.positions);
}

Point3 ImplicitSurface::gradient(const Point3& x) const {
  const double h = 1e-6;
  Point3 g{};
  for (int d = 0; d < 3; ++d) {
    Point3 a = x, b = x;
    a[d] -= h;
    b[d] += h;
    g[d] = (value(b) - value(a)) / (2.0 * h);
  }
  return g;
}

Point3 ImplicitSurface::project(Point3 x) const {
  for (int k = 0; k < 8; ++k) {
    const double f = value(x);
    const Point3 g = gradient(x);
    const double gg = dot(g, g);
    if (gg <= 0.0) break;
    if (std::abs(f) < 1e-14 * std::sqrt(gg)) break;
    x = x - (f / gg) * g;
  }
  return x;
}

ClosestPoint ImplicitSurface::closest_point(const Point3& query) const {
  Point3 y = sampling_mesh_.positions[vertex_grid_->nearest(query)];
  y = project(y);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Point3 n = normalized(gradient(y));
    const Point3 d = query - y;
    const Point3 tangential = d - dot(d, n) * n;
    const Point3 next = project(y + tangential);
    const double moved = distance(next, y);
    y = next;
    if (moved < 1e-13) break;
  }
  ClosestPoint result;
  result.point = y;
  result.normal = normalized(gradient(y));
  result.distance = distance(y, query);
  return result;
}

double ImplicitSurface::compute_area() const {
  return mesh_area(reference_mesh(2 * def_.sampling_resolution));
}

SurfacePoint ImplicitSurface::random_point(Engine& engine) const {
  const double target = uniform01(engine) * cumulative_area_.back();
  const auto it = std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), target);
  const auto& t = sampling_mesh_.complex.triangles[std::min<std::size_t>(
      static_cast<std::size_t>(it - cumulative_area_.begin()), cumulative_area_.size() - 1)];
  double s = uniform01(engine), r = uniform01(engine);
  if (s + r > 1.0) {
    s = 1.0 - s;
    r = 1.0 - r;
  }
  const Point3& a = sampling_mesh_.positions[t[0]];
  const Point3& b = sampling_mesh_.positions[t[1]];
  const Point3& c = sampling_mesh_.positions[t[2]];
  const Point3 x = project(a + s * (b - a) + r * (c - a));
  return {x, normalized(gradient(x))};
}

namespace {

/// Marching tetrahedra over a cubic grid of the box (each cube split into the 6 tetrahedra
/// of the permutations of the axes), every crossing vertex projected onto F = 0 and shared
/// by the tetrahedra around its grid edge.
class MarchingTetrahedra {
 public:
  MarchingTetrahedra(const ImplicitSurface& surface, const Point3& lo, double h,
                     const std::array<std::size_t, 3>& n)
      : surface_(surface), lo_(lo), h_(h), n_(n), f_((n[0] + 1) * (n[1] + 1) * (n[2] + 1)) {
    for (std::size_t index = 0; index < f_.size(); ++index) {
      f_[index] = surface.value(position(index));
      if (f_[index] == 0.0) f_[index] = 1e-300;  // zeros count as outside
    }
  }

  verify::TriangleMesh run() {
    constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                         {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (std::size_t i = 0; i < n_[0]; ++i) {
      for (std::size_t j = 0; j < n_[1]; ++j) {
        for (std::size_t k = 0; k < n_[2]; ++k) {
          for (const auto& perm : kPermutations) {
            std::array<std::size_t, 4> tet{};
            std::array<std::size_t, 3> c{i, j, k};
            tet[0] = node(c);
            for (int step = 0; step < 3; ++step) {
              ++c[static_cast<std::size_t>(perm[step])];
              tet[static_cast<std::size_t>(step) + 1] = node(c);
            }
            triangulate(tet);
          }
        }
      }
    }
    mesh_.complex.vertex_count = mesh_.positions.size();
    return std::move(mesh_);
  }

 private:
  std::size_t node(const std::array<std::size_t, 3>& c) const {
    return (c[0] * (n_[1] + 1) + c[1]) * (n_[2] + 1) + c[2];
  }

  Point3 position(std::size_t index) const {
    const std::size_t k = index % (n_[2] + 1);
    const std::size_t j = (index / (n_[2] + 1)) % (n_[1] + 1);
    const std::size_t i = index / ((n_[1] + 1) * (n_[2] + 1));
    return Point3{lo_[0] + h_ * static_cast<double>(i), lo_[1] + h_ * static_cast<double>(j),
                  lo_[2] + h_ * static_cast<double>(k)};
  }

  /// The mesh vertex where F = 0 on the grid edge ab (linear interpolation, then projected).
  verify::VertexId crossing(std::size_t a, std::size_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto it = edge_vertex_.find(key);
    if (it != edge_vertex_.end()) return it->second;
    const double t = f_[a] / (f_[a] - f_[b]);
    const Point3 x = position(a) + t * (position(b) - position(a));
    mesh_.positions.push_back(surface_.project(x));
    const auto id = static_cast<verify::VertexId>(mesh_.positions.size() - 1);
    edge_vertex_.emplace(key, id);
    return id;
  }

  /// Adds `t`, oriented towards `outward` (towards F > 0).
  void add(verify::Triangle t, const Point3& outward) {
    const Point3 normal = cross(mesh_.positions[t[1]] - mesh_.positions[t[0]],
                                mesh_.positions[t[2]] - mesh_.positions[t[0]]);
    if (dot(normal, outward) < 0.0) std::swap(t[1], t[2]);
    mesh_.complex.triangles.push_back(t);
  }

  /// The part of F = 0 in one tetrahedron: none, a triangle (one vertex on its own side) or
  /// a quad as two triangles (two on each side); outward from the tetrahedron's own vertices.
  void triangulate(const std::array<std::size_t, 4>& tet) {
    std::vector<std::size_t> in, out;
    for (const auto v : tet) (f_[v] < 0.0 ? in : out).push_back(v);
    if (in.empty() || out.empty()) return;
    Point3 mean_in{}, mean_out{};
    for (const auto v : in) mean_in = mean_in + (1.0 / double(in.size())) * position(v);
    for (const auto v : out) mean_out = mean_out + (1.0 / double(out.size())) * position(v);
    const Point3 outward = mean_out - mean_in;
    if (in.size() == 1 || out.size() == 1) {
      const auto& lone = in.size() == 1 ? in : out;
      const auto& rest = in.size() == 1 ? out : in;
      add({crossing(lone[0], rest[0]), crossing(lone[0], rest[1]), crossing(lone[0], rest[2])},
          outward);
    } else {
      const auto q0 = crossing(in[0], out[0]), q1 = crossing(in[0], out[1]),
                 q2 = crossing(in[1], out[1]), q3 = crossing(in[1], out[0]);
      add({q0, q1, q2}, outward);
      add({q0, q2, q3}, outward);
    }
  }

  const ImplicitSurface& surface_;
  const Point3 lo_;
  const double h_;
  const std::array<std::size_t, 3> n_;
  std::vector<double> f_;  ///< F at the grid nodes
  verify::TriangleMesh mesh_;
  std::unordered_map<std::uint64_t, verify::VertexId> edge_vertex_;
};

}  // namespace

verify::TriangleMesh ImplicitSurface::reference_mesh(std::size_t resolution) const {
  if (resolution < 8) {
    throw InputError(def_.name + ": reference mesh resolution must be at least 8, got " +
                     std::to_string(resolution));
  }
  const auto& [lo, hi] = def_.box;
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const double h = side / static_cast<double>(resolution);
  std::array<std::size_t, 3> n{};
  for (int d = 0; d < 3; ++d) {
    n[d] = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil((hi[d] - lo[d]) / h)));
  }
  return MarchingTetrahedra(*this, lo, h, n).run();
}

}  // namespace isopeel::generators
