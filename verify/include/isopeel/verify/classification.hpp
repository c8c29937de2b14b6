#pragma once
/// \file classification.hpp
/// Names of compact surfaces, from the classification theorem: a connected compact surface
/// is determined up to homeomorphism by orientability, its genus g (orientable) or number of
/// crosscaps k (non-orientable), and its number b of boundary circles.

#include <string>

namespace isopeel::verify {

/// The common name of the connected compact surface with the given invariants.
/// Orientable (genus g): g = 0 → "sphere", "disk", "annulus", "pair of pants", then
/// "sphere with b holes"; g = 1 → "torus", "punctured torus", then "torus with b holes";
/// g ≥ 2 → "genus-g surface", then "genus-g surface with b hole(s)".
/// Non-orientable (k crosscaps): k = 1 → "projective plane", "Möbius band"; k = 2 → "Klein
/// bottle", "Klein bottle minus a disk"; otherwise "non-orientable surface with k crosscap(s)"
/// followed by " and b hole(s)" when b > 0.
/// Example: surface_name(true, 0, 1) == "disk"; surface_name(false, 1, 1) == "Möbius band".
/// \pre genus_or_crosscaps ≥ 0 (≥ 1 when non-orientable) and boundary_loops ≥ 0; otherwise
/// throws std::invalid_argument. Complexity: O(1).
[[nodiscard]] std::string surface_name(bool orientable, long genus_or_crosscaps,
                                       long boundary_loops);

}  // namespace isopeel::verify
