#pragma once
/// \file union_find.hpp
/// (private) Disjoint sets over [0, n) with path halving; roots link to the smaller index.

#include <cstdint>
#include <numeric>
#include <vector>

namespace isopeel::verify::detail {

/// Union-find with path halving (Tarjan & van Leeuwen 1984): amortised O(log n) per
/// operation without ranks, in practice nearly constant. One allocation of n indices.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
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

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace isopeel::verify::detail
