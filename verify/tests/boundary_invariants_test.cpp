/// \file boundary_invariants_test.cpp
/// boundary_invariants() on meshes built here whose boundary knots and links are known: by
/// construction (a disk's boundary is an unknot; a ribbon along a knot has two parallel copies
/// of it as boundary) and from the knot tables (determinants: unknot 1, trefoil 3,
/// figure-eight 5, T(2,k) |k|; the standard diagrams' writhes).

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/boundary_invariants.hpp>

namespace isopeel::verify {
namespace {

using std::numbers::pi;
using Curve = std::function<Point3(double)>;

/// The ribbon t ↦ C(t) + s·N(t), s ∈ [−w, w], t ∈ [0, 2π), sampled at n values of t; vertex
/// 2i is s = −w, 2i + 1 is s = +w. `twisted`: N(2π) = −N(0) (an odd number of half-twists),
/// so the last strip is glued with the sides exchanged. Faces are oriented as ∂t ∧ ∂s.
TriangleMesh ribbon(const Curve& core, const Curve& offset, double w, int n, bool twisted) {
  TriangleMesh mesh;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * pi * i / n;
    const Point3 c = core(t), d = offset(t);
    for (const double s : {-w, w}) {
      mesh.positions.push_back({c[0] + s * d[0], c[1] + s * d[1], c[2] + s * d[2]});
    }
  }
  mesh.complex.vertex_count = mesh.positions.size();
  for (int i = 0; i < n; ++i) {
    const auto j = static_cast<VertexId>((i + 1) % n);
    const auto lo = static_cast<VertexId>(2 * i);
    const auto hi = lo + 1;
    const bool swap = twisted && i == n - 1;
    const VertexId lo_j = swap ? 2 * j + 1 : 2 * j;
    const VertexId hi_j = swap ? 2 * j : 2 * j + 1;
    mesh.complex.triangles.push_back({lo, lo_j, hi_j});
    mesh.complex.triangles.push_back({lo, hi_j, hi});
  }
  return mesh;
}

/// The catalogue's band with k half-twists (generators/src/catalog.cpp), rebuilt here.
TriangleMesh band(int k, int n = 200) {
  const double half = k / 2.0;
  return ribbon(
      [](double t) {
        return Point3{std::cos(t), std::sin(t), 0.0};
      },
      [half](double t) {
        return Point3{std::cos(half * t) * std::cos(t), std::cos(half * t) * std::sin(t),
                      std::sin(half * t)};
      },
      0.3, n, k % 2 != 0);
}

Point3 trefoil(double t) {  // the standard parametrisation, a 3-crossing diagram in xy
  return {std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t),
          -std::sin(3.0 * t)};
}
Point3 figure_eight(double t) {  // (2 + cos 2t)(cos 3t, sin 3t), sin 4t
  return {(2.0 + std::cos(2.0 * t)) * std::cos(3.0 * t),
          (2.0 + std::cos(2.0 * t)) * std::sin(3.0 * t), std::sin(4.0 * t)};
}
Point3 up(double /*t*/) {
  return {0.0, 0.0, 1.0};
}

TriangleMesh mirrored(TriangleMesh mesh) {
  for (auto& p : mesh.positions) p[2] = -p[2];
  return mesh;
}

std::vector<long> determinants(const BoundaryInvariants& r) {
  std::vector<long> d;
  for (const auto& loop : r.loops) d.push_back(loop.knot_determinant.value_or(-1));
  std::sort(d.begin(), d.end());
  return d;
}

/// A fan-triangulated regular n-gon in the plane z = 0: a disk, its boundary an unknot.
TriangleMesh disk(int n) {
  TriangleMesh mesh;
  mesh.positions.push_back({0.0, 0.0, 0.0});
  for (int i = 0; i < n; ++i) {
    mesh.positions.push_back({std::cos(2.0 * pi * i / n), std::sin(2.0 * pi * i / n), 0.0});
  }
  mesh.complex.vertex_count = mesh.positions.size();
  for (int i = 0; i < n; ++i) {
    mesh.complex.triangles.push_back(
        {0, static_cast<VertexId>(1 + i), static_cast<VertexId>(1 + (i + 1) % n)});
  }
  return mesh;
}

