#pragma once
/// \file advancing_front.hpp
/// CGAL's advancing-front surface reconstruction (Cohen-Steiner & Da, "A greedy Delaunay-based
/// surface reconstruction algorithm", 2004) wrapped as a function points → mesh, so that
/// `isopeel audit` can compare it with PEEL on surfaces of known topology.

#include <cstddef>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/triangle_mesh.hpp>

namespace isopeel::reference {

/// The parameters of CGAL::advancing_front_surface_reconstruction; the defaults are CGAL 5.5's.
struct AdvancingFrontOptions {
  /// Candidates incident to surface triangles outside the β-wedge are discarded when the ratio
  /// of their radius to the surface triangle's radius exceeds this bound (CGAL manual,
  /// "AFSR_Boundaries"). CGAL default: 5.
  double radius_ratio_bound = 5.0;
  /// Half the angle of the wedge in which only the radius of a candidate counts for its
  /// plausibility (CGAL manual, "AFSR_Selection"). CGAL default: 0.52 rad.
  double beta = 0.52;
};

/// Runs CGAL::advancing_front_surface_reconstruction on `points` (it builds its own Delaunay
/// triangulation with EPICK) and returns the facets it selects, as indices into `points`.
/// Like scale_space(), it interpolates: the mesh's positions are the input points in input
/// order; input points that no triangle uses stay unreferenced (verify's topology() counts
/// them apart).
/// The output is a 2-complex that CGAL aims to make an orientable manifold with boundary; it
/// is NOT checked here (that is verify's job), nor coherently oriented.
/// \pre at least 4 points, all coordinates finite; otherwise InputError.
/// Complexity: that of CGAL's algorithm, O(n log n) expected for the Delaunay triangulation
/// plus the priority-queue driven front advance.
[[nodiscard]] verify::TriangleMesh advancing_front(const std::vector<Point3>& points,
                                                   const AdvancingFrontOptions& options = {});

}  // namespace isopeel::reference
