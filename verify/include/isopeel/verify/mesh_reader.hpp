#pragma once
/// \file mesh_reader.hpp
/// Strict readers of polygon meshes: OFF, PLY, OBJ and STL, into raw indexed faces.
///
/// Which code reads what, and why. All four formats are read by isopeel's own one-pass
/// parsers (verify/src/io/{off,ply,obj,stl}_reader.cpp), not by OpenMesh's IO layer: OpenMesh 9's
/// readers cannot be made strict through a custom OpenMesh::IO::BaseImporter, because they
/// drop bad faces (out-of-range indices, short faces) and NaN/inf coordinates after only
/// logging them, before the importer sees anything; they accept a truncated OFF with extra
/// vertices, return an empty mesh for garbage, hang on a PLY without `end_header`, and reject
/// valid OFF files with comments before the header. On a corpus of 29 malformed files they
/// report success on 17. (CGAL's OBJ reader crashes on index 0 or out-of-range indices.)
/// OpenMesh's IO layer is not used for files at all (for the writers see mesh_writer.hpp).
///
/// Accepted input:
/// - OFF: keyword [ST][C][N]OFF (4OFF/nOFF rejected), counts "V F [E]" on the keyword line or
///   the next one, one vertex per line (3 coordinates, further numbers such as colours and
///   normals ignored), one face per line ("k i1 … ik", further numbers — a colour — ignored);
///   '#' comments anywhere, including before the keyword. Binary OFF is rejected.
/// - PLY: ascii, binary_little_endian, binary_big_endian; element `vertex` with scalar
///   properties x y z of type float/float32/double/float64 among any others; element `face`
///   with a list property `vertex_indices` or `vertex_index` (integer count and item types,
///   e.g. `list uchar int`); every other element and property is skipped. In ascii, each
///   element item is one line.
/// - OBJ: `v x y z [w | r g b]`, `f` with 1-based, negative (relative) and `v/vt/vn`, `v//vn`,
///   `v/vt` indices; vt vn vp g o s usemtl mtllib l p are ignored; other statements rejected.
/// - STL: binary when the size is exactly 84 + 50·n for the triangle count n at byte 80 (not
///   by the word "solid"), else ascii (`solid … facet normal … outer loop, 3 × vertex,
///   endloop endfacet … endsolid`, several solids allowed). STL is a triangle soup: corners
///   with exactly equal coordinates are merged while reading (first-occurrence order) and
///   counted in PolygonMesh::merged_while_reading; a triangle with two equal corners is kept
///   as a degenerate face (a repeated index), which to_triangle_complex reports.
/// CRLF line endings and tabs are valid in every text format.
///
/// Strictness: every malformation throws InputError "<file>: line N: <what>" (text) or
/// "<file>: byte offset N: <what>" (binary): empty file, wrong magic or keyword, garbage,
/// non-numeric tokens, NaN/inf coordinates, negative counts, counts larger than the file can
/// hold (checked against the file size before allocating), a body shorter (truncated) or
/// longer (data after the declared elements) than the header says, faces with fewer than 3
/// vertex entries, indices out of range (and index 0 in OBJ), PLY without
/// `end_header`, binary STL whose triangle count does not match the size.
/// Not an error: a face that lists a vertex twice (a degenerate face: reported, then left out
/// of the complex by to_triangle_complex); it is kept in PolygonMesh::faces as in the file.

#include <filesystem>

#include <isopeel/verify/polygon_mesh.hpp>

namespace isopeel::verify {

/// Reads the mesh at `path`, choosing the format by extension (.off .ply .obj .stl, case
/// insensitive). Faces are returned exactly as in the file (polygons are not triangulated;
/// only STL corners are merged, see above).
/// \throws InputError for an unknown extension, an unreadable file, or any malformation.
/// Complexity: O(file size) time, one pass over the file held in memory (STL: plus
/// O(n log n) for merging its 3n corners).
[[nodiscard]] PolygonMesh read_polygon_mesh(const std::filesystem::path& path);

}  // namespace isopeel::verify
