#pragma once
/// \file dihedral_angle.hpp
/// The interior dihedral angle of a tetrahedron at an edge (paper §3.3: the angles of a
/// 2-2-flat tetrahedron are π − O(ε) at two opposite edges and O(ε) at the other four).

#include <numbers>

#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// θ, the one angle that makes the paper's O(ε) concrete, for both flatness (flatness.hpp:
/// a dihedral angle is *large* iff ≥ π − θ, *small* iff ≤ θ) and top-down peeling (peel.hpp,
/// flatness.hpp: a peel is top-down iff its dihedral angle is large). θ = π/6 (30°).
///
/// Why this value. Proposition 6 (§3.3): for α = O(ε)ρ every tetrahedron of C_α(P) is
/// 2-2-flat, i.e. its dihedral angles are π − O(ε) at two opposite edges and O(ε) at the
/// other four; a peel is top-down when its edge subtends π − O(ε). The paper gives no
/// constant, so any fixed θ is correct for ε small enough that the O(ε) terms are < θ: then
/// "≥ π − θ" holds exactly at the two diagonals of a 2-2-flat tet (and at the three edges
/// of the inner vertex of a 1-3-flat one). The value must stay below acos(1/3) ≈ 70.5° so
/// that a regular tetrahedron (all six angles 70.5°) is neither flat nor peeled top-down,
/// and below π/2 so that no angle is both large and small. 30° lies well inside both bounds, leaves
/// the slivers of C_α(P) in Theorem 3's window (flat angles within a few degrees of 0 and π,
/// docs/sequences.md) clear of it, and admits O(ε) terms up to 30° at practical densities. PEEL
/// reports the smallest dihedral angle at which it peeled (PeelResult::smallest_peel_dihedral), so
/// how close a run came to the threshold is visible.
inline constexpr double kFlatAngleThreshold = std::numbers::pi / 6.0;

/// Whether a peel at an edge of dihedral angle `dihedral` is top-down (§3.3): the angle is
/// large, ≥ π − kFlatAngleThreshold (150°). Example: a regular tetrahedron's 70.5° is not.
[[nodiscard]] constexpr bool is_top_down(double dihedral) {
  return dihedral >= std::numbers::pi - kFlatAngleThreshold;
}

/// Interior dihedral angle, in radians in [0, π], of tetrahedron abcd at its edge ab: the
/// angle between the half-planes bounded by line ab through c and through d. Computed in
/// double precision as atan2(|u × v|, u · v), u and v the components of c − a and d − a
/// orthogonal to b − a (accurate near 0 and near π, where acos is not).
/// Examples: regular tetrahedron → acos(1/3) ≈ 1.2310 at every edge; a, b, c, d coplanar with
/// c and d on opposite sides of ab → π, on the same side → 0.
/// \pre a ≠ b. A degenerate input (c or d on line ab) gives 0. Complexity: O(1).
[[nodiscard]] double dihedral_angle(const Point3& a, const Point3& b, const Point3& c,
                                    const Point3& d);

}  // namespace isopeel::reference
