#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/polygon_mesh.hpp>

#include "coincident_vertices.hpp"
#include "io/mesh_formats.hpp"

namespace isopeel::verify {

TriangulatedMesh to_triangle_complex(const PolygonMesh& mesh, bool merge_coincident) {
  const std::size_t n = mesh.positions.size();
  std::size_t triangle_count = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face.size() < 3) {
      throw InputError("polygon mesh: face " + std::to_string(f) + " has " +
                       std::to_string(face.size()) + " vertices (at least 3 needed)");
    }
    for (const VertexId v : face) {
      if (v >= n) {
        throw InputError("polygon mesh: face " + std::to_string(f) + " references vertex " +
                         std::to_string(v) + ", but there are " + std::to_string(n) + " vertices");
      }
    }
    triangle_count += face.size() - 2;
  }

  TriangulatedMesh out;
  auto groups = detail::group_coincident(mesh.positions);
  out.coincident_vertices = groups.coincident + mesh.merged_while_reading;
  if (merge_coincident) {
    out.positions = std::move(groups.positions);
  } else {
    out.positions = mesh.positions;
  }
  out.complex.vertex_count = out.positions.size();
  out.complex.triangles.reserve(triangle_count);
  const auto id = [&](VertexId v) { return merge_coincident ? groups.new_id[v] : v; };
  for (const auto& face : mesh.faces) {
    // A face listing a vertex twice is left out whole: its fan would not even show the
    // repeat (the fan of a b c b d is a b c, a c b, a b d — no degenerate triangle).
    if (detail::repeated_vertex(face) >= 0) {
      ++out.degenerate_faces;
      continue;
    }
    if (face.size() > 3) ++out.polygons_triangulated;
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      const Triangle t{id(face[0]), id(face[i]), id(face[i + 1])};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++out.collapsed_triangles;
        continue;
      }
      out.complex.triangles.push_back(t);
    }
  }
  return out;
}

}  // namespace isopeel::verify
