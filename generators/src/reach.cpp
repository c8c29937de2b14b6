/// \file reach.cpp
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/nearest_neighbours.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/verify/point_grid.hpp>

namespace isopeel::generators {

using namespace vector3;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct DenseSample {
  std::vector<Point3> points;
  std::vector<Point3> normals;
  std::vector<bool> on_boundary;
  std::vector<Point3> conormals;  ///< outward, in the tangent plane (boundary points only)
  std::vector<Point3> tangents;   ///< of ∂Σ (boundary points only)
  std::vector<verify::Triangle> triangles;
};

DenseSample dense_sample(const Surface& surface, std::size_t resolution) {
  const auto mesh = surface.reference_mesh(resolution);
  DenseSample s;
  s.points = mesh.positions;
  s.triangles = mesh.complex.triangles;
  const std::size_t n = s.points.size();
  s.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.normals[i] = surface.closest_point(s.points[i]).normal;
  // Boundary edges: edges in exactly one triangle, with that triangle's third vertex.
  std::map<std::pair<verify::VertexId, verify::VertexId>, std::pair<int, verify::VertexId>> edges;
  for (const auto& t : mesh.complex.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      auto& entry = edges[{std::min(a, b), std::max(a, b)}];
      ++entry.first;
      entry.second = c;
    }
  }
  s.on_boundary.assign(n, false);
  s.conormals.assign(n, Point3{});
  s.tangents.assign(n, Point3{});
  std::vector<std::vector<verify::VertexId>> boundary_neighbours(n);
  // Per boundary vertex, the sum of the inward heights of its boundary triangles (from the
  // boundary edge towards the third vertex, orthogonal to the edge; unit length times the
  // edge's length, so that a degenerate edge adds nothing). Unlike the direction to the third
  // vertex itself, a height points into Σ however thin the triangle: on a clipped mesh the
  // third vertex of a sliver next to a curved boundary can lie on the hole's side of the
  // tangent line, which turned the conormal outside-in (sphere-holes: a ratio ~h/2 at each
  // such vertex, the known gap of reach estimates on trimmed surfaces).
  std::vector<Point3> inward(n, Point3{});
  for (const auto& [edge, entry] : edges) {
    if (entry.first != 1) continue;
    boundary_neighbours[edge.first].push_back(edge.second);
    boundary_neighbours[edge.second].push_back(edge.first);
    const Point3& a = s.points[edge.first];
    const Point3 along = s.points[edge.second] - a;
    const double length2 = dot(along, along);
    if (!(length2 > 0.0)) continue;
    const Point3 to_third = s.points[entry.second] - a;
    const Point3 height = to_third - (dot(to_third, along) / length2) * along;
    const Point3 weighted = std::sqrt(length2) * normalized(height);
    inward[edge.first] = inward[edge.first] + weighted;
    inward[edge.second] = inward[edge.second] + weighted;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (boundary_neighbours[i].size() != 2) continue;
    s.on_boundary[i] = true;
    // Tangent of the circle through the two boundary neighbours (second-order accurate on
    // unevenly spaced vertices, unlike the chord between the neighbours).
    const Point3 u = s.points[boundary_neighbours[i][0]] - s.points[i];
    const Point3 w = s.points[boundary_neighbours[i][1]] - s.points[i];
    const Point3 t = normalized(dot(u, u) * w - dot(w, w) * u);
    Point3 c = normalized(cross(s.normals[i], t));
    if (dot(c, inward[i]) > 0.0) c = -1.0 * c;
    s.tangents[i] = t;
    s.conormals[i] = c;
  }
  return s;
}

/// Federer ratio |v|² / (2 dist(v, Tan(Σ, x))) for the sample point i and v = y − x.
double surface_ratio(const DenseSample& s, std::size_t i, const Point3& v) {
  const double vv = dot(v, v);
  const double vn = dot(v, s.normals[i]);
  double dist2 = vn * vn;
  if (s.on_boundary[i]) {
    const double vc = dot(v, s.conormals[i]);
    if (vc > 0.0) dist2 += vc * vc;  // v leaves the tangent half-plane
  }
  return dist2 > 0.0 ? vv / (2.0 * std::sqrt(dist2)) : kInfinity;
}

}  // namespace

ReachEstimate estimate_reach_parts(const Surface& surface, const ReachOptions& options) {
  const DenseSample s = dense_sample(surface, options.resolution);
  ReachEstimate result;
  result.points = s.points.size();

  // Pairs closer than a third of the median edge length are skipped: their ratio is
  // dominated by position errors (an error δ off Σ changes |v|²/(2|v·n|) by ~δ/|v|² in
  // relative terms) and carries no information beyond the pairs at mesh spacing.
  std::vector<double> lengths;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k)
      lengths.push_back(distance(s.points[t[k]], s.points[t[(k + 1) % 3]]));
  }
  std::nth_element(lengths.begin(),
                   lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2),
                   lengths.end());
  const double too_close = lengths.empty() ? 0.0 : lengths[lengths.size() / 2] / 3.0;

  // reach(∂Σ): all pairs of boundary points, tangent-line distance.
  std::vector<std::size_t> boundary;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.on_boundary[i]) boundary.push_back(i);
  }
  result.boundary_points = boundary.size();
  result.boundary_reach = kInfinity;
  for (const auto i : boundary) {
    for (const auto j : boundary) {
      if (i == j) continue;
      const Point3 v = s.points[j] - s.points[i];
      if (norm(v) < too_close) continue;
      const Point3 off_line = v - dot(v, s.tangents[i]) * s.tangents[i];
      const double d = norm(off_line);
      if (d > 0.0) result.boundary_reach = std::min(result.boundary_reach, dot(v, v) / (2.0 * d));
    }
  }

  // reach(Σ): ratio ≥ |v|/2, so only pairs closer than 2 × (current best) can lower the
  // answer. Grow the search radius until it exceeds twice the best ratio found.
  const auto box = surface.bounding_box();
  const double diagonal = distance(box[0], box[1]);
  const verify::PointGrid grid(s.points);
  double cap = result.boundary_reach / 2.0;  // only values below the boundary term matter
  double radius = std::min(8.0 * grid.cell_size(), 2.0 * cap);
  double best = kInfinity;
  for (;;) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      grid.for_each_within(s.points[i], radius, [&](std::size_t j) {
        const Point3 v = s.points[j] - s.points[i];
        if (j != i && norm(v) >= too_close) best = std::min(best, surface_ratio(s, i, v));
      });
    }
    const double needed = 2.0 * std::min(best, cap);
    if (needed <= radius || radius >= 2.0 * diagonal) break;
    radius = std::min(needed * 1.0001, 2.0 * diagonal);
  }
  result.surface_reach = best;
  result.rho = std::min(result.surface_reach, result.boundary_reach / 2.0);
  return result;
}

double estimate_reach(const Surface& surface, const ReachOptions& options) {
  return estimate_reach_parts(surface, options).rho;
}

}  // namespace isopeel::generators
