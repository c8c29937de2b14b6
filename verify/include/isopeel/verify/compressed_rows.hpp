#pragma once
/// \file compressed_rows.hpp
/// Grouping by a small integer key with a counting sort: the compressed-row (CSR) layout that
/// the complexes use for "the simplices whose smallest vertex is v" and for incidences.

#include <cstddef>
#include <span>
#include <vector>

namespace isopeel::verify {

/// Values grouped into rows 0 … row_count − 1: row r is values[offsets[r], offsets[r + 1]).
template <class Value>
struct CompressedRows {
  std::vector<std::size_t> offsets;  ///< size row_count + 1, offsets[0] = 0, non-decreasing
  std::vector<Value> values;         ///< the rows one after the other

  [[nodiscard]] std::span<const Value> row(std::size_t r) const {
    return {values.data() + offsets[r], values.data() + offsets[r + 1]};
  }
};

/// Row offsets for `item_count` items of which item i has the entries that
/// `visit(i, emit)` emits, each by calling emit(row, value) with row < row_count (the value
/// is ignored here). Example: rows {0: 2 entries, 2: 1 entry} of 3 rows → {0, 2, 2, 3}.
/// Complexity: O(row_count + entries).
template <class Visit>
[[nodiscard]] std::vector<std::size_t> row_offsets(std::size_t row_count, std::size_t item_count,
                                                   Visit visit) {
  std::vector<std::size_t> offsets(row_count + 1, 0);
  for (std::size_t i = 0; i < item_count; ++i) {
    visit(i, [&](std::size_t row, const auto&) { ++offsets[row + 1]; });
  }
  for (std::size_t r = 0; r < row_count; ++r) offsets[r + 1] += offsets[r];
  return offsets;
}

/// The entries that `visit(i, emit)` emits for the items i = 0 … item_count − 1 (see
/// row_offsets), grouped by row with a counting sort: within a row, values keep the order of
/// their items and of the emits (the sort is stable). `visit` must emit the same entries
/// each time it is called. Complexity: O(row_count + entries), two calls of `visit` per item.
template <class Value, class Visit>
[[nodiscard]] CompressedRows<Value> group_into_rows(std::size_t row_count, std::size_t item_count,
                                                    Visit visit) {
  CompressedRows<Value> rows;
  rows.offsets = row_offsets(row_count, item_count, visit);
  rows.values.resize(rows.offsets[row_count]);
  std::vector<std::size_t> fill(rows.offsets.begin(), rows.offsets.end() - 1);
  for (std::size_t i = 0; i < item_count; ++i) {
    visit(i, [&](std::size_t row, const Value& value) { rows.values[fill[row]++] = value; });
  }
  return rows;
}

}  // namespace isopeel::verify
