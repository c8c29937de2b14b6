#pragma once
/// \file trimmed_surface.hpp
/// Σ = (base surface) minus open balls: each ball B(c, r) centred on the base surface cuts a
/// hole whose boundary circle is base ∩ ∂B. Spheres, tori and genus-g surfaces with holes
/// are trimmed surfaces.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

/// An open ball removed from the base surface.
struct Hole {
  Point3 center{};
  double radius = 0.0;
};

struct TrimmedDefinition {
  std::string name;
  verify::SurfaceTruth truth;
  std::shared_ptr<const Surface> base;
  std::vector<Hole> holes;  ///< pairwise disjoint, each cutting a disk from the base
  std::optional<double> proven_reach_bound;
  std::optional<double> exact_area;  ///< a closed form; otherwise the area of a fine mesh
};

/// See file comment. \pre the holes are disjoint and each meets the base in one disk.
class TrimmedSurface final : public CachedSurface {
 public:
  explicit TrimmedSurface(TrimmedDefinition definition);

  [[nodiscard]] std::string name() const override { return def_.name; }
  [[nodiscard]] verify::SurfaceTruth truth() const override { return def_.truth; }
  /// The base's closest point; when it falls in a hole, the nearest point of that hole's
  /// boundary circle (12 alternating projections onto the base and the sphere ∂B, then a
  /// tangent walk along the circle: at most 40 steps, until a step is < 1e-13).
  [[nodiscard]] ClosestPoint closest_point(const Point3& query) const override;
  /// The base's reference mesh clipped by each ball: triangles inside are dropped, triangles
  /// across the sphere are split at points of the boundary circle shared by both sides of
  /// each cut edge (so the cut has no duplicated vertices).
  [[nodiscard]] verify::TriangleMesh reference_mesh(std::size_t resolution) const override;
  /// Base points, rejected inside a hole: exactly area-uniform when the base's are.
  [[nodiscard]] SurfacePoint random_point(Engine& engine) const override;
  [[nodiscard]] std::array<Point3, 2> bounding_box() const override {
    return def_.base->bounding_box();
  }
  [[nodiscard]] const std::vector<Hole>& holes() const { return def_.holes; }

 protected:
  /// exact_area when given, else the area of reference_mesh(384) (error O(h²)).
  [[nodiscard]] double compute_area() const override;
  [[nodiscard]] std::optional<double> proven_reach_bound() const override {
    return def_.proven_reach_bound;
  }

 private:
  [[nodiscard]] Point3 onto_circle(Point3 x, const Hole& hole) const;

  TrimmedDefinition def_;
};

}  // namespace isopeel::generators
