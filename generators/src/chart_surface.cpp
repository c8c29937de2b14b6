/// \file chart_surface.cpp
#include <algorithm>
#include <cmath>
#include <limits>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/vector3.hpp>
#include <isopeel/generators/chart_surface.hpp>
#include <isopeel/generators/random.hpp>
#include <isopeel/generators/reach.hpp>
#include <isopeel/verify/point_grid.hpp>

#include "gauss_legendre.hpp"

namespace isopeel::generators {

using namespace detail;
using namespace vector3;

namespace {

constexpr std::size_t kGuessU = 96;
constexpr std::size_t kGuessV = 48;
constexpr std::size_t kAreaCells = 64;

/// Calls f(u, v, w) at the 4×4 Gauss-Legendre nodes of each of the kAreaCells² cells of the
/// parameter rectangle, w the product of the two node weights.
template <class F>
void for_each_area_node(const ChartDomain& d, F&& f) {
  const double hu = (d.u1 - d.u0) / kAreaCells;
  const double hv = (d.v1 - d.v0) / kAreaCells;
  for (std::size_t i = 0; i < kAreaCells; ++i) {
    for (std::size_t j = 0; j < kAreaCells; ++j) {
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) {
          const double u = d.u0 + hu * (static_cast<double>(i) + 0.5 + 0.5 * kGaussNodes[a]);
          const double v = d.v0 + hv * (static_cast<double>(j) + 0.5 + 0.5 * kGaussNodes[b]);
          f(u, v, kGaussWeights[a] * kGaussWeights[b]);
        }
      }
    }
  }
}

}  // namespace

ChartSurface::ChartSurface(ChartDefinition definition) : def_(std::move(definition)) {
  const auto& d = def_.domain;
  if (!(d.u1 > d.u0) || !(d.v1 > d.v0)) {
    throw InputError(def_.name + ": empty parameter rectangle");
  }
  // The area-element bound on the quadrature nodes of compute_area() plus the cell corners.
  double jmax = 0.0;
  for_each_area_node(
      d, [&](double u, double v, double) { jmax = std::max(jmax, area_element(u, v)); });
  const double hu = (d.u1 - d.u0) / kAreaCells;
  const double hv = (d.v1 - d.v0) / kAreaCells;
  for (std::size_t i = 0; i <= kAreaCells; ++i) {
    for (std::size_t j = 0; j <= kAreaCells; ++j) {
      jmax = std::max(jmax, area_element(d.u0 + hu * static_cast<double>(i),
                                         d.v0 + hv * static_cast<double>(j)));
    }
  }
  jacobian_bound_ = 1.05 * jmax;

  // Initial guesses for closest_point: the exact points of a 96×48 parameter grid. A pole
  // row is replaced by a row a quarter step inside: at the pole S_u = 0, so Levenberg-
  // Marquardt started there cannot move u (its damping scales with |S_u|²) and would return
  // the pole itself for every query near it.
  std::vector<Point3> points;
  points.reserve((kGuessU + 1) * (kGuessV + 1));
  for (std::size_t i = 0; i <= kGuessU; ++i) {
    for (std::size_t j = 0; j <= kGuessV; ++j) {
      double row = static_cast<double>(j);
      if (j == 0 && d.pole_at_v0) row = 0.25;
      if (j == kGuessV && d.pole_at_v1) row = static_cast<double>(kGuessV) - 0.25;
      const Parameters p{d.u0 + (d.u1 - d.u0) * static_cast<double>(i) / kGuessU,
                         d.v0 + (d.v1 - d.v0) * row / kGuessV};
      guess_parameters_.push_back(p);
      points.push_back(evaluate(p.u, p.v));
    }
  }
  Point3 lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const double margin = 0.05 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  for (int k = 0; k < 3; ++k) {
    lo[k] -= margin;
    hi[k] += margin;
  }
  box_ = {lo, hi};
  guess_grid_ = std::make_shared<const verify::PointGrid>(points);
}

void ChartSurface::derivatives(double u, double v, Point3& su, Point3& sv) const {
  const auto& d = def_.domain;
  const double hu = 1e-6 * (d.u1 - d.u0);
  const double hv = 1e-6 * (d.v1 - d.v0);
  // Central differences; at a side that is not identified, one-sided (still O(h²)).
  const bool u_open = d.u_sides == USides::Open;
  double ua = u - hu, ub = u + hu;
  if (u_open) {
    ua = std::max(ua, d.u0);
    ub = std::min(ub, d.u1);
  }
  double va = v - hv, vb = v + hv;
  if (!d.v_periodic) {
    va = std::max(va, d.v0);
    vb = std::min(vb, d.v1);
  }
  su = (1.0 / (ub - ua)) * (evaluate(ub, v) - evaluate(ua, v));
  sv = (1.0 / (vb - va)) * (evaluate(u, vb) - evaluate(u, va));
}

