#pragma once
/// \file mesh_writer.hpp
/// Writing a triangle complex with its positions as OFF, PLY or OBJ, faithfully: the indexed
/// triangles are written as given, so a non-orientable (Möbius band) or non-manifold complex
/// keeps its topology — no halfedge mesh is built, no vertex is duplicated.
///
/// How: isopeel's own one-pass writers (verify/src/mesh_writer.cpp), not OpenMesh's IO layer.
/// A custom OpenMesh::IO::BaseExporter over the indexed faces was tried first (it does keep
/// the raw faces, since the writer modules only ask it for counts, positions and each face's
/// vertex handles), but OpenMesh 9's writers cannot write the data faithfully: the OFF and OBJ
/// writers take positions from the float-valued BaseExporter::point() even when
/// is_point_double() is true (0.1 is written as 0.10000000149011612), and the PLY writer
/// dereferences BaseExporter::kernel(), which is null for an exporter that is not backed by an
/// OpenMesh kernel (segmentation fault). Numbers are written with std::to_chars and 17
/// significant digits (std::numeric_limits<double>::max_digits10), so text files round-trip
/// every double; binary PLY stores the 8-byte IEEE values. Every file is written with
/// isopeel::write_atomically: no partial output on error.

#include <filesystem>
#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// How write_mesh encodes a file.
struct MeshWriteOptions {
  /// PLY only: binary_little_endian instead of ascii (doubles are then written exactly, as
  /// 8-byte IEEE values).
  bool binary_ply = false;
};

/// Writes `positions` and `complex` to `path`, choosing the format by extension (.off .ply
/// .obj, case insensitive). Vertex i of the file is positions[i]; the triangles are written in
/// order with their orientation; unreferenced vertices are written too.
/// \pre positions.size() == complex.vertex_count, every index < vertex_count, coordinates
///   finite (checked: InputError).
/// \throws InputError for an unknown extension, a violated precondition, or when the file
///   cannot be written (the previous file, if any, is then left untouched).
/// Complexity: O(V + F).
void write_mesh(const std::filesystem::path& path, const std::vector<Point3>& positions,
                const TriangleComplex& complex, const MeshWriteOptions& options = {});

}  // namespace isopeel::verify
