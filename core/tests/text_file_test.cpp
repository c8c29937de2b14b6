/// \file text_file_test.cpp
/// read_text_file: bytes unchanged, and the message for a missing file.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/text_file.hpp>

namespace fs = std::filesystem;

namespace isopeel {
namespace {

TEST(TextFile, ReturnsTheBytesUnchanged) {
  const fs::path path = fs::temp_directory_path() / "isopeel_text_file_test.json";
  using namespace std::string_literals;
  const std::string bytes = "{\"a\": 1}\r\n\0tail"s;  // CR LF and NUL kept (binary mode)
  {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  }
  EXPECT_EQ(read_text_file(path, "the test file"), bytes);
  fs::remove(path);
}

TEST(TextFile, MissingFileNamesPathAndWhat) {
  const fs::path path = fs::temp_directory_path() / "isopeel_text_file_test_missing.json";
  fs::remove(path);
  try {
    (void)read_text_file(path, "the test file");
    ADD_FAILURE() << "no exception for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot open the test file");
  }
}

}  // namespace
}  // namespace isopeel
