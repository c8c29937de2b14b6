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

/// Where a statement is, for messages: the file and the line.
struct ObjLine {
  const std::string& source;
  std::size_t number;
};

/// A 'v' statement's values after the keyword: x y z, optionally w or r g b (ignored).
/// `index` is the vertex's 0-based number, for messages.
Point3 read_vertex(Tokens& tokens, const ObjLine& at, std::size_t index) {
  const auto vertex = [index] { return "vertex " + std::to_string(index); };
  Point3 position{};
  std::string_view token;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (!tokens.next(token)) {
      fail_at_line(at.source, at.number,
                   vertex() + " has " + std::to_string(axis) + " coordinates, expected 3");
    }
    const auto status = parse_double(token, position[axis]);
    if (status != NumberStatus::Ok) {
      fail_at_line(at.source, at.number, vertex() + ": " + describe(status, token));
    }
  }
  int extra = 0;
  while (tokens.next(token)) {
    double ignored = 0.0;
    const auto status = parse_double(token, ignored);
    if (status != NumberStatus::Ok) {
      fail_at_line(at.source, at.number, vertex() + ": " + describe(status, token));
    }
    ++extra;
  }
  if (extra != 0 && extra != 1 && extra != 3) {
    fail_at_line(at.source, at.number,
                 vertex() + " has " + std::to_string(3 + extra) +
                     " values (expected x y z, x y z w or x y z r g b)");
  }
  return position;
}

/// Whether the part of a face token after its first '/' ("vt", "vt/vn" or "/vn") holds
/// integers where it names a texture or normal index.
bool is_valid_reference_suffix(std::string_view rest) {
  const auto second = rest.find('/');
  const std::string_view texture = rest.substr(0, second);
  std::int64_t ignored = 0;
  if (second == std::string_view::npos) {
    return !texture.empty() && parse_integer(texture, ignored) == NumberStatus::Ok;
  }
  return (texture.empty() || parse_integer(texture, ignored) == NumberStatus::Ok) &&
         parse_integer(rest.substr(second + 1), ignored) == NumberStatus::Ok;
}

/// One vertex reference of face f (v, v/vt, v/vt/vn or v//vn; only v is used) as a 0-based
/// index: negative ones count back from the `defined` vertices so far; positive ones may
/// refer to vertices defined later and are range-checked by check_face_indices.
VertexId read_face_index(std::string_view token, std::size_t f, std::int64_t defined,
                         const ObjLine& at) {
  const auto face = [f] { return "face " + std::to_string(f); };
  const auto slash = token.find('/');
  if (slash != std::string_view::npos && !is_valid_reference_suffix(token.substr(slash + 1))) {
    fail_at_line(at.source, at.number, face() + ": bad vertex reference " + quote(token));
  }
  std::int64_t value = 0;
  if (parse_integer(token.substr(0, slash), value) != NumberStatus::Ok) {
    fail_at_line(at.source, at.number, face() + ": bad vertex index " + quote(token));
  }
  if (value == 0) {
    fail_at_line(at.source, at.number, face() + " uses vertex index 0 (OBJ indices start at 1)");
  }
  if (value < 0) {
    if (-value > defined) {
      fail_at_line(at.source, at.number,
                   face() + " references vertex " + std::to_string(value) + ", but only " +
                       std::to_string(defined) + " vertices are defined before it");
    }
    return static_cast<VertexId>(defined + value);  // -1 is the last vertex defined so far
  }
  if (value > static_cast<std::int64_t>(kMaxVertices)) {
    fail_at_line(at.source, at.number,
                 face() + " references vertex " + std::to_string(value) + ", out of range");
  }
  return static_cast<VertexId>(value - 1);
}

/// An 'f' statement's references after the keyword: at least 3. A repeated index (a
/// degenerate face) is kept: to_triangle_complex reports it.
std::vector<VertexId> read_face(Tokens& tokens, std::size_t f, std::size_t defined,
                                const ObjLine& at) {
  std::vector<VertexId> face;
  std::string_view token;
  while (tokens.next(token)) {
    face.push_back(read_face_index(token, f, static_cast<std::int64_t>(defined), at));
  }
  if (face.size() < 3) {
    fail_at_line(at.source, at.number,
                 "face " + std::to_string(f) + " has " + std::to_string(face.size()) +
                     " vertices (at least 3 needed)");
  }
  return face;
}

/// Every face index < the final vertex count; `face_lines[f]` is face f's line.
void check_face_indices(const PolygonMesh& mesh, const std::vector<std::size_t>& face_lines,
                        const std::string& source) {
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
}

}  // namespace

PolygonMesh read_obj(const std::string& source, std::string_view bytes) {
  PolygonMesh mesh;
  // Positive indices may refer to vertices defined later in the file, so their range is
  // checked at the end; this keeps, per face, the line it came from.
  std::vector<std::size_t> face_lines;
  TextLines lines(bytes);
  std::string_view line;
  while (lines.next(line)) {
    const ObjLine at{source, lines.line_number()};
    Tokens tokens(strip_comment(line, '#'));
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    if (keyword == "v") {
      const Point3 position = read_vertex(tokens, at, mesh.positions.size());
      if (mesh.positions.size() >= kMaxVertices) {
        fail_at_line(source, at.number, "too many vertices for 32-bit indices");
      }
      mesh.positions.push_back(position);
    } else if (keyword == "f") {
      mesh.faces.push_back(read_face(tokens, mesh.faces.size(), mesh.positions.size(), at));
      face_lines.push_back(at.number);
    } else if (!is_ignored_statement(keyword)) {
      fail_at_line(source, at.number, "unknown or unsupported OBJ statement " + quote(keyword));
    }
  }
  if (mesh.positions.empty()) {
    fail_at_line(source, lines.line_number(), "no vertex ('v' line) in the file");
  }
  check_face_indices(mesh, face_lines, source);
  return mesh;
}

}  // namespace isopeel::verify::detail
