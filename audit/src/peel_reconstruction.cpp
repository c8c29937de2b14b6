#include <utility>

#include <isopeel/audit/peel_reconstruction.hpp>
#include <isopeel/reference/reconstruction.hpp>

namespace isopeel::audit {

verify::TriangleComplex peel_reconstruction(const std::vector<Point3>& points) {
  reference::ReconstructionOptions options;
  options.alpha_complex.source = "peel input";
  options.peel.order = reference::PeelOrder::TopDown;
  options.peel.record_sequence = false;
  return reference::reconstruct_with_peel(points, options).output();
}

}  // namespace isopeel::audit