Point3 ChartSurface::normal(double u, double v) const {
  const auto& d = def_.domain;
  Point3 su, sv;
  derivatives(u, v, su, sv);
  Point3 n = cross(su, sv);
  const double scale = norm(su) * norm(sv);
  if (norm(n) <= 1e-9 * std::max(scale, 1e-300)) {
    // A pole: the normal is the limit from inside; the area element vanishes there.
    const double step = 1e-7 * (d.v1 - d.v0);
    const double vin = v - d.v0 < d.v1 - v ? v + step : v - step;
    derivatives(u, vin, su, sv);
    n = cross(su, sv);
  }
  return normalized(n);
}

ChartSurface::Parameters ChartSurface::wrap(Parameters p) const {
  const auto& d = def_.domain;
  const double pu = d.u1 - d.u0;
  if (d.u_sides == USides::Open) {
    p.u = std::clamp(p.u, d.u0, d.u1);
  } else {
    const double turns = std::floor((p.u - d.u0) / pu);
    p.u -= turns * pu;
    if (p.u >= d.u1) p.u = d.u0;  // rounding
    if (d.u_sides == USides::Twisted && static_cast<long long>(turns) % 2 != 0) {
      p.v = d.v0 + d.v1 - p.v;
    }
  }
  const double pv = d.v1 - d.v0;
  if (d.v_periodic) {
    p.v -= std::floor((p.v - d.v0) / pv) * pv;
    if (p.v >= d.v1) p.v = d.v0;
  } else {
    p.v = std::clamp(p.v, d.v0, d.v1);
  }
  return p;
}

bool ChartSurface::on_boundary(const Parameters& p) const {
  const auto& d = def_.domain;
  const double tu = def_.solver.boundary_tolerance * (d.u1 - d.u0);
  const double tv = def_.solver.boundary_tolerance * (d.v1 - d.v0);
  if (d.u_sides == USides::Open && (p.u <= d.u0 + tu || p.u >= d.u1 - tu)) return true;
  if (!d.v_periodic) {
    if (!d.pole_at_v0 && p.v <= d.v0 + tv) return true;
    if (!d.pole_at_v1 && p.v >= d.v1 - tv) return true;
  }
  return false;
}

double ChartSurface::area_element(double u, double v) const {
  Point3 su, sv;
  derivatives(u, v, su, sv);
  return norm(cross(su, sv));
}

ClosestPoint ChartSurface::closest_point(const Point3& query) const {
  return foot(query, descend(query, guess_parameters_[guess_grid_->nearest(query)]));
}

ClosestPoint ChartSurface::foot(const Point3& query, ChartParameters p) const {
  ClosestPoint result;
  result.point = evaluate(p.u, p.v);
  result.normal = normal(p.u, p.v);
  result.distance = distance(result.point, query);
  result.on_boundary = on_boundary(p);
  return result;
}

ChartParameters ChartSurface::descend(const Point3& query, ChartParameters start) const {
  return polish(query, levenberg_marquardt(query, start));
}

std::array<bool, 2> ChartSurface::held_at_bound(const Parameters& p, double gu, double gv) const {
  const auto& d = def_.domain;
  const double tu = def_.solver.parameter_tolerance * (d.u1 - d.u0);
  const double tv = def_.solver.parameter_tolerance * (d.v1 - d.v0);
  const bool u_open = d.u_sides == USides::Open;
  return {u_open && ((p.u <= d.u0 + tu && gu > 0) || (p.u >= d.u1 - tu && gu < 0)),
          !d.v_periodic && ((p.v <= d.v0 + tv && gv > 0) || (p.v >= d.v1 - tv && gv < 0))};
}

