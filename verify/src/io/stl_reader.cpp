/// \file stl_reader.cpp
/// Strict STL reader, ascii and binary (binary recognised by its size, 84 + 50·n), merging the
/// triangle soup's coincident corners (see mesh_reader.hpp).

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "coincident_vertices.hpp"
#include "io/mesh_formats.hpp"
#include "io/text_lines.hpp"

namespace isopeel::verify::detail {

namespace {

constexpr std::size_t kBinaryHeader = 84;
constexpr std::size_t kBinaryTriangle = 50;

std::uint32_t load_le_u32(const char* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

float load_le_f32(const char* p) {
  return std::bit_cast<float>(load_le_u32(p));
}

/// Whether the bytes look like text: no NUL and no control bytes other than tab, CR, LF.
bool looks_like_text(std::string_view bytes) {
  for (const char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && u != '\t' && u != '\r' && u != '\n' && u != '\v' && u != '\f') return false;
  }
  return true;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (is_blank(bytes[i]) || bytes[i] == '\n')) ++i;
  return bytes.substr(i, 5) == "solid";
}

/// The ascii grammar: a sequence of solid blocks of facets.
class AsciiStl {
 public:
  AsciiStl(const std::string& source, std::string_view bytes) : source_(source), lines_(bytes) {}

  std::vector<Point3> corners(std::vector<std::size_t>& facet_lines) {
    std::vector<Point3> corners;
    std::string_view word;
    bool any_solid = false;
    while (next_line()) {
      expect_word(word, "solid");
      any_solid = true;
      // "solid [name]": the rest of the line is the name.
      for (;;) {
        if (!next_line()) fail("file ends inside a solid (no endsolid)");
        (void)tokens_.next(word);
        if (word == "endsolid") break;
        if (word != "facet") fail("expected 'facet' or 'endsolid', found " + quote(word));
        facet_lines.push_back(lines_.line_number());
        expect_next(word, "normal");
        for (int k = 0; k < 3; ++k) (void)number();  // the normal is ignored
        expect_end();
        expect_line("outer");
        expect_next(word, "loop");
        expect_end();
        for (int k = 0; k < 3; ++k) {
          if (!next_line()) fail("file ends inside a facet (truncated)");
          (void)tokens_.next(word);
          if (word != "vertex") {
            fail("facet " + std::to_string(corners.size() / 3) +
                 ": expected 3 'vertex' lines, found " + quote(word));
          }
          Point3 p{};
          for (auto& c : p) c = number();
          expect_end();
          corners.push_back(p);
        }
        expect_line("endloop");
        expect_end();
        expect_line("endfacet");
        expect_end();
      }
    }
    if (!any_solid) fail("no 'solid' in the file");
    return corners;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    fail_at_line(source_, lines_.line_number(), what);
  }

  bool next_line() {
    std::string_view line;
    while (lines_.next(line)) {
      if (is_blank_line(line)) continue;
      tokens_ = Tokens(line);
      return true;
    }
    return false;
  }

  void expect_word(std::string_view& word, const char* expected) {
    if (!tokens_.next(word) || word != expected) {
      fail(std::string("expected '") + expected + "', found " + quote(word));
    }
  }
  void expect_next(std::string_view& word, const char* expected) { expect_word(word, expected); }
  void expect_line(const char* expected) {
    if (!next_line())
      fail(std::string("file ends where '") + expected + "' was expected (truncated)");
    std::string_view word;
    expect_word(word, expected);
  }
  void expect_end() {
    if (!tokens_.at_end()) fail("unexpected text at the end of the line");
  }
  double number() {
    std::string_view token;
    if (!tokens_.next(token)) fail("expected a number");
    double value = 0.0;
    const auto status = parse_double(token, value);
    if (status != NumberStatus::Ok) fail(describe(status, token));
    return value;
  }

  const std::string& source_;
  TextLines lines_;
  Tokens tokens_{std::string_view()};
};

std::vector<Point3> binary_corners(const std::string& source, std::string_view bytes,
                                   std::uint32_t count) {
  std::vector<Point3> corners(std::size_t{count} * 3);
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t offset = kBinaryHeader + t * kBinaryTriangle;
    const char* base = bytes.data() + offset + 12;  // skip the normal
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const float value = load_le_f32(base + 12 * k + 4 * axis);
        if (!std::isfinite(value)) {
          fail_at_offset(
              source, offset + 12 + 12 * k + 4 * axis,
              "triangle " + std::to_string(t) + " has a non-finite coordinate (NaN/inf)");
        }
        corners[3 * t + k][axis] = static_cast<double>(value);
      }
    }
  }
  return corners;
}

}  // namespace

PolygonMesh read_stl(const std::string& source, std::string_view bytes) {
  std::vector<Point3> corners;
  std::vector<std::size_t> facet_lines;  // ascii only: the line of each facet
  bool binary = false;
  if (bytes.size() >= kBinaryHeader) {
    const std::uint32_t count = load_le_u32(bytes.data() + 80);
    if (bytes.size() == kBinaryHeader + kBinaryTriangle * std::uint64_t{count}) {
      binary = true;
      corners = binary_corners(source, bytes, count);
    } else if (!starts_with_solid(bytes) || !looks_like_text(bytes)) {
      fail_at_offset(source, 80,
                     "binary STL declares " + std::to_string(count) + " triangles (" +
                         std::to_string(kBinaryHeader + kBinaryTriangle * std::uint64_t{count}) +
                         " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    }
  }
  if (!binary) {
    if (!starts_with_solid(bytes) || !looks_like_text(bytes)) {
      fail_at_offset(source, 0,
                     "not an STL file: neither ascii ('solid') nor binary (84 + 50·n bytes)");
    }
    corners = AsciiStl(source, bytes).corners(facet_lines);
  }
  if (corners.size() / 3 > kMaxVertices) fail_at_offset(source, 0, "too many triangles");
  const auto groups = group_coincident(corners);
  PolygonMesh mesh;
  mesh.positions = groups.positions;
  mesh.merged_while_reading = groups.coincident;
  mesh.faces.resize(corners.size() / 3);
  for (std::size_t t = 0; t < mesh.faces.size(); ++t) {
    auto& face = mesh.faces[t];
    // Two equal corners give a repeated index (a degenerate face): kept, and reported by
    // to_triangle_complex.
    face = {groups.new_id[3 * t], groups.new_id[3 * t + 1], groups.new_id[3 * t + 2]};
  }
  return mesh;
}

}  // namespace isopeel::verify::detail
