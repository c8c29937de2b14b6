#pragma once
/// \file polygon_word.hpp
/// Combinatorial surfaces from glued polygon words (classification theorem): a polygon whose
/// sides are labelled by letters; a letter used twice is glued (x … x⁻¹ preserving, x … x
/// reversing orientation), a letter used once is a boundary side. The normal form
/// [a₁,b₁]⋯[a_g,b_g] c₁c₁⋯c_kc_k d₁e₁d₁⁻¹⋯d_he_hd_h⁻¹ gives the connected sum of g tori and
/// k crosscaps with h holes (each d e d⁻¹ is a tube ending in the boundary circle e).

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

/// One side of the polygon: a letter and whether it is read inverted.
struct WordLetter {
  int letter = 0;
  bool inverse = false;
};

/// A triangulated glued polygon with its known truth.
struct PolygonWordSurface {
  std::string word;  ///< e.g. "a b a' b' d e d'" (' = inverse)
  verify::TriangleComplex complex;
  verify::SurfaceTruth truth;
};

/// Triangulates the polygon `word` with `subdivisions` segments per side (≥ 3, so that the
/// identifications leave a simplicial complex), a second ring of polygon vertices inside and
/// a centre vertex, then identifies the vertices of glued sides. \pre every letter occurs
/// once or twice. Complexity: O(|word| · subdivisions).
[[nodiscard]] verify::TriangleComplex glue_polygon(const std::vector<WordLetter>& word,
                                                   std::size_t subdivisions);

/// The normal-form word of the connected sum of `tori` tori and `crosscaps` crosscaps with
/// `holes` holes (the sphere "a a'" when all are 0), rotated cyclically by `rotation` sides
/// (the same surface), triangulated by glue_polygon, with its truth: orientable iff
/// crosscaps = 0, genus = tori, otherwise crosscaps 2·tori + crosscaps (a torus summand is
/// two crosscaps in the presence of one); b = holes; χ from the classification.
/// \throws InputError for negative counts or subdivisions < 3.
[[nodiscard]] PolygonWordSurface polygon_word_surface(long tori, long crosscaps, long holes,
                                                      std::size_t subdivisions,
                                                      std::size_t rotation = 0);

std::ostream& operator<<(std::ostream& out, const PolygonWordSurface& surface);

}  // namespace isopeel::generators
