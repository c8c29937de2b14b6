#include <atomic>
#include <string>
#include <system_error>

#include <unistd.h>

#include <isopeel/core/atomic_file.hpp>
#include <isopeel/core/errors.hpp>

namespace isopeel {

namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const auto folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on `"." + std::string` at -O3.
  std::string name = ".";
  name += target.stem().string();
  name += ".isopeel-tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter++);
  name += target.extension().string();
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
