#pragma once
/// \file verdict.hpp
/// Judging a reconstruction against the truth of the surface it was sampled from.

#include <string>

#include <isopeel/audit/case_result.hpp>
#include <isopeel/verify/boundary_invariants.hpp>
#include <isopeel/verify/reference_comparison.hpp>
#include <isopeel/verify/surface_truth.hpp>
#include <isopeel/verify/topology.hpp>

namespace isopeel::audit {

/// The five compared invariants of a reconstruction's topology report, as stored in a row.
[[nodiscard]] TopologySummary summary_of(const verify::TopologyReport& report);

/// The five compared invariants of a surface's truth (manifold: true, as for every surface).
[[nodiscard]] TopologySummary summary_of(const verify::SurfaceTruth& truth);

/// The verdict on a mesh that was produced and read.
struct Verdict {
  Failure failure = Failure::None;  ///< None, NonManifold or WrongTopology
  std::string detail;               ///< "" on a match; else the differing keys, expected vs found
};

/// A match is verify::compare_to_truth finding no difference in the five invariants (χ,
/// boundary loops, orientable, manifold, components). A found manifold=false is
/// Failure::NonManifold whatever the counts; any other difference is Failure::WrongTopology.
/// `detail` lists every differing key as "key: expected E, found F" joined with "; ", in the
/// order above, and for a non-manifold mesh the counts of its non-manifold edges and vertices.
[[nodiscard]] Verdict judge(const verify::TopologyReport& found,
                            const verify::SurfaceTruth& expected);

/// The verdict on the boundary of a mesh of the right topology: Failure::WrongIsotopyClass
/// when verify::compare_invariants_to_truth finds a knot determinant or linking number that
/// differs from the truth's (detail: the differing keys). An isotopy keeps both, so a
/// difference rules one out whatever the rest says.
[[nodiscard]] Verdict judge(const verify::BoundaryInvariants& found,
                            const verify::SurfaceTruth& expected);

/// The closeness row of a comparison with Σ (verify::compare_to_reference).
[[nodiscard]] Closeness closeness_of(const verify::ReferenceComparison& comparison,
                                     double default_alpha);

/// The verdict on a mesh of the right topology and isotopy invariants against Σ, in order:
/// Failure::FarFromSurface when an attained distance (lower bound, so certainly) of either
/// direction exceeds the default α — the paper's scale: a PEEL output lies in the α-complex,
/// whose simplices are within α of the samples — then Failure::CertificateFailed when the
/// certificate is not "certified" (detail: its failure text). A certificate that holds only
/// with an unproven reach still matches; the row's certificate text says so.
[[nodiscard]] Verdict judge(const Closeness& closeness,
                            const verify::IsotopyCertificate& certificate);

}  // namespace isopeel::audit
