/// \file flatness.cpp
/// Dihedral angles and ε-flatness types (see flatness.hpp).

#include <cmath>
#include <numbers>

#include <isopeel/core/vector3.hpp>
#include <isopeel/reference/flatness.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

using namespace vector3;

// Whether p projects orthogonally into the interior of triangle abc (barycentric coordinates
// of the projection all > 0, computed from signed areas against the triangle's normal).
bool projects_inside(const Point3& p, const Point3& a, const Point3& b, const Point3& c) {
  const Point3 n = cross(b - a, c - a);
  const double wa = dot(cross(b - p, c - p), n);
  const double wb = dot(cross(c - p, a - p), n);
  const double wc = dot(cross(a - p, b - p), n);
  return wa > 0.0 && wb > 0.0 && wc > 0.0;
}

}  // namespace

std::array<double, 6> dihedral_angles(const std::vector<Point3>& positions,
                                      const Tetrahedron& tet) {
  const auto edges = verify::edges_of(tet);
  std::array<double, 6> angles{};
  for (std::size_t i = 0; i < 6; ++i) {
    const Edge other = verify::opposite_edge(tet, edges[i]);
    angles[i] = dihedral_angle(positions[edges[i][0]], positions[edges[i][1]], positions[other[0]],
                               positions[other[1]]);
  }
  return angles;
}

double dihedral_angle_at(const std::vector<Point3>& positions, const Tetrahedron& tet,
                         const Edge& edge) {
  const Edge other = verify::opposite_edge(tet, edge);
  return dihedral_angle(positions[edge[0]], positions[edge[1]], positions[other[0]],
                        positions[other[1]]);
}

TetFlatness classify_tet(const std::vector<Point3>& positions, const Tetrahedron& tet,
                         const FlatnessOptions& options) {
  TetFlatness f;
  f.tet = tet;
  f.dihedral = dihedral_angles(positions, tet);
  const double theta = options.threshold;
  int large = 0;
  int small = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    f.large[i] = f.dihedral[i] >= std::numbers::pi - theta;
    large += f.large[i] ? 1 : 0;
    small += f.dihedral[i] <= theta ? 1 : 0;
  }
  f.type = Flatness::NotFlat;
  if (large + small != 6) return f;
  if (large == 2) {
    // Edge i and edge 5 − i are opposite (edges_of's order).
    for (std::size_t i = 0; i < 3; ++i) {
      if (f.large[i] && f.large[5 - i]) f.type = Flatness::TwoTwoFlat;
    }
  } else if (large == 3) {
    const auto edges = verify::edges_of(tet);
    for (std::size_t k = 0; k < 4; ++k) {
      const VertexId v = tet[k];
      bool all_at_v = true;
      for (std::size_t i = 0; i < 6; ++i) {
        const bool at_v = edges[i][0] == v || edges[i][1] == v;
        if (at_v != f.large[i]) all_at_v = false;
      }
      if (!all_at_v) continue;
      std::array<VertexId, 3> rest{};
      std::size_t n = 0;
      for (const VertexId w : tet) {
        if (w != v) rest[n++] = w;
      }
      if (projects_inside(positions[v], positions[rest[0]], positions[rest[1]],
                          positions[rest[2]])) {
        f.type = Flatness::OneThreeFlat;
      }
    }
  }
  return f;
}

bool is_top_down_peel(const std::vector<Point3>& positions, const Tetrahedron& tet,
                      const Edge& edge, const FlatnessOptions& options) {
  return dihedral_angle_at(positions, tet, edge) >= std::numbers::pi - options.threshold;
}

FlatnessReport classify_tets(const std::vector<Point3>& positions,
                             const std::vector<Tetrahedron>& tets, const FlatnessOptions& options) {
  FlatnessReport report;
  report.tets.reserve(tets.size());
  for (const auto& tet : tets) {
    report.tets.push_back(classify_tet(positions, tet, options));
    switch (report.tets.back().type) {
      case Flatness::TwoTwoFlat:
        ++report.two_two_flat;
        break;
      case Flatness::OneThreeFlat:
        ++report.one_three_flat;
        break;
      case Flatness::NotFlat:
        ++report.not_flat;
        break;
    }
  }
  return report;
}

SequenceTopDown top_down_steps(const std::vector<Point3>& positions, const PeelSequence& sequence,
                               const FlatnessOptions& options) {
  SequenceTopDown result;
  for (std::size_t i = 0; i < sequence.steps.size(); ++i) {
    if (is_top_down_peel(positions, sequence.steps[i].tet, sequence.steps[i].edge, options)) {
      ++result.top_down;
    } else {
      result.not_top_down_steps.push_back(i);
    }
  }
  return result;
}

std::string_view to_string(Flatness type) {
  switch (type) {
    case Flatness::TwoTwoFlat:
      return "2-2-flat";
    case Flatness::OneThreeFlat:
      return "1-3-flat";
    case Flatness::NotFlat:
      return "not flat";
  }
  return "not flat";
}

}  // namespace isopeel::reference
