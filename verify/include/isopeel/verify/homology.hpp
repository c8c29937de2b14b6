#pragma once
/// \file homology.hpp
/// Betti numbers over Z/2 of a simplicial complex of dimension ≤ 3, to check that each peel
/// keeps the homotopy type (paper §2.2: peeling removes a tetrahedron with two of its
/// triangles and their common edge, an elementary collapse pair sequence).

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// Betti numbers b_k = dim H_k(K; Z/2).
struct Betti {
  long b0 = 0;
  long b1 = 0;
  long b2 = 0;
  long b3 = 0;
  friend bool operator==(const Betti&, const Betti&) = default;
};

/// The Z/2 Betti numbers of `k`: with n_k the number of k-simplices and r_k the rank over
/// Z/2 of the boundary matrix ∂_k (k-simplices → (k−1)-simplices), b_k = n_k − r_k − r_{k+1}
/// (r_0 = r_4 = 0), n_0 = |k.vertices|. Ranks by the standard column reduction with a low-pivot
/// lookup, columns as sorted index lists added mod 2, ∂_3 reduced first and the columns of ∂_2
/// (then ∂_1) that are pivots of the higher matrix skipped (they reduce to zero: "clearing").
/// Examples: a point (1,0,0,0); a tetrahedron with its faces (1,0,0,0); its boundary (1,0,1,0);
/// a torus (1,2,1,0); the projective plane (1,1,1,0) — over Z/2, where H_1 = Z/2 is seen.
/// \pre `k` is a complex (complex.hpp), e.g. made by closure().
/// \throws InputError if a tuple is unsorted or out of range, a simplex is listed twice, or
/// a face of a listed simplex is not listed (not a complex). Complexity: O(n log n) set-up plus the
/// reduction, O(n³) in the worst case and near-linear on the complexes of reconstruction.
[[nodiscard]] Betti betti_numbers_mod2(const SimplicialComplex3& k);

}  // namespace isopeel::verify