TEST(BoundaryInvariants, DiskBoundaryIsAnUnknot) {
  const auto r = boundary_invariants(disk(16));
  ASSERT_EQ(r.loops.size(), 1U);
  EXPECT_EQ(r.loops[0].knot_determinant, 1);
  EXPECT_EQ(r.loops[0].edges, 16U);
  EXPECT_EQ(r.loops[0].smallest_vertex, 1U);
  EXPECT_TRUE(r.linking.empty());
  EXPECT_EQ(r.projection_attempts, 1);
}

TEST(BoundaryInvariants, ClosedSurfaceHasNoLoops) {
  TriangleMesh tetra;
  tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.complex = {4, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
  const auto r = boundary_invariants(tetra);
  EXPECT_TRUE(r.loops.empty());
  EXPECT_EQ(r.projection_attempts, 0);
}

// Band with k half-twists: odd k, one boundary loop T(2,k), determinant |k| (knot tables);
// even k, two unknotted circles with lk = k/2 for the boundary orientation of ∂t ∧ ∂s
// (derived in docs/surfaces.md, "Boundary invariants").
TEST(BoundaryInvariants, BandsAreToldApartByTheirTwists) {
  for (int k = -5; k <= 5; ++k) {
    SCOPED_TRACE("half-twists " + std::to_string(k));
    const auto r = boundary_invariants(band(k));
    if (k % 2 != 0) {
      ASSERT_EQ(r.loops.size(), 1U);
      EXPECT_EQ(r.loops[0].knot_determinant, std::abs(k));
      EXPECT_TRUE(r.linking.empty());
    } else {
      ASSERT_EQ(r.loops.size(), 2U);
      EXPECT_EQ(determinants(r), (std::vector<long>{1, 1}));
      ASSERT_EQ(r.linking.size(), 1U);
      EXPECT_EQ(r.linking[0].linking_number, k / 2);
      EXPECT_TRUE(r.linking[0].is_signed);
    }
  }
}

// A vertical ribbon along the trefoil: both boundary curves are trefoils (determinant 3), and
// their linking number is the writhe of the xy diagram, 3 in absolute value (the pushoff along
// the viewing direction is the blackboard framing). The mirror image has the opposite sign.
TEST(BoundaryInvariants, TrefoilRibbonAndItsMirror) {
  const auto mesh = ribbon(trefoil, up, 0.01, 300, false);
  const auto r = boundary_invariants(mesh);
  EXPECT_EQ(determinants(r), (std::vector<long>{3, 3}));
  ASSERT_EQ(r.linking.size(), 1U);
  EXPECT_EQ(std::abs(r.linking[0].linking_number), 3);
  EXPECT_TRUE(r.linking[0].is_signed);
  const auto m = boundary_invariants(mirrored(mesh));
  EXPECT_EQ(determinants(m), (std::vector<long>{3, 3}));
  ASSERT_EQ(m.linking.size(), 1U);
  EXPECT_EQ(m.linking[0].linking_number, -r.linking[0].linking_number);
}

TEST(BoundaryInvariants, FigureEightHasDeterminantFive) {
  const auto r = boundary_invariants(ribbon(figure_eight, up, 0.01, 400, false));
  EXPECT_EQ(determinants(r), (std::vector<long>{5, 5}));
}

// Two flat rings linked like chain links (ring A in z = 0 around the origin, ring B in y = 0
// around (1, 0, 0), radii 0.9 and 1.1): each circle of B passes through A's hole (at x = ±0.1)
// and outside A (x = 1.9, 2.1), so |lk| = 1 for the four pairs across the rings, unsigned
// (the rings are different components); the concentric circles of one ring are unlinked.
TEST(BoundaryInvariants, LinkedRingsAcrossComponents) {
  const auto ring = [](bool second) {
    return ribbon(
        [second](double t) {
          return second ? Point3{1.0 + std::cos(t), 0.0, std::sin(t)}
                        : Point3{std::cos(t), std::sin(t), 0.0};
        },
        [second](double t) {
          return second ? Point3{std::cos(t), 0.0, std::sin(t)}
                        : Point3{std::cos(t), std::sin(t), 0.0};
        },
        0.1, 64, false);
  };
  TriangleMesh both = ring(false);
  const TriangleMesh b = ring(true);
  const auto shift = static_cast<VertexId>(both.positions.size());
  both.positions.insert(both.positions.end(), b.positions.begin(), b.positions.end());
  for (Triangle t : b.complex.triangles) {
    for (auto& v : t) v += shift;
    both.complex.triangles.push_back(t);
  }
  both.complex.vertex_count = both.positions.size();
  const auto r = boundary_invariants(both);
  ASSERT_EQ(r.loops.size(), 4U);
  EXPECT_EQ(determinants(r), (std::vector<long>{1, 1, 1, 1}));
  ASSERT_EQ(r.linking.size(), 6U);
  for (const auto& l : r.linking) {
    const bool same_ring = (l.loops[0] < 2) == (l.loops[1] < 2);
    EXPECT_EQ(l.linking_number, same_ring ? 0 : 1);
    EXPECT_EQ(l.is_signed, same_ring);
  }
}

// A vertex placed exactly above the midpoint of another triangle's edge along the first
// direction (2, 3, 7): (1, 0, 0) + (2, 3, 7) = (3, 3, 7). The first projection is degenerate,
// the next one generic; two separate triangles: two unknots, unlinked (and unsigned).
TEST(BoundaryInvariants, DegenerateProjectionIsRetried) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {1, -2, 0}, {3, 3, 7}, {6, 3, 7}, {3, 6, 8}};
  mesh.complex = {6, {{0, 1, 2}, {3, 4, 5}}};
  const auto r = boundary_invariants(mesh);
  EXPECT_GE(r.projection_attempts, 2);
  EXPECT_EQ(determinants(r), (std::vector<long>{1, 1}));
  ASSERT_EQ(r.linking.size(), 1U);
  EXPECT_EQ(r.linking[0].linking_number, 0);
  EXPECT_FALSE(r.linking[0].is_signed);
}

