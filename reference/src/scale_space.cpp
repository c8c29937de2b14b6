#include <array>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Scale_space_reconstruction_3/Advancing_front_mesher.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>

#include <isopeel/reference/scale_space.hpp>

#include "reconstruction_input.hpp"

namespace isopeel::reference {

verify::TriangleMesh scale_space(const std::vector<Point3>& points,
                                 const ScaleSpaceOptions& options) {
  detail::check_reconstruction_input(points, "scale-space reconstruction");
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Reconstruction = CGAL::Scale_space_surface_reconstruction_3<Kernel>;
  using Mesher = CGAL::Scale_space_reconstruction_3::Advancing_front_mesher<Kernel>;

  std::vector<Kernel::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto& p : points) cgal_points.emplace_back(p[0], p[1], p[2]);

  Reconstruction reconstruction(cgal_points.begin(), cgal_points.end());
  reconstruction.increase_scale(options.iterations);
  reconstruction.reconstruct_surface(
      Mesher(options.maximum_facet_length, options.radius_ratio_bound, options.beta));

  verify::TriangleMesh mesh;
  mesh.positions = points;  // the points keep their order across scales: interpolate the input
  mesh.complex.vertex_count = points.size();
  mesh.complex.triangles.reserve(reconstruction.number_of_facets());
  for (auto it = reconstruction.facets_begin(); it != reconstruction.facets_end(); ++it) {
    const auto& f = *it;
    mesh.complex.triangles.push_back({static_cast<verify::VertexId>(f[0]),
                                      static_cast<verify::VertexId>(f[1]),
                                      static_cast<verify::VertexId>(f[2])});
  }
  return mesh;
}

}  // namespace isopeel::reference
