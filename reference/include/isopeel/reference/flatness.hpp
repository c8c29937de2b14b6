#pragma once
/// \file flatness.hpp
/// Dihedral angles of tetrahedra and their ε-flatness type (paper §3.3), and whether each
/// peel of a sequence was top-down. Angles come from the one dihedral-angle formula of
/// isopeel, dihedral_angle() in dihedral_angle.hpp (also used by PEEL's order).

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include <isopeel/reference/dihedral_angle.hpp>
#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// The six interior dihedral angles of `tet` at its edges in the order of verify::edges_of(tet).
/// \pre every id of `tet` is < positions.size().
[[nodiscard]] std::array<double, 6> dihedral_angles(const std::vector<Point3>& positions,
                                                    const Tetrahedron& tet);

/// The interior dihedral angle of `tet` at `edge`. \pre verify::is_edge_of(tet, edge).
[[nodiscard]] double dihedral_angle_at(const std::vector<Point3>& positions, const Tetrahedron& tet,
                                       const Edge& edge);

/// The ε-flat configurations of §3.3. An ε-flat tet has every dihedral angle either
/// π − O(ε) ("large") or O(ε) ("small"):
/// - TwoTwoFlat: two large angles at two opposite (vertex-disjoint) edges, four small — the
///   four vertices are nearly coplanar in convex position, the large edges are the diagonals
///   (a sliver).
/// - OneThreeFlat: three large angles at the three edges of one vertex v, three small at the
///   edges of the opposite triangle τ, and v projects orthogonally into the interior of τ
///   (v nearly on τ; the paper's "vertex which subtends a solid angle close to 2π").
/// - NotFlat: anything else (some angle neither large nor small, or another pattern).
enum class Flatness { TwoTwoFlat, OneThreeFlat, NotFlat };

/// The threshold that makes O(ε) concrete: an angle is large iff ≥ π − θ, small iff ≤ θ.
/// Default θ = kFlatAngleThreshold (30°, justified in dihedral_angle.hpp), the same angle
/// PEEL's is_top_down() uses; a different θ is for experiments (`isopeel sequence classify
/// --threshold`). \pre 0 < threshold < π/2.
struct FlatnessOptions {
  double threshold = kFlatAngleThreshold;  ///< θ in radians
};

/// One tet's angles and type.
struct TetFlatness {
  Tetrahedron tet{};
  std::array<double, 6> dihedral{};  ///< in the order of verify::edges_of(tet)
  std::array<bool, 6> large{};       ///< dihedral[i] ≥ π − θ
  Flatness type = Flatness::NotFlat;
};

/// Classifies `tet` as above. \pre ids < positions.size(). Complexity: O(1).
[[nodiscard]] TetFlatness classify_tet(const std::vector<Point3>& positions, const Tetrahedron& tet,
                                       const FlatnessOptions& options = {});

/// Whether peeling `tet` at `edge` is top-down (§3.3) under threshold θ: its dihedral angle
/// at `edge` is large (≥ π − θ). Defined for any tet; for a 2-2-flat one it means one of its
/// two diagonals. With the default θ it equals is_top_down(dihedral_angle_at(…)), the test
/// PEEL counts its own steps with.
[[nodiscard]] bool is_top_down_peel(const std::vector<Point3>& positions, const Tetrahedron& tet,
                                    const Edge& edge, const FlatnessOptions& options = {});

/// Types of a set of tets (e.g. the tets of C_α(P)), with per-type counts.
struct FlatnessReport {
  std::vector<TetFlatness> tets;  ///< in the order given
  std::size_t two_two_flat = 0;
  std::size_t one_three_flat = 0;
  std::size_t not_flat = 0;
};

/// Classifies every tet. Complexity: O(|tets|).
[[nodiscard]] FlatnessReport classify_tets(const std::vector<Point3>& positions,
                                           const std::vector<Tetrahedron>& tets,
                                           const FlatnessOptions& options = {});

/// Whether each step of a sequence is top-down (Prop 7 applies to top-down sequences).
struct SequenceTopDown {
  std::size_t top_down = 0;                     ///< steps with a large angle at their edge
  std::vector<std::size_t> not_top_down_steps;  ///< indices of the others, ascending
  [[nodiscard]] bool all_top_down() const { return not_top_down_steps.empty(); }
};

/// \pre every id of the sequence is < positions.size(). Complexity: O(steps).
[[nodiscard]] SequenceTopDown top_down_steps(const std::vector<Point3>& positions,
                                             const PeelSequence& sequence,
                                             const FlatnessOptions& options = {});

/// "2-2-flat", "1-3-flat", "not flat".
[[nodiscard]] std::string_view to_string(Flatness type);

}  // namespace isopeel::reference
