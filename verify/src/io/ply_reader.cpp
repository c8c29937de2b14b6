/// \file ply_reader.cpp
/// Strict one-pass PLY reader: ascii, binary_little_endian and binary_big_endian (see
/// mesh_reader.hpp for what is accepted). Binary values are read with memcpy and a byte swap
/// when the file's byte order differs from the machine's.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "io/mesh_formats.hpp"
#include "io/text_lines.hpp"

namespace isopeel::verify::detail {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalar_from_name(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::Int8;
  if (name == "uchar" || name == "uint8") return Scalar::UInt8;
  if (name == "short" || name == "int16") return Scalar::Int16;
  if (name == "ushort" || name == "uint16") return Scalar::UInt16;
  if (name == "int" || name == "int32") return Scalar::Int32;
  if (name == "uint" || name == "uint32") return Scalar::UInt32;
  if (name == "float" || name == "float32") return Scalar::Float32;
  if (name == "double" || name == "float64") return Scalar::Float64;
  return std::nullopt;
}

/// Calls f(T{}) with T the C++ type of `type`: the one switch over the PLY scalar types.
template <typename F>
auto visit_scalar(Scalar type, F&& f) {
  switch (type) {
    case Scalar::Int8:
      return f(std::int8_t{});
    case Scalar::UInt8:
      return f(std::uint8_t{});
    case Scalar::Int16:
      return f(std::int16_t{});
    case Scalar::UInt16:
      return f(std::uint16_t{});
    case Scalar::Int32:
      return f(std::int32_t{});
    case Scalar::UInt32:
      return f(std::uint32_t{});
    case Scalar::Float32:
      return f(float{});
    case Scalar::Float64:
      break;
  }
  return f(double{});
}

std::size_t size_of(Scalar s) {
  return visit_scalar(s, [](auto value) { return sizeof(value); });
}

bool is_integer(Scalar s) {
  return s != Scalar::Float32 && s != Scalar::Float64;
}

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;  ///< the value type, or the item type of a list
  bool is_list = false;
  Scalar count_type = Scalar::UInt8;  ///< lists only
};

/// What a property means to us.
enum class Role { Ignored, X, Y, Z, FaceIndices };

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t header_line = 0;
  std::vector<Property> properties;
  std::vector<Role> roles;
};

enum class Encoding { Ascii, LittleEndian, BigEndian };

template <typename T>
T load(const char* p, bool swap) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  if (swap) {
    if constexpr (sizeof(T) == 2) {
      auto bits = std::bit_cast<std::uint16_t>(value);
      bits = static_cast<std::uint16_t>((bits >> 8) | (bits << 8));
      value = std::bit_cast<T>(bits);
    } else if constexpr (sizeof(T) == 4) {
      value = std::bit_cast<T>(__builtin_bswap32(std::bit_cast<std::uint32_t>(value)));
    } else if constexpr (sizeof(T) == 8) {
      value = std::bit_cast<T>(__builtin_bswap64(std::bit_cast<std::uint64_t>(value)));
    }
  }
  return value;
}

/// A binary scalar as double (float types) or exact integer (integer types, in a double:
/// every 32-bit integer is exact).
double load_scalar(Scalar type, const char* p, bool swap) {
  return visit_scalar(
      type, [&](auto value) { return static_cast<double>(load<decltype(value)>(p, swap)); });
}

/// A binary integer scalar; 0 for the float types (callers check is_integer first).
std::int64_t load_integer(Scalar type, const char* p, bool swap) {
  return visit_scalar(type, [&](auto value) -> std::int64_t {
    using T = decltype(value);
    if constexpr (std::is_integral_v<T>) {
      return load<T>(p, swap);
    } else {
      return 0;
    }
  });
}

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;      ///< first byte after the end_header line
  std::size_t end_header_line = 0;  ///< line number of end_header
};

/// The rest of a 'format <encoding> 1.0' line.
Encoding parse_format(Tokens& tokens, const std::string& source, std::size_t number) {
  std::string_view name;
  std::string_view version;
  if (!tokens.next(name) || !tokens.next(version) || !tokens.at_end()) {
    fail_at_line(source, number, "expected 'format <encoding> 1.0'");
  }
  Encoding encoding = Encoding::Ascii;
  if (name == "ascii") {
    encoding = Encoding::Ascii;
  } else if (name == "binary_little_endian") {
    encoding = Encoding::LittleEndian;
  } else if (name == "binary_big_endian") {
    encoding = Encoding::BigEndian;
  } else {
    fail_at_line(source, number, "unknown PLY format " + quote(name));
  }
  if (version != "1.0") fail_at_line(source, number, "unsupported PLY version " + quote(version));
  return encoding;
}

