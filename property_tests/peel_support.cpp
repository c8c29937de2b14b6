#include "peel_support.hpp"
#include <algorithm>
#include <array>

#include <isopeel/reference/sequence_io.hpp>

namespace isopeel::property_tests {

namespace {

struct DenseKind {
  const char* spec;
  std::size_t min_points;  ///< smallest count whose default α is in the window (measured)
  bool closed;
};

// Kinds simplest first. The minimum counts were measured with `isopeel sample SPEC -n N`
// and `isopeel conditions` (release build, seed 1): the smallest N of 3k, 10k, 40k whose
// default α falls in the window. The window's α ≤ ρ/2 is what binds for thin surfaces:
// the Möbius band (width 0.3, ρ bound 0.075) only enters it above ~200k points (width 0.5:
// ~112k), too many for a property drawn many times under sanitizers, so the bands are not
// drawn here (docs/theorem_conditions.md); fixed-seed in-window reconstructions of the Möbius
// band (115k points) and of the sphere with 3 holes run in reference/tests
// (PeelInWindow in peel_reconstruction_test.cpp).
// The flat disk and annulus are not drawn either: their samples are exactly coplanar, which
// alpha_complex() rejects (Del P is 2-dimensional); the cap and the open cylinder are their
// curved counterparts (same topology).
constexpr std::array<DenseKind, 4> kDenseKinds = {{
    {"cap", 10000, false},
    {"cylinder", 40000, false},
    {"sphere", 3000, true},
    {"torus", 40000, true},
}};

}  // namespace

rc::Gen<DenseRecipe> dense_recipe(bool with_boundary, bool closed) {
  std::vector<DenseKind> kinds;
  for (const auto& k : kDenseKinds) {
    if ((k.closed && closed) || (!k.closed && with_boundary)) kinds.push_back(k);
  }
  return rc::gen::map(
      rc::gen::tuple(rc::gen::inRange<std::size_t>(0, kinds.size()), rc::gen::inRange<int>(0, 50),
                     rc::gen::inRange<std::uint64_t>(1, 1u << 20)),
      [kinds](const auto& t) {
        const auto& kind = kinds[std::get<0>(t)];
        DenseRecipe r;
        r.spec = kind.spec;
        r.points =
            kind.min_points + kind.min_points * static_cast<std::size_t>(std::get<1>(t)) / 100;
        r.seed = std::get<2>(t);
        r.closed = kind.closed;
        return r;
      });
}

MeasuredSample measure(const DenseRecipe& recipe) {
  const auto surface = generators::make_surface(recipe.spec);
  generators::SamplerOptions options;
  options.n = recipe.points;
  options.seed = recipe.seed;
  MeasuredSample m;
  m.points = generators::sample(*surface, options).points;
  m.quality = generators::measure_sample(*surface, m.points);
  m.truth = surface->truth();
  return m;
}

reference::PeelSequence as_sequence(const reference::AlphaComplex& k,
                                    std::vector<reference::PeelStep> steps, std::string order) {
  reference::PeelSequence sequence;
  sequence.point_count = k.point_count;
  sequence.alpha = k.alpha;
  sequence.order = std::move(order);
  sequence.steps = std::move(steps);
  return sequence;
}

verify::SimplicialComplex3 alive_simplices(const reference::PeelableComplex& k) {
  verify::SimplicialComplex3 lists;
  lists.vertex_count = k.vertex_count();
  lists.vertices = k.vertices();  // never removed (§2.2)
  for (reference::SimplexId e = 0; e < k.edges().size(); ++e) {
    if (k.edge_alive(e)) lists.edges.push_back(k.edges()[e]);
  }
  for (reference::SimplexId t = 0; t < k.triangles().size(); ++t) {
    if (k.triangle_alive(t)) lists.triangles.push_back(k.triangles()[t]);
  }
  for (reference::SimplexId s = 0; s < k.tetrahedra().size(); ++s) {
    if (k.tetrahedron_alive(s)) lists.tetrahedra.push_back(k.tetrahedra()[s]);
  }
  return lists;
}

}  // namespace isopeel::property_tests
