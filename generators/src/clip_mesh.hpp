#pragma once
/// \file clip_mesh.hpp
/// Cutting a reference mesh along a level set (internal helper of the trimmed surfaces).

#include <functional>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators::detail {

/// Point of the cut on the edge from vertex `inside` (level < 0) to vertex `outside`
/// (level ≥ 0), exactly on the trimmed surface's boundary.
using CutPoint = std::function<Point3(verify::VertexId inside, verify::VertexId outside)>;

/// Removes the part {level < 0} of `mesh` (level: one value per vertex): triangles with all
/// vertices inside are dropped, triangles across the level set are split at one cut vertex
/// per cut edge, shared by both triangles of the edge (so the cut has no duplicated vertices:
/// a cut point within 1e-9 of the edge's length from an end lying on the cut is shared by all
/// edges of that end, and the degenerate pieces are dropped).
/// Vertices no triangle uses any more are dropped. Complexity: O(triangles).
void clip_mesh(verify::TriangleMesh& mesh, const std::vector<double>& level, const CutPoint& cut);

}  // namespace isopeel::generators::detail