/// The rest of an 'element <name> <count>' line (no properties yet).
Element parse_element(Tokens& tokens, const std::string& source, std::size_t number) {
  std::string_view name;
  std::string_view count;
  if (!tokens.next(name) || !tokens.next(count) || !tokens.at_end()) {
    fail_at_line(source, number, "expected 'element <name> <count>'");
  }
  std::int64_t value = 0;
  const auto status = parse_integer(count, value);
  if (status != NumberStatus::Ok) {
    fail_at_line(source, number, "bad element count: " + describe(status, count));
  }
  if (value < 0) fail_at_line(source, number, "negative count for element " + quote(name));
  Element element;
  element.name = std::string(name);
  element.count = static_cast<std::uint64_t>(value);
  element.header_line = number;
  return element;
}

/// The rest of a 'property <type> <name>' or 'property list <count type> <item type> <name>'
/// line.
Property parse_property(Tokens& tokens, const std::string& source, std::size_t number) {
  Property property;
  std::string_view type;
  if (!tokens.next(type)) fail_at_line(source, number, "expected a property type");
  if (type == "list") {
    std::string_view count_type;
    std::string_view item_type;
    if (!tokens.next(count_type) || !tokens.next(item_type)) {
      fail_at_line(source, number, "expected 'property list <count type> <item type> <name>'");
    }
    const auto c = scalar_from_name(count_type);
    const auto i = scalar_from_name(item_type);
    if (!c) fail_at_line(source, number, "unknown PLY type " + quote(count_type));
    if (!i) fail_at_line(source, number, "unknown PLY type " + quote(item_type));
    if (!is_integer(*c)) fail_at_line(source, number, "list count type must be an integer type");
    property.is_list = true;
    property.count_type = *c;
    property.type = *i;
  } else {
    const auto s = scalar_from_name(type);
    if (!s) fail_at_line(source, number, "unknown PLY type " + quote(type));
    property.type = *s;
  }
  std::string_view name;
  if (!tokens.next(name) || !tokens.at_end()) {
    fail_at_line(source, number, "expected one property name after the type");
  }
  property.name = std::string(name);
  return property;
}

/// The header, from the 'ply' line to 'end_header': the format line first, then elements
/// each followed by its properties; comment and obj_info lines are skipped.
Header parse_header(const std::string& source, std::string_view bytes) {
  TextLines lines(bytes);
  std::string_view line;
  (void)lines.next(line);
  Tokens magic(line);
  std::string_view token;
  if (!magic.next(token) || token != "ply" || !magic.at_end()) {
    fail_at_line(source, 1, "not a PLY file: the first line must be 'ply'");
  }
  Header header;
  bool have_format = false;
  bool ended = false;
  while (!ended && lines.next(line)) {
    const std::size_t number = lines.line_number();
    Tokens tokens(line);
    std::string_view keyword;
    if (!tokens.next(keyword) || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (!tokens.at_end()) fail_at_line(source, number, "text after end_header");
      ended = true;
    } else if (keyword == "format") {
      header.encoding = parse_format(tokens, source, number);
      have_format = true;
    } else if (!have_format) {
      fail_at_line(source, number, "expected the 'format' line after 'ply'");
    } else if (keyword == "element") {
      header.elements.push_back(parse_element(tokens, source, number));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail_at_line(source, number, "property before any element");
      header.elements.back().properties.push_back(parse_property(tokens, source, number));
    } else {
      fail_at_line(source, number,
                   "PLY header line starts with " + quote(keyword) +
                       ", not with a header keyword (missing end_header?)");
    }
  }
  if (!ended) fail_at_line(source, lines.line_number(), "PLY header has no end_header line");
  if (!have_format) fail_at_line(source, lines.line_number(), "PLY header has no format line");
  header.body_offset = lines.offset();
  header.end_header_line = lines.line_number();
  return header;
}

