#pragma once
/// \file openmesh_interop.hpp
/// The topology report for meshes held as OpenMesh triangle meshes, and a check of whether
/// such a mesh still represents the raw faces it was built from.
///
/// Why the check: a halfedge mesh cannot hold a non-orientable or non-manifold surface.
/// OpenMesh's add_face refuses a face that would create a "complex edge" or vertex (it
/// returns an invalid handle), and OpenMesh's importer then retries with duplicated
/// vertices, so a Möbius band read through OpenMesh is silently cut open into a different
/// (orientable) surface. Topology computed on such a mesh is the topology of the cut surface.

#include <cstddef>
#include <string>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::verify {

/// The OpenMesh mesh type library users hold.
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

/// The faces of `mesh` as raw indices: vertex v is `mesh`'s vertex with idx() v, face f its
/// face with idx() f, corners in the halfedge order of the face. Deleted (not yet garbage
/// collected) vertices and faces keep their index range slot; deleted faces are skipped.
/// Complexity: O(V + F).
[[nodiscard]] TriangleComplex to_triangle_complex(const TriMesh& mesh);

/// topology(to_triangle_complex(mesh)): the same report as for raw faces.
[[nodiscard]] TopologyReport topology(const TriMesh& mesh);

/// Whether an OpenMesh mesh represents raw faces faithfully.
struct Faithfulness {
  bool faithful = false;  ///< same vertex count, and the same faces (see below)
  std::size_t mesh_vertices = 0;
  std::size_t raw_vertices = 0;
  std::size_t mesh_faces = 0;
  std::size_t raw_faces = 0;
  std::size_t raw_faces_missing = 0;  ///< raw faces (as vertex sets) the mesh does not have
  std::size_t mesh_faces_extra = 0;   ///< mesh faces (as vertex sets) not among the raw ones
  std::string explanation;            ///< one line: "faithful" or what differs
};

/// Compares `mesh` with the raw faces it should hold: the vertex counts must be equal and
/// the faces equal as multisets of vertex sets (orientation and order ignored; OpenMesh may
/// reorder the corners of a face). Degenerate raw faces count as missing, since a TriMesh
/// cannot hold them. Complexity: O(F log F).
[[nodiscard]] Faithfulness check_openmesh_faithful(const TriMesh& mesh, const TriangleComplex& raw);

}  // namespace isopeel::verify
