#include <array>
#include <utility>

#include <isopeel/audit/case_result.hpp>
#include <isopeel/core/errors.hpp>

namespace isopeel::audit {

namespace {

constexpr std::array<std::pair<Failure, std::string_view>, 11> kFailureNames{{
    {Failure::None, "none"},
    {Failure::Crash, "crash"},
    {Failure::Timeout, "timeout"},
    {Failure::NoOutput, "no output"},
    {Failure::UnreadableOutput, "unreadable output"},
    {Failure::NonManifold, "non-manifold"},
    {Failure::WrongTopology, "wrong topology"},
    {Failure::WrongIsotopyClass, "wrong isotopy class"},
    {Failure::FarFromSurface, "far from surface"},
    {Failure::CertificateFailed, "certificate failed"},
    {Failure::SamplingFailed, "sampling failed"},
}};

nlohmann::json summary_json(const TopologySummary& s) {
  return {{"euler_characteristic", s.euler_characteristic},
          {"boundary_loops", s.boundary_loops},
          {"orientable", s.orientable},
          {"manifold", s.manifold},
          {"components", s.components}};
}

TopologySummary summary_from_json(const nlohmann::json& j) {
  TopologySummary s;
  s.euler_characteristic = j.at("euler_characteristic").get<long>();
  s.boundary_loops = j.at("boundary_loops").get<long>();
  s.orientable = j.at("orientable").get<bool>();
  s.manifold = j.at("manifold").get<bool>();
  s.components = j.at("components").get<long>();
  return s;
}

nlohmann::json closeness_json(const Closeness& c) {
  return {
      {"to_surface_lower", c.to_surface_lower},     {"to_surface_upper", c.to_surface_upper},
      {"from_surface_lower", c.from_surface_lower}, {"from_surface_upper", c.from_surface_upper},
      {"default_alpha", c.default_alpha},           {"certificate", c.certificate}};
}

Closeness closeness_from_json(const nlohmann::json& j) {
  Closeness c;
  c.to_surface_lower = j.at("to_surface_lower").get<double>();
  c.to_surface_upper = j.at("to_surface_upper").get<double>();
  c.from_surface_lower = j.at("from_surface_lower").get<double>();
  c.from_surface_upper = j.at("from_surface_upper").get<double>();
  c.default_alpha = j.at("default_alpha").get<double>();
  c.certificate = j.at("certificate").get<std::string>();
  return c;
}

}  // namespace

std::string_view to_string(Failure failure) {
  for (const auto& [f, name] : kFailureNames) {
    if (f == failure) return name;
  }
  return "unknown";
}

Failure parse_failure(std::string_view text) {
  for (const auto& [f, name] : kFailureNames) {
    if (name == text) return f;
  }
  throw InputError("unknown failure reason '" + std::string(text) + "'");
}

std::string case_key(const AuditCase& audit_case, std::string_view reconstructor) {
  return audit_case.recipe.surface + "\x1f" + std::to_string(audit_case.recipe.n) + "\x1f" +
         audit_case.recipe.sampler + "\x1f" + std::to_string(audit_case.seed) + "\x1f" +
         std::string(reconstructor);
}

nlohmann::json to_json(const CaseResult& r) {
  nlohmann::json j;
  j["surface"] = r.audit_case.recipe.surface;
  j["n"] = r.audit_case.recipe.n;
  j["sampler"] = r.audit_case.recipe.sampler;
  j["seed"] = r.audit_case.seed;
  j["seed_index"] = r.audit_case.seed_index;
  j["fixed_seed"] = r.audit_case.recipe.seed.has_value();
  j["reconstructor"] = r.reconstructor;
  j["points"] = r.points;
  j["match"] = r.match;
  j["failure"] = std::string(to_string(r.failure));
  j["expected"] = summary_json(r.expected);
  j["found"] = r.found ? summary_json(*r.found) : nlohmann::json(nullptr);
  j["classification"] = r.classification;
  j["closeness"] = r.closeness ? closeness_json(*r.closeness) : nlohmann::json(nullptr);
  j["seconds"] = r.seconds;
  j["triangles"] = r.triangles;
  j["detail"] = r.detail;
  return j;
}

CaseResult case_result_from_json(const nlohmann::json& j, std::string_view source) {
  try {
    CaseResult r;
    r.audit_case.recipe.surface = j.at("surface").get<std::string>();
    r.audit_case.recipe.n = j.at("n").get<std::size_t>();
    r.audit_case.recipe.sampler = j.at("sampler").get<std::string>();
    r.audit_case.seed = j.at("seed").get<std::uint64_t>();
    r.audit_case.seed_index = j.at("seed_index").get<std::size_t>();
    if (j.at("fixed_seed").get<bool>()) r.audit_case.recipe.seed = r.audit_case.seed;
    r.reconstructor = j.at("reconstructor").get<std::string>();
    r.points = j.at("points").get<std::size_t>();
    r.match = j.at("match").get<bool>();
    r.failure = parse_failure(j.at("failure").get<std::string>());
    r.expected = summary_from_json(j.at("expected"));
    if (!j.at("found").is_null()) r.found = summary_from_json(j.at("found"));
    r.classification = j.at("classification").get<std::string>();
    if (j.contains("closeness") && !j.at("closeness").is_null()) {
      r.closeness = closeness_from_json(j.at("closeness"));
    }
    r.seconds = j.at("seconds").get<double>();
    r.triangles = j.at("triangles").get<std::size_t>();
    r.detail = j.at("detail").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string(source) + ": malformed case: " + e.what());
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

}  // namespace isopeel::audit
