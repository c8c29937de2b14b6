/// The malformed-file corpus (verify/tests/data/malformed/, one hand-written case per file,
/// listed in its README.md): each file must raise InputError whose message names the file,
/// the line or byte offset, and the problem. The expected text is derived by hand from each
/// file's content (the line where the problem is, the values it contains).

#include <algorithm>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/topology.hpp>

#include "io_fixtures.hpp"

#ifndef ISOPEEL_IO_TEST_DATA
#error "ISOPEEL_IO_TEST_DATA must name verify/tests/data"
#endif

namespace isopeel::verify {
namespace {

struct MalformedCase {
  const char* file;
  const char* expected;  ///< a substring of the message, after "<path>: "
};

const MalformedCase kCases[] = {
    {"empty.off", "empty file"},
    {"garbage.off", "line 1: not an OFF file: expected the keyword OFF, found 'Lorem'"},
    {"off_wrong_magic.off", "line 1: not an OFF file: expected the keyword OFF, found 'OFX'"},
    {"off_truncated.off", "line 5: file ends after 3 of 4 vertices (truncated)"},
    {"off_index_out_of_range.off", "line 7: face 0 references vertex 7, but there are 4 vertices"},
    {"off_nan.off", "line 4: vertex 1: 'nan' is not a finite number"},
    {"off_inf.off", "line 4: vertex 1: '-inf' is not a finite number"},
    {"off_negative_count.off", "line 2: negative count in the header"},
    {"off_huge_count.off", "line 2: header declares 1099511627776 vertices and 1 faces, more than"},
    {"off_short_face.off", "line 6: face 0 has 2 vertices (at least 3 needed)"},
    {"off_counts_too_small.off", "line 7: unexpected data after the last of 1 faces"},
    {"off_non_numeric.off", "line 4: vertex 1: 'abc' is not a number"},
    {"off_face_lists_fewer.off", "line 7: face 0 declares 4 vertices but lists fewer"},
    {"ply_wrong_magic.ply", "line 1: not a PLY file: the first line must be 'ply'"},
    {"ply_no_end_header.ply",
     "line 7: PLY header line starts with '0', not with a header keyword (missing end_header?)"},
    {"ply_header_unterminated.ply", "line 6: PLY header has no end_header line"},
    {"ply_lying_face_count.ply", "line 13: 2 face items declared, file ends after 1 (truncated)"},
    {"ply_counts_too_small.ply", "line 14: unexpected data after the last element"},
    {"ply_huge_count.ply",
     "line 3: element vertex declares 1099511627776 items, more than the 0 bytes"},
    {"ply_negative_count.ply", "line 3: negative count for element 'vertex'"},
    {"ply_index_out_of_range.ply", "line 13: face 0 references vertex 3, but there are 3 vertices"},
    {"ply_missing_z.ply", "line 3: vertex element lacks property x, y or z"},
    {"ply_binary_truncated.ply", "byte offset 206: file ends inside face 0 of 1 (truncated)"},
    {"ply_binary_index_out_of_range.ply",
     "byte offset 211: face 0 references vertex 3, but there are 3 vertices"},
    {"obj_index_zero.obj", "line 4: face 0 uses vertex index 0 (OBJ indices start at 1)"},
    {"obj_index_out_of_range.obj", "line 4: face 0 references vertex 9, but there are 3 vertices"},
    {"obj_negative_out_of_range.obj",
     "line 4: face 0 references vertex -4, but only 3 vertices are defined before it"},
    {"obj_short_face.obj", "line 3: face 0 has 2 vertices (at least 3 needed)"},
    {"obj_garbage.obj", "line 1: unknown or unsupported OBJ statement 'this'"},
    {"stl_ascii_truncated.stl", "line 5: file ends inside a facet (truncated)"},
    {"stl_binary_wrong_count.stl",
     "byte offset 80: binary STL declares 3 triangles (234 bytes) but the file has 184 bytes"},
    {"stl_binary_nan.stl", "byte offset 112: triangle 0 has a non-finite coordinate (NaN/inf)"},
};

const std::filesystem::path kFolder = std::filesystem::path(ISOPEEL_IO_TEST_DATA) / "malformed";

class Malformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(Malformed, IsRejectedWithFileLineAndProblem) {
  const auto path = kFolder / GetParam().file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    (void)read_polygon_mesh(path);
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string expected = path.string() + ": " + GetParam().expected;
    EXPECT_NE(message.find(expected), std::string::npos)
        << "message:  " << message << "\nexpected: " << expected;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(kCases), [](const auto& test) {
  std::string name = test.param.file;
  std::replace(name.begin(), name.end(), '.', '_');
  return name;
});

// The corpus and the table agree: every file in the folder is a tested case (plus README.md).
TEST(MalformedCorpus, EveryFileIsACase) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kFolder)) {
    files.insert(entry.path().filename().string());
  }
  std::set<std::string> expected{"README.md"};
  for (const auto& c : kCases) expected.insert(c.file);
  EXPECT_EQ(files, expected);
  EXPECT_GE(std::size(kCases), 15u);
}

