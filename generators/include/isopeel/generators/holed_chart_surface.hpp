#pragma once
/// \file holed_chart_surface.hpp
/// Σ = S(D \ E): a chart surface minus the image of an open ellipse E of its parameter
/// rectangle D. Unlike TrimmedSurface (which removes a ball of R³ and so every sheet passing
/// through it) the hole is cut from one sheet only: this is how the Klein bottle's immersion
/// becomes an embedded Klein bottle minus a disk (docs/surfaces.md).

#include <memory>
#include <string>
#include <vector>

#include <isopeel/generators/chart_surface.hpp>

namespace isopeel::verify {
class PointGrid;
}  // namespace isopeel::verify

namespace isopeel::generators {

/// The open ellipse ((u − u_c)/a_u)² + ((v − v_c)/a_v)² < 1 of the parameter plane.
struct ParameterEllipse {
  double center_u = 0.0, center_v = 0.0;
  double semi_u = 0.0, semi_v = 0.0;
  /// ((u − u_c)/a_u)² + ((v − v_c)/a_v)² − 1: negative inside (removed), zero on the rim.
  [[nodiscard]] double level(const ChartParameters& p) const;
  /// The rim point at angle θ: (u_c + a_u cos θ, v_c + a_v sin θ).
  [[nodiscard]] ChartParameters rim(double theta) const;
};

struct HoledChartDefinition {
  std::string name;
  verify::SurfaceTruth truth;
  std::shared_ptr<const ChartSurface> chart;
  /// \pre the ellipse, grown by its own semi-axes on each side (the refined band of the
  /// reference mesh), lies inside the open parameter rectangle.
  ParameterEllipse hole;
};

/// See file comment. The reach bound is numerical (half estimate_reach).
class HoledChartSurface final : public CachedSurface {
 public:
  /// Precomputes the closest-point guesses (a 192×96 parameter grid
  /// outside the hole plus 256 rim points): O(1), ~10⁵ evaluations.
  explicit HoledChartSurface(HoledChartDefinition definition);

  [[nodiscard]] std::string name() const override { return def_.name; }
  [[nodiscard]] verify::SurfaceTruth truth() const override { return def_.truth; }
  /// Descent on the chart from the nearest guess outside the hole; when it ends inside the
  /// hole, the nearest rim point (256 rim samples, then Newton on the rim angle) with
  /// on_boundary set.
  [[nodiscard]] ClosestPoint closest_point(const Point3& query) const override;
  /// The chart's grid on `resolution` uniform columns and resolution/2 uniform rows, with the
  /// lines inside the band of twice the hole's semi-axes replaced by resolution/2 lines each
  /// way (mirrored rows on a twisted chart), clipped along the ellipse: cut vertices at the
  /// exact parameter crossing of each cut edge, so the boundary loop lies on S(∂E).
  /// \pre resolution ≥ 8.
  [[nodiscard]] verify::TriangleMesh reference_mesh(std::size_t resolution) const override;
  /// The chart's samples with parameters outside the hole (exactly area-uniform).
  [[nodiscard]] SurfacePoint random_point(Engine& engine) const override;
  [[nodiscard]] std::array<Point3, 2> bounding_box() const override {
    return def_.chart->bounding_box();
  }

  [[nodiscard]] const ChartSurface& chart() const { return *def_.chart; }
  [[nodiscard]] const ParameterEllipse& hole() const { return def_.hole; }

 protected:
  /// The chart's area minus the hole's: 4-point Gauss-Legendre on 16 radial × 64 angular
  /// cells of the ellipse in polar coordinates (area element × a_u a_v r).
  [[nodiscard]] double compute_area() const override;

 private:
  [[nodiscard]] double rim_angle(const Point3& query) const;

  HoledChartDefinition def_;
  std::vector<ChartParameters> guess_parameters_;
  std::shared_ptr<const verify::PointGrid> guess_grid_;
};

}  // namespace isopeel::generators
