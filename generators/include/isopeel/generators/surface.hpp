#pragma once
/// \file surface.hpp
/// A known smooth compact surface Σ ⊂ R³ (possibly with boundary ∂Σ): its exact topology,
/// exact points, closest-point projection, area, a lower bound of its reach ρ and a fine
/// triangulation with the right topology. Every generator surface implements this interface;
/// the catalogue (catalog.hpp) builds them from a spec string.

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/reference_surface.hpp>
#include <isopeel/verify/surface_truth.hpp>
#include <isopeel/verify/triangle_mesh.hpp>

namespace isopeel::generators {

/// Builds the truth of a connected surface from orientability, g or k, and b; χ follows from
/// the classification (χ = 2 − 2g − b orientable, 2 − k − b non-orientable) and the name
/// from verify::surface_name. The b boundary loops are unlinked unknots: determinants 1 and
/// every pair lk = 0 (signed when orientable), true of every catalogue surface but the bands
/// (docs/surfaces.md, "Boundary invariants"). \pre genus_or_crosscaps ≥ 0 (≥ 1 if non-orientable),
/// b ≥ 0.
[[nodiscard]] verify::SurfaceTruth connected_surface_truth(bool orientable, long genus_or_crosscaps,
                                                           long boundary_loops);

/// A point of Σ with its unit normal (on a non-orientable surface the sign is local).
struct SurfacePoint {
  Point3 point{};
  Point3 normal{};
};

/// Result of a closest-point query: verify's SurfaceFoot (the foot, its unit normal, the
/// distance, whether the projection was clamped at ∂Σ).
using ClosestPoint = verify::SurfaceFoot;

/// The random engine of every generator: std::mt19937_64, whose output is fixed by the C++
/// standard. Distributions are our own (random.hpp), never std:: distributions.
using Engine = std::mt19937_64;

/// A known surface: a verify::ReferenceSurface (what the checkers query) that also knows its
/// spec, its truth, how to draw points from it and its bounding box. Implementations are
/// immutable after construction, so one surface may be queried from several threads.
class Surface : public verify::ReferenceSurface {
 public:
  /// Canonical spec with all parameters, e.g. "band:twists=3,radius=1,width=0.3";
  /// make_surface(name()) rebuilds the same surface.
  [[nodiscard]] virtual std::string name() const = 0;

  /// The exact topology, by construction.
  [[nodiscard]] virtual verify::SurfaceTruth truth() const = 0;

  /// The point of Σ nearest to `query` (a local minimiser of the distance found from the
  /// nearest point of a dense precomputed set, then refined: Gauss-Newton / Levenberg-
  /// Marquardt on the parameters with clamping at ∂Σ, or Newton projection for implicit
  /// surfaces). Exact up to ~1e-10 for queries within the reach; for farther queries it is
  /// a good local answer. Complexity: O(1) expected: a grid lookup, then a bounded number of
  /// steps (charts: ≤ 100 Levenberg-Marquardt + ≤ 8 Gauss-Newton steps, ChartSolverTolerances;
  /// implicit surfaces: ≤ 60 tangent steps of ≤ 8 Newton steps each).
  [[nodiscard]] ClosestPoint closest_point(const Point3& query) const override = 0;

  /// Area of Σ (per surface: composite Gauss-Legendre quadrature of the exact area element,
  /// a closed form, or the area of a very fine reference mesh; docs/surfaces.md says which).
  [[nodiscard]] double area() const override = 0;

  /// A lower bound of ρ = inf over Σ of lfs (paper §2.1), derived per surface in
  /// docs/surfaces.md. When reach_bound_is_proven() is false the value is a conservative
  /// numerical value (half the estimate_reach value), not a proof.
  [[nodiscard]] double reach_lower_bound() const override = 0;
  [[nodiscard]] bool reach_bound_is_proven() const override = 0;

  /// A fine triangulation of Σ with about `resolution` vertices along the longest parameter
  /// direction (the exact count depends on the surface): vertices on Σ, seams identified
  /// exactly (no duplicated seam vertices), so that verify::topology(complex) has the
  /// topology of truth(). \pre resolution ≥ 8.
  /// Complexity: O(resolution²) (O(resolution³) for implicit surfaces).
  [[nodiscard]] verify::TriangleMesh reference_mesh(std::size_t resolution) const override = 0;

  /// One point drawn from the area measure of Σ (i.i.d. uniform by area, up to the
  /// documented approximation of implicit and mesh-defined surfaces).
  [[nodiscard]] virtual SurfacePoint random_point(Engine& engine) const = 0;

  /// Axis-aligned bounding box {min, max} of Σ (not necessarily tight).
  [[nodiscard]] virtual std::array<Point3, 2> bounding_box() const = 0;
};

/// The base of the generator surfaces: area() and a numerical reach_lower_bound() computed
/// once, on first use, and cached (std::call_once, so concurrent first calls are safe and
/// the surface stays immutable to its users). Subclasses say how the area is computed and
/// whether a proven reach bound is known; without one the bound is half the estimate_reach
/// value (reach.hpp).
class CachedSurface : public Surface {
 public:
  /// compute_area(), on the first call.
  [[nodiscard]] double area() const final;
  /// proven_reach_bound() when there is one, else 0.5 × estimate_reach(*this) (on the first
  /// call: O(estimate_reach)).
  [[nodiscard]] double reach_lower_bound() const final;
  [[nodiscard]] bool reach_bound_is_proven() const final {
    return proven_reach_bound().has_value();
  }

 protected:
  /// The area of Σ (called at most once).
  [[nodiscard]] virtual double compute_area() const = 0;
  /// A proven lower bound of ρ (docs/surfaces.md), if the surface has one.
  [[nodiscard]] virtual std::optional<double> proven_reach_bound() const { return std::nullopt; }

 private:
  mutable std::once_flag area_once_, reach_once_;
  mutable double area_ = 0.0, numeric_reach_ = 0.0;
};

}  // namespace isopeel::generators
