#pragma once
/// \file text_file.hpp
/// Reading a whole small text file (a JSON expectation, a peel sequence, a recipe list) with
/// the error messages every isopeel command gives.

#include <filesystem>
#include <string>
#include <string_view>

namespace isopeel {

/// The bytes of the file at `path`, unchanged (binary mode). `what` names the file in
/// messages, e.g. "the sequence file".
/// \throws InputError `"<path>: cannot open <what>"` when it cannot be opened, and
/// `"<path>: cannot read <what>"` on an I/O error while reading.
/// Complexity: O(size of the file); the whole file is held in memory.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path, std::string_view what);

}  // namespace isopeel
