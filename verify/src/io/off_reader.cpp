/// \file off_reader.cpp
/// Strict one-pass OFF reader (see mesh_reader.hpp for the accepted grammar).

#include <cstdint>
#include <string>
#include <vector>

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

/// The declared counts of the OFF header.
struct OffCounts {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  std::size_t line = 0;  ///< where they were read
};

/// The phases of read_off, in file order, over one cursor of content lines.
class OffParser {
 public:
  OffParser(const std::string& source, std::string_view bytes)
      : source_(source), bytes_(bytes), lines_(bytes) {}

  PolygonMesh parse() {
    const OffCounts counts = read_counts(read_keyword());
    check_counts_fit(counts);
    PolygonMesh mesh;
    mesh.positions.resize(counts.vertices);
    for (std::uint64_t v = 0; v < counts.vertices; ++v) read_vertex(v, counts, mesh.positions[v]);
    mesh.faces.resize(counts.faces);
    for (std::uint64_t f = 0; f < counts.faces; ++f) read_face(f, counts, mesh.faces[f]);
    if (next_content(lines_, content_)) {
      fail_at_line(source_, lines_.line_number(),
                   "unexpected data after the last of " + std::to_string(counts.faces) +
                       " faces (the header's counts are too small)");
    }
    return mesh;
  }

 private:
  /// The keyword line ([ST][C][N]OFF); returns the tokens after the keyword.
  Tokens read_keyword() {
    if (!next_content(lines_, content_)) {
      fail_at_line(source_, lines_.line_number(),
                   "no OFF header (the file holds only blanks and comments)");
    }
    Tokens header(content_);
    std::string_view keyword;
    (void)header.next(keyword);
    bool dimension_prefix = false;
    if (!parse_keyword(keyword, dimension_prefix)) {
      fail_at_line(source_, lines_.line_number(),
                   "not an OFF file: expected the keyword OFF, found " + quote(keyword));
    }
    if (dimension_prefix) {
      fail_at_line(source_, lines_.line_number(),
                   "unsupported OFF variant " + quote(keyword) + " (only 3-dimensional OFF)");
    }
    return header;
  }

  /// Counts "V F [E]": on the keyword line (the rest of `header`), or on the next content line.
  OffCounts read_counts(Tokens header) {
    OffCounts counts{0, 0, lines_.line_number()};
    Tokens tokens = header;
    if (tokens.at_end()) {
      if (!next_content(lines_, content_)) {
        fail_at_line(source_, lines_.line_number(), "file ends before the vertex and face counts");
      }
      tokens = Tokens(content_);
      counts.line = lines_.line_number();
    }
    std::int64_t values[3] = {0, 0, 0};
    int found = 0;
    std::string_view token;
    while (tokens.next(token)) {
      if (token == "BINARY") fail_at_line(source_, counts.line, "binary OFF is not supported");
      if (found == 3) {
        fail_at_line(source_, counts.line, "expected 'V F E' counts, found more than 3 values");
      }
      const auto status = parse_integer(token, values[found]);
      if (status != NumberStatus::Ok) {
        fail_at_line(source_, counts.line, "bad count: " + describe(status, token));
      }
      ++found;
    }
    if (found < 2) {
      fail_at_line(source_, counts.line, "expected 'V F E' counts, found " + std::to_string(found));
    }
    if (values[0] < 0 || values[1] < 0 || (found == 3 && values[2] < 0)) {
      fail_at_line(source_, counts.line, "negative count in the header");
    }
    counts.vertices = static_cast<std::uint64_t>(values[0]);
    counts.faces = static_cast<std::uint64_t>(values[1]);
    return counts;
  }

