/// \file surface.cpp
#include <isopeel/generators/reach.hpp>
#include <isopeel/generators/surface.hpp>
#include <isopeel/verify/classification.hpp>

namespace isopeel::generators {

SurfaceTruth connected_surface_truth(bool orientable, long genus_or_crosscaps,
                                     long boundary_loops) {
  SurfaceTruth truth;
  truth.components = 1;
  truth.boundary_loops = boundary_loops;
  truth.orientable = orientable;
  if (orientable) {
    truth.genus = genus_or_crosscaps;
    truth.euler_characteristic = 2 - 2 * genus_or_crosscaps - boundary_loops;
  } else {
    truth.crosscaps = genus_or_crosscaps;
    truth.euler_characteristic = 2 - genus_or_crosscaps - boundary_loops;
  }
  truth.classification = verify::surface_name(orientable, genus_or_crosscaps, boundary_loops);
  return truth;
}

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
  if (truth.boundary_linking_number) j["boundary_linking_number"] = *truth.boundary_linking_number;
  if (truth.boundary_knot) j["boundary_knot"] = *truth.boundary_knot;
  return j;
}

double CachedSurface::area() const {
  std::call_once(area_once_, [this] { area_ = compute_area(); });
  return area_;
}

double CachedSurface::reach_lower_bound() const {
  if (const auto proven = proven_reach_bound()) return *proven;
  std::call_once(reach_once_, [this] { numeric_reach_ = 0.5 * estimate_reach(*this); });
  return numeric_reach_;
}

}  // namespace isopeel::generators
