#pragma once
/// \file union_find.hpp
/// (private) Disjoint sets over [0, n) with path halving; roots link to the smaller index.

#include <cstdint>
#include <numeric>
#include <vector>

#include "large_array.hpp"

namespace isopeel::verify::detail {

/// Union-find with path halving (Tarjan & van Leeuwen 1984): amortised O(log n) per
/// operation without ranks, in practice nearly constant. One allocation of n indices.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }

  [[nodiscard]] std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  /// Joins the sets of a and b; returns false if they were already one set.
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b) {
      parent_[b] = a;
    } else {
      parent_[a] = b;
    }
    return true;
  }

  [[nodiscard]] std::size_t size() const { return parent_.size(); }

  /// Replaces the structure by dense set labels: afterwards label(x) is the number of the
  /// set of x, sets numbered 0, 1, ... in order of their smallest element, counting only
  /// sets whose smallest element passes `counted` (others get kNoLabel). Relies on every
  /// root being the smallest element of its set (unite links to the smaller root).
  /// No further find/unite after this. O(n).
  template <class Counted>
  std::uint32_t label_sets(Counted counted) {
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) {
      const std::uint32_t p = parent_[i];
      if (p == i) {
        parent_[i] = counted(i) ? kLabelTag | next++ : kNoLabel;
      } else {
        parent_[i] = parent_[p];  // p < i: already a label
      }
    }
    return next;
  }

  [[nodiscard]] std::uint32_t label(std::uint32_t x) const {
    return parent_[x] == kNoLabel ? kNoLabel : parent_[x] & ~kLabelTag;
  }

  static constexpr std::uint32_t kNoLabel = 0xffffffffU;

 private:
  static constexpr std::uint32_t kLabelTag = 0x80000000U;
  LargeArray<std::uint32_t> parent_;
};

}  // namespace isopeel::verify::detail

namespace isopeel::verify::detail {

/// Union-find whose elements carry a bit relative to their root: the orientation double
/// cover stored compactly. Element f stands for the two cover nodes (f, 0) and (f, 1); in a
/// set with root r, node (f, s) lies in the cover component of (r, s ⊕ parity(f)), so each
/// set is one cover component (when an odd cycle made it non-orientable) or two (the sheets).
/// One word per element: (parent << 1) | parity to the parent. Path halving as UnionFind.
class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::size_t n) : word_(n) {
    for (std::size_t i = 0; i < n; ++i) word_[i] = static_cast<std::uint32_t>(i << 1);
  }

  struct Root {
    std::uint32_t root;
    std::uint32_t parity;  ///< of the element relative to the root
  };

  [[nodiscard]] Root find(std::uint32_t x) {
    std::uint32_t parity = 0;
    for (;;) {
      const std::uint32_t p = word_[x] >> 1;
      if (p == x) return {x, parity};
      const std::uint32_t wp = word_[p];
      const std::uint32_t step = (word_[x] ^ wp) & 1U;  // parity of x to its grandparent
      word_[x] = (wp & ~1U) | step;
      parity ^= step;
      x = wp >> 1;
    }
  }

  /// Records parity(a) ⊕ parity(b) = relation. Returns false when that contradicts what the
  /// set already implies (an odd cycle: the cover component joins its own two sheets).
  bool unite(std::uint32_t a, std::uint32_t b, std::uint32_t relation) {
    const Root ra = find(a);
    const Root rb = find(b);
    const std::uint32_t parity = ra.parity ^ rb.parity ^ relation;
    if (ra.root == rb.root) return parity == 0;
    if (ra.root < rb.root) {
      word_[rb.root] = (ra.root << 1) | parity;
    } else {
      word_[ra.root] = (rb.root << 1) | parity;
    }
    return true;
  }

 private:
  LargeArray<std::uint32_t> word_;
};

}  // namespace isopeel::verify::detail