// The same vertex with y moved by one unit in the last place: its projection misses the edge by
// about 10⁻¹⁵, within the floating-point filter's error bound (about 10⁻¹⁴ here), so the exact
// evaluation decides: the first projection is generic.
TEST(BoundaryInvariants, OneUlpFromDegenerateIsDecidedExactly) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {1, -2, 0}, {3, std::nextafter(3.0, 4.0), 7},
                    {6, 3, 7}, {3, 6, 8}};
  mesh.complex = {6, {{0, 1, 2}, {3, 4, 5}}};
  const auto r = boundary_invariants(mesh);
  EXPECT_EQ(r.projection_attempts, 1);
  EXPECT_EQ(determinants(r), (std::vector<long>{1, 1}));
}

// Two triangles sharing only vertex 0 (a bowtie): vertex 0 has 4 boundary edges, so the one
// boundary loop is not a simple cycle.
TEST(BoundaryInvariants, PinchedLoopIsNotApplicable) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  mesh.complex = {5, {{0, 1, 2}, {0, 3, 4}}};
  const auto r = boundary_invariants(mesh);
  ASSERT_EQ(r.loops.size(), 1U);
  EXPECT_FALSE(r.loops[0].knot_determinant);
  EXPECT_EQ(r.loops[0].reason, "not a simple cycle: vertex 0 has 4 boundary edges");
  const auto j = to_json(r);
  EXPECT_TRUE(j.at("boundary_knot_determinants").at(0).is_null());
  EXPECT_EQ(j.at("boundary_invariants").at("not_applicable").size(), 1U);
}

// Two loops that touch in space (a vertex of one is a vertex of the other's position): no
// projection can be generic.
TEST(BoundaryInvariants, TouchingLoopsGiveUp) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {1, -2, 0}, {1, 0, 0}, {1, 3, 1}, {1, 3, -1}};
  mesh.complex = {6, {{0, 1, 2}, {3, 4, 5}}};
  const auto r = boundary_invariants(mesh);
  EXPECT_FALSE(r.projection_found);
  EXPECT_EQ(r.projection_attempts, kMaxProjectionAttempts);
  EXPECT_FALSE(r.loops[0].knot_determinant);
  EXPECT_TRUE(r.linking.empty());
}

