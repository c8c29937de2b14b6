/// libFuzzer target for the peel-sequence file parser (reference/sequence_io.hpp): it may
/// accept the text or throw isopeel::InputError, nothing else.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <isopeel/core/errors.hpp>
#include <isopeel/reference/sequence_io.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)isopeel::reference::parse_sequence(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz-input");
  } catch (const isopeel::InputError&) {
  }
  return 0;
}
