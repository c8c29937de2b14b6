#pragma once
/// \file surface_mesh.hpp
/// A triangle complex with positions (e.g. PEEL's output) as an OpenMesh halfedge mesh, for
/// complexes a halfedge mesh can hold.

#include <optional>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// OpenMesh traits with double-precision points (OpenMesh's default is float, which would
/// move the vertices: 0.1 becomes 0.10000000149011612).
struct DoublePrecisionTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

/// A triangle mesh with double coordinates.
using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<DoublePrecisionTraits>;

/// `surface` as a SurfaceMesh: vertex i is positions[i] for every i < vertex_count
/// (unreferenced vertices included, so ids are kept), faces coherently oriented by
/// orient_consistently, in the order of `surface`.
/// Returns std::nullopt when the complex cannot be a halfedge mesh: a component that is
/// non-orientable (a Möbius band) or non-manifold, or a face OpenMesh refuses (a vertex
/// whose star is two disks meeting at it).
/// \pre positions.size() ≥ surface.vertex_count (else std::invalid_argument).
/// Complexity: O(V + F log F).
[[nodiscard]] std::optional<SurfaceMesh> to_surface_mesh(const TriangleComplex& surface,
                                                         const std::vector<Point3>& positions);

}  // namespace isopeel::verify
