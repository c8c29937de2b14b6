#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/atomic_file.hpp>
#include <isopeel/core/errors.hpp>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_folder(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("isopeel-atomic-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

}  // namespace

// Success: the target holds exactly what the callback wrote; no temporary is left over.
TEST(AtomicFile, WritesTargetAndLeavesNoTemporary) {
  const auto dir = fresh_folder("ok");
  isopeel::write_atomically(dir / "out.off", [](const fs::path& tmp) {
    EXPECT_EQ(tmp.extension(), ".off");  // extension kept for extension-dispatched writers
    std::ofstream(tmp) << "OFF\n0 0 0\n";
  });
  EXPECT_EQ(slurp(dir / "out.off"), "OFF\n0 0 0\n");
  EXPECT_EQ(entries(dir), 1u);
}

// Failure half-way: the previous content survives and the temporary is removed.
TEST(AtomicFile, FailedWriteKeepsOldFile) {
  const auto dir = fresh_folder("fail");
  std::ofstream(dir / "out.off") << "old";
  EXPECT_THROW(isopeel::write_atomically(dir / "out.off",
                                         [](const fs::path& tmp) {
                                           std::ofstream(tmp) << "half";
                                           throw std::runtime_error("disk full");
                                         }),
               std::runtime_error);
  EXPECT_EQ(slurp(dir / "out.off"), "old");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, MissingFolderIsInputError) {
  EXPECT_THROW(
      isopeel::write_atomically("/nonexistent-isopeel-dir/out.off", [](const fs::path&) {}),
      isopeel::InputError);
}
