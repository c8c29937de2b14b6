/// \file cli_boundary_invariants_test.cpp
/// `isopeel verify` prints the boundary invariants of a mesh: a band with 3 half-twists, whose
/// boundary is the trefoil T(2,3), determinant 3 (knot tables), written by `isopeel sample`.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using isopeel::tests::isopeel_executable;
using isopeel::tests::run_command;

namespace {

std::string band_mesh(int twists) {
  std::string path = ::testing::TempDir() + "isopeel_cli_band_" + std::to_string(twists) + ".off";
  const auto r =
      run_command(isopeel_executable() + " sample band:twists=" + std::to_string(twists) +
                  " --mesh -o '" + path + "'");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  return path;
}

TEST(CliVerify, JsonHasTheBoundaryKnotDeterminant) {
  const auto r = run_command(isopeel_executable() + " verify --json '" + band_mesh(3) + "'");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("boundary_knot_determinants"), nlohmann::json::parse("[3]"));
  EXPECT_EQ(j.at("boundary_linking_numbers"), nlohmann::json::array());
}

// Two half-twists: two unknotted circles with lk = 1 for the boundary orientation
// (docs/surfaces.md); --expect accepts the keys and reports a wrong value as a mismatch.
TEST(CliVerify, ExpectAcceptsTheInvariants) {
  const std::string mesh = band_mesh(2);
  const auto met =
      run_command(isopeel_executable() + " verify '" + mesh +
                  R"(' --expect '{"boundary_knot_determinants":[1,1],"boundary_linking_numbers":)" +
                  R"([{"loops":[0,1],"linking_number":1,"signed":true}]}')");
  EXPECT_EQ(met.exit_status, 0) << met.out << met.err;
  EXPECT_NE(met.out.find("linking number of loops 0 and 1: 1"), std::string::npos) << met.out;
  const auto wrong = run_command(isopeel_executable() + " verify '" + mesh +
                                 R"(' --expect '{"boundary_knot_determinants":[3]}')");
  EXPECT_EQ(wrong.exit_status, 1) << wrong.out << wrong.err;
  EXPECT_NE(wrong.out.find("MISMATCH boundary_knot_determinants"), std::string::npos) << wrong.out;
}

}  // namespace
