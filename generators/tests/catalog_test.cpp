/// \file catalog_test.cpp
/// Every catalogue surface's reference mesh has the surface's truth, checked by verify's
/// topology(). The truths are derived by hand from each construction in docs/surfaces.md;
/// here they are restated independently of the code (χ, b, orientability per surface).

#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/generators/catalog.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::generators {
namespace {

struct Expected {
  std::string spec;
  long chi;
  long boundary_loops;
  bool orientable;
  std::size_t resolution;
};

// χ from the construction: disk/cap/heightfield = 1 (a disk); annulus, cylinder, even band =
// 0 with 2 boundary circles; odd band = 0 with 1 boundary circle, non-orientable (Möbius);
// sphere with h holes: 2 − h; torus with h holes: −h; genus g with h holes: 2 − 2g − h;
// Klein bottle (χ = 0, non-orientable) minus a disk: −1 with 1 boundary circle.
class CatalogTruth : public ::testing::TestWithParam<Expected> {};

TEST_P(CatalogTruth, ReferenceMeshVerifiesToTruth) {
  const Expected& e = GetParam();
  const auto surface = make_surface(e.spec);
  const verify::SurfaceTruth truth = surface->truth();
  EXPECT_EQ(truth.euler_characteristic, e.chi);
  EXPECT_EQ(truth.boundary_loops, e.boundary_loops);
  EXPECT_EQ(truth.orientable, e.orientable);

  const auto mesh = surface->reference_mesh(e.resolution);
  const auto report = verify::topology(mesh.complex);
  EXPECT_EQ(verify::to_string(verify::compare_to_truth(report, truth)), "") << e.spec;
  EXPECT_EQ(report.genus, truth.genus) << e.spec;
  EXPECT_EQ(report.crosscaps, truth.crosscaps) << e.spec;
  EXPECT_EQ(report.classification, truth.classification) << e.spec;
  EXPECT_EQ(report.degenerate_faces, 0) << e.spec;
  EXPECT_EQ(report.duplicate_faces, 0) << e.spec;
  EXPECT_EQ(report.unreferenced_vertices, 0) << e.spec;
}

INSTANTIATE_TEST_SUITE_P(
    Catalog, CatalogTruth,
    ::testing::Values(Expected{"disk", 1, 1, true, 16}, Expected{"cap", 1, 1, true, 16},
                      Expected{"annulus", 0, 2, true, 16}, Expected{"cylinder", 0, 2, true, 16},
                      Expected{"moebius", 0, 1, false, 32},
                      Expected{"band:twists=3", 0, 1, false, 48},
                      Expected{"band:twists=2", 0, 2, true, 48},
                      Expected{"band:twists=0", 0, 2, true, 32},
                      Expected{"sphere-holes:holes=3", -1, 3, true, 48},
                      Expected{"sphere-holes:holes=1", 1, 1, true, 48},
                      Expected{"sphere-holes:holes=8", -6, 8, true, 64},
                      Expected{"torus-holes:holes=2", -2, 2, true, 64},
                      Expected{"torus-holes:holes=1", -1, 1, true, 64},
                      Expected{"genus-holes:genus=2,holes=1", -3, 1, true, 60},
                      Expected{"genus-holes:genus=3,holes=2", -6, 2, true, 80},
                      Expected{"klein-minus-disk", -1, 1, false, 32},
                      Expected{"klein-minus-disk:hole=1.25", -1, 1, false, 64},
                      Expected{"klein-minus-disk:hole=3", -1, 1, false, 16},
                      Expected{"heightfield", 1, 1, true, 24}, Expected{"sphere", 2, 0, true, 16},
                      Expected{"torus", 0, 0, true, 24}, Expected{"genus2", -2, 0, true, 60}));

TEST(Catalog, NameRebuildsTheSameSurface) {
  for (const auto& entry : list_surfaces()) {
    const auto surface = make_surface(entry.name);
    const auto again = make_surface(surface->name());
    EXPECT_EQ(again->name(), surface->name()) << entry.name;
    EXPECT_EQ(again->truth(), surface->truth()) << entry.name;
  }
}

TEST(Catalog, UnknownNameListsTheValidOnes) {
  try {
    (void)make_surface("klein-bottle");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown surface 'klein-bottle'"), std::string::npos) << message;
    EXPECT_NE(message.find("moebius"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(Catalog, BadParametersAreInputErrors) {
  EXPECT_THROW((void)make_surface("band:twists=x"), InputError);
  EXPECT_THROW((void)make_surface("band:color=3"), InputError);
  EXPECT_THROW((void)make_surface("annulus:inner=2,outer=1"), InputError);
  EXPECT_THROW((void)make_surface("sphere-holes:holes=0"), InputError);
  EXPECT_THROW((void)make_surface("disk:radius"), InputError);
  EXPECT_THROW((void)make_surface("cap:angle=2"), InputError);
  // The trim must contain the self-intersection circle (hole > 1.004) with a margin.
  EXPECT_THROW((void)make_surface("klein-minus-disk:hole=1"), InputError);
  EXPECT_THROW((void)make_surface("klein-minus-disk:hole=4"), InputError);
}

// The Klein bottle minus a disk: 2 crosscaps (k = 2 − χ − b = 2 − (−1) − 1), verify's name for it.
TEST(Catalog, KleinMinusDiskTruth) {
  const verify::SurfaceTruth truth = make_surface("klein-minus-disk")->truth();
  EXPECT_FALSE(truth.orientable);
  EXPECT_EQ(truth.crosscaps, 2);
  EXPECT_EQ(truth.genus, std::nullopt);
  EXPECT_EQ(truth.classification, "Klein bottle minus a disk");
}

// The truth JSON has the keys `isopeel verify --json` prints (topology.hpp's to_json).
TEST(Catalog, TruthJsonMatchesVerifyKeys) {
  const auto j = to_json(make_surface("moebius")->truth());
  EXPECT_EQ(j.at("components"), 1);
  EXPECT_EQ(j.at("euler_characteristic"), 0);
  EXPECT_EQ(j.at("boundary_loops"), 1);
  EXPECT_EQ(j.at("orientable"), false);
  EXPECT_EQ(j.at("manifold"), true);
  EXPECT_EQ(j.at("crosscaps"), 1);
  EXPECT_FALSE(j.contains("genus"));
  EXPECT_EQ(j.at("classification"), "Möbius band");
  EXPECT_EQ(j.at("boundary_knot"), "unknot");
  EXPECT_EQ(to_json(make_surface("band:twists=3")->truth()).at("boundary_knot"), "trefoil");
  EXPECT_EQ(to_json(make_surface("band:twists=3")->truth()).at("boundary_knot_determinants"),
            nlohmann::json::parse("[3]"));
  EXPECT_EQ(to_json(make_surface("band:twists=4")->truth()).at("boundary_linking_numbers"),
            nlohmann::json::parse(R"([{"loops": [0, 1], "linking_number": 2, "signed": true}])"));
}

}  // namespace
}  // namespace isopeel::generators
