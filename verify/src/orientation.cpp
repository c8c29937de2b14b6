/// \file orientation.cpp
/// orient_consistently() from the double-cover sheets computed by the topology pass.

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <utility>

#include <isopeel/verify/orientation.hpp>

#include "complex_analysis.hpp"

namespace isopeel::verify {

OrientedComplex orient_consistently(const TriangleComplex& complex) {
  const detail::ComplexAnalysis a = detail::analyse(complex, /*with_face_data=*/true);
  const std::size_t face_count = complex.triangles.size();
  OrientedComplex out;
  out.complex = complex;
  out.flipped.assign(face_count, false);
  out.left_as_is.assign(face_count, false);

  auto orientable_manifold = [&](std::uint32_t component) {
    const ComponentTopology& c = a.report.per_component[component];
    return c.manifold && c.orientable;
  };
  for (std::size_t f = 0; f < face_count; ++f) {
    if (a.face_status[f] != detail::FaceStatus::Kept) continue;
    if (!orientable_manifold(a.face_component[f])) {
      out.left_as_is[f] = true;
      continue;
    }
    out.flipped[f] = a.opposite_to_seed[f];
  }
  // Duplicates follow the face they repeat: same cyclic order as the (possibly reversed)
  // original.
  auto same_cyclic_order = [](const Triangle& x, const Triangle& y) {
    for (int r = 0; r < 3; ++r) {
      if (x[0] == y[r] && x[1] == y[(r + 1) % 3]) return true;
    }
    return false;
  };
  for (std::size_t f = 0; f < face_count; ++f) {
    switch (a.face_status[f]) {
      case detail::FaceStatus::Kept:
        break;
      case detail::FaceStatus::Degenerate:
        out.left_as_is[f] = true;
        break;
      case detail::FaceStatus::Duplicate: {
        const std::uint32_t original = a.duplicate_of[f];
        if (out.left_as_is[original]) {
          out.left_as_is[f] = true;
          break;
        }
        const bool same = same_cyclic_order(complex.triangles[f], complex.triangles[original]);
        out.flipped[f] = same ? out.flipped[original] : !out.flipped[original];
        break;
      }
    }
  }
  for (std::size_t f = 0; f < face_count; ++f) {
    if (out.flipped[f]) {
      std::swap(out.complex.triangles[f][1], out.complex.triangles[f][2]);
      ++out.flipped_faces;
    }
    if (out.left_as_is[f]) ++out.faces_left_as_is;
  }
  out.all_oriented = out.faces_left_as_is == 0;
  out.report = a.report;
  return out;
}

bool is_coherently_oriented(const TriangleComplex& complex) {
  // Directed edges (a, b) of all non-degenerate faces, sorted: coherent iff no directed edge
  // appears twice among edges in exactly two faces.
  struct Directed {
    VertexId lo, hi;
    bool forward;  // runs lo → hi
    bool operator<(const Directed& y) const {
      return std::tie(lo, hi, forward) < std::tie(y.lo, y.hi, y.forward);
    }
  };
  std::vector<Directed> edges;
  edges.reserve(3 * complex.triangles.size());
  for (const Triangle& t : complex.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    for (int c = 0; c < 3; ++c) {
      const VertexId u = t[c], w = t[(c + 1) % 3];
      edges.push_back({std::min(u, w), std::max(u, w), u < w});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i == 2 && edges[i].forward == edges[i + 1].forward) return false;
    i = j;
  }
  return true;
}

}  // namespace isopeel::verify
