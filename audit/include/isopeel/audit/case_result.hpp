#pragma once
/// \file case_result.hpp
/// The outcome of one audit case (one sample × one reconstructor), as stored in audit.json.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include <isopeel/audit/audit_case.hpp>

namespace isopeel::audit {

/// Why a case did not match, in the order they are decided: a reconstructor that crashed,
/// timed out, wrote nothing or wrote garbage never gets a topology; one whose mesh is not a
/// manifold is "non-manifold" (before any count is compared); otherwise a mismatch of χ,
/// boundary loops, orientability or components is "wrong topology"; then a boundary knot
/// determinant or linking number that differs from the truth is "wrong isotopy class"; a
/// mesh certainly farther from Σ than the sample's default α is "far from surface"; and a
/// mesh whose normal-projection certificate fails is "certificate failed" (docs/isotopy.md).
enum class Failure {
  None,               ///< the case matched
  Crash,              ///< killed by a signal, non-zero exit, or an exception (built-ins)
  Timeout,            ///< exceeded --timeout
  NoOutput,           ///< ended normally but wrote no mesh file
  UnreadableOutput,   ///< wrote a file verify's strict readers reject
  NonManifold,        ///< the mesh is not a manifold (an edge in > 2 faces or a pinched vertex)
  WrongTopology,      ///< a manifold with the wrong χ, boundary loops, orientability or components
  WrongIsotopyClass,  ///< the right topology, a boundary knot or link of another kind
  FarFromSurface,     ///< a Hausdorff lower bound (either direction) above the default α
  CertificateFailed,  ///< the isotopy certificate failed (or did not apply)
  SamplingFailed,     ///< the sample itself could not be made (reported, never the reconstructor's
                      ///< fault)
};

/// "none", "crash", "timeout", "no output", "unreadable output", "non-manifold",
/// "wrong topology", "wrong isotopy class", "far from surface", "certificate failed",
/// "sampling failed".
[[nodiscard]] std::string_view to_string(Failure failure);
/// Inverse of to_string(Failure). \throws InputError on another text.
[[nodiscard]] Failure parse_failure(std::string_view text);

/// The five invariants compared, on the truth side or on the reconstruction side.
struct TopologySummary {
  long euler_characteristic = 0;
  long boundary_loops = 0;
  bool orientable = true;
  bool manifold = true;
  long components = 0;
  friend bool operator==(const TopologySummary&, const TopologySummary&) = default;
};

/// Where a reconstruction lies relative to Σ (verify/surface_distance.hpp) and what its
/// isotopy certificate said; recorded for every mesh with the right topology.
struct Closeness {
  double to_surface_lower = 0.0;    ///< sup over M of d(·, Σ), attained
  double to_surface_upper = 0.0;    ///< ... certified bound
  double from_surface_lower = 0.0;  ///< sup over Σ of d(·, M), attained
  double from_surface_upper = 0.0;  ///< ... certified bound
  double default_alpha = 0.0;       ///< the scale of "far from surface"
  /// "certified", "certified (reach not proven)", "failed" or "not applicable".
  std::string certificate;

  friend bool operator==(const Closeness&, const Closeness&) = default;
};

/// One row of the audit.
struct CaseResult {
  AuditCase audit_case;
  std::string reconstructor;
  std::size_t points = 0;  ///< points actually sampled (Poisson may give fewer than n)
  bool match = false;      ///< failure == None
  Failure failure = Failure::None;
  TopologySummary expected;              ///< the surface's truth
  std::optional<TopologySummary> found;  ///< absent when there was no readable mesh
  std::string classification;            ///< found classification (verify's name), if any
  std::optional<Closeness> closeness;    ///< present when the topology matched
  double seconds = 0.0;                  ///< wall time of the reconstruction alone
  std::size_t triangles = 0;             ///< triangles in the output mesh
  std::string detail;                    ///< one line: the message, signal, mismatch list, ...
};

/// The key identifying a case for resuming: surface, n, sampler, seed and reconstructor.
[[nodiscard]] std::string case_key(const AuditCase& audit_case, std::string_view reconstructor);

/// The result as the JSON object stored in audit.json (keys: surface, n, sampler, seed,
/// seed_index, fixed_seed, reconstructor, points, match, failure, expected{…}, found{…}|null,
/// classification, closeness{…}|null, seconds, triangles, detail).
[[nodiscard]] nlohmann::json to_json(const CaseResult& result);
/// Reads back to_json's output. \throws InputError (naming `source`) on a malformed object.
[[nodiscard]] CaseResult case_result_from_json(const nlohmann::json& json, std::string_view source);

}  // namespace isopeel::audit
