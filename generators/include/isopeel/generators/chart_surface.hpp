#pragma once
/// \file chart_surface.hpp
/// A surface given by one exact parametrisation S(u, v) on a rectangle [u0,u1]×[v0,v1] with
/// identifications of its sides: u periodic (u1 ≡ u0), u twisted-periodic ((u1, v) ≡
/// (u0, v0 + v1 − v), a Möbius seam), v periodic, and collapsed sides (v = v0 or v = v1 map to
/// one point: a pole). Sides that are neither identified nor collapsed form ∂Σ.
/// Disks, caps, annuli, cylinders, twisted bands, spheres, tori and height fields are charts.

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

class PointGrid;

/// How the u sides of the parameter rectangle are identified.
enum class USides { Open, Periodic, Twisted };

/// The parameter rectangle and the identifications of its sides.
struct ChartDomain {
  double u0 = 0.0, u1 = 1.0, v0 = 0.0, v1 = 1.0;
  USides u_sides = USides::Open;
  bool v_periodic = false;
  bool pole_at_v0 = false;  ///< S(u, v0) is one point for every u
  bool pole_at_v1 = false;  ///< S(u, v1) is one point for every u
};

/// A point (u, v) of the parameter rectangle.
struct ChartParameters {
  double u = 0.0, v = 0.0;
};

/// A reference mesh of a chart with the parameters of each vertex (for a vertex on a seam or
/// a pole, those of one of its preimages).
struct ChartMesh {
  ReferenceMesh mesh;
  std::vector<ChartParameters> parameters;
};

/// Everything that defines a chart surface.
struct ChartDefinition {
  std::string name;  ///< canonical spec (Surface::name())
  verify::SurfaceTruth truth;
  ChartDomain domain;
  /// The exact parametrisation; must be C² and respect the identifications of `domain`.
  std::function<Point3(double u, double v)> evaluate;
  /// A proven lower bound of ρ (docs/surfaces.md); empty: numerical (see Surface).
  std::optional<double> proven_reach_bound;
};

/// A surface with one chart (see file comment). Construction evaluates S on a 96×48 grid for
/// the closest-point initial guesses and the area-element bound: O(1) but ~10⁵ evaluations.
class ChartSurface final : public Surface {
 public:
  explicit ChartSurface(ChartDefinition definition);

  [[nodiscard]] std::string name() const override { return def_.name; }
  [[nodiscard]] verify::SurfaceTruth truth() const override { return def_.truth; }
  [[nodiscard]] ClosestPoint closest_point(const Point3& query) const override;
  /// Composite 4-point Gauss-Legendre quadrature of |S_u × S_v| on 64×64 cells (derivatives
  /// by central differences): relative error ≲ 1e-9 on the catalogue charts.
  [[nodiscard]] double area() const override { return area_; }
  [[nodiscard]] double reach_lower_bound() const override;
  [[nodiscard]] bool reach_bound_is_proven() const override {
    return def_.proven_reach_bound.has_value();
  }
  /// `resolution` columns along u, and rows along v in proportion to the lengths of the two
  /// parameter directions (at least 4). Seams and poles share vertices.
  [[nodiscard]] ReferenceMesh reference_mesh(std::size_t resolution) const override;
  /// The grid mesh on the parameter lines u = us[i], v = vs[j], seams and poles sharing
  /// vertices. \pre us and vs increasing, from u0 to u1 and v0 to v1, at least 2 lines each;
  /// for twisted u sides vs symmetric (vs[n − j] = v0 + v1 − vs[j]). Complexity: O(|us|·|vs|).
  [[nodiscard]] ChartMesh grid_mesh(const std::vector<double>& us,
                                    const std::vector<double>& vs) const;
  /// Rejection sampling: (u, v) uniform on the rectangle, accepted with probability
  /// |S_u × S_v| / J with J = 1.05 × the largest area element on a fine grid.
  [[nodiscard]] SurfacePoint random_point(Engine& engine) const override;
  /// The parameters of one random_point draw (same distribution, same engine use).
  [[nodiscard]] ChartParameters random_parameters(Engine& engine) const;
  [[nodiscard]] std::array<Point3, 2> bounding_box() const override { return box_; }

  /// The exact point S(u, v).
  [[nodiscard]] Point3 evaluate(double u, double v) const { return def_.evaluate(u, v); }
  /// Unit normal S_u × S_v / |S_u × S_v| (at a pole: the limit, from a point nudged inward).
  [[nodiscard]] Point3 normal(double u, double v) const;
  [[nodiscard]] const ChartDomain& domain() const { return def_.domain; }
  /// The area element |S_u × S_v| (central differences).
  [[nodiscard]] double area_element(double u, double v) const;
  /// The local minimiser of |S − query|² reached from `start` (the descent of closest_point).
  [[nodiscard]] ChartParameters descend(const Point3& query, ChartParameters start) const;
  /// The ClosestPoint record of the foot S(p) of `query`.
  [[nodiscard]] ClosestPoint foot(const Point3& query, ChartParameters p) const;

 private:
  using Parameters = ChartParameters;
  void derivatives(double u, double v, Point3& su, Point3& sv) const;
  [[nodiscard]] Parameters wrap(Parameters p) const;
  [[nodiscard]] bool on_boundary(const Parameters& p) const;

  ChartDefinition def_;
  double area_ = 0.0;
  double jacobian_bound_ = 0.0;
  std::array<Point3, 2> box_{};
  std::vector<Parameters> guess_parameters_;
  std::shared_ptr<const PointGrid> guess_grid_;
  mutable std::once_flag reach_once_;
  mutable double numeric_reach_ = 0.0;
};

}  // namespace isopeel::generators
