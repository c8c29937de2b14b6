#pragma once
/// \file linking_number.hpp
/// The linking number of two boundary loops, as the boundary invariants compute it and as a
/// surface's truth states it.

#include <array>
#include <cstddef>

namespace isopeel::verify {

/// lk(loops[0], loops[1]), loops[0] < loops[1] (indices into the list of boundary loops).
/// `is_signed`: the value is the signed linking number of the loops oriented as the boundary of
/// an orientation of the surface (well defined: reversing the orientation of the component
/// reverses both loops and keeps lk); otherwise it is |lk| (a non-orientable component, or
/// loops of different components, each of which could be reversed alone).
struct LinkingNumber {
  std::array<std::size_t, 2> loops{};
  long linking_number = 0;
  bool is_signed = true;

  friend bool operator==(const LinkingNumber&, const LinkingNumber&) = default;
};

}  // namespace isopeel::verify
