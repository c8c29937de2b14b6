#pragma once
/// \file implicit_surface.hpp
/// A closed surface Σ = {x : F(x) = 0} with ∇F ≠ 0 on Σ (F < 0 inside). Used where one chart
/// is impractical (genus g ≥ 2). Triangulated by marching tetrahedra on the Freudenthal
/// (Kuhn) subdivision of a cubic grid — six tetrahedra per cube, consistent across cubes, so
/// the result is a closed 2-manifold whenever no grid node has F = 0 (zeros count as
/// positive) — with each vertex then moved onto Σ by Newton steps along ∇F.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::verify {
class PointGrid;
}  // namespace isopeel::verify

namespace isopeel::generators {

struct ImplicitDefinition {
  std::string name;
  verify::SurfaceTruth truth;
  std::function<double(const Point3&)> function;  ///< F, C² near Σ
  std::array<Point3, 2> box;                      ///< contains Σ strictly inside
  std::size_t sampling_resolution = 72;           ///< grid of the sampling mesh
};

class ImplicitSurface final : public CachedSurface {
 public:
  /// Builds the sampling mesh (marching tetrahedra at `sampling_resolution`): O(res³).
  explicit ImplicitSurface(ImplicitDefinition definition);

  [[nodiscard]] std::string name() const override { return def_.name; }
  [[nodiscard]] verify::SurfaceTruth truth() const override { return def_.truth; }
  /// From the nearest sampling-mesh vertex: y ← P(y + T_y(q − y)) with T_y the projection on
  /// the tangent plane and P the Newton projection onto F = 0 (project()), until the step is
  /// < 1e-13, at most 60 times.
  [[nodiscard]] ClosestPoint closest_point(const Point3& query) const override;
  /// Marching tetrahedra with `resolution` cubes along the longest side of the box.
  [[nodiscard]] verify::TriangleMesh reference_mesh(std::size_t resolution) const override;
  /// A point of the sampling mesh drawn by area, then projected onto Σ: area-uniform up to
  /// the O(h²) distortion of that projection (h the sampling-mesh spacing).
  [[nodiscard]] SurfacePoint random_point(Engine& engine) const override;
  [[nodiscard]] std::array<Point3, 2> bounding_box() const override { return def_.box; }

  [[nodiscard]] double value(const Point3& x) const { return def_.function(x); }
  [[nodiscard]] Point3 gradient(const Point3& x) const;
  /// Newton steps x ← x − F ∇F / |∇F|² (at most 8, until |F| < 1e-14 |∇F|).
  [[nodiscard]] Point3 project(Point3 x) const;

 protected:
  /// Area of reference_mesh(2 × sampling_resolution) (error O(h²)). The reach bound is
  /// numerical: no proven bound for implicit surfaces.
  [[nodiscard]] double compute_area() const override;

 private:
  ImplicitDefinition def_;
  verify::TriangleMesh sampling_mesh_;
  std::vector<double> cumulative_area_;
  std::shared_ptr<const verify::PointGrid> vertex_grid_;
};

}  // namespace isopeel::generators
