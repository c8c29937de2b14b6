#pragma once
/// \file output_buffer.hpp
/// Private: a buffered binary output file for the writers, with max_digits10 number
/// formatting (isopeel/core/number_format.hpp, no allocation per number).

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <isopeel/core/errors.hpp>
#include <isopeel/core/number_format.hpp>

namespace isopeel::verify::detail {

class OutputBuffer {
 public:
  /// Opens `file` for writing; `target` is the name used in error messages.
  OutputBuffer(const std::filesystem::path& file, std::string target)
      : out_(file, std::ios::binary | std::ios::trunc), target_(std::move(target)) {
    if (!out_) throw InputError(target_ + ": cannot open for writing");
    buffer_.reserve(kCapacity + 64);
  }

  void text(std::string_view s) {
    buffer_.append(s);
    if (buffer_.size() >= kCapacity) flush();
  }
  void character(char c) { text(std::string_view(&c, 1)); }

  /// `value` with 17 significant digits (max_digits10): parses back to the same double.
  void number(double value) {
    NumberBuffer digits;
    text(format_max_digits(value, digits));
  }
  void number(std::uint64_t value) {
    char digits[24];
    const auto result = std::to_chars(digits, digits + sizeof(digits), value);
    text(std::string_view(digits, static_cast<std::size_t>(result.ptr - digits)));
  }

  /// `value`'s bytes in little-endian order.
  template <typename T>
  void little_endian(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    text(std::string_view(bytes, sizeof(T)));
  }

  /// Flushes and closes. \throws InputError when any write failed (e.g. disk full).
  void finish() {
    flush();
    out_.close();
    if (!out_) throw InputError(target_ + ": cannot write (I/O error)");
  }

 private:
  static constexpr std::size_t kCapacity = std::size_t{1} << 20;

  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    if (!out_) throw InputError(target_ + ": cannot write (I/O error)");
    buffer_.clear();
  }

  std::ofstream out_;
  std::string target_;
  std::string buffer_;
};

}  // namespace isopeel::verify::detail
