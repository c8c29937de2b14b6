#pragma once
/// \file figure_one.hpp
/// Figure 1 of the paper, rebuilt by hand, shared by the compatibility and validation tests:
/// tets σ = abcd and τ = bcde share the triangle bcd (a..e = 0..4). e2 = ab and e4 = ac are
/// edges of σ only (they share a), e1 = bc and e3 = de are opposite edges of τ.

#include <isopeel/reference/peel_sequence.hpp>

namespace isopeel::reference::figure_one {

inline constexpr Tetrahedron kSigma{0, 1, 2, 3};
inline constexpr Tetrahedron kTau{1, 2, 3, 4};
inline constexpr Edge kE1{1, 2};
inline constexpr Edge kE2{0, 1};
inline constexpr Edge kE3{3, 4};
inline constexpr Edge kE4{0, 2};

}  // namespace isopeel::reference::figure_one
