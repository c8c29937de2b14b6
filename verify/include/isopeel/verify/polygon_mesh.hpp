#pragma once
/// \file polygon_mesh.hpp
/// A polygon mesh exactly as a file stores it (raw indexed faces, no halfedge structure), and
/// its conversion to the TriangleComplex the topology checks work on.
///
/// Why raw faces: a halfedge mesh (OpenMesh, CGAL Surface_mesh) cannot hold a non-orientable
/// or non-manifold surface; OpenMesh's read_mesh silently duplicates vertices of a Möbius band
/// ("complex edge") and so changes its topology. Every check runs on these indices instead.

#include <cstddef>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/triangle_mesh.hpp>

namespace isopeel::verify {

/// Vertex positions and polygonal faces as listed in the file, in file order. Each face has
/// at least 3 vertex indices, each < positions.size() (the readers guarantee it). A face may
/// list a vertex twice (a degenerate face, e.g. OFF "3 0 1 1" or an STL triangle with two equal
/// corners): the readers keep it, to_triangle_complex counts it and leaves it out.
struct PolygonMesh {
  std::vector<Point3> positions;             ///< in file order
  std::vector<std::vector<VertexId>> faces;  ///< in file order, each face's order kept
  /// Vertex records the reader already merged because their coordinates were exactly equal
  /// to an earlier one's. Only STL (a triangle soup: 3 corners per triangle) is merged while
  /// reading; for every other format this is 0.
  std::size_t merged_while_reading = 0;
};

/// A triangle mesh (positions and complex), and what the conversion did.
struct TriangulatedMesh : TriangleMesh {
  /// Vertex records whose coordinates exactly equal (==, so 0.0 == -0.0) those of an
  /// earlier record, plus PolygonMesh::merged_while_reading. Counted whether or not merged.
  std::size_t coincident_vertices = 0;
  /// Faces with more than 3 vertices, each replaced by its fan of k − 2 triangles.
  std::size_t polygons_triangulated = 0;
  /// Faces of the file (not triangles) that list a vertex index twice, k ≥ 3: left out whole,
  /// not triangulated. A k-gon counts once, whatever its fan would have been. Judged on the
  /// file's indices, before any merging (a face made degenerate only by merging coincident
  /// vertices counts in collapsed_triangles instead).
  std::size_t degenerate_faces = 0;
  /// Triangles dropped because merging coincident vertices made two of their corners equal
  /// (always 0 without merging).
  std::size_t collapsed_triangles = 0;
};

/// Fan-triangulates every face (v0 v1 … v(k−1)) into (v0 v(i) v(i+1)), i = 1 … k−2, which
/// keeps the face's orientation and makes each k-gon a disk of k − 2 triangles (the
/// triangulation is combinatorial: a non-convex polygon may get geometrically folded
/// triangles, its topology is unchanged). Coincident vertices are always counted; when
/// `merge_coincident` is true, each group of records with equal coordinates becomes one vertex
/// (numbered in order of first occurrence), and triangles that collapse are dropped and
/// counted. Faces that list a vertex twice are left out and counted in degenerate_faces.
/// Unreferenced vertices are kept (a vertex used only by a degenerate face becomes one).
/// Example: one quad (0 1 2 3) → triangles (0 1 2), (0 2 3); polygons_triangulated = 1.
/// \throws InputError (source "polygon mesh") when a face has fewer than 3 vertices or an
///   index ≥ positions.size() (a PolygonMesh not made by the readers).
/// Complexity: O(V log V + total face size).
[[nodiscard]] TriangulatedMesh to_triangle_complex(const PolygonMesh& mesh, bool merge_coincident);

}  // namespace isopeel::verify
