/// \file sequence_command.cpp
/// `isopeel sequence validate|compat|classify|canonical`: peel sequences as checkable objects
/// (paper §2.2, §3.1, §3.3; docs/sequences.md).

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <isopeel/generators/catalog.hpp>
#include <isopeel/reference/alpha_complex.hpp>
#include <isopeel/reference/canonical_sequence.hpp>
#include <isopeel/reference/compatibility.hpp>
#include <isopeel/reference/flatness.hpp>
#include <isopeel/reference/peel.hpp>
#include <isopeel/reference/sequence_io.hpp>
#include <isopeel/reference/sequence_validation.hpp>
#include <isopeel/verify/errors.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/point_io.hpp>
#include <isopeel/verify/topology.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace isopeel::cli {
namespace {

using Json = nlohmann::json;
namespace ref = isopeel::reference;

struct SequenceArguments {
  std::string points;
  std::string sequence;
  std::string sequence_b;
  std::string output;
  std::string surface;
  double alpha_value = 0.0;
  double threshold_degrees = 30.0;
  bool json = false;
};

std::string ids(const auto& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s + "]";
}

std::string real(double x) {
  std::ostringstream o;
  o.precision(std::numeric_limits<double>::max_digits10);
  o << x;
  return o.str();
}

// The points, a sequence checked against them (if a path is given), and C_α(P) with α from
// --alpha, else the sequence file (bit-exact), else PEEL's default 6 × max NN.
struct Loaded {
  std::vector<Point3> points;
  std::optional<ref::PeelSequence> sequence;
  ref::AlphaComplex complex;
};

ref::PeelSequence load_sequence(const std::string& path, const std::vector<Point3>& points) {
  ref::PeelSequence s = ref::read_sequence(path);
  ref::check_sequence_points(s, points, path);
  return s;
}

Loaded load(const SequenceArguments& args, const CLI::App& cmd, const std::string& sequence) {
  Loaded l;
  l.points = verify::read_points(args.points);
  if (!sequence.empty()) l.sequence = load_sequence(sequence, l.points);
  ref::AlphaComplexOptions options;
  options.source = args.points;
  if (cmd.count("--alpha") > 0) {
    options.alpha = args.alpha_value;
  } else if (l.sequence) {
    options.alpha = l.sequence->alpha;
  }
  l.complex = ref::alpha_complex(l.points, options);
  return l;
}

ref::FlatnessOptions flatness_options(const SequenceArguments& args) {
  if (!(args.threshold_degrees > 0.0 && args.threshold_degrees < 90.0)) {
    throw InputError("--threshold " + real(args.threshold_degrees) +
                     ": expected an angle in degrees in (0, 90)");
  }
  return {args.threshold_degrees * std::numbers::pi / 180.0};
}

Json counts_json(const ref::ComplexCounts& c) {
  return {{"vertices", c.vertices},
          {"edges", c.edges},
          {"triangles", c.triangles},
          {"tetrahedra", c.tetrahedra},
          {"euler_characteristic", c.euler_characteristic}};
}

Json validation_json(const ref::SequenceValidation& v) {
  Json j{{"valid", v.valid()},
         {"applied_steps", v.applied_steps},
         {"removes_all_tetrahedra", v.removes_all_tetrahedra},
         {"before", counts_json(v.before)},
         {"after", counts_json(v.after)}};
  if (v.first_invalid) {
    j["first_invalid"] = {{"step", v.first_invalid->step},
                          {"tet", v.first_invalid->peel.tet},
                          {"edge", v.first_invalid->peel.edge},
                          {"problem", ref::to_string(v.first_invalid->problem)},
                          {"reason", v.first_invalid->reason}};
  }
  return j;
}

std::string validation_text(const std::string& name, const ref::SequenceValidation& v) {
  std::ostringstream o;
  o << name << ": " << (v.valid() ? "valid" : "INVALID") << ", " << v.applied_steps
    << " steps applied";
  if (v.first_invalid) o << "\n  first invalid " << v.first_invalid->reason;
  o << "\n  removes all tetrahedra: " << (v.removes_all_tetrahedra ? "yes" : "no") << " ("
    << v.after.tetrahedra << " left of " << v.before.tetrahedra << ")\n";
  return o.str();
}

void emit(const SequenceArguments& args, const Json& j, const std::string& text) {
  if (args.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << text;
  }
}

int run_validate(const SequenceArguments& args, const CLI::App& cmd) {
  Loaded l = load(args, cmd, args.sequence);
  const auto v = ref::replay_sequence(l.complex.complex, *l.sequence);
  const auto td = ref::top_down_steps(l.points, *l.sequence, flatness_options(args));
  Json j = validation_json(v);
  j["alpha"] = l.complex.alpha;
  j["top_down_steps"] = td.top_down;
  std::ostringstream text;
  text << "alpha " << real(l.complex.alpha) << "\n" << validation_text(args.sequence, v);
  text << "  top-down steps: " << td.top_down << " of " << l.sequence->steps.size() << "\n";
  bool ok = v.valid();
  if (!args.output.empty()) {
    const auto mesh = verify::to_triangle_complex(verify::read_polygon_mesh(args.output), false);
    const auto c =
        ref::compare_with_mesh(v.result.alive_triangles(), l.points, mesh.positions, mesh.complex);
    j["mesh"] = {{"equal", c.equal},
                 {"result_triangles", c.result_triangles},
                 {"mesh_triangles", c.mesh_triangles},
                 {"unmatched_mesh_vertices", c.unmatched_mesh_vertices},
                 {"only_in_result", c.only_in_result.size()},
                 {"only_in_mesh", c.only_in_mesh.size()}};
    text << "  result vs " << args.output << ": " << (c.equal ? "same triangles" : "DIFFERENT")
         << " (" << c.result_triangles << " vs " << c.mesh_triangles << " triangles, "
         << c.only_in_result.size() << " only in the result, " << c.only_in_mesh.size()
         << " only in the mesh, " << c.unmatched_mesh_vertices << " mesh vertices at no point)\n";
    ok = ok && c.equal;
  }
  emit(args, j, text.str());
  return ok ? kExitOk : kExitCheckFailed;
}

int run_compat(const SequenceArguments& args, const CLI::App& cmd) {
  Loaded l = load(args, cmd, args.sequence);
  const ref::PeelSequence b = load_sequence(args.sequence_b, l.points);
  if (cmd.count("--alpha") == 0 && b.alpha != l.sequence->alpha) {
    throw InputError(args.sequence_b + ": alpha " + real(b.alpha) + " differs from " +
                     args.sequence + "'s " + real(l.sequence->alpha) +
                     ": compatibility is defined for sequences on one complex (give --alpha)");
  }
  const auto r = ref::compare_sequences(*l.sequence, b, args.sequence, args.sequence_b);
  const auto va = ref::replay_sequence(l.complex.complex, *l.sequence);
  const auto vb = ref::replay_sequence(l.complex.complex, b);
  Json j{{"alpha", l.complex.alpha},
         {"compatible", r.compatible},
         {"peeled_by_both", r.peeled_by_both},
         {"same_edge", r.same_edge},
         {"opposite_edges", r.opposite_edges},
         {"only_in_a", r.only_in_a.size()},
         {"only_in_b", r.only_in_b.size()},
         {"a", validation_json(va)},
         {"b", validation_json(vb)}};
  Json witnesses = Json::array();
  std::ostringstream text;
  text << "alpha " << real(l.complex.alpha) << "\n"
       << validation_text(args.sequence, va) << validation_text(args.sequence_b, vb);
  text << (r.compatible ? "compatible" : "INCOMPATIBLE") << ": " << r.peeled_by_both
       << " tets peeled by both (" << r.same_edge << " at the same edge, " << r.opposite_edges
       << " at opposite edges, " << r.witnesses.size() << " at adjacent edges), "
       << r.only_in_a.size() << " only in A, " << r.only_in_b.size() << " only in B\n";
  for (const auto& w : r.witnesses) {
    witnesses.push_back({{"tet", w.tet},
                         {"edge_a", w.edge_a},
                         {"edge_b", w.edge_b},
                         {"shared", w.shared},
                         {"step_a", w.step_a},
                         {"step_b", w.step_b}});
    if (witnesses.size() <= 20) {
      text << "  tet " << ids(w.tet) << ": A peels " << ids(w.edge_a) << " (step " << w.step_a
           << "), B peels " << ids(w.edge_b) << " (step " << w.step_b << "), sharing vertex "
           << ids(w.shared) << "\n";
    }
  }
  if (r.witnesses.size() > 20) text << "  ... " << r.witnesses.size() - 20 << " more\n";
  j["witnesses"] = witnesses;
  if (va.valid() && vb.valid()) {
    const auto o = ref::compare_outputs(va.result.alive_triangles(), vb.result.alive_triangles());
    j["outputs"] = {{"relation", ref::to_string(o.relation)},
                    {"a", verify::to_json(o.a)},
                    {"b", verify::to_json(o.b)}};
    text << "outputs: " << ref::to_string(o.relation) << " (A: " << o.a.classification
         << ", B: " << o.b.classification << ")";
    if (!(va.removes_all_tetrahedra && vb.removes_all_tetrahedra)) {
      text << " — Proposition 2 needs both to remove all tetrahedra";
    }
    text << "\n";
  }
  emit(args, j, text.str());
  return r.compatible && va.valid() && vb.valid() ? kExitOk : kExitCheckFailed;
}

int run_classify(const SequenceArguments& args, const CLI::App& cmd) {
  const ref::FlatnessOptions options = flatness_options(args);
  Loaded l = load(args, cmd, args.sequence);
  const auto& k = l.complex.complex;
  std::vector<verify::Tetrahedron> tets;
  for (ref::SimplexId i = 0; i < k.tetrahedra().size(); ++i) {
    if (k.tetrahedron_alive(i)) tets.push_back(k.tetrahedra()[i]);
  }
  const auto report = ref::classify_tets(l.points, tets, options);
  double min_large = std::numbers::pi;
  double max_small = 0.0;
  for (const auto& f : report.tets) {
    if (f.type != ref::Flatness::TwoTwoFlat) continue;
    for (std::size_t i = 0; i < 6; ++i) {
      if (f.large[i]) {
        min_large = std::min(min_large, f.dihedral[i]);
      } else {
        max_small = std::max(max_small, f.dihedral[i]);
      }
    }
  }
  const double deg = 180.0 / std::numbers::pi;
  Json j{{"alpha", l.complex.alpha},
         {"threshold_degrees", args.threshold_degrees},
         {"tetrahedra", tets.size()},
         {"two_two_flat", report.two_two_flat},
         {"one_three_flat", report.one_three_flat},
         {"not_flat", report.not_flat}};
  std::ostringstream text;
  text << "alpha " << real(l.complex.alpha) << ", threshold " << args.threshold_degrees
       << " deg: " << tets.size() << " tetrahedra: " << report.two_two_flat << " 2-2-flat, "
       << report.one_three_flat << " 1-3-flat, " << report.not_flat << " not flat\n";
  if (report.two_two_flat > 0) {
    j["two_two_min_large_degrees"] = min_large * deg;
    j["two_two_max_small_degrees"] = max_small * deg;
    text << "  2-2-flat: smallest large angle " << min_large * deg << " deg, largest small angle "
         << max_small * deg << " deg\n";
  }
  Json others = Json::array();
  for (const auto& f : report.tets) {
    if (f.type == ref::Flatness::TwoTwoFlat || others.size() >= 20) continue;
    Json angles = Json::array();
    for (const double a : f.dihedral) angles.push_back(a * deg);
    others.push_back(
        {{"tet", f.tet}, {"type", ref::to_string(f.type)}, {"dihedral_degrees", angles}});
    text << "  tet " << ids(f.tet) << ": " << ref::to_string(f.type) << "\n";
  }
  j["not_two_two_flat"] = others;
  bool ok = report.two_two_flat == tets.size();
  if (l.sequence) {
    const auto td = ref::top_down_steps(l.points, *l.sequence, options);
    j["sequence"] = {{"steps", l.sequence->steps.size()},
                     {"top_down", td.top_down},
                     {"not_top_down_steps", td.not_top_down_steps}};
    text << args.sequence << ": " << td.top_down << " of " << l.sequence->steps.size()
         << " steps top-down\n";
    ok = ok && td.all_top_down();
  }
  emit(args, j, text.str());
  return ok ? kExitOk : kExitCheckFailed;
}

int run_canonical(const SequenceArguments& args, const CLI::App& cmd) {
  const auto surface = generators::make_surface(args.surface);  // bad name: InputError first
  Loaded l = load(args, cmd, "");
  const auto& k = l.complex.complex;
  const auto projection = [&](const Point3& x) {
    const auto p = surface->closest_point(x);
    return ref::SurfaceProjection{p.point, p.normal, p.on_boundary};
  };
  const auto canonical = ref::canonical_sequence(k, l.points, l.complex.alpha, projection);
  ref::write_sequence(args.output, canonical.sequence);
  const auto v = ref::replay_sequence(k, canonical.sequence);
  ref::PeelSequence greedy = ref::peel(k, {ref::PeelOrder::TopDown, true}, l.points).sequence;
  greedy.point_count = l.points.size();
  greedy.points_hash = ref::points_hash(l.points);
  greedy.alpha = l.complex.alpha;
  const auto r = ref::compare_sequences(canonical.sequence, greedy, "canonical", "top-down");
  const auto td = ref::top_down_steps(l.points, canonical.sequence, flatness_options(args));
  Json j{{"alpha", l.complex.alpha},
         {"surface", surface->name()},
         {"steps", canonical.sequence.steps.size()},
         {"boundary_projections", canonical.boundary_projections},
         {"not_two_up_two_down", canonical.not_two_up_two_down},
         {"top_down_steps", td.top_down},
         {"validation", validation_json(v)},
         {"compatible_with_top_down_peel", r.compatible},
         {"incompatible_tets", r.witnesses.size()}};
  std::ostringstream text;
  text << "surface " << surface->name() << ", alpha " << real(l.complex.alpha) << "\n"
       << "canonical sequence: " << canonical.sequence.steps.size() << " steps written to "
       << args.output << " (" << canonical.boundary_projections
       << " Voronoi vertices project to the boundary, " << canonical.not_two_up_two_down
       << " break the two-up-two-down pattern, " << td.top_down << " steps top-down)\n"
       << validation_text("canonical", v)
       << "vs PEEL top-down: " << (r.compatible ? "compatible" : "INCOMPATIBLE") << " ("
       << r.witnesses.size() << " tets at adjacent edges of " << r.peeled_by_both
       << " peeled by both)\n";
  emit(args, j, text.str());
  return v.valid() && r.compatible ? kExitOk : kExitCheckFailed;
}

}  // namespace

