#pragma once
/// \file orientation.hpp
/// Coherent orientation of the faces of a triangle complex.

#include <cstddef>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::verify {

/// A copy of a complex with faces re-oriented, and what was done to each face.
struct OrientedComplex {
  /// Same vertex range and the same faces in the same order; some faces reversed.
  TriangleComplex complex;
  std::vector<bool> flipped;     ///< per face: reversed (its second and third index swapped)
  std::vector<bool> left_as_is;  ///< per face: degenerate, or in a component that is
                                 ///< non-orientable or non-manifold, hence not re-oriented
  std::size_t flipped_faces = 0;
  std::size_t faces_left_as_is = 0;
  /// No face left as is: every component is an orientable manifold, now coherently oriented.
  bool all_oriented = false;
  /// The topology of the input, equal to topology(complex), from the same pass (so a caller
  /// that needs both pays for one analysis).
  TopologyReport report;
};

/// Orients every orientable manifold component coherently: across each interior edge the
/// two faces run in opposite directions. Each such component keeps the orientation of its
/// lowest-numbered kept face; a face is reversed when its own orientation lies in the other
/// sheet of the orientation double cover (the union-find equivalent of a BFS over the face
/// adjacency). Duplicate faces (topology.hpp) get the orientation of the face they repeat.
/// Components that are non-orientable or non-manifold, and degenerate faces, are left as
/// they are and flagged in `left_as_is`.
/// \throws InputError as topology(). Complexity: that of topology().
[[nodiscard]] OrientedComplex orient_consistently(const TriangleComplex& complex);

/// Whether every edge in exactly two faces is run in opposite directions by them (a
/// coherent orientation; edges in one or more than two faces impose nothing). Degenerate
/// faces are ignored. Complexity: O(F log F).
[[nodiscard]] bool is_coherently_oriented(const TriangleComplex& complex);

}  // namespace isopeel::verify
