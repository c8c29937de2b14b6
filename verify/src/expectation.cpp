/// \file expectation.cpp
/// compare_to_expectation(): key-by-key, per_component by a one-to-one assignment;
/// read_expectation(): the --expect / --expect-file JSON of the commands.

#include <algorithm>
#include <cstddef>
#include <functional>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/text_file.hpp>
#include <isopeel/verify/expectation.hpp>

namespace isopeel::verify {
namespace {

nlohmann::json parse_expectation(const std::string& text, const std::string& source) {
  try {
    nlohmann::json expected = nlohmann::json::parse(text);
    if (!expected.is_object()) {
      throw InputError(source + ": the expectation is not a JSON object");
    }
    return expected;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

bool is_known(const std::string& key, const nlohmann::json& report) {
  const auto& keys = topology_report_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end() || report.contains(key);
}

/// Whether component `found` has every key/value of `wanted`.
bool component_matches(const nlohmann::json& found, const nlohmann::json& wanted) {
  for (const auto& [key, value] : wanted.items()) {
    if (!found.is_object() || !found.contains(key) || found.at(key) != value) return false;
  }
  return true;
}

/// Kuhn's augmenting paths: whether every expected entry gets its own matching component.
bool assignable(const nlohmann::json& found, const nlohmann::json& wanted) {
  const std::size_t n = wanted.size();
  std::vector<std::vector<bool>> fits(n, std::vector<bool>(n));
  for (std::size_t w = 0; w < n; ++w) {
    for (std::size_t f = 0; f < n; ++f) fits[w][f] = component_matches(found[f], wanted[w]);
  }
  std::vector<std::size_t> owner(n, n);  // found component → expected entry, n if free
  std::vector<bool> seen;
  std::function<bool(std::size_t)> augment = [&](std::size_t w) {
    for (std::size_t f = 0; f < n; ++f) {
      if (!fits[w][f] || seen[f]) continue;
      seen[f] = true;
      if (owner[f] == n || augment(owner[f])) {
        owner[f] = w;
        return true;
      }
    }
    return false;
  };
  for (std::size_t w = 0; w < n; ++w) {
    seen.assign(n, false);
    if (!augment(w)) return false;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& topology_report_keys() {
  static const std::vector<std::string> keys{"vertices",
                                             "edges",
                                             "faces",
                                             "euler_characteristic",
                                             "components",
                                             "boundary_edges",
                                             "boundary_loops",
                                             "boundary_cycles",
                                             "orientable",
                                             "manifold",
                                             "non_manifold_edges",
                                             "non_manifold_vertices",
                                             "genus",
                                             "crosscaps",
                                             "classification",
                                             "degenerate_faces",
                                             "duplicate_faces",
                                             "unreferenced_vertices",
                                             "per_component",
                                             "coincident_vertices",
                                             "polygons_triangulated",
                                             "collapsed_triangles",
                                             "boundary_knot_determinants",
                                             "boundary_linking_numbers"};
  return keys;
}

std::vector<Mismatch> compare_to_expectation(const nlohmann::json& report,
                                             const nlohmann::json& expected) {
  if (!expected.is_object()) {
    throw InputError("expectation: expected a JSON object of report keys, got " +
                     std::string(expected.type_name()));
  }
  std::vector<Mismatch> mismatches;
  for (const auto& [key, value] : expected.items()) {
    if (!is_known(key, report)) {
      throw InputError("expectation: unknown key \"" + key + "\"");
    }
    const nlohmann::json found = report.contains(key) ? report.at(key) : nlohmann::json();
    if (key != "per_component") {
      if (found != value) mismatches.push_back({key, value, found});
      continue;
    }
    if (!value.is_array()) {
      throw InputError("expectation: \"per_component\" must be a list of objects");
    }
    for (const auto& entry : value) {
      if (!entry.is_object()) {
        throw InputError("expectation: \"per_component\" must be a list of objects");
      }
      for (const auto& [component_key, component_value] : entry.items()) {
        const auto& keys = topology_report_keys();
        if (std::find(keys.begin(), keys.end(), component_key) == keys.end()) {
          throw InputError("expectation: unknown key \"per_component." + component_key + "\"");
        }
      }
    }
    if (!found.is_array() || found.size() != value.size() || !assignable(found, value)) {
      mismatches.push_back({key, value, found});
    }
  }
  return mismatches;
}

nlohmann::json to_json(const std::vector<Mismatch>& mismatches) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : mismatches) {
    list.push_back({{"key", m.key}, {"expected", m.expected}, {"found", m.found}});
  }
  return list;
}

std::string to_string(const Mismatch& mismatch) {
  return mismatch.key + ": expected " + mismatch.expected.dump() + ", found " +
         mismatch.found.dump();
}

std::string to_string(const std::vector<Mismatch>& mismatches) {
  std::string line;
  for (const Mismatch& m : mismatches) {
    if (!line.empty()) line += "; ";
    line += to_string(m);
  }
  return line;
}

std::optional<nlohmann::json> read_expectation(const std::string& inline_json,
                                               const std::string& path) {
  if (!inline_json.empty()) return parse_expectation(inline_json, "--expect");
  if (path.empty()) return std::nullopt;
  return parse_expectation(read_text_file(path, "the expectation file"), path);
}

}  // namespace isopeel::verify
