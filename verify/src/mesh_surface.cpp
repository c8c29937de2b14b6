/// \file mesh_surface.cpp
/// A triangle mesh as the reference surface: checks, normals, boundary flags, reach estimate.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/verify/boundary_loops.hpp>
#include <isopeel/verify/mesh_surface.hpp>
#include <isopeel/verify/point_grid.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::verify {
using namespace isopeel::vector3;

namespace {

Point3 face_normal(const TriangleMesh& mesh, const Triangle& t) {
  const Point3& a = mesh.positions[t[0]];
  return cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
}

double corner_angle(const Point3& at, const Point3& b, const Point3& c) {
  const Point3 u = b - at, v = c - at;
  return std::atan2(norm(cross(u, v)), dot(u, v));
}

void check_mesh(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.complex.triangles.empty()) throw InputError(what + ": the mesh has no triangle");
  for (const Point3& p : mesh.positions) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw InputError(what + ": a vertex has a non-finite coordinate");
    }
  }
  const TopologyReport report = topology(mesh.complex);
  if (report.degenerate_faces > 0 || report.duplicate_faces > 0) {
    throw InputError(what + ": the mesh has degenerate or duplicate triangles");
  }
  if (!report.manifold) {
    throw InputError(what + ": the mesh is not a 2-manifold (" +
                     std::to_string(report.non_manifold_edges) + " non-manifold edges, " +
                     std::to_string(report.non_manifold_vertices) + " non-manifold vertices)");
  }
  for (const Triangle& t : mesh.complex.triangles) {
    if (!(norm(face_normal(mesh, t)) > 0.0)) {
      throw InputError(what + ": the mesh has a triangle of zero area");
    }
  }
}

/// Angle-weighted vertex normals; at each vertex the faces' normals are first turned to agree
/// with the vertex's first face (a manifold vertex's fan is orientable even when the mesh is
/// not), so the sum does not cancel.
std::vector<Point3> vertex_normals(const TriangleMesh& mesh, const std::vector<Point3>& faces) {
  std::vector<Point3> sum(mesh.positions.size(), Point3{0.0, 0.0, 0.0});
  std::vector<Point3> first(mesh.positions.size(), Point3{0.0, 0.0, 0.0});
  for (std::size_t f = 0; f < mesh.complex.triangles.size(); ++f) {
    const Triangle& t = mesh.complex.triangles[f];
    for (int i = 0; i < 3; ++i) {
      const VertexId v = t[i];
      if (norm(first[v]) == 0.0) first[v] = faces[f];
      const double sign = dot(first[v], faces[f]) < 0.0 ? -1.0 : 1.0;
      const double angle = corner_angle(mesh.positions[v], mesh.positions[t[(i + 1) % 3]],
                                        mesh.positions[t[(i + 2) % 3]]);
      sum[v] = sum[v] + (sign * angle) * faces[f];
    }
  }
  for (Point3& n : sum) n = normalized(n);
  return sum;
}

}  // namespace

MeshSurface::MeshSurface(TriangleMesh mesh, std::optional<double> reach, const std::string& what)
    : mesh_((check_mesh(mesh, what), std::move(mesh))), index_(mesh_) {
  face_normals_.reserve(mesh_.complex.triangles.size());
  for (const Triangle& t : mesh_.complex.triangles) {
    const Point3 n = face_normal(mesh_, t);
    area_ += 0.5 * norm(n);
    face_normals_.push_back(normalized(n));
  }
  vertex_normals_ = vertex_normals(mesh_, face_normals_);
  boundary_vertex_.assign(mesh_.positions.size(), false);
  boundary_edge_.assign(mesh_.complex.triangles.size(), {false, false, false});
  for (const BoundaryEdge& e : boundary_edges(mesh_.complex)) {
    boundary_vertex_[e.low] = boundary_vertex_[e.high] = true;
    const Triangle& t = mesh_.complex.triangles[e.face];
    for (int i = 0; i < 3; ++i) {  // the corner opposite the edge
      if (t[i] != e.low && t[i] != e.high) boundary_edge_[e.face][i] = true;
    }
  }
  if (reach) {
    if (!(*reach > 0.0) || !std::isfinite(*reach)) {
      throw InputError(what + ": the reach must be a positive number");
    }
    reach_ = *reach;
    reach_given_ = true;
  } else {
    reach_ = 0.5 * estimate_mesh_reach(mesh_);
  }
}

SurfaceFoot MeshSurface::closest_point(const Point3& query) const {
  const TriangleFoot f = index_.closest_point(query);
  const Triangle& t = mesh_.complex.triangles[f.triangle];
  const Point3& face = face_normals_[f.triangle];
  Point3 normal{0.0, 0.0, 0.0};
  bool on_boundary = false;
  int zeros = 0;
  for (int i = 0; i < 3; ++i) {
    const Point3& n = vertex_normals_[t[i]];
    normal = normal + ((dot(n, face) < 0.0 ? -1.0 : 1.0) * f.barycentric[i]) * n;
    if (f.barycentric[i] == 0.0) {
      ++zeros;
      on_boundary = on_boundary || boundary_edge_[f.triangle][i];
    }
  }
  if (zeros == 2) {  // on a vertex: the vertex of the one non-zero coordinate
    for (int i = 0; i < 3; ++i) {
      if (f.barycentric[i] != 0.0) on_boundary = boundary_vertex_[t[i]];
    }
  }
  return {f.point, norm(normal) > 0.0 ? normalized(normal) : face, f.distance, on_boundary};
}

TriangleMesh MeshSurface::reference_mesh(std::size_t /*resolution*/) const {
  return mesh_;
}

double estimate_mesh_reach(const TriangleMesh& mesh, double search_radius_factor) {
  std::vector<Point3> faces;
  faces.reserve(mesh.complex.triangles.size());
  double edge_sum = 0.0;
  for (const Triangle& t : mesh.complex.triangles) {
    faces.push_back(normalized(face_normal(mesh, t)));
    for (int i = 0; i < 3; ++i) {
      edge_sum += distance(mesh.positions[t[i]], mesh.positions[t[(i + 1) % 3]]);
    }
  }
  const std::vector<Point3> normals = vertex_normals(mesh, faces);
  const double radius =
      search_radius_factor * edge_sum / (3.0 * static_cast<double>(mesh.complex.triangles.size()));
  PointGrid grid(radius);
  for (const Point3& p : mesh.positions) grid.insert(p);
  double rho = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < mesh.positions.size(); ++a) {
    grid.for_each_within(mesh.positions[a], radius, [&](std::size_t b) {
      const Point3 d = mesh.positions[b] - mesh.positions[a];
      const double normal_part = std::abs(dot(d, normals[a]));
      if (b != a && normal_part > 0.0) rho = std::min(rho, dot(d, d) / (2.0 * normal_part));
    });
  }
  return rho;
}

}  // namespace isopeel::verify
