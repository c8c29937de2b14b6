/// \file surface.cpp
#include <isopeel/generators/reach.hpp>
#include <isopeel/generators/surface.hpp>
#include <isopeel/verify/classification.hpp>

namespace isopeel::generators {

verify::SurfaceTruth connected_surface_truth(bool orientable, long genus_or_crosscaps,
                                             long boundary_loops) {
  verify::SurfaceTruth truth;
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
  const auto b = static_cast<std::size_t>(boundary_loops);
  truth.boundary_knot_determinants.assign(b, 1);
  for (std::size_t i = 0; i < b; ++i) {
    for (std::size_t j = i + 1; j < b; ++j) {
      truth.boundary_linking_numbers.push_back({{i, j}, 0, orientable});
    }
  }
  return truth;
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
