#include "io/mesh_formats.hpp"
#include <algorithm>
#include <fstream>
#include <system_error>

#include <isopeel/core/errors.hpp>

namespace isopeel::verify::detail {

FileBytes read_whole_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string() + ": cannot read: is a folder");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path.string() + ": cannot read: " + ec.message());
  if (size == 0) throw InputError(path.string() + ": empty file");
  FileBytes bytes(size);
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) {
    throw InputError(path.string() + ": cannot read the whole file");
  }
  return bytes;
}

void fail_at_line(const std::string& source, std::size_t line, const std::string& what) {
  throw InputError(source + ": line " + std::to_string(line) + ": " + what);
}

void fail_at_offset(const std::string& source, std::size_t offset, const std::string& what) {
  throw InputError(source + ": byte offset " + std::to_string(offset) + ": " + what);
}

long long repeated_vertex(const std::vector<VertexId>& face) {
  constexpr std::size_t kSmall = 16;
  if (face.size() <= kSmall) {
    for (std::size_t i = 1; i < face.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (face[i] == face[j]) return face[i];
      }
    }
    return -1;
  }
  std::vector<VertexId> sorted = face;
  std::sort(sorted.begin(), sorted.end());
  const auto at = std::adjacent_find(sorted.begin(), sorted.end());
  return at == sorted.end() ? -1 : static_cast<long long>(*at);
}

}  // namespace isopeel::verify::detail
