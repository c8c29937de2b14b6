#pragma once
/// \file gauss_legendre.hpp
/// The 4-point Gauss-Legendre rule on [−1, 1] (internal helper of the area quadratures):
/// exact for polynomials of degree ≤ 7.

namespace isopeel::generators::detail {

inline constexpr double kGaussNodes[4] = {-0.8611363115940526, -0.3399810435848563,
                                          0.3399810435848563, 0.8611363115940526};
inline constexpr double kGaussWeights[4] = {0.3478548451374538, 0.6521451548625461,
                                            0.6521451548625461, 0.3478548451374538};

}  // namespace isopeel::generators::detail
