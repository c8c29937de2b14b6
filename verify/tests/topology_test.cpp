/// \file topology_test.cpp
/// topology() on complexes built in the test, expected counts derived from the construction
/// (see surface_builders.hpp), orientability cross-checked against an independent Boost.Graph
/// computation of the orientation double cover.

#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/topology.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using testing::band;
using testing::disjoint_union;
using testing::Glue;
using testing::grid;

/// Independent orientability check: the orientation double cover as a Boost adjacency list
/// (nodes 2f and 2f+1 for the two orientations of face f; across each edge with exactly two
/// faces, coherent orientations joined), `boost::connected_components`, and a complex is
/// orientable iff no face has both of its orientations in one component.
bool orientable_by_double_cover(const TriangleComplex& k) {
  std::map<std::pair<VertexId, VertexId>, std::vector<std::pair<std::size_t, bool>>> faces_of;
  for (std::size_t f = 0; f < k.triangles.size(); ++f) {
    const Triangle& t = k.triangles[f];
    for (int c = 0; c < 3; ++c) {
      const VertexId a = t[c], b = t[(c + 1) % 3];
      faces_of[{std::min(a, b), std::max(a, b)}].emplace_back(f, a < b);
    }
  }
  boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> cover(2 * k.triangles.size());
  for (const auto& [edge, faces] : faces_of) {
    if (faces.size() != 2) continue;
    const auto [f, f_up] = faces[0];
    const auto [g, g_up] = faces[1];
    const bool coherent = f_up != g_up;
    boost::add_edge(2 * f, 2 * g + (coherent ? 0 : 1), cover);
    boost::add_edge(2 * f + 1, 2 * g + (coherent ? 1 : 0), cover);
  }
  std::vector<int> component(boost::num_vertices(cover));
  boost::connected_components(cover, component.data());
  for (std::size_t f = 0; f < k.triangles.size(); ++f) {
    if (component[2 * f] == component[2 * f + 1]) return false;
  }
  return true;
}

struct Expected {
  long v, e, f, boundary_edges, loops;
};

void expect_counts(const TopologyReport& r, const Expected& x) {
  EXPECT_EQ(r.vertices, x.v);
  EXPECT_EQ(r.edges, x.e);
  EXPECT_EQ(r.faces, x.f);
  EXPECT_EQ(r.euler_characteristic, x.v - x.e + x.f);
  EXPECT_EQ(r.boundary_edges, x.boundary_edges);
  EXPECT_EQ(r.boundary_loops, x.loops);
}

// m × n grid: V = (m+1)(n+1), E = m(n+1) + n(m+1) + mn, F = 2mn, χ = 1; the boundary is the
// rectangle of 2(m + n) edges, one loop.
TEST(Topology, Disk) {
  const auto k = grid(3, 4, Glue::None, Glue::None);
  const auto r = topology(k);
  expect_counts(r, {20, 15 + 16 + 12, 24, 14, 1});
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_EQ(r.boundary_cycles, 1);
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.genus, 0);
  EXPECT_FALSE(r.crosscaps.has_value());
  EXPECT_EQ(r.classification, "disk");
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.non_manifold_vertices, 0);
  EXPECT_TRUE(orientable_by_double_cover(k));
}

// One triangle: 3 − 3 + 1 = 1, the doc-comment example.
TEST(Topology, SingleTriangle) {
  const auto r = topology({3, {{0, 1, 2}}});
  expect_counts(r, {3, 3, 1, 3, 1});
  EXPECT_EQ(r.classification, "disk");
}

// Columns j = 0 and j = n glued straight: V = (m+1)n, E = mn + (m+1)n + mn, F = 2mn, χ = 0;
// rows i = 0 and i = m stay boundary: two loops of n edges. Orientable genus (2−0−2)/2 = 0.
TEST(Topology, Annulus) {
  const auto k = grid(3, 5, Glue::Straight, Glue::None);
  const auto r = topology(k);
  expect_counts(r, {20, 15 + 20 + 15, 30, 10, 2});
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.classification, "annulus");
  EXPECT_TRUE(orientable_by_double_cover(k));
}

// Same counts as the annulus, but (i, n) ~ (m − i, 0) joins the two boundary rows into one
// loop of 2n edges; non-orientable, k = 2 − 0 − 1 = 1.
TEST(Topology, MoebiusBandFromGrid) {
  const auto k = grid(3, 5, Glue::Twisted, Glue::None);
  const auto r = topology(k);
  expect_counts(r, {20, 50, 30, 10, 1});
  EXPECT_FALSE(r.orientable);
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(r.crosscaps, 1);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_EQ(r.classification, "Möbius band");
  EXPECT_FALSE(orientable_by_double_cover(k));
}

