#pragma once
/// \file dihedral_angle.hpp
/// The interior dihedral angle of a tetrahedron at an edge (paper §3.3: the angles of a
/// 2-2-flat tetrahedron are π − O(ε) at two opposite edges and O(ε) at the other four).

#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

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