void add_sequence_command(CLI::App& app, CommandContext& context) {
  auto* root = app.add_subcommand(
      "sequence",
      "Check peel sequences (docs/sequences.md): validate one on C_alpha(P), compare two for "
      "compatibility, classify the tetrahedra's flatness, build the canonical sequence from a "
      "known surface");
  root->require_subcommand(1);
  auto args = std::make_shared<SequenceArguments>();

  auto add_common = [&](CLI::App* cmd) {
    cmd->add_option("POINTS", args->points, "the points (.xyz/.ply/.off)")->required();
    cmd->add_option("--alpha", args->alpha_value,
                    "alpha (ball radius); default: the sequence file's (bit-exact), else 6 x "
                    "the largest nearest-neighbour distance");
    cmd->add_option("--threshold", args->threshold_degrees,
                    "flatness threshold theta in degrees: large >= 180 - theta, small <= theta")
        ->capture_default_str();
    cmd->add_flag("--json", args->json, "print the report as JSON");
  };

  auto* validate =
      root->add_subcommand("validate",
                           "Replay SEQ on C_alpha(P): first invalid step, whether all tets go, and "
                           "(with --output) whether the result equals a mesh");
  add_common(validate);
  validate->add_option("SEQ", args->sequence, "the sequence file")->required();
  validate->add_option("--output", args->output,
                       "a mesh (.off/.ply/.obj) to compare the result with, by coordinates");
  validate->callback(
      [args, validate, &context] { context.exit_status = run_validate(*args, *validate); });

  auto* compat =
      root->add_subcommand("compat",
                           "Whether SEQ_A and SEQ_B are compatible (paper 2.2), witnesses, and the "
                           "topology of both outputs (Proposition 2)");
  add_common(compat);
  compat->add_option("SEQ_A", args->sequence, "first sequence file")->required();
  compat->add_option("SEQ_B", args->sequence_b, "second sequence file")->required();
  compat->callback([args, compat, &context] { context.exit_status = run_compat(*args, *compat); });

  auto* classify = root->add_subcommand(
      "classify",
      "Dihedral angles and flatness type (2-2, 1-3, not flat; paper 3.3) of every "
      "tet of C_alpha(P); with --sequence, which peels are top-down");
  add_common(classify);
  classify->add_option("--sequence", args->sequence, "a sequence file to check for top-down");
  classify->callback(
      [args, classify, &context] { context.exit_status = run_classify(*args, *classify); });

  auto* canonical = root->add_subcommand(
      "canonical",
      "The canonical sequence (paper 3.1) from a known surface: written to -o, "
      "validated, and compared with PEEL's top-down sequence");
  add_common(canonical);
  canonical->add_option("--surface", args->surface, "surface spec, as `isopeel sample`")
      ->required();
  canonical->add_option("-o,--output", args->output, "the sequence file to write")->required();
  canonical->callback(
      [args, canonical, &context] { context.exit_status = run_canonical(*args, *canonical); });
}

}  // namespace isopeel::cli
