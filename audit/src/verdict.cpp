#include <isopeel/audit/verdict.hpp>
#include <isopeel/core/errors.hpp>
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

}  // namespace isopeel::audit
