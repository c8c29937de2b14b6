/// Reader tests: the same constructed meshes serialised in every format and encoding (by the
/// independent serialisers below, not by isopeel's writer) must read back as exactly the
/// constructed positions and faces. Expected values come from the construction.

#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/mesh_reader.hpp>

#include "io_fixtures.hpp"

namespace isopeel::verify {
namespace {

using testing::annulus;
using testing::as_faces;
using testing::ConstructedMesh;
using testing::exact;
using testing::moebius_band;
using testing::ScratchFolder;

std::string off_text(const ConstructedMesh& m, const std::string& eol) {
  std::string s = "# comment before the header" + eol + "OFF" + eol + "# counts follow" + eol;
  s += std::to_string(m.positions.size()) + " " + std::to_string(m.triangles.size()) + " 0" + eol;
  for (const auto& p : m.positions) {
    s += exact(p[0]) + "\t" + exact(p[1]) + " " + exact(p[2]) + "  # a vertex" + eol;
  }
  for (const auto& t : m.triangles) {
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + "\t" + std::to_string(t[2]) +
         eol;
  }
  return s;
}

/// ascii PLY with extra vertex and face properties and an extra element, to exercise skipping.
std::string ply_ascii_text(const ConstructedMesh& m) {
  std::string s = "ply\r\nformat ascii 1.0\r\ncomment made by the test\r\n";
  s += "element vertex " + std::to_string(m.positions.size()) + "\r\n";
  s += "property float nx\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n";
  s += "property uchar red\r\n";
  s += "element face " + std::to_string(m.triangles.size()) + "\r\n";
  s += "property uchar flags\r\nproperty list uint8 int32 vertex_index\r\n";
  s += "property list uchar float texcoord\r\n";
  s += "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\nend_header\r\n";
  for (const auto& p : m.positions) {
    s += "0.5 " + exact(p[0]) + " " + exact(p[1]) + " " + exact(p[2]) + " 255\r\n";
  }
  for (const auto& t : m.triangles) {
    s += "7 3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
         " 2 0.25 0.75\r\n";
  }
  s += "0 1\r\n";
  return s;
}

/// Binary PLY; `float_xyz` stores x y z as float (else double). Extra properties, a list
/// property before the indices and an extra element in between are skipped by the reader.
std::string ply_binary_bytes(const ConstructedMesh& m, bool big_endian, bool float_xyz) {
  std::string s = "ply\nformat ";
  s += big_endian ? "binary_big_endian" : "binary_little_endian";
  s += " 1.0\nelement vertex " + std::to_string(m.positions.size()) + "\n";
  const std::string type = float_xyz ? "float" : "double";
  s += "property short id\nproperty " + type + " x\nproperty " + type + " y\nproperty " + type +
       " z\nproperty float32 confidence\n";
  s += "element material 2\nproperty list uchar uchar name\n";
  s += "element face " + std::to_string(m.triangles.size()) + "\n";
  s += "property list uchar uint16 corners\nproperty list uchar uint vertex_indices\n";
  s += "property int tag\nend_header\n";
  using testing::append_binary;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    append_binary(s, static_cast<std::int16_t>(i), big_endian);
    for (const double c : m.positions[i]) {
      if (float_xyz) {
        append_binary(s, static_cast<float>(c), big_endian);
      } else {
        append_binary(s, c, big_endian);
      }
    }
    append_binary(s, 0.5f, big_endian);
  }
  for (int k = 0; k < 2; ++k) {  // two materials with names of length 3 and 0
    const std::uint8_t length = k == 0 ? 3 : 0;
    append_binary(s, length, big_endian);
    for (std::uint8_t c = 0; c < length; ++c) append_binary(s, c, big_endian);
  }
  for (const auto& t : m.triangles) {
    append_binary(s, std::uint8_t{1}, big_endian);
    append_binary(s, std::uint16_t{9}, big_endian);
    append_binary(s, std::uint8_t{3}, big_endian);
    for (const VertexId v : t) append_binary(s, std::uint32_t{v}, big_endian);
    append_binary(s, std::int32_t{-5}, big_endian);
  }
  return s;
}

/// OBJ using negative (relative) indices for even faces, v/vt/vn and v//vn for odd ones; the
/// faces are interleaved with the vertices so that relative indices are exercised.
std::string obj_text(const ConstructedMesh& m) {
  std::string s = "# test\nmtllib none.mtl\no band\ng part\ns 1\nusemtl m\nvt 0 0\nvn 0 0 1\n";
  for (const auto& p : m.positions) {
    s += "v " + exact(p[0]) + " " + exact(p[1]) + " " + exact(p[2]) + "\n";
  }
  const long long n = static_cast<long long>(m.positions.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    s += "f";
    for (const VertexId v : m.triangles[f]) {
      if (f % 2 == 0) {
        s += " " + std::to_string(static_cast<long long>(v) - n);  // -n is vertex 0
      } else if (f % 4 == 1) {
        s += " " + std::to_string(v + 1) + "/1/1";
      } else {
        s += " " + std::to_string(v + 1) + "//1";
      }
    }
    s += "\r\n";
  }
  return s;
}

std::string stl_ascii_text(const ConstructedMesh& m) {
  std::string s = "solid band\n";
  for (const auto& t : m.triangles) {
    s += "  facet normal 0 0 1\n    outer loop\n";
    for (const VertexId v : t) {
      const auto& p = m.positions[v];
      s += "      vertex " + exact(p[0]) + " " + exact(p[1]) + " " + exact(p[2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  s += "endsolid band\n";
  return s;
}

std::string stl_binary_bytes(const ConstructedMesh& m) {
  // The 80-byte header starts with "solid" on purpose: binary detection must go by size.
  std::string s = "solid but binary";
  s.resize(80, ' ');
  testing::append_binary(s, static_cast<std::uint32_t>(m.triangles.size()), false);
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) testing::append_binary(s, 0.0f, false);
    for (const VertexId v : t) {
      for (const double c : m.positions[v]) {
        testing::append_binary(s, static_cast<float>(c), false);
      }
    }
    testing::append_binary(s, std::uint16_t{0}, false);
  }
  return s;
}

class EveryFormat : public ::testing::TestWithParam<bool> {
 protected:
  /// The Möbius band (non-orientable) or the annulus, by the test parameter.
  static ConstructedMesh mesh() { return GetParam() ? moebius_band(7) : annulus(6); }
};

TEST_P(EveryFormat, OffWithCommentsCrlfAndTabs) {
  const ScratchFolder folder("reader-off");
  const auto m = mesh();
  for (const std::string eol : {"\n", "\r\n"}) {
    testing::write_bytes(folder / "m.off", off_text(m, eol));
    const auto read = read_polygon_mesh(folder / "m.off");
    EXPECT_EQ(read.positions, m.positions);
    EXPECT_EQ(read.faces, as_faces(m.triangles));
    EXPECT_EQ(read.merged_while_reading, 0u);
  }
}

TEST_P(EveryFormat, PlyAsciiSkippingOtherPropertiesAndElements) {
  const ScratchFolder folder("reader-ply-ascii");
  const auto m = mesh();
  testing::write_bytes(folder / "m.PLY", ply_ascii_text(m));
  const auto read = read_polygon_mesh(folder / "m.PLY");
  EXPECT_EQ(read.positions, m.positions);
  EXPECT_EQ(read.faces, as_faces(m.triangles));
}

TEST_P(EveryFormat, PlyBinaryBothByteOrdersFloatAndDouble) {
  const ScratchFolder folder("reader-ply-binary");
  const auto m = mesh();
  for (const bool big_endian : {false, true}) {
    for (const bool float_xyz : {false, true}) {
      testing::write_bytes(folder / "m.ply", ply_binary_bytes(m, big_endian, float_xyz));
      const auto read = read_polygon_mesh(folder / "m.ply");
      EXPECT_EQ(read.positions, float_xyz ? testing::rounded_to_float(m.positions) : m.positions)
          << "big_endian=" << big_endian << " float=" << float_xyz;
      EXPECT_EQ(read.faces, as_faces(m.triangles));
    }
  }
}

TEST_P(EveryFormat, ObjNegativeAndSlashIndices) {
  const ScratchFolder folder("reader-obj");
  const auto m = mesh();
  testing::write_bytes(folder / "m.obj", obj_text(m));
  const auto read = read_polygon_mesh(folder / "m.obj");
  EXPECT_EQ(read.positions, m.positions);
  EXPECT_EQ(read.faces, as_faces(m.triangles));
}

TEST_P(EveryFormat, StlAsciiAndBinaryMergeTheSoup) {
  const ScratchFolder folder("reader-stl");
  const auto m = mesh();
  // Expected: corners merged by exact coordinates, vertices numbered by first occurrence in
  // the triangle list (all constructed positions are distinct, and every vertex is used).
  std::vector<VertexId> first_order;
  const auto faces = testing::renumbered_by_first_occurrence(m.triangles, first_order);
  std::vector<Point3> positions;
  positions.reserve(first_order.size());
  for (const VertexId v : first_order) positions.push_back(m.positions[v]);
  const std::size_t merged = 3 * m.triangles.size() - m.positions.size();

  testing::write_bytes(folder / "a.stl", stl_ascii_text(m));
  const auto ascii = read_polygon_mesh(folder / "a.stl");
  EXPECT_EQ(ascii.positions, positions);
  EXPECT_EQ(ascii.faces, faces);
  EXPECT_EQ(ascii.merged_while_reading, merged);

  testing::write_bytes(folder / "b.stl", stl_binary_bytes(m));
  const auto binary = read_polygon_mesh(folder / "b.stl");
  EXPECT_EQ(binary.positions, testing::rounded_to_float(positions));
  EXPECT_EQ(binary.faces, faces);
  EXPECT_EQ(binary.merged_while_reading, merged);
}

INSTANTIATE_TEST_SUITE_P(MoebiusAndAnnulus, EveryFormat, ::testing::Bool(),
                         [](const auto& test) { return test.param ? "Moebius" : "Annulus"; });

// OFF header variants: counts on the keyword line, COFF with per-vertex colours and a face
// colour, NOFF with normals. Expected: the 4 positions and 2 faces written below.
TEST(MeshReader, OffVariants) {
  const ScratchFolder folder("reader-off-variants");
  const std::vector<Point3> positions{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<std::vector<VertexId>> faces{{0, 1, 2}, {0, 2, 3}};
  const std::vector<std::string> files{
      "OFF 4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
      "COFF\n4 2\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 1 1 1 1\n0 1 0 0 0 0 0\n"
      "3 0 1 2 0.5 0.5 0.5\n3 0 2 3\n",
      "NOFF\n4 2 5\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n3 0 2 3",
  };
  for (const auto& text : files) {
    testing::write_bytes(folder / "v.off", text);
    const auto read = read_polygon_mesh(folder / "v.off");
    EXPECT_EQ(read.positions, positions) << text;
    EXPECT_EQ(read.faces, faces) << text;
  }
}

// A quad, a pentagon and a triangle: fan triangulation gives 2 + 3 + 1 = 6 triangles, fans
// from each face's first vertex (by definition in polygon_mesh.hpp), 2 polygons triangulated.
TEST(MeshReader, PolygonsAreFanTriangulatedAndCounted) {
  const ScratchFolder folder("reader-polygons");
  testing::write_bytes(folder / "p.off",
                       "OFF\n8 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n3 0 0\n3 1 0\n2 2 0\n"
                       "4 0 1 2 3\n5 4 5 6 7 1\n3 7 6 5\n");
  const auto mesh = read_polygon_mesh(folder / "p.off");
  ASSERT_EQ(mesh.faces.size(), 3u);
  EXPECT_EQ(mesh.faces[1], (std::vector<VertexId>{4, 5, 6, 7, 1}));  // raw, not triangulated
  const auto t = to_triangle_complex(mesh, false);
  EXPECT_EQ(t.polygons_triangulated, 2u);
  const std::vector<Triangle> expected{{0, 1, 2}, {0, 2, 3}, {4, 5, 6},
                                       {4, 6, 7}, {4, 7, 1}, {7, 6, 5}};
  EXPECT_EQ(t.complex.triangles, expected);
  EXPECT_EQ(t.complex.vertex_count, 8u);
  EXPECT_EQ(t.coincident_vertices, 0u);
}

// Two triangles sharing an edge, stored with the shared vertices duplicated (records 3 and 4
// repeat records 1 and 2; record 5 is −0.0 = 0.0 of record 0's x): 3 coincident records.
TEST(MeshReader, CoincidentVerticesCountedAndMergedOnlyOnRequest) {
  const ScratchFolder folder("reader-coincident");
  testing::write_bytes(folder / "c.off",
                       "OFF\n7 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n0 1 0\n-0.0 0 0\n1 1 0\n"
                       "3 0 1 2\n3 3 6 4\n");
  const auto mesh = read_polygon_mesh(folder / "c.off");
  const auto kept = to_triangle_complex(mesh, false);
  EXPECT_EQ(kept.coincident_vertices, 3u);
  EXPECT_EQ(kept.complex.vertex_count, 7u);
  EXPECT_EQ(kept.complex.triangles, (std::vector<Triangle>{{0, 1, 2}, {3, 6, 4}}));
  const auto merged = to_triangle_complex(mesh, true);
  EXPECT_EQ(merged.coincident_vertices, 3u);
  EXPECT_EQ(merged.complex.vertex_count, 4u);  // groups: {0,5}, {1,3}, {2,4}, {6}
  // New ids by first occurrence: 0→0, 1→1, 2→2, 6→3.
  EXPECT_EQ(merged.complex.triangles, (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}}));
  EXPECT_EQ(merged.positions, (std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
  EXPECT_EQ(merged.collapsed_triangles, 0u);
}

// Merging can make a triangle degenerate: records 0 and 2 coincide, so (0 1 2) collapses.
TEST(MeshReader, MergingDropsAndCountsCollapsedTriangles) {
  PolygonMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}, {0, 1, 3}};
  const auto merged = to_triangle_complex(mesh, true);
  EXPECT_EQ(merged.collapsed_triangles, 1u);
  EXPECT_EQ(merged.complex.triangles, (std::vector<Triangle>{{0, 1, 2}}));
  EXPECT_EQ(to_triangle_complex(mesh, false).complex.triangles.size(), 2u);
}

// The STL count is kept through the conversion: a binary STL of 2 triangles sharing an edge
// has 6 corners and 4 distinct positions, so 2 corners were merged.
TEST(MeshReader, StlMergeCountCarriesIntoTriangulatedMesh) {
  const ScratchFolder folder("reader-stl-count");
  ConstructedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  testing::write_bytes(folder / "t.stl", stl_binary_bytes(m));
  const auto t = to_triangle_complex(read_polygon_mesh(folder / "t.stl"), false);
  EXPECT_EQ(t.coincident_vertices, 2u);
  EXPECT_EQ(t.complex.vertex_count, 4u);
}

TEST(MeshReader, HandMadePolygonMeshIsChecked) {
  PolygonMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 5}};
  EXPECT_THROW((void)to_triangle_complex(mesh, false), InputError);
  mesh.faces = {{0, 1}};
  EXPECT_THROW((void)to_triangle_complex(mesh, false), InputError);
}

TEST(MeshReader, UnknownExtensionAndMissingFile) {
  const ScratchFolder folder("reader-ext");
  testing::write_bytes(folder / "m.txt", "OFF\n0 0 0\n");
  try {
    (void)read_polygon_mesh(folder / "m.txt");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown mesh format '.txt'"), std::string::npos);
  }
  EXPECT_THROW((void)read_polygon_mesh(folder / "missing.off"), InputError);
}

}  // namespace
}  // namespace isopeel::verify
