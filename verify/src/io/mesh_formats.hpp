#pragma once
/// \file mesh_formats.hpp
/// Private: the per-format strict readers behind read_polygon_mesh and read_points, and the
/// helpers they share. `source` is the file name used in error messages; `bytes` is the
/// whole, non-empty file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <isopeel/verify/polygon_mesh.hpp>

#include "large_array.hpp"

namespace isopeel::verify::detail {

/// The bytes of a whole file: not zero-filled first (a std::string would be), and on huge pages
/// where the kernel allows (measurements: docs/performance.md, "read buffer").
class FileBytes {
 public:
  explicit FileBytes(std::size_t size) : bytes_(size) {}
  [[nodiscard]] char* data() { return bytes_.data(); }
  [[nodiscard]] std::string_view view() const { return {bytes_.data(), bytes_.size()}; }

 private:
  LargeArray<char> bytes_;
};

/// The whole file, never empty. \throws InputError "<path>: empty file" for a file of 0 bytes,
/// and when it cannot be opened or read.
[[nodiscard]] FileBytes read_whole_file(const std::filesystem::path& path);

/// Throws InputError "<source>: line <line>: <what>".
[[noreturn]] void fail_at_line(const std::string& source, std::size_t line,
                               const std::string& what);
/// Throws InputError "<source>: byte offset <offset>: <what>".
[[noreturn]] void fail_at_offset(const std::string& source, std::size_t offset,
                                 const std::string& what);

/// The first vertex that occurs twice in `face`, or -1. Complexity: O(k²) for k ≤ 16, else
/// O(k log k).
[[nodiscard]] long long repeated_vertex(const std::vector<VertexId>& face);

/// Largest vertex count a VertexId can index.
inline constexpr std::size_t kMaxVertices = 0xffffffffULL;

[[nodiscard]] PolygonMesh read_off(const std::string& source, std::string_view bytes);
[[nodiscard]] PolygonMesh read_ply(const std::string& source, std::string_view bytes);
[[nodiscard]] PolygonMesh read_obj(const std::string& source, std::string_view bytes);
[[nodiscard]] PolygonMesh read_stl(const std::string& source, std::string_view bytes);

}  // namespace isopeel::verify::detail