// band(m, n, h): V = (m+1)n, E = (2m+1)n + mn, F = 2mn (χ = 0), 2n boundary edges; odd h
// gives one boundary loop (Möbius band), even h two (annulus), whatever the number of twists.
TEST(Topology, BandsWithHalfTwists) {
  for (const int h : {1, 3, 2, 4}) {
    SCOPED_TRACE("half twists " + std::to_string(h));
    const int m = 2, n = 9;
    const auto k = band(m, n, h);
    const auto r = topology(k);
    const long lm = m, ln = n;
    expect_counts(
        r, {(lm + 1) * ln, (2 * lm + 1) * ln + lm * ln, 2 * lm * ln, 2 * ln, h % 2 == 1 ? 1 : 2});
    EXPECT_EQ(r.orientable, h % 2 == 0);
    EXPECT_EQ(r.classification, h % 2 == 1 ? "Möbius band" : "annulus");
    EXPECT_EQ(orientable_by_double_cover(k), h % 2 == 0);
  }
}

// Both sides glued straight: V = mn, E = 3mn, F = 2mn, χ = 0, closed, genus 1.
TEST(Topology, Torus) {
  const auto k = grid(3, 4, Glue::Straight, Glue::Straight);
  const auto r = topology(k);
  expect_counts(r, {12, 36, 24, 0, 0});
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.classification, "torus");
}

// Torus minus one quad: the quad's two faces and its diagonal go, its 4 sides become the
// boundary. V = 16, E = 48 − 1, F = 32 − 2, χ = −1, b = 1, g = (2 + 1 − 1)/2 = 1.
TEST(Topology, PuncturedTorus) {
  const auto k = grid(4, 4, Glue::Straight, Glue::Straight, {{1, 1}});
  const auto r = topology(k);
  expect_counts(r, {16, 47, 30, 4, 1});
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.classification, "punctured torus");
}

// (i, n) ~ (i, 0) and (m, j) ~ (0, n − j): V = mn, E = 3mn, F = 2mn, χ = 0, non-orientable,
// closed: k = 2. Minus a quad: χ = −1, b = 1, k = 2 − (−1) − 1 = 2.
TEST(Topology, KleinBottleAndKleinBottleMinusADisk) {
  const auto closed = grid(4, 4, Glue::Straight, Glue::Twisted);
  const auto r = topology(closed);
  expect_counts(r, {16, 48, 32, 0, 0});
  EXPECT_FALSE(r.orientable);
  EXPECT_EQ(r.crosscaps, 2);
  EXPECT_EQ(r.classification, "Klein bottle");
  EXPECT_FALSE(orientable_by_double_cover(closed));

  const auto open = grid(4, 4, Glue::Straight, Glue::Twisted, {{1, 1}});
  const auto s = topology(open);
  expect_counts(s, {16, 47, 30, 4, 1});
  EXPECT_FALSE(s.orientable);
  EXPECT_EQ(s.crosscaps, 2);
  EXPECT_EQ(s.classification, "Klein bottle minus a disk");
}

// Two punctured 4 × 4 tori (V = 16, E = 47, F = 30 each) glued along their 4-cycles:
// V = 32 − 4, E = 94 − 4, F = 60, χ = −2, closed, genus 2.
TEST(Topology, GenusTwoClosed) {
  const auto k = testing::genus_two(4);
  const auto r = topology(k);
  expect_counts(r, {28, 90, 60, 0, 0});
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(r.genus, 2);
  EXPECT_EQ(r.classification, "genus-2 surface");
}

// 6 × 6 tori (V = 36, E = 107, F = 70 once punctured), the second with two more
// vertex-disjoint quads removed (E − 2, F − 4): V = 72 − 4 = 68, E = 107 + 105 − 4 = 208,
// F = 70 + 66 = 136, χ = −4, two boundary loops of 4 edges, g = (2 + 4 − 2)/2 = 2.
TEST(Topology, GenusTwoWithTwoHoles) {
  const auto k = testing::genus_two(6, {{2, 2}, {4, 4}});
  const auto r = topology(k);
  expect_counts(r, {68, 208, 136, 8, 2});
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(r.genus, 2);
  EXPECT_EQ(r.classification, "genus-2 surface with 2 holes");
  EXPECT_TRUE(orientable_by_double_cover(k));
}

