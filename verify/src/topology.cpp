/// \file topology.cpp
/// topology() and its JSON form.

#include <isopeel/verify/topology.hpp>

#include "complex_analysis.hpp"

namespace isopeel::verify {

TopologyReport topology(const TriangleComplex& complex) {
  return detail::analyse(complex, /*with_face_data=*/false).report;
}

namespace {

void put_component_keys(nlohmann::json& j, const ComponentTopology& c) {
  j["vertices"] = c.vertices;
  j["edges"] = c.edges;
  j["faces"] = c.faces;
  j["euler_characteristic"] = c.euler_characteristic;
  j["boundary_edges"] = c.boundary_edges;
  j["boundary_loops"] = c.boundary_loops;
  j["boundary_cycles"] = c.boundary_cycles;
  j["orientable"] = c.orientable;
  j["manifold"] = c.manifold;
  j["non_manifold_edges"] = c.non_manifold_edges;
  j["non_manifold_vertices"] = c.non_manifold_vertices;
  if (c.genus) j["genus"] = *c.genus;
  if (c.crosscaps) j["crosscaps"] = *c.crosscaps;
  j["classification"] = c.classification;
}

}  // namespace

nlohmann::json to_json(const ComponentTopology& component) {
  nlohmann::json j = nlohmann::json::object();
  put_component_keys(j, component);
  j["components"] = 1;
  return j;
}

nlohmann::json to_json(const TopologyReport& report) {
  nlohmann::json j = nlohmann::json::object();
  put_component_keys(j, report);
  j["components"] = report.components;
  j["degenerate_faces"] = report.degenerate_faces;
  j["duplicate_faces"] = report.duplicate_faces;
  j["unreferenced_vertices"] = report.unreferenced_vertices;
  nlohmann::json per = nlohmann::json::array();
  for (const ComponentTopology& c : report.per_component) per.push_back(to_json(c));
  j["per_component"] = std::move(per);
  return j;
}

}  // namespace isopeel::verify
