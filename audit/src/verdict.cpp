#include <algorithm>
#include <string>

#include <isopeel/audit/verdict.hpp>
#include <isopeel/core/errors.hpp>
#include <isopeel/core/number_format.hpp>
#include <isopeel/verify/expectation.hpp>

namespace isopeel::audit {

TopologySummary summary_of(const verify::TopologyReport& report) {
  TopologySummary s;
  s.euler_characteristic = report.euler_characteristic;
  s.boundary_loops = report.boundary_loops;
  s.orientable = report.orientable;
  s.manifold = report.manifold;
  s.components = report.components;
  return s;
}

TopologySummary summary_of(const verify::SurfaceTruth& truth) {
  TopologySummary s;
  s.euler_characteristic = truth.euler_characteristic;
  s.boundary_loops = truth.boundary_loops;
  s.orientable = truth.orientable;
  s.manifold = true;
  s.components = truth.components;
  return s;
}

Verdict judge(const verify::TopologyReport& found, const verify::SurfaceTruth& expected) {
  Verdict v;
  v.detail = verify::to_string(verify::compare_to_truth(found, expected));
  if (v.detail.empty()) return v;
  if (!found.manifold) {
    v.failure = Failure::NonManifold;
    v.detail += " (" + std::to_string(found.non_manifold_edges) + " non-manifold edges, " +
                std::to_string(found.non_manifold_vertices) + " non-manifold vertices)";
  } else {
    v.failure = Failure::WrongTopology;
  }
  return v;
}

Verdict judge(const verify::BoundaryInvariants& found, const verify::SurfaceTruth& expected) {
  Verdict v;
  v.detail = verify::to_string(verify::compare_invariants_to_truth(found, expected));
  if (!v.detail.empty()) v.failure = Failure::WrongIsotopyClass;
  return v;
}

Closeness closeness_of(const verify::ReferenceComparison& comparison, double default_alpha) {
  Closeness c;
  c.to_surface_lower = comparison.to_reference.lower;
  c.to_surface_upper = comparison.to_reference.upper;
  c.from_surface_lower = comparison.from_reference.lower;
  c.from_surface_upper = comparison.from_reference.upper;
  c.default_alpha = default_alpha;
  c.certificate = verify::to_string(comparison.certificate.status);
  if (comparison.certificate.status == verify::CertificateStatus::Certified &&
      !comparison.certificate.reach_proven) {
    c.certificate += " (reach not proven)";
  }
  return c;
}

Verdict judge(const Closeness& closeness, const verify::IsotopyCertificate& certificate) {
  Verdict v;
  const double far = std::max(closeness.to_surface_lower, closeness.from_surface_lower);
  if (closeness.default_alpha > 0.0 && far > closeness.default_alpha) {
    v.failure = Failure::FarFromSurface;
    v.detail = "Hausdorff distance ≥ " + format_significant(far) + " (to Σ ≥ " +
               format_significant(closeness.to_surface_lower) + ", from Σ ≥ " +
               format_significant(closeness.from_surface_lower) +
               ") > default α = " + format_significant(closeness.default_alpha);
    return v;
  }
  if (certificate.status != verify::CertificateStatus::Certified) {
    v.failure = Failure::CertificateFailed;
    v.detail = verify::to_string(certificate.status) + ": " + certificate.failure;
  }
  return v;
}

}  // namespace isopeel::audit