/// Assigns roles and checks the properties we need; returns the vertex count.
std::uint64_t assign_roles(const std::string& source, Header& header, Element*& vertex,
                           Element*& face) {
  vertex = nullptr;
  face = nullptr;
  for (auto& element : header.elements) {
    element.roles.assign(element.properties.size(), Role::Ignored);
    if (element.name == "vertex") {
      if (vertex) fail_at_line(source, element.header_line, "second vertex element");
      vertex = &element;
      bool seen[3] = {false, false, false};
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const auto& property = element.properties[p];
        const int axis = property.name == "x"   ? 0
                         : property.name == "y" ? 1
                         : property.name == "z" ? 2
                                                : -1;
        if (axis < 0) continue;
        if (property.is_list || is_integer(property.type)) {
          fail_at_line(source, element.header_line,
                       "vertex property " + property.name + " must be a float or double scalar");
        }
        if (seen[axis])
          fail_at_line(source, element.header_line,
                       "vertex property " + property.name + " appears twice");
        seen[axis] = true;
        element.roles[p] = axis == 0 ? Role::X : axis == 1 ? Role::Y : Role::Z;
      }
      if (!seen[0] || !seen[1] || !seen[2]) {
        fail_at_line(source, element.header_line, "vertex element lacks property x, y or z");
      }
    } else if (element.name == "face") {
      if (face) fail_at_line(source, element.header_line, "second face element");
      face = &element;
      bool found = false;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const auto& property = element.properties[p];
        if (property.name != "vertex_indices" && property.name != "vertex_index") continue;
        if (found) fail_at_line(source, element.header_line, "face element has two index lists");
        if (!property.is_list || !is_integer(property.type)) {
          fail_at_line(source, element.header_line,
                       "face property " + property.name + " must be a list of integers");
        }
        element.roles[p] = Role::FaceIndices;
        found = true;
      }
      if (!found) {
        fail_at_line(source, element.header_line,
                     "face element lacks the list property vertex_indices");
      }
    }
  }
  if (!vertex) fail_at_line(source, header.end_header_line, "PLY file has no vertex element");
  if (vertex->count > kMaxVertices) {
    fail_at_line(source, vertex->header_line, "too many vertices for 32-bit indices");
  }
  return vertex->count;
}

/// Rejects element counts the body cannot hold (before anything is allocated): every item
/// takes at least its fixed binary size, or 2 bytes per property in ascii ("0 ").
void check_counts_against_size(const std::string& source, const Header& header,
                               std::size_t body_size) {
  std::uint64_t needed = 0;
  for (const auto& element : header.elements) {
    std::uint64_t item = 0;
    for (const auto& property : element.properties) {
      if (header.encoding == Encoding::Ascii) {
        item += 2;
      } else {
        item += size_of(property.is_list ? property.count_type : property.type);
      }
    }
    if (item == 0) continue;
    const std::uint64_t limit = (body_size + 1) / item + 1;
    if (element.count > limit || needed + element.count * item > body_size + 1) {
      fail_at_line(source, element.header_line,
                   "element " + element.name + " declares " + std::to_string(element.count) +
                       " items, more than the " + std::to_string(body_size) +
                       " bytes after the header can hold");
    }
    needed += element.count * item;
  }
}

class AsciiBody {
 public:
  AsciiBody(const std::string& source, std::string_view bytes, const Header& header)
      : source_(source), lines_(bytes, header.body_offset) {
    // Continue the numbering of the header's lines.
    line_offset_ = header.end_header_line;
  }

  void read(const Header& header, std::uint64_t vertex_count, PolygonMesh& mesh) {
    for (const auto& element : header.elements) {
      const bool is_vertex = element.name == "vertex";
      const bool is_face = element.name == "face";
      for (std::uint64_t item = 0; item < element.count; ++item) {
        std::string_view line;
        do {
          if (!lines_.next(line)) {
            fail(std::to_string(element.count) + " " + element.name +
                 " items declared, file ends after " + std::to_string(item) + " (truncated)");
          }
        } while (is_blank_line(line));
        Tokens tokens(line);
        std::vector<VertexId>* face = is_face ? &mesh.faces[item] : nullptr;
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const auto& property = element.properties[p];
          const Role role = element.roles[p];
          if (!property.is_list) {
            const double value = number(tokens, property.type, element, item);
            if (is_vertex && role != Role::Ignored) {
              mesh.positions[item][role == Role::X ? 0 : role == Role::Y ? 1 : 2] = value;
            }
            continue;
          }
          const double count = number(tokens, property.count_type, element, item);
          if (count < 0) fail(element.name + " " + std::to_string(item) + ": negative list length");
          const auto n = static_cast<std::uint64_t>(count);
          if (n > line.size()) {
            fail(element.name + " " + std::to_string(item) + ": list length " + std::to_string(n) +
                 " exceeds the line");
          }
          if (role == Role::FaceIndices) {
            face_header(n, item);
            face->resize(n);
          }
          for (std::uint64_t k = 0; k < n; ++k) {
            const double value = number(tokens, property.type, element, item);
            if (role == Role::FaceIndices) (*face)[k] = index(value, vertex_count, item);
          }
        }
        if (!tokens.at_end()) {
          fail(element.name + " " + std::to_string(item) +
               ": more values than the header's properties");
        }
        // A repeated index (a degenerate face) is kept: to_triangle_complex reports it.
      }
    }
    std::string_view line;
    while (lines_.next(line)) {
      if (!is_blank_line(line))
        fail("unexpected data after the last element (header counts too small)");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    fail_at_line(source_, line_offset_ + lines_.line_number(), what);
  }

