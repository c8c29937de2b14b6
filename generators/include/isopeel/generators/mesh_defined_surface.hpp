#pragma once
/// \file mesh_defined_surface.hpp
/// A user's triangle mesh as a generator surface (spec "mesh:PATH"): sampled by area, its
/// truth computed by verify on the mesh itself, Σ for the checkers the mesh
/// (verify::MeshSurface). What `isopeel audit --mesh REF_MESH` samples.

#include <memory>
#include <string>
#include <vector>

#include <isopeel/generators/surface.hpp>
#include <isopeel/verify/mesh_surface.hpp>

namespace isopeel::generators {

class MeshDefinedSurface final : public Surface {
 public:
  /// Reads `path` (any format verify reads, exactly coincident vertices merged).
  /// \throws InputError naming the file if it cannot be read or is not a manifold mesh
  /// without degenerate triangles (verify::MeshSurface).
  explicit MeshDefinedSurface(const std::string& path);

  [[nodiscard]] std::string name() const override { return "mesh:" + path_; }
  /// From the mesh: verify::topology (components, χ, boundary loops, orientability, genus or
  /// crosscaps, classification) and verify::boundary_invariants — "by construction" here
  /// means: the user's mesh is the ground truth.
  [[nodiscard]] verify::SurfaceTruth truth() const override { return truth_; }
  [[nodiscard]] ClosestPoint closest_point(const Point3& query) const override {
    return surface_.closest_point(query);
  }
  [[nodiscard]] double area() const override { return surface_.area(); }
  /// verify::MeshSurface's: half of estimate_mesh_reach, never proven.
  [[nodiscard]] double reach_lower_bound() const override { return surface_.reach_lower_bound(); }
  [[nodiscard]] bool reach_bound_is_proven() const override { return false; }
  [[nodiscard]] verify::TriangleMesh reference_mesh(std::size_t /*resolution*/) const override {
    return surface_.mesh();
  }
  [[nodiscard]] bool reference_mesh_is_surface() const override { return true; }
  /// A triangle drawn with probability proportional to its area (binary search in the
  /// cumulative areas), then a uniform point in it (the square-root rule). Exactly uniform.
  [[nodiscard]] SurfacePoint random_point(Engine& engine) const override;
  [[nodiscard]] std::array<Point3, 2> bounding_box() const override { return box_; }

 private:
  std::string path_;
  verify::MeshSurface surface_;
  verify::SurfaceTruth truth_;
  std::vector<double> cumulative_area_;
  std::array<Point3, 2> box_{};
};

}  // namespace isopeel::generators
