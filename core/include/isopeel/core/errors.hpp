#pragma once
/// \file errors.hpp
/// The exception every isopeel library throws for bad input.

#include <stdexcept>

namespace isopeel {

/// Malformed or unusable input: an unreadable or malformed file, a NaN coordinate, too few
/// points, a bad option value. The message is one line that names the source and the problem,
/// e.g. `"mesh.off: line 12: face 7 references vertex 40, but there are 30 vertices"`.
/// The CLI prints it as is and exits with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace isopeel
