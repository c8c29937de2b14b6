/// \file mesh_reader.cpp
/// read_polygon_mesh(): one strict reader per extension (io/mesh_formats.hpp).

#include <string>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/file_extension.hpp>
#include <isopeel/verify/mesh_reader.hpp>

#include "io/mesh_formats.hpp"

namespace isopeel::verify {

PolygonMesh read_polygon_mesh(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string extension = lower_extension(path);
  using Reader = PolygonMesh (*)(const std::string&, std::string_view);
  Reader reader = nullptr;
  if (extension == ".off") {
    reader = &detail::read_off;
  } else if (extension == ".ply") {
    reader = &detail::read_ply;
  } else if (extension == ".obj") {
    reader = &detail::read_obj;
  } else if (extension == ".stl") {
    reader = &detail::read_stl;
  } else {
    throw InputError(source + ": unknown mesh format '" + extension +
                     "' (expected .off, .ply, .obj or .stl)");
  }
  const detail::FileBytes file = detail::read_whole_file(path);
  const std::string_view bytes = file.view();
  return reader(source, bytes);
}

}  // namespace isopeel::verify
