/// CGAL's own data set (Debian package libcgal-demo): real meshes with holes, read with our
/// strict reader, and their χ and boundary loops from topology() checked against an
/// independent computation with OpenMesh (a halfedge PolyMesh is fine for these orientable
/// manifold meshes): χ = V − E + F from OpenMesh's counts (isolated vertices left out, as
/// topology() leaves out unreferenced ones) and the boundary loops counted by walking
/// OpenMesh's boundary halfedges. Polygonal faces stay polygons in OpenMesh and are
/// fan-triangulated by us; both χ and the boundary are unchanged by triangulating a polygon
/// (each diagonal adds one edge and one face, interior to the polygon).
///
/// The meshes are extracted at configure time (verify/CMakeLists.txt) into the build folder.

#include <string>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>

#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/topology.hpp>

#if !defined(ISOPEEL_CGAL_DATA_DIR) || !defined(ISOPEEL_CGAL_DATA_PRESENT)
#error "ISOPEEL_CGAL_DATA_DIR and ISOPEEL_CGAL_DATA_PRESENT must be defined by the build"
#endif

namespace isopeel::verify {
namespace {

using OpenMeshPoly = OpenMesh::PolyMesh_ArrayKernelT<>;

struct Independent {
  long vertices = 0;  ///< non-isolated
  long euler_characteristic = 0;
  long boundary_loops = 0;
};

Independent count_with_openmesh(const OpenMeshPoly& mesh) {
  Independent r;
  for (const auto v : mesh.vertices()) {
    if (!mesh.is_isolated(v)) ++r.vertices;
  }
  r.euler_characteristic =
      r.vertices - static_cast<long>(mesh.n_edges()) + static_cast<long>(mesh.n_faces());
  std::vector<bool> visited(mesh.n_halfedges(), false);
  for (const auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || visited[static_cast<std::size_t>(h.idx())]) continue;
    ++r.boundary_loops;
    auto g = h;
    do {
      visited[static_cast<std::size_t>(g.idx())] = true;
      g = mesh.next_halfedge_handle(g);
    } while (g != h);
  }
  return r;
}

class CgalData : public ::testing::TestWithParam<const char*> {};

TEST_P(CgalData, TopologyMatchesOpenMeshCounts) {
  if (!ISOPEEL_CGAL_DATA_PRESENT) {
    FAIL() << "the Debian package libcgal-demo is missing: /usr/share/doc/libcgal-dev/"
              "data.tar.gz was not found when CMake ran (apt-get install libcgal-demo, then "
              "re-run cmake)";
  }
  const std::string path = std::string(ISOPEEL_CGAL_DATA_DIR) + "/" + GetParam() + ".off";
  const auto ours = topology(to_triangle_complex(read_polygon_mesh(path), false).complex);

  OpenMeshPoly mesh;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path)) << path;
  const auto independent = count_with_openmesh(mesh);
  // If OpenMesh had to duplicate vertices (non-manifold input), its counts would not be an
  // independent check of the same complex: make that visible.
  ASSERT_EQ(ours.vertices, independent.vertices) << path << ": OpenMesh changed the vertex count";
  EXPECT_EQ(ours.euler_characteristic, independent.euler_characteristic) << path;
  EXPECT_EQ(ours.boundary_loops, independent.boundary_loops) << path;
  EXPECT_GE(independent.boundary_loops, 1) << path << " was chosen as a mesh with holes";
  EXPECT_TRUE(ours.manifold) << path;
  EXPECT_TRUE(ours.orientable) << path;
}

// Names as in data/meshes/ of CGAL's data set; the same list is in verify/CMakeLists.txt.
INSTANTIATE_TEST_SUITE_P(MeshesWithHoles, CgalData,
                         ::testing::Values("corner_with_hole", "cube-ouvert", "mech-holes-shark",
                                           "holes", "elephant-with-holes"),
                         [](const auto& test) {
                           std::string name = test.param;
                           for (auto& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace isopeel::verify
