#pragma once
/// \file alpha_rule.hpp
/// PEEL's default choice of α, shared by the reconstruction (reference) and the measurement
/// of samples (generators), which cannot see each other.

namespace isopeel::verify {

/// The default α of PEEL is this factor times the largest nearest-neighbour distance of P:
/// the paper's experiments (§5, "Extensions and experiments") "chose the α to be a factor
/// (six times) of the largest nearest neighbor distance among the given points". Not to be
/// confused with the 6 of Theorem 3's lower bound 6ερ < α, a statement about ε, not a rule.
inline constexpr double kDefaultAlphaFactor = 6.0;

}  // namespace isopeel::verify
