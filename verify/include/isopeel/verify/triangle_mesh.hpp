#pragma once
/// \file triangle_mesh.hpp
/// A triangle complex with coordinates beside it: what the generators' reference meshes, the
/// CGAL reconstructors and the mesh readers (after triangulating) produce.

#include <vector>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// Vertex positions and a triangle complex over them: positions[i] is vertex i of `complex`,
/// complex.vertex_count == positions.size().
struct TriangleMesh {
  std::vector<Point3> positions;
  TriangleComplex complex;
};

}  // namespace isopeel::verify
