#pragma once
/// \file large_array.hpp
/// (private) A fixed-size array of trivially copyable values for the multi-megabyte scratch
/// arrays of the topology pass and the bytes of an input file. Not value-initialised (each user
/// writes before reading), and on Linux backed by transparent huge pages where the kernel allows it
/// (madvise), which cuts the page faults of touching fresh memory — a quarter of topology()'s time
/// with 4 KiB pages.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace isopeel::verify::detail {

template <class T>
class LargeArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  LargeArray() = default;
  explicit LargeArray(std::size_t n) : size_(n) {
    if (n == 0) return;
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kHugePage) {
      const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      data_ = static_cast<T*>(std::aligned_alloc(kHugePage, rounded));
#ifdef __linux__
      if (data_ != nullptr) (void)madvise(data_, rounded, MADV_HUGEPAGE);  // a hint only
#endif
    } else {
      data_ = static_cast<T*>(std::malloc(bytes));
    }
    if (data_ == nullptr) throw std::bad_alloc();
  }
  LargeArray(const LargeArray&) = delete;
  LargeArray& operator=(const LargeArray&) = delete;
  LargeArray(LargeArray&& other) noexcept : data_(other.data_), size_(other.size_) {
    other.data_ = nullptr;
    other.size_ = 0;
  }
  LargeArray& operator=(LargeArray&& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    return *this;
  }
  ~LargeArray() {
    std::free(data_);
  }

  T& operator[](std::size_t i) {
    return data_[i];
  }
  const T& operator[](std::size_t i) const {
    return data_[i];
  }
  [[nodiscard]] std::size_t size() const {
    return size_;
  }
  [[nodiscard]] T* data() {
    return data_;
  }
  [[nodiscard]] const T* data() const {
    return data_;
  }
  void fill(const T& value) {
    for (std::size_t i = 0; i < size_; ++i) data_[i] = value;
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace isopeel::verify::detail