// Suspension of a 5-cycle: V = 7, E = 15, F = 10, χ = 2: sphere.
TEST(Topology, Sphere) {
  const auto r = topology(testing::suspension_sphere(5));
  expect_counts(r, {7, 15, 10, 0, 0});
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.classification, "sphere");
}

// Hemi-icosahedron: V = 6, E = 15, F = 10, χ = 1, closed and non-orientable: k = 1.
TEST(Topology, ProjectivePlane) {
  const auto k = testing::projective_plane_6();
  const auto r = topology(k);
  expect_counts(r, {6, 15, 10, 0, 0});
  EXPECT_FALSE(r.orientable);
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(r.crosscaps, 1);
  EXPECT_EQ(r.classification, "projective plane");
  EXPECT_FALSE(orientable_by_double_cover(k));
}

// Möbius band (F = 24 by band(2, 6, 1)), torus (F = 18), disk (F = 8): three components listed
// by decreasing face count; genus sums the orientable ones (1 + 0), crosscaps the other (1).
TEST(Topology, DisjointUnion) {
  const auto k = disjoint_union(disjoint_union(grid(2, 2, Glue::None, Glue::None),
                                               grid(3, 3, Glue::Straight, Glue::Straight)),
                                band(2, 6, 1));
  const auto r = topology(k);
  EXPECT_EQ(r.components, 3);
  ASSERT_EQ(r.per_component.size(), 3U);
  EXPECT_EQ(r.per_component[0].classification, "Möbius band");
  EXPECT_EQ(r.per_component[1].classification, "torus");
  EXPECT_EQ(r.per_component[2].classification, "disk");
  EXPECT_EQ(r.classification, "Möbius band + torus + disk");
  EXPECT_EQ(r.per_component[2].vertices, 9);  // 3 × 3 grid vertices
  EXPECT_EQ(r.euler_characteristic, 0 + 0 + 1);
  EXPECT_EQ(r.boundary_loops, 1 + 0 + 1);
  EXPECT_FALSE(r.orientable);
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.crosscaps, 1);
}

// Two triangles sharing only vertex 0: V = 5, E = 6, F = 2, χ = 1. The link of 0 is two
// disjoint edges (non-manifold vertex); the six boundary edges form one connected graph (a
// figure eight, 1 loop) but two traced cycles.
TEST(Topology, BowtieIsNonManifoldAtItsVertex) {
  const auto r = topology({5, {{0, 1, 2}, {0, 3, 4}}});
  expect_counts(r, {5, 6, 2, 6, 1});
  EXPECT_EQ(r.boundary_cycles, 2);
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(r.components, 1);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_FALSE(r.crosscaps.has_value());
  EXPECT_EQ(r.classification, "non-manifold");
}

// Two suspension spheres (V = 7, E = 15, F = 10 each) sharing one pole: V = 13, E = 30,
// F = 20, χ = 3; the shared pole's link is two disjoint 5-cycles: non-manifold, no boundary.
TEST(Topology, TwoSpheresTouchingAtAVertex) {
  auto k = disjoint_union(testing::suspension_sphere(5), testing::suspension_sphere(5));
  for (auto& t : k.triangles) {
    for (auto& v : t) {
      if (v == 7 + 5) v = 5;  // the second sphere's north pole is the first's
    }
  }
  const auto r = topology(testing::compact(k));
  expect_counts(r, {13, 30, 20, 0, 0});
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.classification, "non-manifold");
}

// Three triangles on edge 01: V = 5, E = 7, F = 3. Edge 01 is in three faces, so both its
// ends have a link vertex of degree 3; the other six edges are boundary. The link of 0 is a
// star with centre 1 (one component), so all boundary edges chain into one loop and cycle.
TEST(Topology, ThreeFacesOnAnEdge) {
  const TriangleComplex k{5, {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}}};
  const auto r = topology(k);
  expect_counts(r, {5, 7, 3, 6, 1});
  EXPECT_EQ(r.boundary_cycles, 1);
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.non_manifold_vertices, 2);
  EXPECT_FALSE(r.manifold);
  EXPECT_TRUE(r.orientable);  // no edge in exactly two faces constrains the orientations
  EXPECT_EQ(r.classification, "non-manifold");
}

