#pragma once
/// \file sequence_validation.hpp
/// Replaying a peel sequence on a complex K (normally C_α(P)) and checking every step with
/// the §2.2 peel step of peel.hpp (is_peelable / peel_step: one implementation of
/// peelability); comparing the result with an output mesh.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/reference/peelable_complex.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// Why a step cannot be applied.
enum class StepProblem {
  TetNotInComplex,   ///< the tet is not a simplex of K at all
  TetAlreadyPeeled,  ///< the tet is in K but was removed by an earlier step
  EdgeNotInTet,      ///< the edge is not one of the tet's six edges
  NotPeelable,       ///< the edge has more than the tet's 2 alive triangles (§2.2)
};

/// The first step that cannot be applied, and why.
struct InvalidStep {
  std::size_t step = 0;  ///< its index in the sequence
  PeelStep peel;         ///< the step itself
  StepProblem problem = StepProblem::NotPeelable;
  /// For NotPeelable: the number of alive triangles on the edge at that moment (> 2).
  std::uint32_t edge_triangles = 0;
  /// One line, e.g. "step 12: tet [3,5,8,9] is not peelable by edge [3,9]: the edge has 3
  /// alive triangles, peelable needs exactly the tet's 2".
  std::string reason;
};

/// The outcome of a replay.
struct SequenceValidation {
  std::optional<InvalidStep> first_invalid;  ///< empty iff every step was applied
  std::size_t applied_steps = 0;             ///< steps applied (the valid prefix)
  ComplexCounts before;                      ///< counts of K
  ComplexCounts after;                       ///< counts after the applied steps
  /// Valid and no tetrahedron left: K --e1..ek--> a 2-complex (Proposition 2's hypothesis).
  bool removes_all_tetrahedra = false;
  PeelableComplex result;  ///< K after the applied steps
  [[nodiscard]] bool valid() const { return !first_invalid.has_value(); }
};

/// Applies the steps in order with peel_step, stopping at the first one that is not
/// applicable (see StepProblem). Complexity: O(steps · log |K|) (simplex look-ups).
[[nodiscard]] SequenceValidation replay_sequence(PeelableComplex k, const PeelSequence& sequence);

/// "tet not in the complex", "tet already peeled", "edge not in tet", "not peelable".
[[nodiscard]] std::string_view to_string(StepProblem problem);

/// How a replayed result compares with an output mesh (e.g. the file `isopeel peel` wrote).
struct MeshComparison {
  /// The same set of triangles: every mesh vertex matched a point, and the sets of sorted
  /// vertex triples are equal (mesh duplicates counted in duplicate_mesh_triangles).
  bool equal = false;
  std::size_t result_triangles = 0;          ///< distinct triangles of the result
  std::size_t mesh_triangles = 0;            ///< distinct triangles of the mesh
  std::size_t unmatched_mesh_vertices = 0;   ///< mesh vertices at no point's coordinates
  std::size_t unmatched_mesh_triangles = 0;  ///< mesh triangles with an unmatched vertex
  std::size_t duplicate_mesh_triangles = 0;  ///< repeats of a vertex triple in the mesh
  std::vector<Triangle> only_in_result;      ///< sorted point-id triples, ascending
  std::vector<Triangle> only_in_mesh;        ///< sorted point-id triples, ascending
};

/// Compares `result` (triangles on point ids) with a mesh given by its vertex positions and
/// triangles. Each mesh vertex is matched to the points by exact coordinates (==). Points with
/// identical coordinates are one vertex of C_α(P) (the Delaunay triangulation merges them),
/// so every id is first replaced by the smallest id of a point at the same coordinates, on
/// both sides. Triangles compare as sorted vertex triples (orientation ignored).
/// \pre every id of `result` is < points.size() and of `mesh` < mesh_positions.size().
/// Complexity: O((|P| + |mesh|) log).
[[nodiscard]] MeshComparison compare_with_mesh(const verify::TriangleComplex& result,
                                               const std::vector<Point3>& points,
                                               const std::vector<Point3>& mesh_positions,
                                               const verify::TriangleComplex& mesh);

}  // namespace isopeel::reference
