#pragma once
/// \file boundary_invariants.hpp
/// Isotopy invariants of the boundary of an embedded mesh, from the mesh alone: the knot
/// determinant |Δ(−1)| of each boundary loop and the linking number of each pair of loops,
/// computed from one generic parallel projection with exact predicates.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <isopeel/verify/expectation.hpp>
#include <isopeel/verify/linking_number.hpp>
#include <isopeel/verify/surface_truth.hpp>
#include <isopeel/verify/triangle_mesh.hpp>

namespace isopeel::verify {

/// One boundary loop: a connected component of the graph of boundary edges (edges in exactly
/// one non-degenerate face).
struct LoopInvariant {
  VertexId smallest_vertex = 0;  ///< the loop's smallest vertex id (the loops' sort key)
  std::size_t edges = 0;         ///< boundary edges in the loop
  /// The knot determinant |Δ(−1)| of the loop; nullopt when not applicable (see `reason`).
  std::optional<long> knot_determinant;
  /// Crossings of the loop with itself in the projection used (0 when not applicable).
  std::size_t self_crossings = 0;
  /// Why the invariants are not applicable: "" when they are; e.g. "not a simple cycle:
  /// vertex 7 has 4 boundary edges", or "no generic projection found".
  std::string reason;
};

/// What boundary_invariants() found.
struct BoundaryInvariants {
  /// The boundary loops, ordered by their smallest vertex id, ascending (independent of the
  /// order of the faces and of the order of the vertices within each face).
  std::vector<LoopInvariant> loops;
  /// One entry per pair i < j of loops that both have invariants, in lexicographic order;
  /// empty when more than kMaxLinkedLoops loops have invariants (`linking_omitted`).
  std::vector<LinkingNumber> linking;
  /// More than kMaxLinkedLoops loops (e.g. a triangle soup, one loop per triangle): the
  /// quadratic list of pairs is not built.
  bool linking_omitted = false;
  /// Projection directions tried (1 when the first was generic; 0 when no loop is a simple
  /// cycle, so that nothing was projected).
  int projection_attempts = 0;
  /// The projection direction used (an integer vector), when one was generic.
  std::optional<std::array<long, 3>> direction;
  /// Whether a generic projection was found within kMaxProjectionAttempts (true when nothing
  /// needed projecting).
  bool projection_found = true;
};

/// Directions tried before boundary_invariants() gives up: the loops are then marked "not
/// applicable" (this happens when no projection can be generic, e.g. two loops that touch or
/// a loop through the same point twice).
inline constexpr int kMaxProjectionAttempts = 12;

/// Above this many loops with invariants, no linking numbers are listed (32,640 pairs at most).
inline constexpr std::size_t kMaxLinkedLoops = 256;

/// The knot determinant of every boundary loop that is a simple cycle (every vertex on it has
/// exactly two boundary edges) and the linking number of every pair of such loops.
///
/// Method. The loops are the closed polygons of their vertex positions. They are projected
/// along an integer direction d: first (2, 3, 7), then up to kMaxProjectionAttempts − 1 small
/// integer vectors from a fixed-seed generator (so the result is deterministic). The projection is
/// generic when no segment projects to a point, no vertex projects onto another segment or vertex,
/// no two crossings fall on the same point of a segment, and no crossing is a point of both
/// segments in space; otherwise the next direction is tried. Every test is the exact sign of a
/// polynomial with integer coefficients in the input doubles (projected orientation
/// det[b−a, c−a, d]; over/under −sign(det[u1, u2, c−a])·sign(det[u1, u2, d]); crossing order
/// along a segment by exact comparison of the parameters), evaluated in floating point with a
/// running error bound and, only when that bound cannot decide the sign, again in exact
/// rational arithmetic (Boost.Multiprecision).
///
/// Knot determinant: the self-crossings of a loop cut it into arcs; the colouring matrix at
/// t = −1 has one row per crossing (2 at the over-arc, −1 at each under-arc); |det| of the
/// matrix without its last row and column (exact, fraction-free Bareiss) is |Δ(−1)|
/// (Lickorish, An Introduction to Knot Theory, ch. 6); no self-crossing gives 1. The unknot
/// has 1, the trefoil 3, the figure-eight 5, T(2,k) |k|.
///
/// Linking number of loops i, j: half the sum of the signs of the crossings between them (sign
/// +1 when (over direction × under direction)·d > 0, d towards the viewer). Loops are oriented
/// as the boundary of the orientation orient_consistently() gives their component (each
/// boundary edge runs as in its face); the value is signed when both loops lie on the same
/// orientable manifold component, else its absolute value with is_signed = false.
///
/// Complexity: O(n log n + K + Σ c_i³) for n boundary edges, K pairs of segments whose projected
/// bounding boxes overlap in the sweep's u range (found by a sweep over the projected segments
/// sorted by their smallest u, typically O(n) for a sampled curve), and c_i self-crossings of
/// loop i (Bareiss, big integers); plus orient_consistently(), O(F log F). A loop of 10⁴
/// edges (a T(2,5) band boundary) takes about 15 ms in release (bench/topology_bench.cpp).
/// \throws InputError if a position of a vertex of a face is not finite, or as topology().
[[nodiscard]] BoundaryInvariants boundary_invariants(const TriangleMesh& mesh);

/// The two keys `isopeel verify --json` prints: "boundary_knot_determinants" (the loops'
/// determinants in the order of `loops`, null when not applicable) and
/// "boundary_linking_numbers" (a list of {"loops": [i, j], "linking_number": L, "signed": b});
/// plus "boundary_invariants" with the details: "projection_attempts", "direction" (null if
/// none), "linking_omitted", and "not_applicable" (a list of {"loop": i, "reason": text}).
[[nodiscard]] nlohmann::json to_json(const BoundaryInvariants& invariants);

/// Where the invariants differ from the truth of Σ:
/// - "boundary_knot_determinants": the determinants compared as multisets (a loop that is not
///   applicable counts as null, which no truth has);
/// - "boundary_linking_numbers": there must be a bijection π from the found loops to the
///   truth's loops, preserving determinants (when their multisets agree), with lk_found(i, j) =
///   lk_truth(π i, π j) for every pair (compared as |lk| when either side is unsigned; a pair
///   listed on one side only is a mismatch, so the truth lists every pair, 0 included). For b ≤ 8
///   loops every permutation is tried; beyond, only the multisets of the values |lk| are compared
///   (a weaker test).
/// At most one Mismatch per key (with both whole lists as JSON). Complexity: O(b! · b²) for
/// b ≤ 8 loops, O(b² log b) above.
[[nodiscard]] std::vector<Mismatch> compare_invariants_to_truth(const BoundaryInvariants& found,
                                                                const SurfaceTruth& truth);

}  // namespace isopeel::verify
