#pragma once
/// \file complex_analysis.hpp
/// (private) The single pass behind topology() and orient_consistently(): the report, and on
/// request what each face needs for re-orientation.

#include <cstdint>
#include <limits>
#include <vector>

#include <isopeel/verify/complex.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::verify::detail {

enum class FaceStatus : std::uint8_t { Kept, Degenerate, Duplicate };

inline constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

struct ComplexAnalysis {
  TopologyReport report;
  // The rest is filled only when analyse(..., true) is asked for it.
  std::vector<FaceStatus> face_status;        ///< per input face
  std::vector<std::uint32_t> duplicate_of;    ///< the earlier face a duplicate repeats
  std::vector<std::uint32_t> face_component;  ///< index into report.per_component (kNoIndex
                                              ///< for degenerate faces)
  /// Kept faces: whether the face's own orientation lies in the other sheet of the
  /// orientation double cover than its component's first kept face (meaningful only in
  /// orientable components; flip those faces to orient the component coherently).
  std::vector<bool> opposite_to_seed;
};

/// See topology(). `with_face_data` fills the per-face vectors too.
[[nodiscard]] ComplexAnalysis analyse(const TriangleComplex& complex, bool with_face_data);

}  // namespace isopeel::verify::detail
