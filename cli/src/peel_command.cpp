/// \file peel_command.cpp
/// `isopeel peel POINTS -o OUT`: PEEL(P, α) (paper §3.4) — the α-complex of the points,
/// peeled top-down, the remaining triangles written as a mesh, with a topology summary.

#include <chrono>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <isopeel/reference/alpha_complex.hpp>
#include <isopeel/reference/peel.hpp>
#include <isopeel/reference/sequence_io.hpp>
#include <isopeel/verify/alpha_rule.hpp>
#include <isopeel/verify/errors.hpp>
#include <isopeel/verify/expectation.hpp>
#include <isopeel/verify/file_extension.hpp>
#include <isopeel/verify/mesh_writer.hpp>
#include <isopeel/verify/orientation.hpp>
#include <isopeel/verify/point_io.hpp>
#include <isopeel/verify/topology.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace isopeel::cli {
namespace {

struct PeelArguments {
  std::string points;
  std::string output;
  std::optional<double> alpha;         // set from alpha_value when --alpha was given
  std::optional<double> alpha_factor;  // likewise
  double alpha_value = 0.0;
  double alpha_factor_value = verify::kDefaultAlphaFactor;
  std::string order = "top-down";
  std::string sequence;
  std::string expect;       // inline JSON
  std::string expect_file;  // JSON in a file
  bool json = false;
  bool parallel = false;
};

// The keys an expectation may name besides the output's topology report.
constexpr const char* kPeelKeys[] = {
    "stuck_tetrahedra", "leftover_edges", "leftover_vertices", "peels",
    "top_down_peels",   "other_peels",    "duplicate_points"};

nlohmann::json counts_json(const reference::ComplexCounts& c) {
  return {{"vertices", c.vertices},
          {"edges", c.edges},
          {"triangles", c.triangles},
          {"tetrahedra", c.tetrahedra},
          {"euler_characteristic", c.euler_characteristic}};
}

// Progress on stderr, only once the run has taken more than a second.
class Progress {
 public:
  void stage(const std::string& what) {
    const double t = std::chrono::duration<double>(Clock::now() - start_).count();
    if (t > 1.0)
      std::cerr << "isopeel peel: " << what << " (" << std::fixed << std::setprecision(1) << t
                << " s)\n"
                << std::defaultfloat;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
};

int run_peel(const PeelArguments& args) {
  // Everything that can be bad input is checked before any output is written.
  const std::string ext = verify::lower_extension(args.output);
  if (ext != ".off" && ext != ".ply" && ext != ".obj") {
    throw InputError(args.output + ": unknown output format '" + ext +
                     "' (expected .off, .ply or .obj)");
  }
  const reference::PeelOrder order = reference::parse_peel_order(args.order);
  const std::optional<nlohmann::json> expected =
      verify::read_expectation(args.expect, args.expect_file);
  if (expected) {
    // Unknown keys are bad usage: reject them before any work or output.
    nlohmann::json keys_only = verify::to_json(verify::TopologyReport{});
    for (const char* key : kPeelKeys) keys_only[key] = 0;
    (void)verify::compare_to_expectation(keys_only, *expected);
  }

  Progress progress;
  const std::vector<Point3> points = verify::read_points(args.points);
  progress.stage("read " + std::to_string(points.size()) + " points");

  reference::AlphaComplexOptions alpha_options;
  alpha_options.alpha = args.alpha;
  if (args.alpha_factor) alpha_options.alpha_factor = *args.alpha_factor;
  alpha_options.parallel = args.parallel;
  alpha_options.source = args.points;
  reference::AlphaComplex k = reference::alpha_complex(points, alpha_options);
  progress.stage("α-complex");
  const reference::ComplexCounts k_counts = k.complex.counts();

  reference::PeelOptions peel_options;
  peel_options.order = order;
  peel_options.record_sequence = !args.sequence.empty();
  reference::PeelResult result = reference::peel(std::move(k.complex), peel_options, points);
  progress.stage("peeled");

  verify::OrientedComplex oriented = verify::orient_consistently(result.surface);
  const verify::TopologyReport& report = oriented.report;
  const verify::TriangleComplex& to_write =
      oriented.all_oriented ? oriented.complex : result.surface;

  nlohmann::json summary;
  summary["points"] = points.size();
  summary["duplicate_points"] = k.duplicate_points;
  summary["largest_nearest_neighbour_distance"] = k.largest_nearest_neighbour_distance;
  summary["alpha"] = k.alpha;
  summary["order"] = args.order;
  summary["delaunay_cells"] = k.delaunay_cells;
  summary["alpha_complex"] = counts_json(k_counts);
  summary["peels"] = result.top_down_peels + result.other_peels;
  summary["top_down_peels"] = result.top_down_peels;
  summary["other_peels"] = result.other_peels;
  summary["stuck_tetrahedra"] = result.stuck.size();
  nlohmann::json stuck = nlohmann::json::array();
  for (std::size_t i = 0; i < result.stuck.size() && i < 20; ++i) {
    stuck.push_back({{"tet", result.stuck[i].tet},
                     {"edge_triangle_counts", result.stuck[i].edge_triangle_counts}});
  }
  summary["stuck"] = stuck;
  summary["leftover_edges"] = result.leftover_edges.size();
  summary["leftover_vertices"] = result.leftover_vertices.size();
  summary["after_peel"] = counts_json(result.after);
  summary["oriented"] = oriented.all_oriented;
  summary["output"] = verify::to_json(report);

  std::vector<verify::Mismatch> mismatches;
  if (expected) {
    // The output's topology report plus the peel's own keys, so an expectation may also
    // ask for "stuck_tetrahedra": 0 or "leftover_edges": 0.
    nlohmann::json checked = summary["output"];
    for (const char* key : kPeelKeys) checked[key] = summary[key];
    mismatches = verify::compare_to_expectation(checked, *expected);
  }

  verify::write_mesh(args.output, points, to_write);
  if (!args.sequence.empty()) {
    result.sequence.point_count = points.size();
    result.sequence.points_hash = reference::points_hash(points);
    result.sequence.alpha = k.alpha;
    reference::write_sequence(args.sequence, result.sequence);
  }
  progress.stage("written");

  if (args.json) {
    nlohmann::json out = summary;
    if (expected) {
      out["expectation_met"] = mismatches.empty();
      out["mismatches"] = verify::to_json(mismatches);
    }
    std::cout << out.dump(2) << '\n';
  } else {
    std::ostringstream s;
    s << std::setprecision(std::numeric_limits<double>::max_digits10);
    s << "points: " << points.size();
    if (k.duplicate_points > 0) s << " (" << k.duplicate_points << " duplicates merged)";
    s << "\nalpha: " << k.alpha << " (largest nearest-neighbour distance "
      << k.largest_nearest_neighbour_distance << ")\n";
    s << "alpha-complex: V " << k_counts.vertices << ", E " << k_counts.edges << ", F "
      << k_counts.triangles << ", T " << k_counts.tetrahedra << ", chi "
      << k_counts.euler_characteristic << "\n";
    s << "peels: " << result.top_down_peels + result.other_peels << " (" << result.top_down_peels
      << " top-down, " << result.other_peels << " other; order " << args.order << ")\n";
    s << "stuck tetrahedra: " << result.stuck.size() << "\n";
    if (!result.leftover_edges.empty() || !result.leftover_vertices.empty()) {
      s << "leftover: " << result.leftover_edges.size() << " edges, "
        << result.leftover_vertices.size() << " vertices on no triangle\n";
    }
    s << "output: V " << report.vertices << ", E " << report.edges << ", F " << report.faces
      << ", chi " << report.euler_characteristic << ", boundary loops " << report.boundary_loops
      << ", orientable " << (report.orientable ? "yes" : "no") << ", manifold "
      << (report.manifold ? "yes" : "no") << ", components " << report.components;
    if (!report.classification.empty()) s << " (" << report.classification << ")";
    s << "\n";
    s << "wrote " << args.output;
    if (!args.sequence.empty()) s << " and " << args.sequence;
    s << "\n";
    if (expected && mismatches.empty()) s << "expectation: met\n";
    for (const auto& m : mismatches) {
      s << "MISMATCH " << verify::to_string(m) << "\n";
    }
    std::cout << s.str();
  }
  if (!mismatches.empty()) return kExitCheckFailed;
  return kExitOk;
}

}  // namespace

void add_peel_command(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<PeelArguments>();
  auto* cmd = app.add_subcommand(
      "peel",
      "Reconstruct a surface from points with PEEL (Dey et al. 2009, §3.4): the α-complex of "
      "the points, peeled top-down until no tetrahedron is peelable; write the triangles left");
  cmd->add_option("POINTS", args->points, "input points (.xyz, .ply, .off)")->required();
  cmd->add_option("-o,--output", args->output, "output mesh (.off, .ply, .obj)")->required();
  auto* alpha = cmd->add_option("--alpha", args->alpha_value, "α, the ball radius (not squared)");
  auto* factor = cmd->add_option("--alpha-factor", args->alpha_factor_value,
                                 "α = factor × the largest nearest-neighbour distance (§5)")
                     ->capture_default_str()
                     ->excludes(alpha);
  cmd->add_option("--order", args->order,
                  "peel order: top-down (the paper's), any, bottom-up (see docs/peel.md)")
      ->capture_default_str();
  cmd->add_option("--sequence", args->sequence,
                  "also write the peel sequence as JSON (docs/sequences.md)");
  auto* expect = cmd->add_option(
      "--expect", args->expect,
      R"(expected output topology as a JSON object of report keys, as in isopeel verify --expect, )"
      R"(plus stuck_tetrahedra, leftover_edges, leftover_vertices, peels, top_down_peels, )"
      R"(other_peels, duplicate_points; e.g. '{"boundary_loops":1,"stuck_tetrahedra":0}'; )"
      R"(exit 1 on a mismatch)");
  auto* expect_file =
      cmd->add_option("--expect-file", args->expect_file, "the expectation JSON in a file");
  expect->excludes(expect_file);
  cmd->add_flag("--json", args->json, "print the summary as JSON");
  cmd->add_flag("--parallel", args->parallel, "build the Delaunay triangulation with TBB");
  cmd->callback([args, alpha, factor, &context] {
    if (alpha->count() > 0) args->alpha = args->alpha_value;
    if (factor->count() > 0) args->alpha_factor = args->alpha_factor_value;
    context.exit_status = run_peel(*args);
  });
}

}  // namespace isopeel::cli
