/// \file audit_command.cpp
/// `isopeel audit`: sample known surfaces, run reconstructors (PEEL, CGAL's, external
/// commands) on the samples, verify each output against the surface's truth, and report.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <isopeel/core/errors.hpp>

#include "audit/audit_case.hpp"
#include "audit/point_counts.hpp"
#include "audit/reconstructor.hpp"
#include "audit/report.hpp"
#include "audit/runner.hpp"
#include "audit/sampling.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace isopeel::cli {

namespace {

/// The default audit (docs/audit.md): surfaces with boundary, three of them non-orientable
/// (the Möbius band, the 3-half-twist band, whose boundary is a trefoil, and the Klein bottle
/// minus a disk, 2 crosscaps), a flat and a curved disk.
const char* const kDefaultSurfaces =
    "moebius,band:twists=3,klein-minus-disk,annulus,sphere-holes:holes=3,disk,cap";

struct AuditSettings {
  std::string recipes_file;
  std::string surfaces = kDefaultSurfaces;
  std::string counts = "2k,10k,50k";
  std::string sampler = "poisson";
  std::size_t seeds = 2;
  std::vector<std::string> reconstructors;
  std::string output = "audit-report";
  std::size_t jobs = 0;
  double timeout = 600.0;
  double memory_limit_mb = 0.0;
  double cpu_limit = 0.0;
  bool require_match = false;
  bool no_resume = false;
};

std::string format_duration(double seconds) {
  if (seconds < 10) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2fs", seconds);
    return text;
  }
  const auto s = static_cast<long>(std::lround(seconds));
  if (s < 60) return std::to_string(s) + "s";
  if (s < 3600) return std::to_string(s / 60) + "m" + std::to_string(s % 60) + "s";
  return std::to_string(s / 3600) + "h" + std::to_string(s / 60 % 60) + "m";
}

/// A mkdtemp folder for the per-run work folders, removed with the object.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "isopeel-audit-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw InputError(pattern + ": cannot create a temporary folder");
    }
    path_ = pattern;
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

int run_audit(const AuditSettings& settings, bool surfaces_given) {
  using namespace audit;
  // Everything the user typed is checked before any work starts (exit 2, no report).
  std::vector<Recipe> recipes;
  if (!settings.recipes_file.empty()) {
    if (surfaces_given) throw InputError("--recipes and --surfaces exclude each other");
    recipes = read_recipes(settings.recipes_file);
  } else {
    recipes = cross_recipes(split_surface_list(settings.surfaces),
                            parse_point_counts(settings.counts, "--n"), settings.sampler);
  }
  for (const auto& r : recipes) check_recipe(r);
  if (settings.seeds == 0) throw InputError("--seeds: must be at least 1");
  if (!(settings.timeout > 0)) throw InputError("--timeout: must be positive");
  if (settings.memory_limit_mb < 0 || settings.cpu_limit < 0) {
    throw InputError("--memory-limit/--cpu-limit: must not be negative");
  }
  std::vector<std::string> specs = settings.reconstructors;
  if (specs.empty()) specs = builtin_reconstructor_names();
  std::vector<std::unique_ptr<Reconstructor>> owned;
  std::vector<const Reconstructor*> reconstructors;
  std::set<std::string> seen;
  for (const auto& spec : specs) {
    if (!seen.insert(spec).second) throw InputError("--reconstructor '" + spec + "' given twice");
    owned.push_back(make_reconstructor(spec));
    reconstructors.push_back(owned.back().get());
  }
  const auto cases = expand_cases(recipes, settings.seeds);
  const std::filesystem::path folder = settings.output;

  // Resume: the cases of a previous audit.json in the same folder are kept and not rerun.
  std::vector<CaseResult> all =
      settings.no_resume ? std::vector<CaseResult>{} : read_previous_results(folder);
  std::set<std::string> done;
  for (const auto& r : all) done.insert(case_key(r.audit_case, r.reconstructor));
  const std::size_t resumed = all.size();

  RunnerOptions options;
  options.jobs =
      settings.jobs != 0 ? settings.jobs : std::max(1U, std::thread::hardware_concurrency());
  options.limits.timeout_seconds = settings.timeout;
  options.limits.address_space_bytes =
      static_cast<std::uint64_t>(settings.memory_limit_mb * 1024.0 * 1024.0);
  options.limits.cpu_seconds = static_cast<std::uint64_t>(
      std::ceil(settings.cpu_limit > 0 ? settings.cpu_limit : 2 * settings.timeout));
  const ScratchFolder scratch;
  options.scratch = scratch.path();

  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  std::vector<CaseResult> fresh;
  const auto progress = [&](const CaseResult& r, std::size_t finished, std::size_t total) {
    fresh.push_back(r);
    // Written after every case, so an interrupted audit resumes where it stopped.
    auto so_far = all;
    so_far.insert(so_far.end(), fresh.begin(), fresh.end());
    sort_results(so_far);
    write_reports(folder, so_far);

    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta =
        elapsed / static_cast<double>(finished) * static_cast<double>(total - finished);
    const std::string verdict = r.match ? "match" : std::string(to_string(r.failure));
    const std::string what = r.reconstructor + " on " + r.audit_case.recipe.surface +
                             " n=" + std::to_string(r.audit_case.recipe.n) + " seed#" +
                             std::to_string(r.audit_case.seed_index) + ": " + verdict;
    if (terminal) {
      std::cerr << "\r\033[K[" << finished << "/" << total << "] ETA " << format_duration(eta)
                << "  " << what << std::flush;
      if (finished == total) std::cerr << '\n';
    } else {
      std::cerr << "audit: [" << finished << "/" << total << "] " << what << " ("
                << format_duration(r.seconds) << ", ETA " << format_duration(eta) << ")\n";
    }
  };
  const auto results = run_cases(cases, reconstructors, done, options, prepare_sample, progress);

  all.insert(all.end(), results.begin(), results.end());
  sort_results(all);
  write_reports(folder, all);

  std::cout << format_summary_table(all);
  std::cout << "\n" << results.size() << " cases run";
  if (resumed != 0)
    std::cout << ", " << resumed << " kept from the previous " << folder.string() << "/audit.json";
  std::cout << "; reports in " << (folder / "audit.{json,csv,md}").string() << "\n";

  if (settings.require_match) {
    std::set<std::string> planned;
    for (const auto& c : cases) {
      for (const auto* r : reconstructors) planned.insert(case_key(c, r->name()));
    }
    for (const auto& r : all) {
      if (!r.match && planned.count(case_key(r.audit_case, r.reconstructor)) != 0) {
        return kExitCheckFailed;
      }
    }
  }
  return kExitOk;
}

}  // namespace

