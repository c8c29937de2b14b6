/// \file expectation_test.cpp
/// compare_to_expectation() on reports built from complexes whose topology the test knows
/// by construction (a 2 × 3 grid disk, a Möbius band, a disk + torus union); read_expectation()
/// on inline text and files written by the test.

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/expectation.hpp>
#include <isopeel/verify/topology.hpp>

#include "io_fixtures.hpp"
#include "surface_builders.hpp"

namespace isopeel::verify {
namespace {

using nlohmann::json;
using testing::Glue;
using testing::grid;

// Disk grid 2 × 3: V = 12, χ = 1, one boundary loop, genus 0.
TEST(Expectation, MatchingSubsetHasNoMismatch) {
  const auto report = to_json(topology(grid(2, 3, Glue::None, Glue::None)));
  EXPECT_TRUE(compare_to_expectation(report, json::parse(R"({"vertices": 12,
      "euler_characteristic": 1, "boundary_loops": 1, "genus": 0, "orientable": true,
      "classification": "disk"})"))
                  .empty());
  EXPECT_TRUE(compare_to_expectation(report, json::object()).empty());
  // Numbers compare by value.
  EXPECT_TRUE(compare_to_expectation(report, json::parse(R"({"vertices": 12.0})")).empty());
}

TEST(Expectation, EachWrongKeyIsOneMismatch) {
  const auto report = to_json(topology(grid(2, 3, Glue::None, Glue::None)));
  const auto m = compare_to_expectation(
      report, json::parse(R"({"boundary_loops": 2, "orientable": false, "faces": 12})"));
  ASSERT_EQ(m.size(), 2U);  // faces = 2·2·3 = 12 is right
  EXPECT_EQ(m[0].key, "boundary_loops");
  EXPECT_EQ(m[0].expected, 2);
  EXPECT_EQ(m[0].found, 1);
  EXPECT_EQ(m[1].key, "orientable");
  EXPECT_EQ(m[1].found, true);
}

// A Möbius band has crosscaps 1 and no genus: asking for a genus is a mismatch with null.
TEST(Expectation, MissingReportKeyIsAMismatchWithNull) {
  const auto report = to_json(topology(testing::band(2, 6, 1)));
  const auto m = compare_to_expectation(report, json::parse(R"({"genus": 0, "crosscaps": 1})"));
  ASSERT_EQ(m.size(), 1U);
  EXPECT_EQ(m[0].key, "genus");
  EXPECT_TRUE(m[0].found.is_null());
}

TEST(Expectation, UnknownKeyIsAnInputErrorNamingIt) {
  const auto report = to_json(topology(grid(2, 3, Glue::None, Glue::None)));
  try {
    (void)compare_to_expectation(report, json::parse(R"({"gneus": 0})"));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gneus"), std::string::npos);
  }
  EXPECT_THROW((void)compare_to_expectation(report, json::array()), InputError);
  EXPECT_THROW(
      (void)compare_to_expectation(report, json::parse(R"({"per_component": [{"genuss": 1}]})")),
      InputError);
  // A key the report has is known even if topology does not produce it.
  auto extended = report;
  extended["file"] = "x.off";
  EXPECT_TRUE(compare_to_expectation(extended, json::parse(R"({"file": "x.off"})")).empty());
}

// Disk + torus: the per_component list matches in any order, not with a wrong count or value.
TEST(Expectation, PerComponentMatchesAsAnAssignment) {
  const auto report = to_json(topology(testing::disjoint_union(
      grid(2, 2, Glue::None, Glue::None), grid(3, 3, Glue::Straight, Glue::Straight))));
  EXPECT_TRUE(compare_to_expectation(report, json::parse(R"({"per_component": [
      {"classification": "disk", "genus": 0}, {"classification": "torus", "genus": 1}]})"))
                  .empty());
  EXPECT_TRUE(compare_to_expectation(report, json::parse(R"({"per_component": [
      {"classification": "torus"}, {"classification": "disk"}]})"))
                  .empty());
  // The first entry fits both (the torus comes first: more faces), the second only the
  // torus: a first-fit assignment fails, the augmenting one must not.
  EXPECT_TRUE(compare_to_expectation(report, json::parse(R"({"per_component": [
      {"orientable": true}, {"genus": 1}]})"))
                  .empty());
  EXPECT_EQ(compare_to_expectation(report, json::parse(R"({"per_component": [
      {"genus": 1}, {"genus": 1}]})"))
                .size(),
            1U);
  EXPECT_EQ(
      compare_to_expectation(report, json::parse(R"({"per_component": [{"genus": 1}]})")).size(),
      1U);
}

// The commands' output forms of a mismatch, built by hand from the Mismatch fields.
TEST(Expectation, MismatchAsJsonAndText) {
  const Mismatch genus{"genus", json(1), json()};
  const Mismatch loops{"boundary_loops", json(2), json(1)};
  EXPECT_EQ(to_json(std::vector<Mismatch>{genus, loops}),
            json::parse(R"([{"key": "genus", "expected": 1, "found": null},
                            {"key": "boundary_loops", "expected": 2, "found": 1}])"));
  EXPECT_EQ(to_json(std::vector<Mismatch>{}), json::array());
  EXPECT_EQ(to_string(genus), "genus: expected 1, found null");
  EXPECT_EQ(to_string(loops), "boundary_loops: expected 2, found 1");
}

// read_expectation: inline text wins over the file; each failure names its source.
TEST(ReadExpectation, InlineFileOrNothing) {
  EXPECT_FALSE(read_expectation("", "").has_value());
  EXPECT_EQ(read_expectation(R"({"genus": 1})", "ignored.json"), json::parse(R"({"genus": 1})"));
  const testing::ScratchFolder folder("expectation");
  const std::string file = (folder / "expect.json").string();
  testing::write_bytes(file, R"({"boundary_loops": 2})");
  EXPECT_EQ(read_expectation("", file), json::parse(R"({"boundary_loops": 2})"));
}

TEST(ReadExpectation, ErrorsNameTheSource) {
  const auto message_of = [](const std::string& text, const std::string& path) {
    try {
      (void)read_expectation(text, path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message_of("[1, 2]", "").rfind("--expect: the expectation is not a JSON object", 0),
            0u);
  EXPECT_EQ(message_of("{genus", "").rfind("--expect: not valid JSON", 0), 0u);
  const testing::ScratchFolder folder("expectation-errors");
  const std::string missing = (folder / "missing.json").string();
  EXPECT_EQ(message_of("", missing), missing + ": cannot open the expectation file");
  const std::string bad = (folder / "bad.json").string();
  testing::write_bytes(bad, "3");
  EXPECT_EQ(message_of("", bad), bad + ": the expectation is not a JSON object");
}

}  // namespace
}  // namespace isopeel::verify
