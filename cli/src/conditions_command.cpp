/// \file conditions_command.cpp
/// `isopeel conditions POINTS --surface NAME`: are the hypotheses of Theorem 1 (closed Σ) or
/// Theorem 3 (Σ with boundary) met by this sample of a known surface? Measures ε, ρ and the
/// nearest-neighbour spacing (generators/sample_quality.hpp) and judges α against the window
/// 6ερ < α ≤ min(12ερ, ρ/2) (docs/theorem_conditions.md explains the reading of the paper).

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <isopeel/core/errors.hpp>
#include <isopeel/generators/catalog.hpp>
#include <isopeel/generators/sample_quality.hpp>
#include <isopeel/verify/point_io.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace isopeel::cli {

namespace {

struct ConditionsArguments {
  std::string points;
  std::string surface;
  std::optional<double> alpha;
  std::optional<double> alpha_factor;
  std::size_t evaluation_points = 0;
  bool estimate_reach = false;
  bool json = false;
};

/// Why α is outside the window, in words; empty when it is inside.
std::vector<std::string> reasons(const generators::SampleQuality& q) {
  std::vector<std::string> why;
  const double eps_rho = q.six_epsilon_rho / 6;
  if (12 * eps_rho >= q.rho / 2 && q.six_epsilon_rho >= q.rho / 2) {
    why.push_back("the sample is too sparse for any alpha: 6*eps*rho >= rho/2 (eps >= 1/12)");
  }
  if (q.alpha <= q.six_epsilon_rho) why.push_back("alpha <= 6*eps*rho (too small)");
  if (q.alpha > 12 * eps_rho) why.push_back("alpha > 12*eps*rho (above 6*eps*rho + O(eps*rho))");
  if (q.alpha > q.rho / 2) why.push_back("alpha > rho/2 (Proposition 4 needs kappa*eps <= 1/2)");
  return why;
}

void run(const ConditionsArguments& a, CommandContext& context) {
  if (a.alpha && !(*a.alpha > 0 && std::isfinite(*a.alpha))) {
    throw InputError("conditions: --alpha must be a finite number > 0");
  }
  if (a.alpha_factor && !(*a.alpha_factor > 0 && std::isfinite(*a.alpha_factor))) {
    throw InputError("conditions: --alpha-factor must be a finite number > 0");
  }
  const auto surface = generators::make_surface(a.surface);
  const std::vector<Point3> points = verify::read_points(a.points);
  if (points.size() < 4) {
    throw InputError(a.points + ": " + std::to_string(points.size()) +
                     " points; at least 4 are needed");
  }
  generators::QualityOptions options;
  options.evaluation_points = a.evaluation_points;
  options.estimate_reach = a.estimate_reach;
  options.alpha = a.alpha;
  auto q = generators::measure_sample(*surface, points, options);
  if (a.alpha_factor) {  // α = factor × largest NN distance, as `isopeel peel --alpha-factor`
    options.alpha = *a.alpha_factor * q.max_nearest_neighbour;
    q = generators::measure_sample(*surface, points, options);
  }
  const auto truth = surface->truth();
  const bool closed = truth.boundary_loops == 0;
  const double low = q.six_epsilon_rho, high = q.window_upper;
  const bool window_exists = low < high;
  const auto why = reasons(q);

  nlohmann::json j = generators::to_json(q);
  j["file"] = a.points;
  j["surface"] = surface->name();
  j["theorem"] = closed ? 1 : 3;
  j["window_exists"] = window_exists;
  j["hypothesis_met"] = q.in_window;
  j["reasons"] = why;
  if (window_exists && q.max_nearest_neighbour > 0) {
    j["alpha_factor_window"] = {low / q.max_nearest_neighbour, high / q.max_nearest_neighbour};
  }

  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << std::setprecision(std::numeric_limits<double>::max_digits10);
    std::cout << "surface            " << surface->name() << " (" << truth.classification
              << "; Theorem " << (closed ? 1 : 3) << " applies)\n"
              << "points             " << q.points << " from " << a.points << '\n'
              << "rho                " << q.rho
              << (q.rho_proven ? " (proven bound)" : " (numerical)") << '\n'
              << "eps                " << q.epsilon << " (coverage radius " << q.coverage_radius
              << " over " << q.evaluation_points << " points of the surface)\n"
              << "nearest neighbour  max " << q.max_nearest_neighbour << ", min "
              << q.min_nearest_neighbour << ", ratio " << q.nearest_neighbour_ratio << '\n'
              << "alpha              " << q.alpha << '\n'
              << "window             6*eps*rho = " << low
              << " < alpha <= min(12*eps*rho, rho/2) = " << high
              << (window_exists ? "" : "  (empty)") << '\n';
    if (window_exists && q.max_nearest_neighbour > 0) {
      std::cout << "alpha-factor range " << low / q.max_nearest_neighbour
                << " < factor <= " << high / q.max_nearest_neighbour << '\n';
    }
    std::cout << "hypothesis         " << (q.in_window ? "met" : "NOT met") << '\n';
    for (const auto& r : why) std::cout << "  - " << r << '\n';
  }
  context.exit_status = q.in_window ? kExitOk : kExitCheckFailed;
}

}  // namespace

void add_conditions_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand(
      "conditions",
      "Measure eps, rho and the nearest-neighbour spacing of a sample of a known surface and say "
      "whether the hypothesis of Theorem 1 (closed) or Theorem 3 (with boundary) holds for alpha");
  auto a = std::make_shared<ConditionsArguments>();
  cmd->add_option("POINTS", a->points, "sample (.xyz, .ply, .off)")->required();
  cmd->add_option("--surface", a->surface,
                  "the sampled surface, as an `isopeel sample --list` spec (e.g. moebius)")
      ->required();
  auto* alpha = cmd->add_option("--alpha", a->alpha, "alpha (radius, not squared) to judge");
  cmd->add_option("--alpha-factor", a->alpha_factor,
                  "alpha = factor x largest nearest-neighbour distance (default 6, as peel)")
      ->excludes(alpha);
  cmd->add_option("--evaluation-points", a->evaluation_points,
                  "points of the surface at which eps is measured (default max(16 n, 20000))");
  cmd->add_flag("--estimate-reach", a->estimate_reach,
                "also estimate rho numerically and report eps with it");
  cmd->add_flag("--json", a->json, "print JSON instead of a table");
  cmd->footer("Exit status: 0 hypothesis met, 1 not met, 2 bad input.");
  cmd->callback([a, &context] { run(*a, context); });
}

}  // namespace isopeel::cli