void add_audit_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand(
      "audit",
      "Validate reconstructors on known surfaces: sample each recipe, run each reconstructor, "
      "verify its output against the surface's truth (χ, boundary loops, orientability, "
      "manifoldness, components), and write a verdict table");
  auto s = std::make_shared<AuditSettings>();
  auto* recipes = cmd->add_option("--recipes", s->recipes_file,
                                  "JSON list of {surface, n, sampler, seed} recipes");
  auto* surfaces = cmd->add_option("--surfaces", s->surfaces,
                                   "comma-separated surface specs (see `isopeel sample --list`)")
                       ->capture_default_str();
  recipes->excludes(surfaces);
  cmd->add_option("--n", s->counts, "comma-separated point counts, e.g. 2k,10k,1.5M")
      ->capture_default_str();
  cmd->add_option("--sampler", s->sampler, "poisson, uniform, noisy or varying")
      ->capture_default_str();
  cmd->add_option("--seeds", s->seeds,
                  "samples per recipe without a fixed seed (seeds derived from the recipe)")
      ->capture_default_str();
  cmd->add_option("--reconstructor", s->reconstructors,
                  "peel, afsr, scale-space, or a command template 'CMD ... {in} ... {out}' "
                  "(repeatable; default: the three built-ins)")
      ->allow_extra_args(false);
  cmd->add_option("-o,--output", s->output,
                  "report folder (audit.json, audit.csv, audit.md); an existing audit.json "
                  "there is resumed")
      ->capture_default_str();
  cmd->add_option("--jobs", s->jobs, "parallel cases (default: all cores)");
  cmd->add_option("--timeout", s->timeout, "seconds per reconstruction")->capture_default_str();
  cmd->add_option("--memory-limit", s->memory_limit_mb,
                  "RLIMIT_AS of external reconstructors in MiB (0: none)")
      ->capture_default_str();
  cmd->add_option("--cpu-limit", s->cpu_limit,
                  "RLIMIT_CPU of external reconstructors in seconds (0: twice --timeout)")
      ->capture_default_str();
  cmd->add_flag("--require-match", s->require_match, "exit 1 when some case did not match");
  cmd->add_flag("--no-resume", s->no_resume, "ignore an existing audit.json (overwrite it)");
  cmd->footer(
      "External commands are split like a shell splits words (quotes and backslashes), then "
      "{in} (points, .xyz) and {out} (mesh, .off unless the template says {out}.EXT) are "
      "substituted inside the words; no shell runs. Exit: 0 the audit ran, 1 with "
      "--require-match and a case that did not match, 2 bad input.");
  cmd->callback(
      [s, surfaces, &context] { context.exit_status = run_audit(*s, surfaces->count() > 0); });
}

}  // namespace isopeel::cli
