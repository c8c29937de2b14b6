/// \file alpha_complex.cpp
/// C_α(P) by classifying the simplices of one Delaunay triangulation with exact predicates.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <isopeel/reference/alpha_complex.hpp>
#include <isopeel/verify/errors.hpp>

namespace isopeel::reference {
namespace {

/// Largest |coordinate| accepted (see prepare()).
constexpr double kLargestCoordinate = 1e150;

/// A double as the shortest text that reads back to it ("1e-200", "0.5").
std::string shortest(double x) {
  std::ostringstream out;
  out << x;
  if (std::strtod(out.str().c_str(), nullptr) != x) {
    out.str("");
    out << std::setprecision(std::numeric_limits<double>::max_digits10) << x;
  }
  return out.str();
}

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_3;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<VertexId, Kernel>;
// Cell info: bit 0 = the cell is in C_α; bit 1 + i = its facet i is in C_α.
using CellBase =
    CGAL::Triangulation_cell_base_with_info_3<std::uint8_t, Kernel,
                                              CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using SequentialDt = CGAL::Delaunay_triangulation_3<
    Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase, CGAL::Sequential_tag>>;
#ifdef CGAL_LINKED_WITH_TBB
using ParallelDt = CGAL::Delaunay_triangulation_3<
    Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase, CGAL::Parallel_tag>>;
#endif

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::uint64_t edge_code(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// Everything that does not depend on the triangulation type.
struct Prepared {
  std::vector<std::pair<CgalPoint, VertexId>> unique;  // first occurrence of each point
  std::vector<VertexId> vertex_ids;                    // their indices, sorted
  std::size_t duplicates = 0;
};

Prepared prepare(const std::vector<Point3>& points, const std::string& source) {
  if (points.size() < 4) {
    throw InputError(source + ": " + std::to_string(points.size()) +
                     " points; the α-complex needs at least 4");
  }
  if (points.size() > std::numeric_limits<VertexId>::max()) {
    throw InputError(source + ": too many points for 32-bit vertex ids");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (const double x : points[i]) {
      if (!std::isfinite(x)) {
        throw InputError(source + ": point " + std::to_string(i) +
                         " has a NaN or infinite coordinate");
      }
      // Squared distances and radii are computed in double (nearest neighbours, α²): with
      // |x| ≤ 1e150 they stay below 1.2e301, beyond that they overflow to inf.
      if (std::fabs(x) > kLargestCoordinate) {
        throw InputError(source + ": point " + std::to_string(i) + " has coordinate " +
                         shortest(x) + ": coordinates too large (|x| > 1e150, squared " +
                         "distances would overflow); rescale the points");
      }
    }
  }
  std::vector<VertexId> order(points.size());
  std::iota(order.begin(), order.end(), VertexId{0});
  // Stable: among equal points the smallest index comes first and is kept.
  std::stable_sort(order.begin(), order.end(),
                   [&](VertexId a, VertexId b) { return points[a] < points[b]; });
  Prepared out;
  out.unique.reserve(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && points[order[k]] == points[order[k - 1]]) {
      ++out.duplicates;
      continue;
    }
    const Point3& p = points[order[k]];
    out.unique.emplace_back(CgalPoint(p[0], p[1], p[2]), order[k]);
    out.vertex_ids.push_back(order[k]);
  }
  if (out.unique.size() < 4) {
    throw InputError(source + ": only " + std::to_string(out.unique.size()) +
                     " distinct points; the α-complex needs at least 4 not coplanar");
  }
  std::sort(out.vertex_ids.begin(), out.vertex_ids.end());
  return out;
}

template <class Dt>
void classify(const Dt& dt, double alpha_squared, SimplexLists& lists) {
  const auto& traits = dt.geom_traits();
  const auto radius = traits.compare_squared_radius_3_object();
  const auto side = traits.side_of_bounded_sphere_3_object();
  const auto in_ball = [&](const CgalPoint& p, const CgalPoint& q, const CgalPoint& r,
                           const CgalPoint& s) {
    return side(p, q, r, s) == CGAL::ON_BOUNDED_SIDE;
  };
  const auto info = [](const auto& cell, int i) { return cell->vertex(i)->info(); };
  const auto point = [](const auto& cell, int i) -> const CgalPoint& {
    return cell->vertex(i)->point();
  };

  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) c->info() = 0;
  // Cells.
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    if (radius(point(c, 0), point(c, 1), point(c, 2), point(c, 3), alpha_squared) != CGAL::LARGER) {
      c->info() = 1;
      lists.tetrahedra.push_back({info(c, 0), info(c, 1), info(c, 2), info(c, 3)});
    }
  }
  // Facets, each once: from its finite cell with the smaller handle.
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      const bool n_finite = !dt.is_infinite(n);
      if (n_finite && n < c) continue;
      const int a = Dt::vertex_triple_index(i, 0);
      const int b = Dt::vertex_triple_index(i, 1);
      const int d = Dt::vertex_triple_index(i, 2);
      bool in = (c->info() & 1) != 0 || (n_finite && (n->info() & 1) != 0);
      if (!in && radius(point(c, a), point(c, b), point(c, d), alpha_squared) != CGAL::LARGER) {
        const int m = n->index(c);
        in = !in_ball(point(c, a), point(c, b), point(c, d), point(c, i)) &&
             (!n_finite || !in_ball(point(c, a), point(c, b), point(c, d), point(n, m)));
      }
      if (in) {
        c->info() = static_cast<std::uint8_t>(c->info() | (2u << i));
        n->info() = static_cast<std::uint8_t>(n->info() | (2u << n->index(c)));
        lists.triangles.push_back({info(c, a), info(c, b), info(c, d)});
      }
    }
  }
  // Edges not on an in-facet (the edges of in-facets come with the closure): short ones are
  // candidates, rejected when some incident cell has a vertex strictly inside their
  // diametral sphere (the union of the cells' other vertices is the edge's link).
  std::vector<std::uint64_t> candidates;
  std::vector<std::uint64_t> rejected;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        int k = 0;
        while (k == i || k == j) ++k;
        const int l = 6 - i - j - k;
        if ((c->info() & ((2u << k) | (2u << l))) != 0) continue;  // on an in-facet of c
        if (radius(point(c, i), point(c, j), alpha_squared) == CGAL::LARGER) continue;
        const CgalPoint& p = point(c, i);
        const CgalPoint& q = point(c, j);
        const bool attached = side(p, q, point(c, k)) == CGAL::ON_BOUNDED_SIDE ||
                              side(p, q, point(c, l)) == CGAL::ON_BOUNDED_SIDE;
        (attached ? rejected : candidates).push_back(edge_code(info(c, i), info(c, j)));
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::sort(rejected.begin(), rejected.end());
  rejected.erase(std::unique(rejected.begin(), rejected.end()), rejected.end());
  std::vector<std::uint64_t> kept;
  std::set_difference(candidates.begin(), candidates.end(), rejected.begin(), rejected.end(),
                      std::back_inserter(kept));
  lists.edges.reserve(kept.size());
  for (const std::uint64_t code : kept) {
    lists.edges.push_back({static_cast<VertexId>(code >> 32), static_cast<VertexId>(code)});
  }
}

