#pragma once
/// \file reach.hpp
/// Numerical estimate of ρ = inf over Σ of lfs(x), lfs(x) = min{d(x, M), (d(x, M′) +
/// d(x, ∂Σ))/2} (paper §2.1; M the medial axis of Σ, M′ that of ∂Σ).
///
/// Reduction used: inf d(x, M) over Σ is the reach of Σ, and the infimum of the second term
/// is attained on ∂Σ (for x inside, d(x, M′) + d(x, ∂Σ) ≥ d(b, M′) with b the point of ∂Σ
/// nearest to x), where it is reach(∂Σ)/2. So ρ = min{reach(Σ), reach(∂Σ)/2}.
/// Each reach is estimated with Federer's formula reach(A) = inf over x ≠ y in A of
/// |y − x|² / (2 dist(y − x, Tan(A, x))), with Tan the tangent plane at an interior point, the
/// tangent half-plane at a boundary point of Σ, the tangent line for ∂Σ. Near pairs measure
/// curvature radii, far pairs bottlenecks (self-distance of far-apart points, and pairs of
/// boundary points for M′).

#include <cstddef>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

struct ReachOptions {
  /// Resolution of the reference mesh whose vertices are the dense sample.
  std::size_t resolution = 96;
};

/// The parts of the estimate.
struct ReachEstimate {
  double surface_reach = 0.0;   ///< reach(Σ) estimate (+∞ for a convex flat piece)
  double boundary_reach = 0.0;  ///< reach(∂Σ) estimate (+∞ without boundary)
  double rho = 0.0;             ///< min{surface_reach, boundary_reach / 2}
  std::size_t points = 0;       ///< dense sample size
  std::size_t boundary_points = 0;
};

/// Estimates ρ from the vertices of reference_mesh(resolution), exact normals from
/// closest_point, boundary tangents and conormals from the boundary edges. As an infimum over
/// a finite subset of pairs the estimate is ≥ the true value up to discretisation error
/// O(h²/ρ) (h the mesh spacing). Complexity: O(n·m) with m the number of sample points
/// within 2ρ of a point (range search with a PointGrid).
[[nodiscard]] ReachEstimate estimate_reach_parts(const Surface& surface,
                                                 const ReachOptions& options = {});

/// estimate_reach_parts(surface, options).rho.
[[nodiscard]] double estimate_reach(const Surface& surface, const ReachOptions& options = {});

}  // namespace isopeel::generators
