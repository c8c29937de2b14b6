/// Replays every seed of tests/fuzz/corpus/<target>/ through the reader its fuzzer drives
/// (mesh_reader_fuzz.cpp, sequence_parser_fuzz.cpp), so CI checks the fuzzers' findings
/// without clang or libFuzzer. The contract is the fuzzers' own: a reader accepts the input
/// or throws isopeel::InputError with a one-line message naming the file; any other
/// exception, a crash or a sanitizer report (this test runs under ASan + UBSan in CI) fails.
/// Inputs that once crashed a reader are kept in the corpus as `crash_*` (tests/fuzz/README.md).

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/sequence_io.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/point_io.hpp>
#include <isopeel/verify/polygon_mesh.hpp>

#ifndef ISOPEEL_FUZZ_CORPUS_DIR
#error "ISOPEEL_FUZZ_CORPUS_DIR must name tests/fuzz/corpus"
#endif

namespace isopeel::tests {
namespace {

namespace fs = std::filesystem;

struct Seed {
  std::string target;  ///< off ply obj stl xyz sequence
  fs::path path;
};

std::vector<Seed> seeds() {
  std::vector<Seed> out;
  for (const char* target : {"off", "ply", "obj", "stl", "xyz", "sequence"}) {
    const fs::path folder = fs::path(ISOPEEL_FUZZ_CORPUS_DIR) / target;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) out.push_back({target, f});
  }
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class Replay : public ::testing::TestWithParam<Seed> {};

TEST_P(Replay, AcceptedOrCleanInputError) {
  const Seed& seed = GetParam();
  const std::string bytes = slurp(seed.path);
  try {
    if (seed.target == "sequence") {
      (void)reference::parse_sequence(bytes, "seed.json");
      return;
    }
    // The fuzzers write the bytes to a file with the target's extension (dispatch by name).
    const fs::path copy = fs::temp_directory_path() /
                          ("isopeel-replay-" + std::to_string(::getpid()) + "." + seed.target);
    {
      std::ofstream out(copy, std::ios::binary | std::ios::trunc);
      out << bytes;
    }
    struct Remove {
      fs::path p;
      ~Remove() {
        std::error_code ec;
        fs::remove(p, ec);
      }
    } remove{copy};
    try {
      if (seed.target == "xyz") {
        (void)verify::read_points(copy);
      } else {
        const auto mesh = verify::read_polygon_mesh(copy);
        (void)verify::to_triangle_complex(mesh, /*merge_coincident=*/true);
        (void)verify::to_triangle_complex(mesh, /*merge_coincident=*/false);
      }
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(copy.string() + ": ", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("seed.json: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, Replay, ::testing::ValuesIn(seeds()), [](const auto& test) {
  std::string name = test.param.target + "_" + test.param.path.filename().string();
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
      '_');
  return name;
});

// Every fuzzer has seeds (tests/fuzz/run.sh starts from them).
TEST(ReplayCorpus, EveryTargetHasSeeds) {
  for (const char* target : {"off", "ply", "obj", "stl", "xyz", "sequence"}) {
    const auto all = seeds();
    EXPECT_GE(
        std::count_if(all.begin(), all.end(), [&](const Seed& s) { return s.target == target; }), 5)
        << target;
  }
}

}  // namespace
}  // namespace isopeel::tests
