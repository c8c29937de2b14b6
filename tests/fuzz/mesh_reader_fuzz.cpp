/// libFuzzer target for the strict mesh and point readers. One source, built once per format:
/// ISOPEEL_FUZZ_EXTENSION selects the reader by file extension, exactly as users reach it.
/// A reader may accept the input or throw isopeel::InputError; anything else (another
/// exception, a crash, a sanitizer report, a hang) is a bug.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <isopeel/core/errors.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/point_io.hpp>

#ifndef ISOPEEL_FUZZ_EXTENSION
#error "ISOPEEL_FUZZ_EXTENSION must be set by the build (e.g. \".off\")"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("isopeel-fuzz-" + std::to_string(::getpid()) + ISOPEEL_FUZZ_EXTENSION);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    if (std::string(ISOPEEL_FUZZ_EXTENSION) == ".xyz") {
      (void)isopeel::verify::read_points(path);
    } else {
      const auto mesh = isopeel::verify::read_polygon_mesh(path);
      (void)isopeel::verify::to_triangle_complex(mesh, /*merge_coincident=*/true);
    }
  } catch (const isopeel::InputError&) {
    // A clean rejection is the expected outcome for most inputs.
  }
  return 0;
}
