#pragma once
/// \file vec3.hpp
/// The vector algebra on Point3 inside the generators library (not installed API): verify's
/// (isopeel/verify/vector3.hpp), reached through `using namespace detail;`.

#include <isopeel/verify/vector3.hpp>

namespace isopeel::generators::detail {

using namespace verify::vector3;

}  // namespace isopeel::generators::detail
