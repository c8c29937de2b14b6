#pragma once
/// \file compatibility.hpp
/// Compatibility of two peel sequences (paper §2.2): sequences {e_i}, {g_i} peeling the same
/// complex K are compatible iff for every tetrahedron σ peeled by both, at e in one and g in
/// the other, e = g or e and g are vertex-disjoint (opposite edges of σ). Proposition 2: two
/// compatible sequences that both remove all tets of K give isotopic 2-complexes (compare the
/// outputs with verify::compare_outputs, isopeel/verify/output_comparison.hpp).

#include <cstddef>
#include <string>
#include <vector>

#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/verify/complex.hpp>

namespace isopeel::reference {

/// A tet peeled by both sequences at two different edges that share a vertex: the witness
/// of incompatibility.
struct IncompatibleTet {
  Tetrahedron tet{};
  Edge edge_a{};                 ///< its edge in sequence A
  Edge edge_b{};                 ///< its edge in sequence B
  std::vector<VertexId> shared;  ///< the vertices edge_a and edge_b share (1 of them)
  std::size_t step_a = 0;        ///< index of its step in A
  std::size_t step_b = 0;        ///< index of its step in B
};

/// The verdict and the evidence.
struct CompatibilityReport {
  /// Same point_count, points_hash and bit-identical α: the sequences peel the same K. When
  /// false the verdict below is still computed on the ids, but compatibility is undefined.
  bool same_complex = false;
  bool compatible = false;                 ///< no witness
  std::vector<IncompatibleTet> witnesses;  ///< every incompatible tet, ascending by tet
  std::size_t peeled_by_both = 0;          ///< tets in both sequences
  std::size_t same_edge = 0;               ///< of those, peeled at the same edge
  std::size_t opposite_edges = 0;          ///< of those, peeled at vertex-disjoint edges
  std::vector<Tetrahedron> only_in_a;      ///< tets peeled by A only, ascending
  std::vector<Tetrahedron> only_in_b;      ///< tets peeled by B only, ascending
};

/// Compares two sequences as data (no complex needed: compatibility only looks at the edge
/// each tet is peeled by). `name_a`/`name_b` name the sequences in error messages.
/// \throws InputError when one sequence peels the same tet twice (no valid sequence does:
/// the first peel removes it), naming the sequence and both steps.
/// Complexity: O((|A| + |B|) log(|A| + |B|)).
[[nodiscard]] CompatibilityReport compare_sequences(const PeelSequence& a, const PeelSequence& b,
                                                    const std::string& name_a = "sequence A",
                                                    const std::string& name_b = "sequence B");

}  // namespace isopeel::reference
