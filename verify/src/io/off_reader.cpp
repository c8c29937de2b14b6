/// \file off_reader.cpp
/// Strict one-pass OFF reader (see mesh_reader.hpp for the accepted grammar).

#include <cstdint>
#include <string>

#include "io/mesh_formats.hpp"
#include "io/text_lines.hpp"

namespace isopeel::verify::detail {

namespace {

/// The next line with '#' comments removed that is not blank; false at the end.
bool next_content(TextLines& lines, std::string_view& content) {
  std::string_view line;
  while (lines.next(line)) {
    content = strip_comment(line, '#');
    if (!is_blank_line(content)) return true;
  }
  return false;
}

/// Whether `keyword` is [ST][C][N][4][n]OFF; sets `dimension_prefix` when 4 or n is present.
bool parse_keyword(std::string_view keyword, bool& dimension_prefix) {
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") return false;
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
  if (!prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
  if (!prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
  dimension_prefix = false;
  if (!prefix.empty() && prefix.front() == '4') {
    prefix.remove_prefix(1);
    dimension_prefix = true;
  }
  if (!prefix.empty() && prefix.front() == 'n') {
    prefix.remove_prefix(1);
    dimension_prefix = true;
  }
  return prefix.empty();
}

/// Checks that the rest of a line holds only numbers (colours, normals: ignored).
void expect_numbers_only(Tokens& tokens, const std::string& source, std::size_t line,
                         const char* what) {
  std::string_view token;
  while (tokens.next(token)) {
    double ignored = 0.0;
    const auto status = parse_double(token, ignored);
    if (status == NumberStatus::NotANumber) {
      fail_at_line(source, line, std::string(what) + ": " + describe(status, token));
    }
  }
}

}  // namespace

PolygonMesh read_off(const std::string& source, std::string_view bytes) {
  TextLines lines(bytes);
  std::string_view content;
  if (!next_content(lines, content)) {
    fail_at_line(source, lines.line_number(),
                 "no OFF header (the file holds only blanks and comments)");
  }
  Tokens header(content);
  std::string_view keyword;
  (void)header.next(keyword);
  bool dimension_prefix = false;
  if (!parse_keyword(keyword, dimension_prefix)) {
    fail_at_line(source, lines.line_number(),
                 "not an OFF file: expected the keyword OFF, found " + quote(keyword));
  }
  if (dimension_prefix) {
    fail_at_line(source, lines.line_number(),
                 "unsupported OFF variant " + quote(keyword) + " (only 3-dimensional OFF)");
  }

  // Counts "V F [E]": on the keyword line, or on the next content line.
  std::size_t counts_line = lines.line_number();
  Tokens counts = header;
  if (counts.at_end()) {
    if (!next_content(lines, content)) {
      fail_at_line(source, lines.line_number(), "file ends before the vertex and face counts");
    }
    counts = Tokens(content);
    counts_line = lines.line_number();
  }
  std::int64_t values[3] = {0, 0, 0};
  int found = 0;
  std::string_view token;
  while (counts.next(token)) {
    if (token == "BINARY") {
      fail_at_line(source, counts_line, "binary OFF is not supported");
    }
    if (found == 3) {
      fail_at_line(source, counts_line, "expected 'V F E' counts, found more than 3 values");
    }
    const auto status = parse_integer(token, values[found]);
    if (status != NumberStatus::Ok) {
      fail_at_line(source, counts_line, "bad count: " + describe(status, token));
    }
    ++found;
  }
  if (found < 2) {
    fail_at_line(source, counts_line, "expected 'V F E' counts, found " + std::to_string(found));
  }
  if (values[0] < 0 || values[1] < 0 || (found == 3 && values[2] < 0)) {
    fail_at_line(source, counts_line, "negative count in the header");
  }
  const auto vertex_count = static_cast<std::uint64_t>(values[0]);
  const auto face_count = static_cast<std::uint64_t>(values[1]);
  // Each vertex line takes at least 6 bytes ("0 0 0\n") and each face line 8 ("3 0 1 2\n").
  const std::uint64_t remaining = bytes.size() - lines.offset();
  if (vertex_count > remaining / 6 + 1 || face_count > remaining / 8 + 1 ||
      6 * vertex_count + 8 * face_count > remaining + 2) {
    fail_at_line(source, counts_line,
                 "header declares " + std::to_string(vertex_count) + " vertices and " +
                     std::to_string(face_count) + " faces, more than the " +
                     std::to_string(remaining) + " remaining bytes can hold");
  }
  if (vertex_count > kMaxVertices) {
    fail_at_line(source, counts_line, "too many vertices for 32-bit indices");
  }

  PolygonMesh mesh;
  mesh.positions.resize(vertex_count);
  for (std::uint64_t v = 0; v < vertex_count; ++v) {
    if (!next_content(lines, content)) {
      fail_at_line(source, lines.line_number(),
                   "file ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) +
                       " vertices (truncated)");
    }
    Tokens tokens(content);
    for (int axis = 0; axis < 3; ++axis) {
      if (!tokens.next(token)) {
        fail_at_line(source, lines.line_number(),
                     "vertex " + std::to_string(v) + " has " + std::to_string(axis) +
                         " coordinates, expected 3");
      }
      const auto status = parse_double(token, mesh.positions[v][static_cast<std::size_t>(axis)]);
      if (status != NumberStatus::Ok) {
        fail_at_line(source, lines.line_number(),
                     "vertex " + std::to_string(v) + ": " + describe(status, token));
      }
    }
    expect_numbers_only(tokens, source, lines.line_number(), "vertex");
  }

  mesh.faces.resize(face_count);
  for (std::uint64_t f = 0; f < face_count; ++f) {
    if (!next_content(lines, content)) {
      fail_at_line(source, lines.line_number(),
                   "file ends after " + std::to_string(f) + " of " + std::to_string(face_count) +
                       " faces (truncated)");
    }
    const std::size_t line = lines.line_number();
    Tokens tokens(content);
    std::int64_t size = 0;
    (void)tokens.next(token);
    const auto status = parse_integer(token, size);
    if (status != NumberStatus::Ok) {
      fail_at_line(source, line,
                   "face " + std::to_string(f) + ": bad vertex count: " + describe(status, token));
    }
    if (size < 3) {
      fail_at_line(source, line,
                   "face " + std::to_string(f) + " has " + std::to_string(size) +
                       " vertices (at least 3 needed)");
    }
    if (static_cast<std::uint64_t>(size) > content.size()) {
      fail_at_line(source, line,
                   "face " + std::to_string(f) + " declares " + std::to_string(size) +
                       " vertices, more than the line holds");
    }
    auto& face = mesh.faces[f];
    face.resize(static_cast<std::size_t>(size));
    for (auto& index : face) {
      std::int64_t value = 0;
      if (!tokens.next(token)) {
        fail_at_line(source, line,
                     "face " + std::to_string(f) + " declares " + std::to_string(size) +
                         " vertices but lists fewer");
      }
      const auto index_status = parse_integer(token, value);
      if (index_status != NumberStatus::Ok) {
        fail_at_line(
            source, line,
            "face " + std::to_string(f) + ": bad vertex index: " + describe(index_status, token));
      }
      if (value < 0 || static_cast<std::uint64_t>(value) >= vertex_count) {
        fail_at_line(source, line,
                     "face " + std::to_string(f) + " references vertex " + std::to_string(value) +
                         ", but there are " + std::to_string(vertex_count) + " vertices");
      }
      index = static_cast<VertexId>(value);
    }
    expect_numbers_only(tokens, source, line, "face colour");
    // A repeated index (a degenerate face) is kept: to_triangle_complex reports it.
  }
  if (next_content(lines, content)) {
    fail_at_line(source, lines.line_number(),
                 "unexpected data after the last of " + std::to_string(face_count) +
                     " faces (the header's counts are too small)");
  }
  return mesh;
}

}  // namespace isopeel::verify::detail
