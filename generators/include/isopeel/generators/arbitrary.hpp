#pragma once
/// \file arbitrary.hpp
/// RapidCheck generators (tests and property tests only: include it from code that links
/// rapidcheck). Properties generate *recipes*, not raw points, so that a failing case shrinks
/// to the simplest surface and the fewest points that still fail, and prints as a recipe.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>

#include <rapidcheck.h>

#include <isopeel/generators/catalog.hpp>
#include <isopeel/generators/polygon_word.hpp>
#include <isopeel/generators/sampler.hpp>

namespace isopeel::generators {

/// The kinds a recipe draws from, simplest first (shrinking moves towards index 0).
inline constexpr std::array<const char*, 9> kRecipeKinds = {
    "disk",         "annulus",     "cap",         "cylinder",        "band",
    "sphere-holes", "torus-holes", "genus-holes", "klein-minus-disk"};

/// A surface of the catalogue and how to sample it.
struct SurfaceRecipe {
  std::string kind = "disk";  ///< one of kRecipeKinds
  long genus = 2;             ///< genus-holes: 2 or 3
  long holes = 1;             ///< sphere-holes 1..4, torus-holes 1..3, genus-holes 0..2
  long twists = 1;            ///< band: half-twists 0..4
  double scale = 1.0;         ///< overall size, [0.5, 2]; klein-minus-disk: the hole factor
                              ///< 0.25 + scale (its immersion has a fixed size)
  std::size_t points = 500;   ///< sample size
  SamplerKind sampler = SamplerKind::Poisson;
  std::uint64_t seed = 1;

  /// The catalogue spec this recipe stands for (make_surface(spec())).
  [[nodiscard]] std::string spec() const {
    const std::string s = std::to_string(scale);
    if (kind == "disk") return "disk:radius=" + s;
    if (kind == "annulus") return "annulus:inner=" + std::to_string(0.5 * scale) + ",outer=" + s;
    if (kind == "cap") return "cap:radius=" + s;
    if (kind == "cylinder") return "cylinder:radius=" + s + ",height=" + std::to_string(2 * scale);
    if (kind == "band") {
      return "band:twists=" + std::to_string(twists) + ",radius=" + s +
             ",width=" + std::to_string(0.3 * scale);
    }
    if (kind == "sphere-holes")
      return "sphere-holes:holes=" + std::to_string(holes) + ",radius=" + s;
    if (kind == "torus-holes") {
      return "torus-holes:holes=" + std::to_string(holes) + ",major=" + s +
             ",minor=" + std::to_string(0.4 * scale);
    }
    if (kind == "klein-minus-disk") return "klein-minus-disk:hole=" + std::to_string(0.25 + scale);
    return "genus-holes:genus=" + std::to_string(genus) + ",holes=" + std::to_string(holes);
  }
};

inline std::ostream& operator<<(std::ostream& out, const SurfaceRecipe& r) {
  return out << "SurfaceRecipe{spec=\"" << r.spec() << "\", points=" << r.points
             << ", sampler=" << to_string(r.sampler) << ", seed=" << r.seed << "}";
}

/// The sample a recipe describes.
[[nodiscard]] inline Sample sample(const SurfaceRecipe& recipe) {
  SamplerOptions options;
  options.n = recipe.points;
  options.seed = recipe.seed;
  options.kind = recipe.sampler;
  options.noise = recipe.sampler == SamplerKind::Noisy ? 0.002 * recipe.scale : 0.0;
  return sample(*make_surface(recipe.spec()), options);
}

/// Parameters of a glued-polygon surface (polygon_word_surface).
struct PolygonWordRecipe {
  long tori = 0, crosscaps = 0, holes = 0;
  std::size_t subdivisions = 3, rotation = 0;
};

}  // namespace isopeel::generators

namespace rc {

template <>
struct Arbitrary<isopeel::generators::SurfaceRecipe> {
  static Gen<isopeel::generators::SurfaceRecipe> arbitrary() {
    using isopeel::generators::SamplerKind;
    using isopeel::generators::SurfaceRecipe;
    return gen::map(
        gen::tuple(gen::inRange<int>(0, static_cast<int>(isopeel::generators::kRecipeKinds.size())),
                   gen::inRange<long>(0, 5), gen::inRange<long>(0, 4), gen::inRange<int>(0, 4),
                   gen::inRange<std::size_t>(0, 1500), gen::inRange<int>(0, 3),
                   gen::inRange<std::uint64_t>(1, 1000), gen::inRange<long>(2, 4)),
        [](const auto& t) {
          SurfaceRecipe r;
          r.kind = isopeel::generators::kRecipeKinds[static_cast<std::size_t>(std::get<0>(t))];
          r.twists = std::get<1>(t);  // shrinks to 0 (plain annulus)
          const long h = std::get<2>(t);
          r.holes = r.kind == std::string("sphere-holes")  ? 1 + h
                    : r.kind == std::string("torus-holes") ? 1 + std::min(h, 2L)
                                                           : std::min(h, 2L);
          r.scale = 1.0 + 0.25 * static_cast<double>(std::get<3>(t));  // 1, 1.25, ..., 1.75
          r.points = 100 + std::get<4>(t);
          const SamplerKind kinds[3] = {SamplerKind::Poisson, SamplerKind::Uniform,
                                        SamplerKind::Noisy};
          r.sampler = kinds[std::get<5>(t)];
          r.seed = std::get<6>(t);
          r.genus = std::get<7>(t);
          return r;
        });
  }
};

template <>
struct Arbitrary<isopeel::generators::PolygonWordSurface> {
  static Gen<isopeel::generators::PolygonWordSurface> arbitrary() {
    return gen::map(
        gen::tuple(gen::inRange<long>(0, 4), gen::inRange<long>(0, 4), gen::inRange<long>(0, 5),
                   gen::inRange<std::size_t>(3, 6), gen::inRange<std::size_t>(0, 20)),
        [](const auto& t) {
          return isopeel::generators::polygon_word_surface(
              std::get<0>(t), std::get<1>(t), std::get<2>(t), std::get<3>(t), std::get<4>(t));
        });
  }
};

}  // namespace rc
