// Builds a Möbius band as raw indexed triangles and asks isopeel::verify for its topology.
// Construction: a strip of `n` quads between two rows of vertices (top i, bottom n + i), the
// last quad glued to the first with top and bottom swapped (one half-twist): V = 2n,
// E = 5n (n rungs, 2n rails, 2n diagonals), F = 2n, so χ = 0, with one boundary loop and
// non-orientable. Exit 0 when the verifier agrees.
#include <iostream>

#include <isopeel/verify/topology.hpp>

int main() {
  using isopeel::verify::VertexId;
  const VertexId n = 8;
  isopeel::verify::TriangleComplex band;
  band.vertex_count = 2 * n;
  for (VertexId i = 0; i < n; ++i) {
    const VertexId top = i, bottom = n + i;
    const bool last = i + 1 == n;
    const VertexId next_top = last ? n : i + 1;  // the twist: top row continues as bottom
    const VertexId next_bottom = last ? 0 : n + i + 1;
    band.triangles.push_back({top, bottom, next_top});
    band.triangles.push_back({bottom, next_bottom, next_top});
  }
  const auto report = isopeel::verify::topology(band);
  std::cout << report.classification << ": chi=" << report.euler_characteristic
            << " boundary_loops=" << report.boundary_loops
            << " orientable=" << report.orientable << '\n';
  const bool ok = report.euler_characteristic == 0 && report.boundary_loops == 1 &&
                  !report.orientable && report.manifold;
  return ok ? 0 : 1;
}