// Valid but degenerate (the specification: "degenerate faces (repeated index) and duplicate faces
// are reported and then left out of the complex").
// verify/tests/data/degenerate/off_repeated_vertex.off is a triangle (0 1 1) on 3 vertices: read as
// is, then counted once and left out, so the complex is empty and every vertex is unreferenced (3,
// by construction).
TEST(DegenerateFaces, RepeatedIndexIsReadThenLeftOutAndCounted) {
  const auto path =
      std::filesystem::path(ISOPEEL_IO_TEST_DATA) / "degenerate" / "off_repeated_vertex.off";
  const PolygonMesh mesh = read_polygon_mesh(path);
  EXPECT_EQ(mesh.faces, (std::vector<std::vector<VertexId>>{{0, 1, 1}}));
  for (const bool merge : {false, true}) {
    const auto t = to_triangle_complex(mesh, merge);
    EXPECT_EQ(t.degenerate_faces, 1u) << merge;
    EXPECT_EQ(t.collapsed_triangles, 0u) << merge;  // degenerate in the file, not by merging
    EXPECT_TRUE(t.complex.triangles.empty()) << merge;
    EXPECT_EQ(topology(t.complex).unreferenced_vertices, 3) << merge;
  }
}

// The same degenerate content in every format: a unit square as two triangles (0 1 2),
// (0 2 3), plus a pentagon listing vertex 1 twice (0 1 2 1 3) and a triangle (2 3 3).
// Expected by construction: 2 degenerate faces (file faces, not fan triangles — the
// pentagon's fan (0 1 2), (0 2 1), (0 1 3) would hold no degenerate triangle at all), the
// complex is the square: V = 4, E = 5, F = 2, χ = 1, one boundary loop.
TEST(DegenerateFaces, EveryFormatAcceptsAndCountsPerFileFace) {
  const testing::ScratchFolder folder("degenerate-formats");
  const std::string off =
      "OFF\n4 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"
      "5 0 1 2 1 3\n3 2 3 3\n";
  const std::string ply_header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string ply =
      ply_header + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" + "5 0 1 2 1 3\n3 2 3 3\n";
  std::string ply_binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const auto& c : corners) {
    for (const float x : c) testing::append_binary(ply_binary, x, false);
  }
  const std::vector<std::vector<std::int32_t>> faces = {
      {0, 1, 2}, {0, 2, 3}, {0, 1, 2, 1, 3}, {2, 3, 3}};
  for (const auto& f : faces) {
    testing::append_binary(ply_binary, static_cast<std::uint8_t>(f.size()), false);
    for (const auto v : f) testing::append_binary(ply_binary, v, false);
  }
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"
      "f 1 2 3 2 4\nf 3 4 4\n";
  const std::pair<const char*, std::string> files[] = {
      {"d.off", off}, {"d.ply", ply}, {"b.ply", ply_binary}, {"d.obj", obj}};
  for (const auto& [name, bytes] : files) {
    testing::write_bytes(folder / name, bytes);
    const auto t = to_triangle_complex(read_polygon_mesh(folder / name), false);
    EXPECT_EQ(t.degenerate_faces, 2u) << name;
    EXPECT_EQ(t.polygons_triangulated, 0u) << name;  // the pentagon is left out, not fanned
    const auto r = topology(t.complex);
    EXPECT_EQ(r.vertices, 4) << name;
    EXPECT_EQ(r.edges, 5) << name;
    EXPECT_EQ(r.faces, 2) << name;
    EXPECT_EQ(r.euler_characteristic, 1) << name;
    EXPECT_EQ(r.boundary_loops, 1) << name;
    EXPECT_EQ(r.degenerate_faces, 0) << name;  // none reaches the complex
  }
}

// STL: a triangle with two equal corners (0,0,0), (1,0,0), (1,0,0) next to a good one. STL
// corners are merged by coordinates while reading, so the bad one is (0 1 1): kept by the
// reader, then counted as 1 degenerate face and left out (by construction).
TEST(DegenerateFaces, StlTriangleWithTwoEqualCorners) {
  const testing::ScratchFolder folder("degenerate-stl");
  const std::string stl =
      "solid d\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
      "endfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 0 0\nendloop\n"
      "endfacet\n"
      "endsolid d\n";
  testing::write_bytes(folder / "d.stl", stl);
  const auto mesh = read_polygon_mesh(folder / "d.stl");
  EXPECT_EQ(mesh.faces, (std::vector<std::vector<VertexId>>{{0, 1, 2}, {0, 1, 1}}));
  const auto t = to_triangle_complex(mesh, true);
  EXPECT_EQ(t.degenerate_faces, 1u);
  EXPECT_EQ(t.complex.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

}  // namespace
}  // namespace isopeel::verify
