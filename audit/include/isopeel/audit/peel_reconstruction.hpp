#pragma once
/// \file peel_reconstruction.hpp
/// PEEL as the audit's built-in "peel" reconstructor.

#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::audit {

/// PEEL at its defaults (paper §3.4, §5): reference::reconstruct_with_peel at α = 6 × the
/// largest nearest-neighbour distance, in the top-down order (no sequence recorded); its
/// output (oriented where possible) is the reconstruction, over indices into `points`.
/// \throws InputError for points alpha_complex rejects (too few, degenerate, non-finite).
/// Complexity: that of alpha_complex (expected O(n log n)) plus peel (O(T log T)).
[[nodiscard]] verify::TriangleComplex peel_reconstruction(const std::vector<Point3>& points);

}  // namespace isopeel::audit
