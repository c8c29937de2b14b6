#pragma once
/// \file io_fixtures.hpp
/// Test helpers of the I/O tests: meshes built by construction (the expected values), a
/// scratch folder, and small serialisers written independently of isopeel's writers, so that
/// reader tests do not depend on the writer under test.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/polygon_mesh.hpp>

namespace isopeel::verify::testing {

/// Positions and indexed triangles, as constructed.
struct ConstructedMesh {
  std::vector<Point3> positions;
  std::vector<Triangle> triangles;
};

/// Möbius band with `segments` quads (2 triangles each), 1 half-twist. Vertex 2i is the top
/// and 2i+1 the bottom of cross-section i at angle u = 2πi/segments; the last quad joins
/// cross-section n−1 to cross-section 0 with top and bottom exchanged (the twist). By
/// construction V = 2n, E = 4n (n rungs, n diagonals, 2n boundary edges), F = 2n, χ = 0; it
/// is non-orientable, which a halfedge mesh cannot hold. \pre segments ≥ 3.
inline ConstructedMesh moebius_band(int segments) {
  ConstructedMesh m;
  const double width = 0.3;
  for (int i = 0; i < segments; ++i) {
    const double u = 2.0 * std::numbers::pi * i / segments;
    for (const double v : {width, -width}) {
      m.positions.push_back({(1.0 + v * std::cos(u / 2)) * std::cos(u),
                             (1.0 + v * std::cos(u / 2)) * std::sin(u), v * std::sin(u / 2)});
    }
  }
  for (int i = 0; i < segments; ++i) {
    const auto top = static_cast<VertexId>(2 * i);
    const auto bottom = static_cast<VertexId>(2 * i + 1);
    auto next_top = static_cast<VertexId>(2 * ((i + 1) % segments));
    auto next_bottom = static_cast<VertexId>(2 * ((i + 1) % segments) + 1);
    if (i == segments - 1) std::swap(next_top, next_bottom);
    m.triangles.push_back({top, bottom, next_bottom});
    m.triangles.push_back({top, next_bottom, next_top});
  }
  return m;
}

/// Annulus (two boundary circles, orientable) with `segments` quads split in 2 triangles:
/// vertex i on the inner circle (radius 1), vertex n+i on the outer one (radius 2), z = i/7
/// so that coordinates are not all "nice".
inline ConstructedMesh annulus(int segments) {
  ConstructedMesh m;
  for (const double radius : {1.0, 2.0}) {
    for (int i = 0; i < segments; ++i) {
      const double u = 2.0 * std::numbers::pi * i / segments;
      m.positions.push_back({radius * std::cos(u), radius * std::sin(u), i / 7.0});
    }
  }
  const auto n = static_cast<VertexId>(segments);
  for (VertexId i = 0; i < n; ++i) {
    const VertexId j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

/// The triangles as the faces a reader returns (vectors).
inline std::vector<std::vector<VertexId>> as_faces(const std::vector<Triangle>& triangles) {
  std::vector<std::vector<VertexId>> faces;
  faces.reserve(triangles.size());
  for (const auto& t : triangles) faces.emplace_back(t.begin(), t.end());
  return faces;
}

/// Positions rounded to float (what a file with float coordinates holds).
inline std::vector<Point3> rounded_to_float(std::vector<Point3> positions) {
  for (auto& p : positions) {
    for (auto& c : p) {
      // volatile: GCC 12.2 at -O3 (Release) vectorises this loop and its epilogue drops the
      // rounding of the last elements (reproduced outside the project: 4 of 42 left as
      // doubles), which failed EveryFormat.*/Moebius in Release builds only.
      const volatile float rounded = static_cast<float>(c);
      c = rounded;
    }
  }
  return positions;
}

/// A folder under the system temp folder, removed with its contents on destruction.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("isopeel-io-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] std::filesystem::path operator/(const std::string& file) const {
    return path_ / file;
  }

 private:
  std::filesystem::path path_;
};

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Text with 17 significant digits (independent of isopeel's to_chars formatting).
inline std::string exact(double value) {
  std::ostringstream s;
  s << std::setprecision(17) << value;
  return s.str();
}

/// Appends `value` in little- or big-endian byte order.
template <typename T>
void append_binary(std::string& out, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out.append(bytes, sizeof(T));
}

/// Renumbers the vertices of `triangles` by first occurrence (what an STL reader must do).
inline std::vector<std::vector<VertexId>> renumbered_by_first_occurrence(
    const std::vector<Triangle>& triangles, std::vector<VertexId>& first_order) {
  std::map<VertexId, VertexId> id;
  std::vector<std::vector<VertexId>> faces;
  for (const auto& t : triangles) {
    std::vector<VertexId> face;
    for (const VertexId v : t) {
      auto [it, inserted] = id.try_emplace(v, static_cast<VertexId>(id.size()));
      if (inserted) first_order.push_back(v);
      face.push_back(it->second);
    }
    faces.push_back(face);
  }
  return faces;
}

}  // namespace isopeel::verify::testing
