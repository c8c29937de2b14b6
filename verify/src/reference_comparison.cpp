/// \file reference_comparison.cpp
/// One pass of feet for the distances and the certificate.

#include <limits>
#include <string>
#include <vector>

#include <isopeel/verify/reference_comparison.hpp>

namespace isopeel::verify {

ReferenceComparison compare_to_reference(const TriangleMesh& mesh, const ReferenceSurface& surface,
                                         const IsotopyCertificateOptions& options) {
  ReferenceComparison result;
  result.reach = surface.reach_lower_bound();
  if (mesh.complex.triangles.empty()) {
    result.from_reference.lower = result.from_reference.upper =
        std::numeric_limits<double>::infinity();
    result.certificate = certify_isotopy(mesh, surface, options);
    return result;
  }
  const std::vector<SurfaceFoot> feet = vertex_feet(mesh, surface);
  const TriangleMesh net = surface.reference_mesh(options.net_resolution);  // built once
  result.to_reference = distance_to_surface(mesh, surface, feet, options.distance);
  result.from_reference = distance_from_surface(surface, mesh, net);
  result.certificate = certify_isotopy(mesh, surface, feet, result.to_reference, net, options);
  return result;
}

namespace {

nlohmann::json bound_json(const DistanceBound& bound, double reach) {
  nlohmann::json j = to_json(bound);
  j["upper_over_reach"] = bound.upper / reach;
  return j;
}

}  // namespace

void add_to_json(nlohmann::json& report, const ReferenceComparison& comparison) {
  const double reach = comparison.reach;
  report["hausdorff_to_reference"] = bound_json(comparison.to_reference, reach);
  report["hausdorff_from_reference"] = bound_json(comparison.from_reference, reach);
  report["isotopy_certificate"] = to_string(comparison.certificate.status);
  report["isotopy_failure"] = comparison.certificate.failure;
  report["isotopy_certificate_details"] = to_json(comparison.certificate);
}

const std::vector<std::string>& reference_comparison_keys() {
  static const std::vector<std::string> keys{"hausdorff_to_reference", "hausdorff_from_reference",
                                             "isotopy_certificate", "isotopy_failure",
                                             "isotopy_certificate_details"};
  return keys;
}

}  // namespace isopeel::verify
