#pragma once
/// \file peel.hpp
/// The peel step (paper §2.2) and the greedy PEEL loop (§3.4, step 2) on a
/// PeelableComplex, with the exact order documented in docs/peel.md.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <isopeel/reference/dihedral_angle.hpp>
#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/reference/peelable_complex.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// Whether tetrahedron `s` is peelable by its edge `e` in K (paper §2.2): s and e are alive,
/// e is an edge of s, and the only alive triangles containing e are the two triangles of s
/// on e. (Then no other tetrahedron contains e either: it would bring a third triangle.)
/// Returns false when e is not an edge of s. Complexity: O(1).
[[nodiscard]] bool is_peelable(const PeelableComplex& k, SimplexId s, SimplexId e);

/// Peels s by e: K --e--> K' removes s, its two triangles on e, and e (§2.2). χ is kept
/// (−1 tetrahedron, −2 triangles, −1 edge). \throws std::invalid_argument when
/// !is_peelable(k, s, e) (a bug in the caller: nothing is changed). Complexity: O(1).
void peel_step(PeelableComplex& k, SimplexId s, SimplexId e);

/// The order in which PEEL picks among the peelable (tetrahedron, edge) pairs. Every order
/// runs until no tetrahedron is peelable; they differ only in which peel comes next.
enum class PeelOrder {
  /// The paper's order (§3.3): the peelable pair with the LARGEST dihedral angle at its edge
  /// first, ties by smallest tetrahedron then smallest edge (ids = lexicographic vertex ids).
  /// Every top-down peel available anywhere is done before any non-top-down one.
  TopDown,
  /// The first peelable edge in a fixed order: smallest tetrahedron id first, then the first
  /// of its edges in verify::edges_of() order. Ignores geometry (a counter-example order).
  Any,
  /// The SMALLEST dihedral angle first, same ties as TopDown (a counter-example order).
  BottomUp,
};

/// "top-down", "any", "bottom-up".
[[nodiscard]] std::string_view to_string(PeelOrder order);
/// Inverse of to_string. \throws InputError naming the value and the accepted names.
[[nodiscard]] PeelOrder parse_peel_order(std::string_view name);

/// Options of peel().
struct PeelOptions {
  PeelOrder order = PeelOrder::TopDown;  ///< which peelable pair goes first
  bool record_sequence = true;           ///< fill PeelResult::sequence.steps
};

/// A tetrahedron left when no tetrahedron was peelable, and why: for each of its six edges
/// (verify::edges_of() order) the number of alive triangles on it. It is stuck because no edge has
/// exactly 2 (every edge of an alive tet carries at least its own 2 triangles).
struct StuckTetrahedron {
  SimplexId id = 0;
  Tetrahedron tet{};
  std::array<Edge, 6> edges{};
  std::array<std::uint32_t, 6> edge_triangle_counts{};
};

/// What PEEL produced.
struct PeelResult {
  verify::TriangleComplex surface;  ///< the alive triangles at the end: the reconstruction
  PeelableComplex remaining;        ///< everything left, stuck tetrahedra included
  PeelSequence sequence;            ///< order name and steps (point_count, hash, α: caller's)
  ComplexCounts before;             ///< counts of the input complex
  ComplexCounts after;              ///< counts of `remaining` (χ equal to before's)
  std::size_t top_down_peels = 0;   ///< steps with is_top_down(dihedral) (dihedral_angle.hpp)
  std::size_t other_peels = 0;      ///< the other steps
  /// The smallest dihedral angle (radians) at which a peel happened; empty when nothing was
  /// peeled. Below π − kFlatAngleThreshold exactly when other_peels > 0.
  std::optional<double> smallest_peel_dihedral;
  std::vector<StuckTetrahedron> stuck;      ///< alive tetrahedra at the end, by id
  std::vector<Edge> leftover_edges;         ///< alive edges on no alive triangle
  std::vector<VertexId> leftover_vertices;  ///< vertices of K on no alive triangle
};

/// PEEL step 2 (§3.4): while some tetrahedron of `k` is peelable, peel one, chosen by
/// `options.order`. A worklist (binary heap) of peelable pairs: a pair is pushed when it
/// becomes peelable (at the start, or when a peel lowers the triangle count of one of its
/// edges to 2); a pair stays peelable until its tetrahedron is peeled, so popped pairs of dead
/// tetrahedra are the only stale entries. Dihedral angles are taken from `positions`
/// (indexed by vertex id). Asserts internally that χ is unchanged (std::logic_error if not).
/// \pre positions.size() ≥ k.vertex_count() (else std::invalid_argument).
/// Complexity: O(T log T + Σ edge degrees) for T tetrahedra.
[[nodiscard]] PeelResult peel(PeelableComplex k, const PeelOptions& options,
                              const std::vector<Point3>& positions);

}  // namespace isopeel::reference
