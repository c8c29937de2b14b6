#pragma once
/// \file output_comparison.hpp
/// How two 2-complexes on the same vertex ids relate: identical, topologically equal, or
/// different (the check that goes with Proposition 2 of the paper, §2.2: two compatible peel
/// sequences that remove all tetrahedra give isotopic 2-complexes).

#include <string_view>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::verify {

/// How two output 2-complexes relate.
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
/// sufficient (the embedding is not checked; docs/sequences.md). Complexity: O(components).
[[nodiscard]] bool same_topology(const TopologyReport& a, const TopologyReport& b);

/// The two outputs' topology reports and their relation.
struct OutputComparison {
  OutputRelation relation = OutputRelation::TopologicallyDifferent;
  TopologyReport a;
  TopologyReport b;
};

/// Compares two output 2-complexes on the same vertex ids (e.g. the results of replaying
/// two peel sequences on K). Complexity: that of topology() plus O(F log F).
[[nodiscard]] OutputComparison compare_outputs(const TriangleComplex& a, const TriangleComplex& b);

/// "identical", "topologically equal", "topologically different".
[[nodiscard]] std::string_view to_string(OutputRelation relation);

}  // namespace isopeel::verify
