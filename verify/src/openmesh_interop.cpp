/// \file openmesh_interop.cpp
/// OpenMesh TriMesh → raw faces, and the faithfulness comparison.

#include <algorithm>
#include <string>
#include <vector>

#include <isopeel/verify/openmesh_interop.hpp>

namespace isopeel::verify {

TriangleComplex to_triangle_complex(const TriMesh& mesh) {
  TriangleComplex k;
  k.vertex_count = mesh.n_vertices();
  k.triangles.reserve(mesh.n_faces());
  for (const auto fh : mesh.faces()) {  // skips deleted faces
    Triangle t{};
    int c = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      if (c < 3) t[static_cast<std::size_t>(c)] = static_cast<VertexId>(vh.idx());
      ++c;
    }
    k.triangles.push_back(t);
  }
  return k;
}

TopologyReport topology(const TriMesh& mesh) {
  return topology(to_triangle_complex(mesh));
}

Faithfulness check_openmesh_faithful(const TriMesh& mesh, const TriangleComplex& raw) {
  auto sorted_faces = [](const TriangleComplex& k) {
    std::vector<Triangle> faces = k.triangles;
    for (Triangle& t : faces) std::sort(t.begin(), t.end());
    std::sort(faces.begin(), faces.end());
    return faces;
  };
  const TriangleComplex held = to_triangle_complex(mesh);
  const std::vector<Triangle> a = sorted_faces(raw);
  const std::vector<Triangle> b = sorted_faces(held);
  std::vector<Triangle> missing, extra;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(missing));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(extra));

  Faithfulness f;
  f.mesh_vertices = held.vertex_count;
  f.raw_vertices = raw.vertex_count;
  f.mesh_faces = held.triangles.size();
  f.raw_faces = raw.triangles.size();
  f.raw_faces_missing = missing.size();
  f.mesh_faces_extra = extra.size();
  f.faithful = f.mesh_vertices == f.raw_vertices && missing.empty() && extra.empty();
  if (f.faithful) {
    f.explanation = "faithful";
  } else {
    f.explanation = "OpenMesh mesh has " + std::to_string(f.mesh_vertices) + " vertices and " +
                    std::to_string(f.mesh_faces) + " faces for " + std::to_string(f.raw_vertices) +
                    " and " + std::to_string(f.raw_faces) + " raw ones; " +
                    std::to_string(f.raw_faces_missing) + " raw faces missing, " +
                    std::to_string(f.mesh_faces_extra) + " faces not in the raw input";
  }
  return f;
}

}  // namespace isopeel::verify