ChartSurface::Parameters ChartSurface::levenberg_marquardt(const Point3& query,
                                                           Parameters p) const {
  const auto& d = def_.domain;
  const ChartSolverTolerances& tol = def_.solver;
  auto cost_of = [&](const Parameters& q) {
    const Point3 r = evaluate(q.u, q.v) - query;
    return dot(r, r);
  };
  double cost = cost_of(p);
  double lambda = tol.initial_damping;
  for (int iteration = 0; iteration < tol.max_descent_steps; ++iteration) {
    Point3 su, sv;
    derivatives(p.u, p.v, su, sv);
    const Point3 r = evaluate(p.u, p.v) - query;
    const double a = dot(su, su), b = dot(su, sv), c = dot(sv, sv);
    const double gu = dot(su, r), gv = dot(sv, r);
    // Sides that are not identified are constraints: a coordinate at its bound whose
    // descent direction points outward is held fixed (projected Levenberg-Marquardt).
    const auto [hold_u, hold_v] = held_at_bound(p, gu, gv);
    const double a_damped = a + lambda * a + 1e-30;
    const double c_damped = c + lambda * c + 1e-30;
    double du = 0.0, dv = 0.0;
    if (hold_u && hold_v) {
      break;
    } else if (hold_u) {
      dv = -gv / c_damped;
    } else if (hold_v) {
      du = -gu / a_damped;
    } else {
      const double det = a_damped * c_damped - b * b;
      if (std::abs(det) < 1e-300) {
        du = -gu / a_damped;
        dv = -gv / c_damped;
      } else {
        du = (-gu * c_damped + gv * b) / det;
        dv = (-gv * a_damped + gu * b) / det;
      }
    }
    const Parameters trial = wrap({p.u + du, p.v + dv});
    const double trial_cost = cost_of(trial);
    if (trial_cost <= cost) {
      const bool converged =
          cost - trial_cost <= tol.cost_tolerance_absolute + tol.cost_tolerance_relative * cost &&
          std::abs(du) <= tol.parameter_tolerance * (d.u1 - d.u0) &&
          std::abs(dv) <= tol.parameter_tolerance * (d.v1 - d.v0);
      p = trial;
      cost = trial_cost;
      lambda = std::max(lambda / 4.0, tol.min_damping);
      if (converged) break;
    } else {
      lambda *= 8.0;
      if (lambda > tol.max_damping) break;
    }
  }
  return p;
}

// The cost |S − q|² cannot resolve tangential errors below ~1e-8 |S − q| in double
// precision, the gradient can; so Gauss-Newton steps are taken while the projected gradient
// (tangential residual) shrinks.
ChartSurface::Parameters ChartSurface::polish(const Point3& query, Parameters p) const {
  const auto tangential = [&](const Parameters& q, Point3& su, Point3& sv) {
    derivatives(q.u, q.v, su, sv);
    const Point3 r = evaluate(q.u, q.v) - query;
    const double gu = dot(su, r), gv = dot(sv, r);
    const auto [hold_u, hold_v] = held_at_bound(q, gu, gv);
    return std::array<double, 2>{hold_u ? 0.0 : gu, hold_v ? 0.0 : gv};
  };
  const auto residual = [](const std::array<double, 2>& g, const Point3& su, const Point3& sv) {
    return std::hypot(g[0] / std::max(norm(su), 1e-300), g[1] / std::max(norm(sv), 1e-300));
  };
  for (int iteration = 0; iteration < def_.solver.max_polish_steps; ++iteration) {
    Point3 su, sv;
    const auto g = tangential(p, su, sv);
    const double size = residual(g, su, sv);
    if (size == 0.0) break;
    const double a = dot(su, su), b = dot(su, sv), c = dot(sv, sv);
    double du = 0.0, dv = 0.0;
    if (g[0] == 0.0) {
      dv = -g[1] / c;
    } else if (g[1] == 0.0) {
      du = -g[0] / a;
    } else {
      const double det = a * c - b * b;
      if (!(std::abs(det) > 1e-300)) break;
      du = (-g[0] * c + g[1] * b) / det;
      dv = (-g[1] * a + g[0] * b) / det;
    }
    const Parameters trial = wrap({p.u + du, p.v + dv});
    Point3 trial_su, trial_sv;
    const auto trial_g = tangential(trial, trial_su, trial_sv);
    if (!(residual(trial_g, trial_su, trial_sv) < size)) break;
    p = trial;
  }
  return p;
}

double ChartSurface::compute_area() const {
  const auto& d = def_.domain;
  double area = 0.0;
  for_each_area_node(d, [&](double u, double v, double w) { area += w * area_element(u, v); });
  return area * ((d.u1 - d.u0) / kAreaCells) * ((d.v1 - d.v0) / kAreaCells) / 4.0;
}

