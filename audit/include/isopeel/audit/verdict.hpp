#pragma once
/// \file verdict.hpp
/// Judging a reconstruction against the truth of the surface it was sampled from.

#include <string>

#include <nlohmann/json.hpp>

#include <isopeel/audit/case_result.hpp>

namespace isopeel::audit {

/// The five compared invariants read from a JSON object with verify's keys (verify's
/// `to_json(TopologyReport)` or generators' `to_json(SurfaceTruth)`, which share them):
/// "euler_characteristic", "boundary_loops", "orientable", "manifold", "components".
/// \throws InputError when a key is missing or has the wrong type.
[[nodiscard]] TopologySummary summary_of(const nlohmann::json& report);

/// The verdict on a mesh that was produced and read.
struct Verdict {
  Failure failure = Failure::None;  ///< None, NonManifold or WrongTopology
  std::string detail;               ///< "" on a match; else the differing keys, expected vs found
};

/// A match is the exact equality of all five invariants (χ, boundary loops, orientable,
/// manifold, components). A found manifold=false is Failure::NonManifold whatever the counts;
/// any other difference is Failure::WrongTopology. `detail` lists every differing key as
/// "key: expected E, found F" joined with "; ", in the order above (non-manifold adds the
/// counts of non-manifold edges and vertices when `found_report` has them).
[[nodiscard]] Verdict judge(const nlohmann::json& found_report, const TopologySummary& expected);

}  // namespace isopeel::audit
