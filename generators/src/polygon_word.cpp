/// \file polygon_word.cpp
#include <numeric>

#include <isopeel/core/errors.hpp>
#include <isopeel/generators/polygon_word.hpp>

namespace isopeel::generators {

namespace {
std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}
}  // namespace

verify::TriangleComplex glue_polygon(const std::vector<WordLetter>& word,
                                     std::size_t subdivisions) {
  const std::size_t m = subdivisions;
  const std::size_t sides = word.size();
  if (m < 3) throw InputError("glue_polygon: need at least 3 subdivisions per side");
  if (sides < 2) throw InputError("glue_polygon: need at least 2 sides");
  const std::size_t n = sides * m;  // polygon ring vertices
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  // Ring vertex at segment s ∈ [0, m] of side e (s = m is the next corner).
  const auto ring = [&](std::size_t e, std::size_t s) { return (e * m + s) % n; };
  for (std::size_t e1 = 0; e1 < sides; ++e1) {
    for (std::size_t e2 = e1 + 1; e2 < sides; ++e2) {
      if (word[e1].letter != word[e2].letter) continue;
      for (std::size_t s = 0; s <= m; ++s) {
        // Parameter along the letter of the point at segment s of side e1, then the segment
        // of side e2 at the same parameter.
        const std::size_t t = word[e1].inverse ? m - s : s;
        const std::size_t s2 = word[e2].inverse ? m - t : t;
        const auto a = find_root(parent, ring(e1, s)), b = find_root(parent, ring(e2, s2));
        if (a != b) parent[a] = b;
      }
    }
  }
  std::vector<std::int64_t> id(n, -1);
  verify::VertexId next = 0;
  std::vector<verify::VertexId> outer(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto r = find_root(parent, k);
    if (id[r] < 0) id[r] = next++;
    outer[k] = static_cast<verify::VertexId>(id[r]);
  }
  std::vector<verify::VertexId> inner(n);
  for (std::size_t k = 0; k < n; ++k) inner[k] = next++;
  const verify::VertexId centre = next++;
  verify::TriangleComplex complex;
  complex.vertex_count = next;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    complex.triangles.push_back({outer[k], outer[k1], inner[k1]});
    complex.triangles.push_back({outer[k], inner[k1], inner[k]});
    complex.triangles.push_back({inner[k], inner[k1], centre});
  }
  return complex;
}

PolygonWordSurface polygon_word_surface(long tori, long crosscaps, long holes,
                                        std::size_t subdivisions, std::size_t rotation) {
  if (tori < 0 || crosscaps < 0 || holes < 0) {
    throw InputError("polygon_word_surface: counts must be non-negative");
  }
  std::vector<WordLetter> word;
  int letter = 0;
  for (long i = 0; i < tori; ++i, letter += 2) {
    word.insert(word.end(),
                {{letter, false}, {letter + 1, false}, {letter, true}, {letter + 1, true}});
  }
  for (long i = 0; i < crosscaps; ++i, ++letter) {
    word.insert(word.end(), {{letter, false}, {letter, false}});
  }
  for (long i = 0; i < holes; ++i, letter += 2) {
    word.insert(word.end(), {{letter, false}, {letter + 1, false}, {letter, true}});
  }
  if (word.empty()) word = {{0, false}, {0, true}};  // the sphere
  std::vector<WordLetter> rotated(word.size());
  for (std::size_t i = 0; i < word.size(); ++i) rotated[i] = word[(i + rotation) % word.size()];

  PolygonWordSurface s;
  for (const auto& w : rotated) {
    if (!s.word.empty()) s.word += ' ';
    s.word += static_cast<char>('a' + w.letter % 26);
    if (w.letter >= 26) s.word += std::to_string(w.letter / 26);
    if (w.inverse) s.word += '\'';
  }
  s.complex = glue_polygon(rotated, subdivisions);
  const bool orientable = crosscaps == 0;
  s.truth = connected_surface_truth(orientable, orientable ? tori : 2 * tori + crosscaps, holes);
  return s;
}

std::ostream& operator<<(std::ostream& out, const PolygonWordSurface& surface) {
  return out << "polygon word \"" << surface.word << "\" (" << surface.truth.classification
             << ", chi " << surface.truth.euler_characteristic << ", "
             << surface.complex.triangles.size() << " triangles)";
}

}  // namespace isopeel::generators
