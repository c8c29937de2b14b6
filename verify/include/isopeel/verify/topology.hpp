#pragma once
/// \file topology.hpp
/// Combinatorial topology of a triangle complex: counts, boundary, manifoldness,
/// orientability and the classification of each connected component.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <isopeel/verify/complex.hpp>

namespace isopeel::verify {

/// Topology of one connected component (or, as the base of TopologyReport, of the whole
/// complex). All counts are over the kept faces (degenerate and duplicate faces left out).
struct ComponentTopology {
  long vertices = 0;              ///< V: vertices of kept faces
  long edges = 0;                 ///< E: distinct edges of kept faces
  long faces = 0;                 ///< F: kept faces
  long euler_characteristic = 0;  ///< χ = V − E + F
  long boundary_edges = 0;        ///< edges in exactly one face
  /// Connected components of the graph formed by the boundary edges.
  long boundary_loops = 0;
  /// Boundary cycles traced through the faces: boundary edges vw, vw' at v are consecutive
  /// when w and w' lie in the same connected component of the link of v. Equals
  /// boundary_loops on a manifold; larger where the boundary is pinched at a vertex (bowtie:
  /// 1 loop, 2 cycles).
  long boundary_cycles = 0;
  /// The orientation double cover (a node per face and orientation; across every edge in
  /// exactly two faces the coherent pairs joined) has twice as many components as the faces
  /// have edge-connected pieces. On non-manifold input only edges in two faces constrain.
  bool orientable = true;
  /// Every edge in ≤ 2 faces and the link of every vertex one path or one cycle.
  bool manifold = true;
  long non_manifold_edges = 0;     ///< edges in more than two faces
  long non_manifold_vertices = 0;  ///< vertices whose link is not a single path or cycle
  /// Orientable manifold: g = (2 − χ − b)/2 with b = boundary_loops. For the whole complex:
  /// the sum over the orientable components, present when every component is a manifold
  /// and at least one is orientable (or there is none: the empty complex has genus 0).
  std::optional<long> genus;
  /// Non-orientable manifold: k = 2 − χ − b. For the whole complex: the sum over the
  /// non-orientable components, present when every component is a manifold and at least
  /// one is non-orientable.
  std::optional<long> crosscaps;
  /// surface_name(...) of a manifold component, "non-manifold" otherwise; for the whole
  /// complex the component names joined with " + " in per_component order ("empty" if none).
  std::string classification;

  friend bool operator==(const ComponentTopology&, const ComponentTopology&) = default;
};

/// Topology of a whole complex: the totals (base), input defects and the components.
struct TopologyReport : ComponentTopology {
  long components = 0;             ///< connected components (faces sharing a vertex connect)
  long degenerate_faces = 0;       ///< faces with a repeated vertex index; left out
  long duplicate_faces = 0;        ///< faces with the vertex set of an earlier face; left out
  long unreferenced_vertices = 0;  ///< vertex_count − V (includes vertices of left-out faces)
  /// One entry per connected component in a canonical order (more faces first, then more
  /// vertices, edges, ...), so that the report does not depend on vertex or face order.
  std::vector<ComponentTopology> per_component;

  friend bool operator==(const TopologyReport&, const TopologyReport&) = default;
};

/// The topology of `complex` (definitions at each field of TopologyReport). Degenerate faces
/// and duplicates are counted and left out. Example: one triangle → V=3, E=3, F=1, χ=1,
/// 3 boundary edges, 1 boundary loop, orientable genus 0: "disk".
/// Works on raw indices: non-orientable, inconsistently oriented and non-manifold input are
/// all handled (a component is classified only when it is a manifold).
/// \throws InputError if a face references a vertex ≥ vertex_count or there are ≥ 2³⁰ faces.
/// Complexity: O(V + F·d) time with d the largest vertex degree (a counting sort of the 3F
/// corners by vertex, an insertion sort of each vertex's link, union-find with path halving
/// over the vertices and over the faces — the orientation double cover stored as one set per
/// cover component pair, each face with a sheet bit); about 30 bytes per face of scratch
/// memory, no per-face allocation. Measured: bench/topology_bench.cpp.
[[nodiscard]] TopologyReport topology(const TriangleComplex& complex);

/// The report as JSON with the keys "vertices", "edges", "faces", "euler_characteristic",
/// "components", "boundary_edges", "boundary_loops", "boundary_cycles", "orientable",
/// "manifold", "non_manifold_edges", "non_manifold_vertices", "genus" and "crosscaps" (only
/// when defined), "classification", "degenerate_faces", "duplicate_faces",
/// "unreferenced_vertices" and "per_component": a list of objects with the keys of a
/// component ("components" is 1 there; the three input-defect keys are whole-complex only).
[[nodiscard]] nlohmann::json to_json(const TopologyReport& report);

/// One component as JSON (the per_component entries of to_json(const TopologyReport&)).
[[nodiscard]] nlohmann::json to_json(const ComponentTopology& component);

}  // namespace isopeel::verify
