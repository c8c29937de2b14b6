#include <array>
#include <iterator>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <isopeel/reference/advancing_front.hpp>

#include "reconstruction_input.hpp"

namespace isopeel::reference {

verify::TriangleMesh advancing_front(const std::vector<Point3>& points,
                                     const AdvancingFrontOptions& options) {
  detail::check_reconstruction_input(points, "advancing-front reconstruction");
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto& p : points) cgal_points.emplace_back(p[0], p[1], p[2]);

  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(cgal_points.begin(), cgal_points.end(),
                                               std::back_inserter(facets),
                                               options.radius_ratio_bound, options.beta);

  verify::TriangleMesh mesh;
  mesh.positions = points;
  mesh.complex.vertex_count = points.size();
  mesh.complex.triangles.reserve(facets.size());
  for (const auto& f : facets) {
    mesh.complex.triangles.push_back({static_cast<verify::VertexId>(f[0]),
                                      static_cast<verify::VertexId>(f[1]),
                                      static_cast<verify::VertexId>(f[2])});
  }
  return mesh;
}

}  // namespace isopeel::reference
