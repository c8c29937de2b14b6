#pragma once
/// \file atomic_file.hpp
/// Writing an output file so that readers see the old file or the complete new one, never
/// half of it.

#include <filesystem>
#include <functional>

namespace isopeel {

/// Writes `target` atomically: `write` is called with the path of a fresh temporary file in
/// the same folder (same extension, so extension-dispatched writers such as OpenMesh's pick
/// the right format); when it returns, the temporary is renamed over `target` (rename(2) is
/// atomic within a file system). If `write` throws, the temporary is removed, `target` is left
/// as it was, and the exception propagates.
/// \throws InputError when the folder of `target` does not exist or is not writable.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& temporary)>& write);

}  // namespace isopeel
