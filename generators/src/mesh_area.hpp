#pragma once
/// \file mesh_area.hpp
/// Sum of triangle areas of a reference mesh (internal helper).

#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/surface.hpp>

namespace isopeel::generators::detail {

using namespace isopeel::vector3;

[[nodiscard]] inline double triangle_area(const Point3& a, const Point3& b, const Point3& c) {
  return 0.5 * norm(cross(b - a, c - a));
}

[[nodiscard]] inline double mesh_area(const verify::TriangleMesh& mesh) {
  double total = 0.0;
  for (const auto& t : mesh.complex.triangles) {
    total += triangle_area(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
  }
  return total;
}

}  // namespace isopeel::generators::detail
