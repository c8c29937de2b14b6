#pragma once
/// \file file_extension.hpp
/// The file-name extension that selects a reader or writer.

#include <filesystem>
#include <string>

namespace isopeel::verify {

/// The extension of `path` with its dot, lower-cased in the C locale (".PLY" → ".ply"); empty
/// when the name has none. Readers and writers dispatch on it. Complexity: O(|path|).
[[nodiscard]] std::string lower_extension(const std::filesystem::path& path);

}  // namespace isopeel::verify