// 300 separate triangles (a soup): 300 unknotted loops, more than kMaxLinkedLoops, so the
// 44,850 pairs are not listed.
TEST(BoundaryInvariants, SoupOmitsTheLinkingList) {
  TriangleMesh soup;
  for (int i = 0; i < 300; ++i) {
    const double x = 3.0 * i;
    soup.positions.push_back({x, 0.0, 0.0});
    soup.positions.push_back({x + 1.0, 0.0, 0.0});
    soup.positions.push_back({x, 1.0, 0.5});
    const auto v = static_cast<VertexId>(3 * i);
    soup.complex.triangles.push_back({v, v + 1, v + 2});
  }
  soup.complex.vertex_count = soup.positions.size();
  const auto r = boundary_invariants(soup);
  EXPECT_EQ(r.loops.size(), 300U);
  EXPECT_EQ(determinants(r), std::vector<long>(300, 1));
  EXPECT_TRUE(r.linking_omitted);
  EXPECT_TRUE(r.linking.empty());
}

TEST(BoundaryInvariants, NonFiniteCoordinateIsAnInputError) {
  auto mesh = disk(5);
  mesh.positions[2][1] = std::nan("");
  EXPECT_THROW((void)boundary_invariants(mesh), InputError);
}

// The loops are ordered by smallest vertex and the result does not depend on face order or on
// the order of the vertices inside a face (a rotation keeps its orientation).
TEST(BoundaryInvariants, IndependentOfFaceOrder) {
  auto mesh = band(4, 60);
  const auto expected = to_json(boundary_invariants(mesh));
  std::mt19937 rng(15);
  std::shuffle(mesh.complex.triangles.begin(), mesh.complex.triangles.end(), rng);
  for (auto& t : mesh.complex.triangles) std::rotate(t.begin(), t.begin() + 1, t.end());
  EXPECT_EQ(to_json(boundary_invariants(mesh)), expected);
}

TEST(BoundaryInvariants, JsonKeys) {
  const auto j = to_json(boundary_invariants(band(2, 40)));
  EXPECT_EQ(j.at("boundary_knot_determinants"), nlohmann::json::parse("[1, 1]"));
  EXPECT_EQ(j.at("boundary_linking_numbers"),
            nlohmann::json::parse(R"([{"loops": [0, 1], "linking_number": 1, "signed": true}])"));
  EXPECT_EQ(j.at("boundary_invariants").at("direction"), nlohmann::json::parse("[2, 3, 7]"));
}

SurfaceTruth band_truth(long k) {
  SurfaceTruth t;
  if (k % 2 != 0) {
    t.boundary_knot_determinants = {std::abs(k)};
  } else {
    t.boundary_knot_determinants = {1, 1};
    t.boundary_linking_numbers = {{{0, 1}, k / 2, true}};
  }
  return t;
}

TEST(BoundaryInvariants, ComparedWithTruth) {
  EXPECT_TRUE(compare_invariants_to_truth(boundary_invariants(band(3)), band_truth(3)).empty());
  EXPECT_TRUE(compare_invariants_to_truth(boundary_invariants(band(4)), band_truth(4)).empty());
  const auto wrong_knot = compare_invariants_to_truth(boundary_invariants(band(1)), band_truth(3));
  ASSERT_EQ(wrong_knot.size(), 1U);
  EXPECT_EQ(wrong_knot[0].key, "boundary_knot_determinants");
  const auto wrong_sign = compare_invariants_to_truth(boundary_invariants(band(-2)), band_truth(2));
  ASSERT_EQ(wrong_sign.size(), 1U);
  EXPECT_EQ(wrong_sign[0].key, "boundary_linking_numbers");
  // Unsigned on one side: compared as |lk|.
  auto unsigned_truth = band_truth(2);
  unsigned_truth.boundary_linking_numbers[0].is_signed = false;
  EXPECT_TRUE(compare_invariants_to_truth(boundary_invariants(band(-2)), unsigned_truth).empty());
}

}  // namespace
}  // namespace isopeel::verify