ChartParameters ChartSurface::random_parameters(Engine& engine) const {
  const auto& d = def_.domain;
  for (;;) {
    const double u = uniform(engine, d.u0, d.u1);
    const double v = uniform(engine, d.v0, d.v1);
    const double accept = uniform01(engine);
    if (accept * jacobian_bound_ < area_element(u, v)) return {u, v};
  }
}

SurfacePoint ChartSurface::random_point(Engine& engine) const {
  const ChartParameters p = random_parameters(engine);
  return {evaluate(p.u, p.v), normal(p.u, p.v)};
}

verify::TriangleMesh ChartSurface::reference_mesh(std::size_t resolution) const {
  if (resolution < 8) {
    throw InputError(def_.name + ": reference mesh resolution must be at least 8, got " +
                     std::to_string(resolution));
  }
  const auto& d = def_.domain;
  // Lengths of the two parameter directions, along the middle lines.
  auto length = [&](bool along_u) {
    double total = 0.0;
    Point3 previous{};
    for (int k = 0; k <= 64; ++k) {
      const double t = k / 64.0;
      const Point3 x = along_u ? evaluate(d.u0 + t * (d.u1 - d.u0), 0.5 * (d.v0 + d.v1))
                               : evaluate(0.5 * (d.u0 + d.u1), d.v0 + t * (d.v1 - d.v0));
      if (k > 0) total += distance(x, previous);
      previous = x;
    }
    return total;
  };
  const std::size_t nu = resolution;
  const double ratio = length(false) / std::max(length(true), 1e-300);
  const std::size_t nv =
      std::max<std::size_t>(4, static_cast<std::size_t>(std::lround(ratio * double(nu))));
  std::vector<double> us(nu + 1), vs(nv + 1);
  for (std::size_t i = 0; i <= nu; ++i) {
    us[i] = d.u0 + (d.u1 - d.u0) * static_cast<double>(i) / static_cast<double>(nu);
  }
  for (std::size_t j = 0; j <= nv; ++j) {
    vs[j] = d.v0 + (d.v1 - d.v0) * static_cast<double>(j) / static_cast<double>(nv);
  }
  return grid_mesh(us, vs).mesh;
}

ChartMesh ChartSurface::grid_mesh(const std::vector<double>& us,
                                  const std::vector<double>& vs) const {
  const auto& d = def_.domain;
  if (us.size() < 2 || vs.size() < 2) {
    throw InputError(def_.name + ": a grid mesh needs at least 2 lines in each direction");
  }
  const std::size_t nu = us.size() - 1;
  const std::size_t nv = vs.size() - 1;
  // Grid node (i, j), i ∈ [0, nu], j ∈ [0, nv], to its vertex after the identifications.
  const std::size_t cols = d.u_sides == USides::Open ? nu + 1 : nu;
  const std::size_t rows = d.v_periodic ? nv : nv + 1;
  std::vector<std::int64_t> id(cols * rows, -1);
  ChartMesh result;
  verify::TriangleMesh& mesh = result.mesh;
  std::int64_t pole0 = -1, pole1 = -1;
  auto vertex = [&](std::size_t i, std::size_t j) -> verify::VertexId {
    if (i == nu && d.u_sides != USides::Open) {
      i = 0;
      if (d.u_sides == USides::Twisted) j = nv - j;
    }
    if (j == nv && d.v_periodic) j = 0;
    std::int64_t* slot = &id[i * rows + j];
    if (j == 0 && d.pole_at_v0) slot = &pole0;
    if (j == nv && d.pole_at_v1) slot = &pole1;
    if (*slot < 0) {
      *slot = static_cast<std::int64_t>(mesh.positions.size());
      mesh.positions.push_back(evaluate(us[i], vs[j]));
      result.parameters.push_back({us[i], vs[j]});
    }
    return static_cast<verify::VertexId>(*slot);
  };
  for (std::size_t i = 0; i < nu; ++i) {
    for (std::size_t j = 0; j < nv; ++j) {
      const auto a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                 e = vertex(i, j + 1);
      for (const verify::Triangle& t : {verify::Triangle{a, b, c}, verify::Triangle{a, c, e}}) {
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh.complex.triangles.push_back(t);
      }
    }
  }
  mesh.complex.vertex_count = mesh.positions.size();
  return result;
}

}  // namespace isopeel::generators
