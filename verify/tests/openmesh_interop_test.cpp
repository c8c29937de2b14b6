/// \file openmesh_interop_test.cpp
/// OpenMesh TriMesh: the same report as raw faces where OpenMesh can hold the surface, and
/// the Möbius band that OpenMesh cannot hold, detected by check_openmesh_faithful.

#include <vector>

#include <gtest/gtest.h>

// GCC 12 reports a maybe-uninitialized VectorT inside OpenMesh's PropertyT::push_back (the
// default-constructed point of a new vertex, overwritten right after); not our code.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <isopeel/verify/openmesh_interop.hpp>
#include <isopeel/verify/topology.hpp>

#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using testing::Glue;
using testing::grid;

const TriMesh::Point kOrigin(0.0F, 0.0F, 0.0F);  // positions play no part here

/// Adds the raw faces one by one with add_face; returns how many OpenMesh refused.
std::size_t add_faces(TriMesh& mesh, const TriangleComplex& k) {
  std::vector<TriMesh::VertexHandle> vh;
  for (std::size_t v = 0; v < k.vertex_count; ++v) vh.push_back(mesh.add_vertex(kOrigin));
  std::size_t refused = 0;
  for (const Triangle& t : k.triangles) {
    if (!mesh.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid()) ++refused;
  }
  return refused;
}

/// What OpenMesh's importer does with a refused face: add it again on fresh copies of its
/// three vertices.
std::size_t add_faces_duplicating_on_failure(TriMesh& mesh, const TriangleComplex& k) {
  std::vector<TriMesh::VertexHandle> vh;
  for (std::size_t v = 0; v < k.vertex_count; ++v) vh.push_back(mesh.add_vertex(kOrigin));
  std::size_t duplicated = 0;
  for (const Triangle& t : k.triangles) {
    if (mesh.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid()) continue;
    ++duplicated;
    const auto a = mesh.add_vertex(kOrigin), b = mesh.add_vertex(kOrigin),
               c = mesh.add_vertex(kOrigin);
    EXPECT_TRUE(mesh.add_face(a, b, c).is_valid());
  }
  return duplicated;
}

// A coherently oriented torus and a punctured torus (grid() orients all quads alike) go into
// a TriMesh unchanged: the mesh is faithful and its report equals the raw one.
TEST(OpenMeshInterop, OrientableSurfacesAreHeldFaithfully) {
  for (const auto& k : {grid(3, 4, Glue::Straight, Glue::Straight),
                        grid(4, 4, Glue::Straight, Glue::Straight, {{1, 1}})}) {
    TriMesh mesh;
    EXPECT_EQ(add_faces(mesh, k), 0U);
    const Faithfulness f = check_openmesh_faithful(mesh, k);
    EXPECT_TRUE(f.faithful) << f.explanation;
    EXPECT_EQ(topology(mesh), topology(k));
  }
}

// The Möbius band (band(2, 8, 1): V = 24, F = 32) cannot be a halfedge mesh: the face that
// closes the twist would need a halfedge running the wrong way, so add_face refuses it.
TEST(OpenMeshInterop, MoebiusBandIsRefusedByAddFace) {
  const auto k = testing::band(2, 8, 1);
  TriMesh mesh;
  const std::size_t refused = add_faces(mesh, k);
  EXPECT_GT(refused, 0U);
  const Faithfulness f = check_openmesh_faithful(mesh, k);
  EXPECT_FALSE(f.faithful);
  EXPECT_EQ(f.raw_faces_missing, refused);
  EXPECT_EQ(f.mesh_vertices, 24U);
  EXPECT_FALSE(topology(k).orientable);
  EXPECT_TRUE(topology(mesh).orientable);  // what is left is a cut-open band
}

// Duplicating the vertices of refused faces (the importer's strategy) keeps every face but
// adds vertices: the vertex count differs, and the mesh is an orientable surface, not the
// Möbius band the faces describe.
TEST(OpenMeshInterop, DuplicatedVerticesAreDetected) {
  const auto k = testing::band(2, 8, 1);
  TriMesh mesh;
  const std::size_t duplicated = add_faces_duplicating_on_failure(mesh, k);
  ASSERT_GT(duplicated, 0U);
  const Faithfulness f = check_openmesh_faithful(mesh, k);
  EXPECT_FALSE(f.faithful);
  EXPECT_EQ(f.mesh_vertices, 24 + 3 * duplicated);
  EXPECT_EQ(f.mesh_faces, f.raw_faces);
  EXPECT_EQ(f.raw_faces_missing, duplicated);
  const auto r = topology(mesh);
  EXPECT_TRUE(r.orientable);
  EXPECT_NE(r.classification, "Möbius band");
}

}  // namespace
}  // namespace isopeel::verify
