#pragma once
/// \file scale_space.hpp
/// CGAL's scale-space surface reconstruction (Digne, Morel, Souzani, Lartigue, "Scale space
/// meshing of raw data point sets", 2011) with its advancing-front mesher, wrapped as a
/// function points → mesh for `isopeel audit`.

#include <cstddef>
#include <vector>

#include <isopeel/reference/advancing_front.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// The parameters of CGAL::Scale_space_surface_reconstruction_3; the defaults are CGAL 5.5's
/// defaults of `increase_scale()` and of `Scale_space_reconstruction_3::Advancing_front_mesher`.
struct ScaleSpaceOptions {
  /// Smoothing iterations of the default Weighted_PCA_smoother (CGAL default of
  /// `increase_scale()`: 1). 0 meshes the raw points.
  std::size_t iterations = 1;
  /// Facets longer than this are penalised by the mesher; 0 means no limit (CGAL default).
  double maximum_facet_length = 0.0;
  /// Passed to the advancing-front mesher, as in advancing_front.hpp (CGAL default: 5).
  double radius_ratio_bound = 5.0;
  /// Passed to the advancing-front mesher, as in advancing_front.hpp (CGAL default: 0.52).
  double beta = 0.52;
};

/// Smooths `points` `options.iterations` times at the scale CGAL's Weighted_PCA_smoother
/// estimates, meshes the smoothed points with the advancing-front mesher, and returns the
/// facets over the ORIGINAL points (CGAL keeps the point order across scales, so the mesh
/// interpolates the input: the "back-projection" the CGAL manual describes). Not checked for
/// manifoldness here.
/// \pre at least 4 points, all coordinates finite; otherwise InputError.
/// Complexity: each smoothing iteration does a k-nearest-neighbour query and a 3×3
/// eigen-decomposition per point (O(n log n) expected); meshing as in advancing_front().
[[nodiscard]] verify::TriangleMesh scale_space(const std::vector<Point3>& points,
                                               const ScaleSpaceOptions& options = {});

}  // namespace isopeel::reference