  double number(Tokens& tokens, Scalar type, const Element& element, std::uint64_t item) {
    std::string_view token;
    if (!tokens.next(token)) {
      fail(element.name + " " + std::to_string(item) +
           ": fewer values than the header's properties");
    }
    if (is_integer(type)) {
      std::int64_t value = 0;
      const auto status = parse_integer(token, value);
      if (status != NumberStatus::Ok)
        fail(element.name + " " + std::to_string(item) + ": " + describe(status, token));
      return static_cast<double>(value);
    }
    double value = 0.0;
    const auto status = parse_double(token, value);
    if (status != NumberStatus::Ok)
      fail(element.name + " " + std::to_string(item) + ": " + describe(status, token));
    return value;
  }

  void face_header(std::uint64_t n, std::uint64_t item) {
    if (n < 3) {
      fail("face " + std::to_string(item) + " has " + std::to_string(n) +
           " vertices (at least 3 needed)");
    }
  }

  VertexId index(double value, std::uint64_t vertex_count, std::uint64_t item) {
    if (value < 0 || value >= static_cast<double>(vertex_count)) {
      fail("face " + std::to_string(item) + " references vertex " +
           std::to_string(static_cast<long long>(value)) + ", but there are " +
           std::to_string(vertex_count) + " vertices");
    }
    return static_cast<VertexId>(value);
  }

  const std::string& source_;
  TextLines lines_;
  std::size_t line_offset_ = 0;
};

class BinaryBody {
 public:
  BinaryBody(const std::string& source, std::string_view bytes, const Header& header)
      : source_(source),
        bytes_(bytes),
        pos_(header.body_offset),
        swap_((header.encoding == Encoding::BigEndian) !=
              (std::endian::native == std::endian::big)) {}

  void read(const Header& header, std::uint64_t vertex_count, PolygonMesh& mesh) {
    for (const auto& element : header.elements) {
      if (element.name == "vertex") {
        read_vertices(element, mesh);
      } else if (element.name == "face") {
        read_faces(element, vertex_count, mesh);
      } else {
        skip(element);
      }
    }
    if (pos_ != bytes_.size()) {
      fail_at_offset(source_, pos_,
                     std::to_string(bytes_.size() - pos_) +
                         " bytes after the last element (header counts too small)");
    }
  }

 private:
  void need(std::size_t size, const Element& element, std::uint64_t item) {
    if (bytes_.size() - pos_ < size) {
      fail_at_offset(source_, pos_,
                     "file ends inside " + element.name + " " + std::to_string(item) + " of " +
                         std::to_string(element.count) + " (truncated)");
    }
  }

  std::uint64_t list_length(const Property& property, const Element& element, std::uint64_t item) {
    need(size_of(property.count_type), element, item);
    const std::int64_t n = load_integer(property.count_type, bytes_.data() + pos_, swap_);
    if (n < 0)
      fail_at_offset(source_, pos_,
                     element.name + " " + std::to_string(item) + ": negative list length");
    pos_ += size_of(property.count_type);
    return static_cast<std::uint64_t>(n);
  }

  void skip_property(const Property& property, const Element& element, std::uint64_t item) {
    std::uint64_t n = 1;
    if (property.is_list) n = list_length(property, element, item);
    const std::uint64_t size = n * size_of(property.type);
    need(size, element, item);
    pos_ += size;
  }

