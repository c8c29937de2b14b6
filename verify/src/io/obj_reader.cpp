/// \file obj_reader.cpp
/// Strict one-pass Wavefront OBJ reader (geometry only; see mesh_reader.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "io/mesh_formats.hpp"
#include "io/text_lines.hpp"

namespace isopeel::verify::detail {

namespace {

bool is_ignored_statement(std::string_view keyword) {
  return keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g" ||
         keyword == "o" || keyword == "s" || keyword == "usemtl" || keyword == "mtllib" ||
         keyword == "l" || keyword == "p";
}

}  // namespace

PolygonMesh read_obj(const std::string& source, std::string_view bytes) {
  PolygonMesh mesh;
  // Positive indices may refer to vertices defined later in the file, so their range is
  // checked at the end; this keeps, per face, the line it came from.
  std::vector<std::size_t> face_lines;
  TextLines lines(bytes);
  std::string_view line;
  std::string_view token;
  while (lines.next(line)) {
    const std::size_t number = lines.line_number();
    Tokens tokens(strip_comment(line, '#'));
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    if (keyword == "v") {
      Point3 position{};
      for (std::size_t axis = 0; axis < 3; ++axis) {
        if (!tokens.next(token)) {
          fail_at_line(source, number,
                       "vertex " + std::to_string(mesh.positions.size()) + " has " +
                           std::to_string(axis) + " coordinates, expected 3");
        }
        const auto status = parse_double(token, position[axis]);
        if (status != NumberStatus::Ok) {
          fail_at_line(
              source, number,
              "vertex " + std::to_string(mesh.positions.size()) + ": " + describe(status, token));
        }
      }
      int extra = 0;
      while (tokens.next(token)) {
        double ignored = 0.0;
        const auto status = parse_double(token, ignored);
        if (status != NumberStatus::Ok) {
          fail_at_line(
              source, number,
              "vertex " + std::to_string(mesh.positions.size()) + ": " + describe(status, token));
        }
        ++extra;
      }
      if (extra != 0 && extra != 1 && extra != 3) {
        fail_at_line(source, number,
                     "vertex " + std::to_string(mesh.positions.size()) + " has " +
                         std::to_string(3 + extra) +
                         " values (expected x y z, x y z w or x y z r g b)");
      }
      if (mesh.positions.size() >= kMaxVertices) {
        fail_at_line(source, number, "too many vertices for 32-bit indices");
      }
      mesh.positions.push_back(position);
      continue;
    }
    if (keyword == "f") {
      const std::size_t f = mesh.faces.size();
      std::vector<VertexId> face;
      while (tokens.next(token)) {
        // v, v/vt, v/vt/vn or v//vn: only v is used; vt and vn must be integers if present.
        const auto slash = token.find('/');
        const std::string_view vertex = token.substr(0, slash);
        if (slash != std::string_view::npos) {
          std::string_view rest = token.substr(slash + 1);
          const auto second = rest.find('/');
          const std::string_view texture = rest.substr(0, second);
          const std::string_view normal =
              second == std::string_view::npos ? std::string_view() : rest.substr(second + 1);
          std::int64_t ignored = 0;
          if ((second == std::string_view::npos && texture.empty()) ||
              (!texture.empty() && parse_integer(texture, ignored) != NumberStatus::Ok) ||
              (second != std::string_view::npos &&
               parse_integer(normal, ignored) != NumberStatus::Ok)) {
            fail_at_line(source, number,
                         "face " + std::to_string(f) + ": bad vertex reference " + quote(token));
          }
        }
        std::int64_t value = 0;
        const auto status = parse_integer(vertex, value);
        if (status != NumberStatus::Ok) {
          fail_at_line(source, number,
                       "face " + std::to_string(f) + ": bad vertex index " + quote(token));
        }
        if (value == 0) {
          fail_at_line(
              source, number,
              "face " + std::to_string(f) + " uses vertex index 0 (OBJ indices start at 1)");
        }
        const auto defined = static_cast<std::int64_t>(mesh.positions.size());
        if (value < 0) {
          if (-value > defined) {
            fail_at_line(source, number,
                         "face " + std::to_string(f) + " references vertex " +
                             std::to_string(value) + ", but only " + std::to_string(defined) +
                             " vertices are defined before it");
          }
          value = defined + value;  // -1 is the last vertex defined so far
        } else {
          if (value > static_cast<std::int64_t>(kMaxVertices)) {
            fail_at_line(source, number,
                         "face " + std::to_string(f) + " references vertex " +
                             std::to_string(value) + ", out of range");
          }
          value -= 1;
        }
        face.push_back(static_cast<VertexId>(value));
      }
      if (face.size() < 3) {
        fail_at_line(source, number,
                     "face " + std::to_string(f) + " has " + std::to_string(face.size()) +
                         " vertices (at least 3 needed)");
      }
      // A repeated index (a degenerate face) is kept: to_triangle_complex reports it.
      mesh.faces.push_back(std::move(face));
      face_lines.push_back(number);
      continue;
    }
    if (is_ignored_statement(keyword)) continue;
    fail_at_line(source, number, "unknown or unsupported OBJ statement " + quote(keyword));
  }
  if (mesh.positions.empty()) {
    fail_at_line(source, lines.line_number(), "no vertex ('v' line) in the file");
  }
  const std::size_t vertex_count = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for (const VertexId index : mesh.faces[f]) {
      if (index >= vertex_count) {
        fail_at_line(source, face_lines[f],
                     "face " + std::to_string(f) + " references vertex " +
                         std::to_string(std::uint64_t{index} + 1) + ", but there are " +
                         std::to_string(vertex_count) + " vertices");
      }
    }
  }
  return mesh;
}

}  // namespace isopeel::verify::detail
