#pragma once
/// \file compatibility.hpp
/// Compatibility of two peel sequences (paper §2.2): sequences {e_i}, {g_i} peeling the same
/// complex K are compatible iff for every tetrahedron σ peeled by both, at e in one and g in
/// the other, e = g or e and g are vertex-disjoint (opposite edges of σ). Proposition 2: two
/// compatible sequences that both remove all tets of K give isotopic 2-complexes.

#include <cstddef>
#include <string>
#include <vector>

#include <isopeel/reference/peel_sequence.hpp>
#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/topology.hpp>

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

/// How two output 2-complexes relate (the check that goes with Proposition 2).
enum class OutputRelation {
  Identical,               ///< the same set of triangles (sorted vertex triples)
  TopologicallyEqual,      ///< different triangles, same_topology() of their reports
  TopologicallyDifferent,  ///< the reports differ in an invariant
};

/// Whether two topology reports agree on every topological invariant verify computes: χ,
/// components, boundary loops and cycles, orientable, manifold, non-manifold edge and vertex
/// counts, genus, crosscaps, classification, and per component (in verify's canonical order)
/// χ, boundary loops, orientability, manifoldness and classification. Sizes (V, E, F) and
/// input defects are not compared. Equal invariants are necessary for isotopy, not
/// sufficient (the embedding is not checked; docs/sequences.md).
[[nodiscard]] bool same_topology(const verify::TopologyReport& a, const verify::TopologyReport& b);

/// The two outputs' topology reports and their relation.
struct OutputComparison {
  OutputRelation relation = OutputRelation::TopologicallyDifferent;
  verify::TopologyReport a;
  verify::TopologyReport b;
};

/// Compares two output 2-complexes on the same vertex ids (e.g. the results of replaying
/// two sequences on K). Complexity: that of verify::topology plus O(F log F).
[[nodiscard]] OutputComparison compare_outputs(const verify::TriangleComplex& a,
                                               const verify::TriangleComplex& b);

/// "identical", "topologically equal", "topologically different".
[[nodiscard]] const char* to_string(OutputRelation relation);

}  // namespace isopeel::reference