  void skip(const Element& element) {
    for (std::uint64_t item = 0; item < element.count; ++item) {
      for (const auto& property : element.properties) skip_property(property, element, item);
    }
  }

  void read_vertices(const Element& element, PolygonMesh& mesh) {
    // Fixed-size items (no lists): per-property byte offsets, one bounds check per item.
    bool fixed = true;
    std::size_t item_size = 0;
    std::size_t offsets[3] = {0, 0, 0};
    Scalar types[3] = {Scalar::Float32, Scalar::Float32, Scalar::Float32};
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const auto& property = element.properties[p];
      if (property.is_list) {
        fixed = false;
        break;
      }
      const Role role = element.roles[p];
      if (role == Role::X || role == Role::Y || role == Role::Z) {
        const std::size_t axis = role == Role::X ? 0 : role == Role::Y ? 1 : 2;
        offsets[axis] = item_size;
        types[axis] = property.type;
      }
      item_size += size_of(property.type);
    }
    for (std::uint64_t item = 0; item < element.count; ++item) {
      auto& position = mesh.positions[item];
      if (fixed) {
        need(item_size, element, item);
        const char* base = bytes_.data() + pos_;
        for (std::size_t axis = 0; axis < 3; ++axis) {
          position[axis] = load_scalar(types[axis], base + offsets[axis], swap_);
        }
        check_finite(position, item);
        pos_ += item_size;
        continue;
      }
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const auto& property = element.properties[p];
        const Role role = element.roles[p];
        if (role == Role::Ignored) {
          skip_property(property, element, item);
          continue;
        }
        need(size_of(property.type), element, item);
        position[role == Role::X   ? 0
                 : role == Role::Y ? 1
                                   : 2] = load_scalar(property.type, bytes_.data() + pos_, swap_);
        pos_ += size_of(property.type);
      }
      check_finite(position, item);
    }
  }

  void check_finite(const Point3& position, std::uint64_t item) {
    if (!std::isfinite(position[0]) || !std::isfinite(position[1]) || !std::isfinite(position[2])) {
      fail_at_offset(source_, pos_,
                     "vertex " + std::to_string(item) + " has a non-finite coordinate (NaN/inf)");
    }
  }

  void read_faces(const Element& element, std::uint64_t vertex_count, PolygonMesh& mesh) {
    for (std::uint64_t item = 0; item < element.count; ++item) {
      auto& face = mesh.faces[item];
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const auto& property = element.properties[p];
        if (element.roles[p] != Role::FaceIndices) {
          skip_property(property, element, item);
          continue;
        }
        const std::size_t start = pos_;
        const std::uint64_t n = list_length(property, element, item);
        if (n < 3) {
          fail_at_offset(source_, start,
                         "face " + std::to_string(item) + " has " + std::to_string(n) +
                             " vertices (at least 3 needed)");
        }
        const std::size_t item_size = size_of(property.type);
        need(n * item_size, element, item);
        face.resize(n);
        for (std::uint64_t k = 0; k < n; ++k) {
          const std::int64_t value = load_integer(property.type, bytes_.data() + pos_, swap_);
          if (value < 0 || static_cast<std::uint64_t>(value) >= vertex_count) {
            fail_at_offset(source_, pos_,
                           "face " + std::to_string(item) + " references vertex " +
                               std::to_string(value) + ", but there are " +
                               std::to_string(vertex_count) + " vertices");
          }
          face[k] = static_cast<VertexId>(value);
          pos_ += item_size;
        }
        // A repeated index (a degenerate face) is kept: to_triangle_complex reports it.
      }
    }
  }

  const std::string& source_;
  std::string_view bytes_;
  std::size_t pos_;
  bool swap_;
};

}  // namespace

PolygonMesh read_ply(const std::string& source, std::string_view bytes) {
  Header header = parse_header(source, bytes);
  Element* vertex = nullptr;
  Element* face = nullptr;
  check_counts_against_size(source, header, bytes.size() - header.body_offset);
  const std::uint64_t vertex_count = assign_roles(source, header, vertex, face);
  PolygonMesh mesh;
  mesh.positions.resize(vertex_count);
  if (face) mesh.faces.resize(face->count);
  if (header.encoding == Encoding::Ascii) {
    AsciiBody(source, bytes, header).read(header, vertex_count, mesh);
  } else {
    BinaryBody(source, bytes, header).read(header, vertex_count, mesh);
  }
  return mesh;
}

}  // namespace isopeel::verify::detail
