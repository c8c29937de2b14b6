#pragma once
/// \file surface_truth.hpp
/// The topology a reconstruction must have, known by construction (the generators' surfaces
/// produce it), and the one comparison of a topology report against it.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <isopeel/verify/expectation.hpp>
#include <isopeel/verify/linking_number.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::verify {

/// The topology of a compact surface Σ, known by construction (each catalogue surface's
/// values are derived by hand in docs/surfaces.md), in the vocabulary of TopologyReport.
struct SurfaceTruth {
  long components = 1;
  long euler_characteristic = 2;
  long boundary_loops = 0;
  bool orientable = true;
  std::optional<long> genus;      ///< orientable only: g = (2 − χ − b)/2
  std::optional<long> crosscaps;  ///< non-orientable only: k = 2 − χ − b
  /// surface_name(orientable, g or k, b), e.g. "Möbius band".
  std::string classification;
  /// The knot determinant |Δ(−1)| of each boundary loop, one per loop (compared as a
  /// multiset: the loops of Σ have no order): 1 for an unknot, |k| for the T(2,k) boundary of
  /// a band with an odd number k of half-twists.
  std::vector<long> boundary_knot_determinants{};
  /// The linking number of every pair of boundary loops (indices into the determinants),
  /// signed with the loops oriented as the boundary of an orientation of Σ when Σ is
  /// orientable (is_signed), else |lk|.
  std::vector<LinkingNumber> boundary_linking_numbers{};
  /// Bands with an odd number k of half-twists: the knot type of the single boundary loop,
  /// "unknot" (k = ±1), "trefoil" (k = ±3), else "torus knot T(2,k)".
  std::optional<std::string> boundary_knot;

  friend bool operator==(const SurfaceTruth&, const SurfaceTruth&) = default;
};

/// The truth as JSON with the keys `isopeel verify --json` prints for the whole complex:
/// "components", "euler_characteristic", "boundary_loops", "orientable", "manifold" (always
/// true: every catalogue surface is a 2-manifold), "genus" and "crosscaps" (each only when
/// defined, as verify does), "classification", "boundary_knot_determinants" and
/// "boundary_linking_numbers" (as to_json(const BoundaryInvariants&) writes them), and
/// "boundary_knot" when defined.
[[nodiscard]] nlohmann::json to_json(const SurfaceTruth& truth);

/// Where `report` differs from `truth`: one Mismatch {key, expected, found} per differing
/// invariant, in the order "euler_characteristic", "boundary_loops", "orientable",
/// "manifold" (expected true), "components"; empty when they all agree. These are the
/// invariants of Σ that an isotopy to the reconstruction keeps (Theorems 1 and 3) and that
/// topology() computes; for a connected Σ they determine the genus or the crosscaps (by the
/// classification theorem, g = (2 − χ − b)/2, k = 2 − χ − b), so those are not compared
/// again. Example: a Möbius band's truth against an annulus's report (χ 0, b 2, orientable)
/// gives boundary_loops (1 vs 2) and orientable (false vs true). Complexity: O(1).
[[nodiscard]] std::vector<Mismatch> compare_to_truth(const TopologyReport& report,
                                                     const SurfaceTruth& truth);

}  // namespace isopeel::verify
