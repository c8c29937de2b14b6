#pragma once
/// \file point3.hpp
/// The point type of every isopeel library.

#include <array>

namespace isopeel {

/// A point of R³. Coordinates live beside complexes, never inside them.
using Point3 = std::array<double, 3>;

}  // namespace isopeel