  /// Rejects counts the rest of the file cannot hold before anything is allocated: each
  /// vertex line takes at least 6 bytes ("0 0 0\n") and each face line 8 ("3 0 1 2\n").
  void check_counts_fit(const OffCounts& counts) const {
    const std::uint64_t remaining = bytes_.size() - lines_.offset();
    if (counts.vertices > remaining / 6 + 1 || counts.faces > remaining / 8 + 1 ||
        6 * counts.vertices + 8 * counts.faces > remaining + 2) {
      fail_at_line(source_, counts.line,
                   "header declares " + std::to_string(counts.vertices) + " vertices and " +
                       std::to_string(counts.faces) + " faces, more than the " +
                       std::to_string(remaining) + " remaining bytes can hold");
    }
    if (counts.vertices > kMaxVertices) {
      fail_at_line(source_, counts.line, "too many vertices for 32-bit indices");
    }
  }

  /// Vertex line v: three finite coordinates, then only numbers (colours, normals: ignored).
  void read_vertex(std::uint64_t v, const OffCounts& counts, Point3& position) {
    if (!next_content(lines_, content_)) {
      fail_at_line(source_, lines_.line_number(),
                   "file ends after " + std::to_string(v) + " of " +
                       std::to_string(counts.vertices) + " vertices (truncated)");
    }
    Tokens tokens(content_);
    std::string_view token;
    for (int axis = 0; axis < 3; ++axis) {
      if (!tokens.next(token)) {
        fail_at_line(source_, lines_.line_number(),
                     "vertex " + std::to_string(v) + " has " + std::to_string(axis) +
                         " coordinates, expected 3");
      }
      const auto status = parse_double(token, position[static_cast<std::size_t>(axis)]);
      if (status != NumberStatus::Ok) {
        fail_at_line(source_, lines_.line_number(),
                     "vertex " + std::to_string(v) + ": " + describe(status, token));
      }
    }
    expect_numbers_only(tokens, source_, lines_.line_number(), "vertex");
  }

  /// Face line f: "k i1 … ik" with k ≥ 3 indices < V, then only numbers (a colour). A
  /// repeated index (a degenerate face) is kept: to_triangle_complex reports it.
  void read_face(std::uint64_t f, const OffCounts& counts, std::vector<VertexId>& face) {
    if (!next_content(lines_, content_)) {
      fail_at_line(source_, lines_.line_number(),
                   "file ends after " + std::to_string(f) + " of " + std::to_string(counts.faces) +
                       " faces (truncated)");
    }
    const std::size_t line = lines_.line_number();
    const auto name = [f] { return "face " + std::to_string(f); };  // for messages only
    Tokens tokens(content_);
    std::string_view token;
    std::int64_t size = 0;
    (void)tokens.next(token);
    const auto status = parse_integer(token, size);
    if (status != NumberStatus::Ok) {
      fail_at_line(source_, line, name() + ": bad vertex count: " + describe(status, token));
    }
    if (size < 3) {
      fail_at_line(source_, line,
                   name() + " has " + std::to_string(size) + " vertices (at least 3 needed)");
    }
    if (static_cast<std::uint64_t>(size) > content_.size()) {
      fail_at_line(
          source_, line,
          name() + " declares " + std::to_string(size) + " vertices, more than the line holds");
    }
    face.resize(static_cast<std::size_t>(size));
    for (auto& index : face) {
      std::int64_t value = 0;
      if (!tokens.next(token)) {
        fail_at_line(source_, line,
                     name() + " declares " + std::to_string(size) + " vertices but lists fewer");
      }
      const auto index_status = parse_integer(token, value);
      if (index_status != NumberStatus::Ok) {
        fail_at_line(source_, line,
                     name() + ": bad vertex index: " + describe(index_status, token));
      }
      if (value < 0 || static_cast<std::uint64_t>(value) >= counts.vertices) {
        fail_at_line(source_, line,
                     name() + " references vertex " + std::to_string(value) + ", but there are " +
                         std::to_string(counts.vertices) + " vertices");
      }
      index = static_cast<VertexId>(value);
    }
    expect_numbers_only(tokens, source_, line, "face colour");
  }

  const std::string& source_;
  std::string_view bytes_;
  TextLines lines_;
  std::string_view content_;  ///< the current content line
};

}  // namespace

PolygonMesh read_off(const std::string& source, std::string_view bytes) {
  return OffParser(source, bytes).parse();
}

}  // namespace isopeel::verify::detail
