#include <isopeel/audit/peel_reconstruction.hpp>
#include <utility>

#include <isopeel/reference/alpha_complex.hpp>
#include <isopeel/reference/peel.hpp>

namespace isopeel::audit {

verify::TriangleComplex peel_reconstruction(const std::vector<Point3>& points) {
  reference::AlphaComplexOptions alpha_options;
  alpha_options.source = "peel input";
  auto k = reference::alpha_complex(points, alpha_options);
  reference::PeelOptions peel_options;
  peel_options.order = reference::PeelOrder::TopDown;
  peel_options.record_sequence = false;
  auto result = reference::peel(std::move(k.complex), peel_options, points);
  return std::move(result.surface);
}

}  // namespace isopeel::audit
