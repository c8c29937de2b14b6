/// \file classification.cpp
/// Names of compact surfaces from (orientability, genus or crosscaps, boundary circles).

#include <stdexcept>
#include <string>

#include <isopeel/verify/classification.hpp>

namespace isopeel::verify {
namespace {

std::string count_of(long n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

std::string with_holes(std::string base, long holes) {
  if (holes == 0) return base;
  return base + " with " + count_of(holes, "hole", "holes");
}

}  // namespace

std::string surface_name(bool orientable, long genus_or_crosscaps, long boundary_loops) {
  const long b = boundary_loops;
  if (b < 0 || genus_or_crosscaps < 0 || (!orientable && genus_or_crosscaps == 0)) {
    throw std::invalid_argument(
        "surface_name: no surface has " + std::string(orientable ? "genus " : "crosscaps ") +
        std::to_string(genus_or_crosscaps) + " and " + std::to_string(b) + " boundary loops");
  }
  if (orientable) {
    const long g = genus_or_crosscaps;
    if (g == 0) {
      switch (b) {
        case 0:
          return "sphere";
        case 1:
          return "disk";
        case 2:
          return "annulus";
        case 3:
          return "pair of pants";
        default:
          return with_holes("sphere", b);
      }
    }
    if (g == 1) {
      if (b == 0) return "torus";
      if (b == 1) return "punctured torus";
      return with_holes("torus", b);
    }
    return with_holes("genus-" + std::to_string(g) + " surface", b);
  }
  const long k = genus_or_crosscaps;
  if (k == 1 && b == 0) return "projective plane";
  if (k == 1 && b == 1) return "Möbius band";
  if (k == 2 && b == 0) return "Klein bottle";
  if (k == 2 && b == 1) return "Klein bottle minus a disk";
  std::string name = "non-orientable surface with " + count_of(k, "crosscap", "crosscaps");
  if (b > 0) name += " and " + count_of(b, "hole", "holes");
  return name;
}

}  // namespace isopeel::verify