template <class Dt>
double largest_nearest_neighbour(const Dt& dt, std::size_t point_count) {
  std::vector<double> nearest(point_count, std::numeric_limits<double>::infinity());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        const double d2 = CGAL::squared_distance(c->vertex(i)->point(), c->vertex(j)->point());
        double& a = nearest[c->vertex(i)->info()];
        double& b = nearest[c->vertex(j)->info()];
        a = std::min(a, d2);
        b = std::min(b, d2);
      }
    }
  }
  double largest = 0.0;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    largest = std::max(largest, nearest[v->info()]);
  }
  return std::sqrt(largest);
}

template <class Dt>
AlphaComplex run(Dt& dt, const Prepared& prepared, const std::vector<Point3>& points,
                 const AlphaComplexOptions& options, Clock::time_point start) {
  AlphaComplex out;
  out.point_count = points.size();
  out.duplicate_points = prepared.duplicates;
  if (dt.dimension() < 3) {
    throw InputError(options.source + ": all " + std::to_string(prepared.unique.size()) +
                     " distinct points are " + (dt.dimension() == 2 ? "coplanar" : "collinear") +
                     "; the α-complex needs points spanning 3-D");
  }
  out.delaunay_cells = dt.number_of_finite_cells();
  out.delaunay_seconds = seconds_since(start);

  const auto classify_start = Clock::now();
  out.largest_nearest_neighbour_distance = largest_nearest_neighbour(dt, points.size());
  out.alpha = options.alpha.value_or(options.alpha_factor * out.largest_nearest_neighbour_distance);
  if (!options.alpha.has_value() && out.largest_nearest_neighbour_distance == 0.0) {
    throw InputError(options.source +
                     ": the nearest-neighbour distances underflow to 0 in double precision "
                     "(coordinates too small, e.g. denormal); rescale the points");
  }
  if (!std::isfinite(out.alpha) || out.alpha <= 0.0) {
    throw InputError(options.source + ": α = " + shortest(out.alpha) +
                     " is not a finite positive radius");
  }
  // Simplices are classified against α² (exact predicates, but α² itself is a double).
  if (!std::isnormal(out.alpha * out.alpha)) {
    throw InputError(options.source + ": α = " + shortest(out.alpha) + ": α² " +
                     (out.alpha < 1.0 ? "underflows" : "overflows") +
                     " in double precision; rescale the points");
  }
  SimplexLists lists;
  lists.vertex_count = points.size();
  lists.vertices = prepared.vertex_ids;
  classify(dt, out.alpha * out.alpha, lists);
  out.classify_seconds = seconds_since(classify_start);

  const auto complex_start = Clock::now();
  out.complex = SimplicialComplex3(std::move(lists));
  out.complex_seconds = seconds_since(complex_start);
  return out;
}

}  // namespace

AlphaComplex alpha_complex(const std::vector<Point3>& points, const AlphaComplexOptions& options) {
  if (options.alpha.has_value() && !(std::isfinite(*options.alpha) && *options.alpha > 0.0)) {
    throw InputError(options.source + ": α must be finite and > 0");
  }
  if (!options.alpha.has_value() &&
      !(std::isfinite(options.alpha_factor) && options.alpha_factor > 0.0)) {
    throw InputError(options.source + ": the α factor must be finite and > 0");
  }
  const Prepared prepared = prepare(points, options.source);
  const auto start = Clock::now();
#ifdef CGAL_LINKED_WITH_TBB
  if (options.parallel) {
    CGAL::Bbox_3 box;
    for (const auto& [p, id] : prepared.unique) box += p.bbox();
    typename ParallelDt::Lock_data_structure locks(box, 50);
    ParallelDt dt(prepared.unique.begin(), prepared.unique.end(), &locks);
    return run(dt, prepared, points, options, start);
  }
#endif
  SequentialDt dt(prepared.unique.begin(), prepared.unique.end());
  return run(dt, prepared, points, options, start);
}

}  // namespace isopeel::reference