// Reversing faces changes no simplex: a torus and a disk with every other face reversed are
// still orientable (an orientation exists; the given one is merely inconsistent).
TEST(Topology, InconsistentFaceOrientationsAreStillOrientable) {
  for (auto k : {grid(3, 4, Glue::Straight, Glue::Straight), grid(3, 3, Glue::None, Glue::None)}) {
    const auto before = topology(k);
    for (std::size_t f = 0; f < k.triangles.size(); f += 2)
      std::swap(k.triangles[f][1], k.triangles[f][2]);
    const auto after = topology(k);
    EXPECT_TRUE(after.orientable);
    EXPECT_TRUE(orientable_by_double_cover(k));
    EXPECT_EQ(after, before);
  }
}

// A 2 × 2 disk (V = 9, E = 16, F = 8) plus: face 0 repeated as is, face 1 repeated reversed
// (2 duplicates); (0, 0, 1), (2, 2, 2) and (9, 9, 0) (3 degenerate), vertex 9 being in the
// degenerate face only (1 unreferenced vertex). The report is the disk's plus those counts.
TEST(Topology, DuplicateAndDegenerateFacesAreCountedAndLeftOut) {
  const auto disk = grid(2, 2, Glue::None, Glue::None);
  auto k = disk;
  k.vertex_count = 10;
  const Triangle f0 = k.triangles[0], f1 = k.triangles[1];
  k.triangles.push_back(f0);
  k.triangles.push_back({f1[2], f1[1], f1[0]});
  k.triangles.push_back({0, 0, 1});
  k.triangles.push_back({2, 2, 2});
  k.triangles.push_back({9, 9, 0});
  auto r = topology(k);
  EXPECT_EQ(r.duplicate_faces, 2);
  EXPECT_EQ(r.degenerate_faces, 3);
  EXPECT_EQ(r.unreferenced_vertices, 1);
  expect_counts(r, {9, 16, 8, 8, 1});
  EXPECT_EQ(r.classification, "disk");
  r.duplicate_faces = 0;
  r.degenerate_faces = 0;
  r.unreferenced_vertices = 0;
  EXPECT_EQ(r, topology(disk));
}

// Five extra indices that no face uses: counted as unreferenced, V unchanged.
TEST(Topology, UnreferencedVerticesAreNotInV) {
  auto k = grid(2, 3, Glue::None, Glue::None);
  const auto v = static_cast<long>(k.vertex_count);
  k.vertex_count += 5;
  const auto r = topology(k);
  EXPECT_EQ(r.vertices, v);
  EXPECT_EQ(r.unreferenced_vertices, 5);
}

// No faces: nothing counted; genus 0 (sum over no components), classification "empty".
TEST(Topology, Empty) {
  const auto r = topology({4, {}});
  EXPECT_EQ(r.components, 0);
  EXPECT_EQ(r.vertices, 0);
  EXPECT_EQ(r.unreferenced_vertices, 4);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.classification, "empty");
}

TEST(Topology, IndexOutOfRangeIsAnInputError) {
  EXPECT_THROW((void)topology({3, {{0, 1, 3}}}), InputError);
}

// The exact key set of the specification; genus only for orientable manifolds, crosscaps
// only for non-orientable ones; per_component entries carry the component keys.
TEST(Topology, JsonKeys) {
  const auto j = to_json(topology(grid(2, 3, Glue::None, Glue::None)));
  const std::set<std::string> expected{"vertices",
                                       "edges",
                                       "faces",
                                       "euler_characteristic",
                                       "components",
                                       "boundary_edges",
                                       "boundary_loops",
                                       "boundary_cycles",
                                       "orientable",
                                       "manifold",
                                       "non_manifold_edges",
                                       "non_manifold_vertices",
                                       "genus",
                                       "classification",
                                       "degenerate_faces",
                                       "duplicate_faces",
                                       "unreferenced_vertices",
                                       "per_component"};
  std::set<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.insert(key);
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["euler_characteristic"], 1);
  EXPECT_EQ(j["per_component"].size(), 1U);
  EXPECT_EQ(j["per_component"][0]["classification"], "disk");
  EXPECT_EQ(j["per_component"][0]["components"], 1);

  const auto m = to_json(topology(band(2, 6, 1)));
  EXPECT_FALSE(m.contains("genus"));
  EXPECT_EQ(m["crosscaps"], 1);
  const auto bowtie = to_json(topology({5, {{0, 1, 2}, {0, 3, 4}}}));
  EXPECT_FALSE(bowtie.contains("genus"));
  EXPECT_FALSE(bowtie.contains("crosscaps"));
  EXPECT_EQ(bowtie["manifold"], false);
}

}  // namespace
}  // namespace isopeel::verify
