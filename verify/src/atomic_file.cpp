#include <atomic>
#include <string>
#include <system_error>

#include <unistd.h>

#include <isopeel/verify/atomic_file.hpp>
#include <isopeel/verify/errors.hpp>

namespace isopeel {

namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const auto folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const std::string name = "." + target.stem().string() + ".isopeel-tmp-" +
                           std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                           target.extension().string();
  return folder / name;
}

}  // namespace

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& temporary)>& write) {
  const auto folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw InputError(target.string() + ": cannot write: folder " + folder.string() +
                     " does not exist");
  }
  const auto temporary = temporary_beside(target);
  try {
    write(temporary);
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(target.string() + ": cannot write: " + ec.message());
  }
}

}  // namespace isopeel
