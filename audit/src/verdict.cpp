#include <isopeel/audit/verdict.hpp>

#include <isopeel/core/errors.hpp>

namespace isopeel::audit {

namespace {

template <class T>
T required(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(std::string("topology report: missing key \"") + key + "\"");
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(std::string("topology report: key \"") + key + "\" has the wrong type");
  }
}

std::string text(bool b) {
  return b ? "true" : "false";
}
std::string text(long v) {
  return std::to_string(v);
}

template <class T>
void compare(std::string& detail, const char* key, T expected, T found) {
  if (expected == found) return;
  if (!detail.empty()) detail += "; ";
  detail += std::string(key) + ": expected " + text(expected) + ", found " + text(found);
}

}  // namespace

TopologySummary summary_of(const nlohmann::json& report) {
  TopologySummary s;
  s.euler_characteristic = required<long>(report, "euler_characteristic");
  s.boundary_loops = required<long>(report, "boundary_loops");
  s.orientable = required<bool>(report, "orientable");
  s.manifold = required<bool>(report, "manifold");
  s.components = required<long>(report, "components");
  return s;
}

Verdict judge(const nlohmann::json& found_report, const TopologySummary& expected) {
  const TopologySummary found = summary_of(found_report);
  Verdict v;
  compare(v.detail, "euler_characteristic", expected.euler_characteristic,
          found.euler_characteristic);
  compare(v.detail, "boundary_loops", expected.boundary_loops, found.boundary_loops);
  compare(v.detail, "orientable", expected.orientable, found.orientable);
  compare(v.detail, "manifold", expected.manifold, found.manifold);
  compare(v.detail, "components", expected.components, found.components);
  if (v.detail.empty()) return v;
  if (!found.manifold) {
    v.failure = Failure::NonManifold;
    const auto edges = found_report.find("non_manifold_edges");
    const auto vertices = found_report.find("non_manifold_vertices");
    if (edges != found_report.end() && vertices != found_report.end()) {
      v.detail += " (" + edges->dump() + " non-manifold edges, " + vertices->dump() +
                  " non-manifold vertices)";
    }
  } else {
    v.failure = Failure::WrongTopology;
  }
  return v;
}

}  // namespace isopeel::audit
