#pragma once
/// \file expectation.hpp
/// Comparing a JSON report (topology, or any report with extra keys) with an expectation.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace isopeel::verify {

/// One key whose expected value the report does not have.
struct Mismatch {
  std::string key;          ///< e.g. "genus", "per_component" or "per_component[1]"
  nlohmann::json expected;  ///< the value asked for
  nlohmann::json found;     ///< the report's value; null when the report lacks the key
};

/// Compares each key of `expected` (any subset) with `report`. Numbers compare by value
/// (2 == 2.0), strings and booleans exactly. "per_component" expects a list of objects, each
/// a subset of keys of one component: the lists must have the same length and there must be
/// a one-to-one assignment of report components to expected entries that matches every
/// listed key (order does not matter); otherwise one Mismatch "per_component" with the whole
/// lists. A key of the topology report (topology.hpp) that the report lacks — "genus" of a
/// non-orientable surface, say — is a mismatch with `found` null.
/// \throws InputError if `expected` is not an object, or names a key that is neither a
/// topology-report key nor present in `report` (a typo would otherwise pass silently).
/// Complexity: O(size of expected) plus O(c³) for c components.
[[nodiscard]] std::vector<Mismatch> compare_to_expectation(const nlohmann::json& report,
                                                           const nlohmann::json& expected);

/// The mismatches as a JSON list of {"key", "expected", "found"} objects, the "mismatches" of
/// the commands' --json output.
[[nodiscard]] nlohmann::json to_json(const std::vector<Mismatch>& mismatches);

/// One mismatch as text, "<key>: expected <json>, found <json>", the commands' MISMATCH line.
[[nodiscard]] std::string to_string(const Mismatch& mismatch);

/// The mismatches as one line: each as to_string(const Mismatch&), joined with "; " ("" when
/// there is none).
[[nodiscard]] std::string to_string(const std::vector<Mismatch>& mismatches);

/// The expectation a command was given: `inline_json` (the text of `--expect`) when not empty,
/// else the contents of the file `path` (`--expect-file`) when not empty, else nullopt.
/// \throws InputError naming the source ("--expect" or the file) if the file cannot be read,
/// the text is not JSON, or it is not a JSON object. Complexity: linear in the text.
[[nodiscard]] std::optional<nlohmann::json> read_expectation(const std::string& inline_json,
                                                             const std::string& path);

/// The keys of the topology report (to_json(const TopologyReport&)), including the reader's
/// "coincident_vertices", "polygons_triangulated" and "collapsed_triangles" that
/// `isopeel verify --json` adds (verify/polygon_mesh.hpp: TriangulatedMesh), and its boundary
/// invariants "boundary_knot_determinants" and "boundary_linking_numbers"
/// (verify/boundary_invariants.hpp; compared as JSON values, in the report's loop order).
[[nodiscard]] const std::vector<std::string>& topology_report_keys();

}  // namespace isopeel::verify
