/// \file surface_truth.cpp
/// SurfaceTruth as JSON, and compare_to_truth().

#include <isopeel/verify/surface_truth.hpp>

namespace isopeel::verify {

nlohmann::json to_json(const SurfaceTruth& truth) {
  nlohmann::json j;
  j["components"] = truth.components;
  j["euler_characteristic"] = truth.euler_characteristic;
  j["boundary_loops"] = truth.boundary_loops;
  j["orientable"] = truth.orientable;
  j["manifold"] = true;
  if (truth.genus) j["genus"] = *truth.genus;
  if (truth.crosscaps) j["crosscaps"] = *truth.crosscaps;
  j["classification"] = truth.classification;
  j["boundary_knot_determinants"] = truth.boundary_knot_determinants;
  nlohmann::json linking = nlohmann::json::array();
  for (const LinkingNumber& l : truth.boundary_linking_numbers) {
    linking.push_back({{"loops", {l.loops[0], l.loops[1]}},
                       {"linking_number", l.linking_number},
                       {"signed", l.is_signed}});
  }
  j["boundary_linking_numbers"] = linking;
  if (truth.boundary_knot) j["boundary_knot"] = *truth.boundary_knot;
  return j;
}

namespace {

template <class T>
void compare(std::vector<Mismatch>& mismatches, const char* key, T expected, T found) {
  if (expected != found) mismatches.push_back({key, expected, found});
}

}  // namespace

std::vector<Mismatch> compare_to_truth(const TopologyReport& report, const SurfaceTruth& truth) {
  std::vector<Mismatch> mismatches;
  compare(mismatches, "euler_characteristic", truth.euler_characteristic,
          report.euler_characteristic);
  compare(mismatches, "boundary_loops", truth.boundary_loops, report.boundary_loops);
  compare(mismatches, "orientable", truth.orientable, report.orientable);
  compare(mismatches, "manifold", true, report.manifold);
  compare(mismatches, "components", truth.components, report.components);
  return mismatches;
}

}  // namespace isopeel::verify
