/// \file mesh_defined_surface.cpp
/// Area sampling and the truth of a mesh read from a file.

#include <algorithm>
#include <cmath>
#include <utility>

#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/mesh_defined_surface.hpp>
#include <isopeel/generators/random.hpp>
#include <isopeel/verify/boundary_invariants.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/polygon_mesh.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::generators {
using namespace isopeel::vector3;

namespace {

verify::TriangleMesh read_mesh(const std::string& path) {
  verify::TriangulatedMesh mesh =
      verify::to_triangle_complex(verify::read_polygon_mesh(path), /*merge_coincident=*/true);
  return {std::move(mesh.positions), std::move(mesh.complex)};  // the counts are not needed
}

verify::SurfaceTruth truth_of(const verify::TriangleMesh& mesh) {
  const verify::TopologyReport report = verify::topology(mesh.complex);
  verify::SurfaceTruth truth;
  truth.components = report.components;
  truth.euler_characteristic = report.euler_characteristic;
  truth.boundary_loops = report.boundary_loops;
  truth.orientable = report.orientable;
  truth.genus = report.genus;
  truth.crosscaps = report.crosscaps;
  truth.classification = report.classification;
  const verify::BoundaryInvariants invariants = verify::boundary_invariants(mesh);
  for (const auto& loop : invariants.loops) {
    if (loop.knot_determinant) truth.boundary_knot_determinants.push_back(*loop.knot_determinant);
  }
  truth.boundary_linking_numbers = invariants.linking;
  return truth;
}

}  // namespace

MeshDefinedSurface::MeshDefinedSurface(const std::string& path)
    : path_(path),
      surface_(read_mesh(path), std::nullopt, path),
      truth_(truth_of(surface_.mesh())) {
  const verify::TriangleMesh& mesh = surface_.mesh();
  double sum = 0.0;
  for (const verify::Triangle& t : mesh.complex.triangles) {
    const Point3& a = mesh.positions[t[0]];
    sum += 0.5 * norm(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
    cumulative_area_.push_back(sum);
  }
  box_ = {mesh.positions.front(), mesh.positions.front()};
  for (const Point3& p : mesh.positions) {
    for (int i = 0; i < 3; ++i) {
      box_[0][i] = std::min(box_[0][i], p[i]);
      box_[1][i] = std::max(box_[1][i], p[i]);
    }
  }
}

SurfacePoint MeshDefinedSurface::random_point(Engine& engine) const {
  const double target = uniform01(engine) * cumulative_area_.back();
  const auto f = static_cast<std::size_t>(
      std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), target) -
      cumulative_area_.begin());
  const verify::TriangleMesh& mesh = surface_.mesh();
  const verify::Triangle& t = mesh.complex.triangles[std::min(f, cumulative_area_.size() - 1)];
  const Point3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
  const double r1 = std::sqrt(uniform01(engine));  // uniform in the triangle (Osada et al.)
  const double r2 = uniform01(engine);
  const Point3 p = (1.0 - r1) * a + (r1 * (1.0 - r2)) * b + (r1 * r2) * c;
  return {p, normalized(cross(b - a, c - a))};
}

}  // namespace isopeel::generators
