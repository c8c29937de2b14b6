/// \file surface_mesh.cpp

#include <stdexcept>

#include <isopeel/verify/orientation.hpp>
#include <isopeel/verify/surface_mesh.hpp>

namespace isopeel::verify {

std::optional<SurfaceMesh> to_surface_mesh(const TriangleComplex& surface,
                                           const std::vector<Point3>& positions) {
  if (positions.size() < surface.vertex_count) {
    throw std::invalid_argument("to_surface_mesh: fewer positions than vertex ids");
  }
  const OrientedComplex oriented = orient_consistently(surface);
  if (!oriented.all_oriented) return std::nullopt;
  SurfaceMesh mesh;
  std::vector<SurfaceMesh::VertexHandle> handles;
  handles.reserve(surface.vertex_count);
  for (std::size_t i = 0; i < surface.vertex_count; ++i) {
    handles.push_back(
        mesh.add_vertex(SurfaceMesh::Point(positions[i][0], positions[i][1], positions[i][2])));
  }
  for (const auto& t : oriented.complex.triangles) {
    const auto face = mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
    if (!face.is_valid()) return std::nullopt;
  }
  return mesh;
}

}  // namespace isopeel::verify
