/// Robustness of the whole program: every subcommand that reads files is run, as a
/// user runs it, on the bad and degenerate inputs of tests/robustness/inputs/, each with the
/// outcome stated in tests/robustness/cases.tsv (see tests/robustness/README.md). The expected
/// messages and values there were derived by hand from each file's bytes and the readers'
/// documented grammar (verify/mesh_reader.hpp, point_io.hpp, docs/sequences.md), not copied
/// from the program's output. Also here: the external-reconstructor path of `isopeel audit`
/// on malformed output, and the SIGKILL test of atomic output files.

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/point_io.hpp>

#include "cli_runner.hpp"

#ifndef ISOPEEL_ROBUSTNESS_DIR
#error "ISOPEEL_ROBUSTNESS_DIR must name tests/robustness"
#endif

namespace isopeel::tests {
namespace {

namespace fs = std::filesystem;

const fs::path kRobustness = ISOPEEL_ROBUSTNESS_DIR;
const fs::path kInputs = kRobustness / "inputs";

/// One row of cases.tsv.
struct Case {
  std::string name;     ///< unique; "<input stem>.<subcommand>"
  std::string input;    ///< file under inputs/, or "-"
  std::string command;  ///< isopeel's arguments; {in} {out} {dir} {inputs} substituted
  int exit_status = 0;
  std::string err;               ///< substring of stderr ("-": none asserted)
  std::string output;            ///< "absent", "present:<file in {dir}>" or "-"
  std::vector<std::string> out;  ///< substrings of stdout (" && "-separated in the file)
};

std::vector<std::string> split(const std::string& text, const std::string& separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    parts.push_back(text.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + separator.size();
  }
}

std::vector<Case> load_cases() {
  std::ifstream in(kRobustness / "cases.tsv");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line, "\t");
    if (f.size() != 7) throw std::runtime_error("cases.tsv: bad row: " + line);
    Case c{f[0], f[1], f[2], std::stoi(f[3]), f[4], f[5], {}};
    if (f[6] != "-") c.out = split(f[6], " && ");
    cases.push_back(std::move(c));
  }
  return cases;
}

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases = load_cases();
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// A fresh, empty folder removed at the end of the test.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("isopeel-rob-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    names.push_back(fs::relative(e.path(), folder).string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// gtest prints a failing parameter with this (the case name, not its bytes). GoogleTest looks
// the function up by this exact name, hence the exception to the naming scheme.
// NOLINTNEXTLINE(readability-identifier-naming)
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class Corpus : public ::testing::TestWithParam<Case> {};

TEST_P(Corpus, ExitMessageAndOutputAsStated) {
  const Case& c = GetParam();
  std::string safe = c.name;
  std::replace(safe.begin(), safe.end(), '.', '_');
  const TempFolder dir(safe);
  const std::string in = c.input == "-" ? "" : (kInputs / c.input).string();
  const auto expand = [&](std::string text) {
    text = replace_all(std::move(text), "{in}", in);
    text = replace_all(std::move(text), "{out}", (dir.path() / "out").string());
    text = replace_all(std::move(text), "{dir}", dir.path().string());
    return replace_all(std::move(text), "{inputs}", kInputs.string());
  };
  if (!in.empty()) {
    ASSERT_TRUE(fs::exists(in)) << in;
  }
  const auto r = run_command(isopeel_executable() + " " + expand(c.command));
  const std::string context = "command: isopeel " + expand(c.command) + "\nstderr: " + r.err;

  EXPECT_EQ(r.exit_status, c.exit_status) << context;
  if (c.err != "-") {
    EXPECT_NE(r.err.find(expand(c.err)), std::string::npos) << context;
  }
  if (c.exit_status == 2) {
    // One line, "isopeel: " first, naming the input file (option cases name the option).
    EXPECT_EQ(r.err.rfind("isopeel: ", 0), 0u) << context;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << context;
    EXPECT_EQ(r.err.back(), '\n') << context;
    if (!in.empty() && c.name.rfind("option_", 0) != 0) {
      EXPECT_NE(r.err.find(in), std::string::npos) << "does not name the file\n" << context;
    }
  }
  for (const auto& s : c.out) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }

  // No output left behind on error, never a temporary (.<stem>.isopeel-tmp-<pid>-<n>.<ext>).
  const auto left = entries(dir.path());
  for (const auto& name : left) {
    EXPECT_EQ(name.find(".isopeel-tmp-"), std::string::npos) << name << "\n" << context;
  }
  if (c.output == "absent") {
    EXPECT_TRUE(left.empty()) << left.front() << "\n" << context;
  } else if (c.output.rfind("present:", 0) == 0) {
    const fs::path written = dir.path() / c.output.substr(8);
    ASSERT_TRUE(fs::exists(written)) << context;
    // The strict readers accept it: the file is complete.
    if (written.extension() == ".xyz") {
      EXPECT_NO_THROW((void)verify::read_points(written));
    } else {
      EXPECT_NO_THROW((void)verify::read_polygon_mesh(written));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Corpus, ::testing::ValuesIn(all_cases()), [](const auto& test) {
  std::string name = test.param.name;
  std::replace(name.begin(), name.end(), '.', '_');
  return name;
});

// The manifest and the folder agree, and the corpus is as wide as documented: ≥ 40 bad or
// degenerate inputs, every file used, every file-reading subcommand exercised.
TEST(CorpusManifest, CoversEveryInputAndSubcommand) {
  std::set<std::string> used;
  std::set<std::string> names;
  std::set<std::string> subcommands;
  for (const auto& c : all_cases()) {
    EXPECT_TRUE(names.insert(c.name).second) << "case listed twice: " << c.name;
    if (c.input != "-") used.insert(c.input);
    const auto words = split(c.command, " ");
    subcommands.insert(words[0] == "sequence" ? words[0] + " " + words[1] : words[0]);
  }
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(kInputs)) files.insert(e.path().filename().string());
  EXPECT_EQ(used, files);
  EXPECT_GE(files.size(), 40u);
  for (const char* sub :
       {"verify", "peel", "sample", "sequence validate", "sequence compat", "sequence classify"}) {
    EXPECT_EQ(subcommands.count(sub), 1u) << sub;
  }
}

