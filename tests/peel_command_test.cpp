/// \file peel_command_test.cpp
/// `isopeel peel` as a user runs it: the smallest peel angle in the JSON summary and in the
/// text summary (docs/peel.md §4).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using isopeel::tests::isopeel_executable;
using isopeel::tests::run_command;
namespace fs = std::filesystem;

fs::path fresh_directory(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("isopeel-peel-command-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A sampled open cylinder, peeled with the sequence written: the summary's
// smallest_peel_dihedral is the smallest angle the sequence file records for a step, and
// it is below 150° exactly when the summary counts a non-top-down peel (dihedral_angle.hpp).
TEST(PeelCommand, JsonReportsTheSmallestPeelAngle) {
  const fs::path dir = fresh_directory("json");
  const std::string exe = isopeel_executable();
  const std::string points = (dir / "p.xyz").string();
  ASSERT_EQ(run_command(exe + " sample cylinder -n 2000 --seed 4 -o " + points).exit_status, 0);
  const std::string sequence = (dir / "seq.json").string();
  const auto r = run_command(exe + " peel " + points + " -o " + (dir / "out.off").string() +
                             " --sequence " + sequence + " --json");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  std::ifstream in(sequence);
  std::stringstream text;
  text << in.rdbuf();
  const auto steps = nlohmann::json::parse(text.str()).at("steps");
  ASSERT_FALSE(steps.empty());
  double smallest = std::numbers::pi;
  for (const auto& step : steps) smallest = std::min(smallest, step.at("dihedral").get<double>());
  EXPECT_NEAR(summary.at("smallest_peel_dihedral").get<double>(), smallest, 1e-12);
  EXPECT_EQ(smallest<5.0 * std::numbers::pi / 6.0, summary.at("other_peels").get<int>()> 0);

  const auto plain = run_command(exe + " peel " + points + " -o " + (dir / "out2.off").string());
  ASSERT_EQ(plain.exit_status, 0) << plain.err;
  std::ostringstream degrees;
  degrees.setf(std::ios::fixed);
  degrees.precision(2);
  degrees << smallest * 180.0 / std::numbers::pi;
  EXPECT_NE(plain.out.find("smallest angle " + degrees.str() + " deg"), std::string::npos)
      << plain.out;
  fs::remove_all(dir);
}

}  // namespace
