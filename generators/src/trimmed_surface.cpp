/// \file trimmed_surface.cpp
#include <algorithm>
#include <cmath>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/trimmed_surface.hpp>

#include "clip_mesh.hpp"
#include "mesh_area.hpp"

namespace isopeel::generators {

using namespace detail;
using namespace vector3;

TrimmedSurface::TrimmedSurface(TrimmedDefinition definition) : def_(std::move(definition)) {
  if (!def_.base) throw InputError(def_.name + ": no base surface");
  for (const auto& h : def_.holes) {
    if (!(h.radius > 0.0)) throw InputError(def_.name + ": hole radius must be positive");
  }
}

Point3 TrimmedSurface::onto_circle(Point3 x, const Hole& hole) const {
  for (int k = 0; k < 12; ++k) {
    x = hole.center + hole.radius * normalized(x - hole.center);
    x = def_.base->closest_point(x).point;
  }
  return x;
}

ClosestPoint TrimmedSurface::closest_point(const Point3& query) const {
  ClosestPoint base = def_.base->closest_point(query);
  const Hole* inside = nullptr;
  for (const auto& h : def_.holes) {
    if (distance(base.point, h.center) < h.radius) inside = &h;
  }
  if (inside == nullptr) return base;
  const Hole& hole = *inside;
  Point3 y = onto_circle(base.point, hole);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Point3 n = def_.base->closest_point(y).normal;
    const Point3 t = normalized(cross(n, y - hole.center));
    const double step = dot(query - y, t);
    y = onto_circle(y + step * t, hole);
    if (std::abs(step) < 1e-13) break;
  }
  ClosestPoint result;
  result.point = y;
  result.normal = def_.base->closest_point(y).normal;
  result.distance = distance(y, query);
  result.on_boundary = true;
  return result;
}

double TrimmedSurface::compute_area() const {
  return def_.exact_area ? *def_.exact_area : mesh_area(reference_mesh(384));
}

SurfacePoint TrimmedSurface::random_point(Engine& engine) const {
  for (;;) {
    const SurfacePoint p = def_.base->random_point(engine);
    const bool removed = std::any_of(def_.holes.begin(), def_.holes.end(), [&](const Hole& h) {
      return distance(p.point, h.center) < h.radius;
    });
    if (!removed) return p;
  }
}

verify::TriangleMesh TrimmedSurface::reference_mesh(std::size_t resolution) const {
  verify::TriangleMesh mesh = def_.base->reference_mesh(resolution);
  for (const auto& hole : def_.holes) {
    const auto level = [&](const Point3& x) {
      const Point3 d = x - hole.center;
      return dot(d, d) - hole.radius * hole.radius;  // < 0: removed
    };
    std::vector<double> g(mesh.positions.size());
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = level(mesh.positions[i]);
    clip_mesh(mesh, g, [&](verify::VertexId inside, verify::VertexId outside) {
      // Bisection for the sphere crossing on the chord, then onto the circle.
      Point3 in = mesh.positions[inside], out = mesh.positions[outside];
      for (int k = 0; k < 50; ++k) {
        const Point3 mid = 0.5 * (in + out);
        (level(mid) < 0.0 ? in : out) = mid;
      }
      return onto_circle(0.5 * (in + out), hole);
    });
  }
  return mesh;
}

}  // namespace isopeel::generators