// `isopeel audit` with external reconstructors whose output is a malformed file from the
// corpus (copied by tests/robustness/copy_reconstructor.sh): each case must be reported as
// "unreadable output" with the strict reader's message for that file (as in cases.tsv), and
// the audit itself succeeds (exit 0: a bad reconstructor is a finding, not bad input).
TEST(AuditWithGarbage, ReconstructorOutputIsRejectedWithTheReaderMessage) {
  const TempFolder dir("audit");
  std::map<std::string, std::string> expected;  // corpus file → message substring
  for (const auto& c : all_cases()) {
    if (c.name == "mesh_nan.verify" || c.name == "mesh_ply_binary_cut.verify" ||
        c.name == "mesh_stl_wrong_count.verify") {
      expected[c.input] = c.err;
    }
  }
  ASSERT_EQ(expected.size(), 3u);
  std::string command = isopeel_executable() + " audit -o '" + (dir.path() / "a").string() +
                        "' --surfaces disk --n 100 --seeds 1 --jobs 1";
  std::map<std::string, std::string> templates;  // corpus file → reconstructor template
  for (const auto& [file, message] : expected) {
    const std::string ext = fs::path(file).extension().string();
    const std::string templ = "sh " + (kRobustness / "copy_reconstructor.sh").string() + " " +
                              (kInputs / file).string() + " {in} {out}" + ext;
    templates[file] = templ;
    command += " --reconstructor \"" + templ + "\"";
  }
  const auto r = run_command(command);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(dir.path() / "a" / "audit.json"));
  for (const auto& [file, templ] : templates) {
    int seen = 0;
    for (const auto& c : report.at("cases")) {
      if (c.at("reconstructor") != templ) continue;
      ++seen;
      EXPECT_EQ(c.at("failure"), "unreadable output") << file;
      EXPECT_NE(c.at("detail").get<std::string>().find(expected[file]), std::string::npos)
          << file << ": " << c.at("detail");
    }
    EXPECT_EQ(seen, 1) << file;
  }
}

/// Starts `argv` with output to /dev/null; returns its pid.
pid_t spawn_quiet(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  return pid;
}

/// Waits for `pid`; true when it exited with status 0.
bool wait_ok(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Atomic outputs (common rule: temp file then rename): a long `isopeel peel` writing over an
// existing OUT.off is SIGKILLed at several moments of its run. Afterwards OUT.off must be the
// old file byte for byte, or the complete new one — byte-equal to the output of an
// uninterrupted run of the same command (PEEL is deterministic) and accepted by the strict
// reader — never anything in between. (A SIGKILLed run cannot remove its temporary
// .out.isopeel-tmp-*.off; only the target's state is asserted, temporaries are counted.)
TEST(AtomicOutput, SigkillLeavesTheOldFileOrTheCompleteNewOne) {
  const TempFolder dir("kill");
  const char* env = std::getenv("ISOPEEL_KILL_TEST_POINTS");
  // 50k points keep the test near a minute under ASan on 2 cores (5 kills + 1 full run);
  // ISOPEEL_KILL_TEST_POINTS=200000 for the size.
  const std::string n = env != nullptr ? env : "50000";
  const fs::path points = dir.path() / "points.xyz";
  const auto sampled = run_command(isopeel_executable() + " sample sphere -n " + n + " -o '" +
                                   points.string() + "'");
  ASSERT_EQ(sampled.exit_status, 0) << sampled.err;

  const fs::path out = dir.path() / "out.off";
  const fs::path reference = dir.path() / "reference.off";
  const std::string old_content = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";  // a triangle
  const auto peel = [&](const fs::path& target) {
    return std::vector<std::string>{isopeel_executable(), "peel", points.string(), "-o",
                                    target.string()};
  };
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_ok(spawn_quiet(peel(reference))));
  const double full =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string new_content = slurp(reference);
  ASSERT_NO_THROW((void)verify::read_polygon_mesh(reference));
  ASSERT_NE(new_content, old_content);

  int old_seen = 0;
  int new_seen = 0;
  // Fractions of the full run time; the last ones aim at the final writing phase.
  for (const double fraction : {0.05, 0.5, 0.9, 0.98, 1.02}) {
    {
      std::ofstream o(out, std::ios::binary | std::ios::trunc);
      o << old_content;
    }
    const pid_t pid = spawn_quiet(peel(out));
    std::this_thread::sleep_for(std::chrono::duration<double>(fraction * full));
    ::kill(pid, SIGKILL);
    (void)wait_ok(pid);
    const std::string now = slurp(out);
    if (now == old_content) {
      ++old_seen;
    } else {
      EXPECT_EQ(now.size(), new_content.size()) << "partial file after a kill at " << fraction;
      EXPECT_TRUE(now == new_content) << "changed file after a kill at " << fraction;
      EXPECT_NO_THROW((void)verify::read_polygon_mesh(out));
      ++new_seen;
    }
  }
  std::cout << "kills: old file kept " << old_seen << ", complete new file " << new_seen
            << " (full run " << full << " s)\n";
  EXPECT_GE(old_seen, 1);  // the early kill cannot have finished
}

}  // namespace
}  // namespace isopeel::tests
