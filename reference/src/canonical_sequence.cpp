/// \file canonical_sequence.cpp
/// The canonical edge sequence from a known surface (see canonical_sequence.hpp).

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <isopeel/core/hash.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/reference/canonical_sequence.hpp>
#include <isopeel/reference/dihedral_angle.hpp>
#include <isopeel/reference/sequence_io.hpp>
#include <isopeel/verify/point_grid.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

using namespace vector3;

// The end of the connected component containing s of the union of the intervals that the
// balls B(p, r) cut on the line o + s·u (u unit). Each round takes, among the balls that
// contain the current end, the one reaching farthest; a finite union of closed intervals
// makes this stop at the component's supremum. `grid` holds the positions; any query radius
// above √r2 finds every candidate, and the test below keeps exactly those within √r2.
double covered_ray_end(const verify::PointGrid& grid, const Point3& o, const Point3& u, double s,
                       double r) {
  const double r2 = r * r * (1.0 + 1e-12);  // a ball whose end is the current end is kept
  double end = s;
  for (int round = 0; round < 100000; ++round) {
    const Point3 q = o + end * u;
    double best = end;
    grid.for_each_within(q, 2.0 * r, [&](std::size_t index) {
      const Point3& p = grid.point(index);
      const Point3 w = p - o;
      const double sp = dot(w, u);
      const double d2 = dot(w, w) - sp * sp;
      const Point3 qp = p - q;
      if (dot(qp, qp) > r2 || d2 > r * r) return;
      best = std::max(best, sp + std::sqrt(r * r - d2));
    });
    if (!(best > end)) break;
    end = best;
  }
  return end;
}

}  // namespace

Point3 circumcenter(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const Point3 bp = b - a;
  const Point3 cp = c - a;
  const Point3 dp = d - a;
  const Point3 cd = cross(cp, dp);
  const Point3 db = cross(dp, bp);
  const Point3 bc = cross(bp, cp);
  const double denominator = 2.0 * dot(bp, cd);
  Point3 n{};
  for (std::size_t i = 0; i < 3; ++i) {
    n[i] = dot(bp, bp) * cd[i] + dot(cp, cp) * db[i] + dot(dp, dp) * bc[i];
  }
  return a + (1.0 / denominator) * n;
}

CanonicalSequence canonical_sequence(const PeelableComplex& k, const std::vector<Point3>& positions,
                                     double alpha, const ClosestPointFunction& closest_point,
                                     const CanonicalOptions& options) {
  if (positions.size() < k.vertex_count()) {
    throw std::invalid_argument("canonical_sequence: fewer positions than vertex ids");
  }
  if (!(alpha > 0.0) || !std::isfinite(alpha)) {
    throw std::invalid_argument("canonical_sequence: alpha must be finite and > 0");
  }
  const double r = alpha * options.ball_radius_factor;
  verify::PointGrid grid(r);
  for (const Point3& p : positions) grid.insert(p);

  CanonicalSequence result;
  for (SimplexId id = 0; id < k.tetrahedra().size(); ++id) {
    if (!k.tetrahedron_alive(id)) continue;
    CanonicalTet ct;
    ct.tet = k.tetrahedra()[id];
    const auto& t = ct.tet;
    ct.circumcenter =
        circumcenter(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]);
    ct.foot = closest_point(ct.circumcenter);
    const Point3 offset = ct.circumcenter - ct.foot.point;
    ct.s = norm(offset);
    Point3 u{};
    if (ct.s <= options.on_surface_tolerance * alpha) {
      ct.on_surface = true;
      u = ct.foot.normal;
      const double n = norm(u);
      if (n > 0.0) u = (1.0 / n) * u;
    } else {
      u = (1.0 / ct.s) * offset;
    }
    ct.s_max = covered_ray_end(grid, ct.foot.point, u, ct.s, r);
    ct.t_leave = ct.s_max > 0.0 ? 1.0 - ct.s / ct.s_max : 0.0;

    // Outward unit normal of face i (the face without vertex t[i]), scored against u.
    std::array<std::size_t, 4> order{0, 1, 2, 3};
    int positive = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      std::array<Point3, 3> f{};
      std::size_t m = 0;
      for (std::size_t j = 0; j < 4; ++j) {
        if (j != i) f[m++] = positions[t[j]];
      }
      Point3 n = cross(f[1] - f[0], f[2] - f[0]);
      if (dot(n, positions[t[i]] - f[0]) > 0.0) n = -1.0 * n;
      const double length = norm(n);
      ct.face_scores[i] = length > 0.0 ? dot(n, u) / length : 0.0;
      positive += ct.face_scores[i] > 0.0 ? 1 : 0;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return ct.face_scores[a] > ct.face_scores[b];
    });
    ct.two_up_two_down = positive == 2 && ct.face_scores[order[2]] < 0.0;
    // The two best faces lack vertices t[order[0]] and t[order[1]]: their common edge is
    // made of the other two vertices.
    std::size_t m = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      if (j != order[0] && j != order[1]) ct.edge[m++] = t[j];
    }
    result.boundary_projections += ct.foot.on_boundary ? 1 : 0;
    result.not_two_up_two_down += ct.two_up_two_down ? 0 : 1;
    result.on_surface += ct.on_surface ? 1 : 0;
    result.tets.push_back(ct);
  }
  std::stable_sort(result.tets.begin(), result.tets.end(),
                   [](const CanonicalTet& a, const CanonicalTet& b) {
                     if (a.t_leave != b.t_leave) return a.t_leave < b.t_leave;
                     return a.tet < b.tet;
                   });
  result.sequence.point_count = positions.size();
  result.sequence.points_hash = points_hash(positions);
  result.sequence.alpha = alpha;
  result.sequence.order = "canonical";
  result.sequence.steps.reserve(result.tets.size());
  for (const auto& ct : result.tets) {
    const Edge other = verify::opposite_edge(ct.tet, ct.edge);
    result.sequence.steps.push_back({ct.tet, ct.edge,
                                     dihedral_angle(positions[ct.edge[0]], positions[ct.edge[1]],
                                                    positions[other[0]], positions[other[1]])});
  }
  return result;
}

}  // namespace isopeel::reference
