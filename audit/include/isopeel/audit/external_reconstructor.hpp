#pragma once
/// \file external_reconstructor.hpp
/// A reconstructor that is an external program, given as a command template.

#include <memory>
#include <string>

#include <isopeel/audit/reconstructor.hpp>

namespace isopeel::audit {

/// The reconstructor for `command_template` (command_template.hpp). A run: the points are
/// written to `<work_dir>/points.xyz` (verify's write_points, max_digits10); the argv is the
/// template with {in} = that file and {out} = `<work_dir>/mesh<ext>`; it runs with
/// run_process() (no shell, own process group, timeout, RLIMIT_AS, RLIMIT_CPU), its stdout and
/// stderr going to `<work_dir>/log.txt`. Then, in this order: killed by our timeout →
/// Timeout; killed by a signal → Crash ("SIGSEGV"); exec failed or non-zero exit → Crash
/// ("exit status 3", with the log's last line); no mesh file → NoOutput; a file verify's
/// strict read_polygon_mesh rejects → UnreadableOutput (with its message). The mesh is
/// triangulated with to_triangle_complex(merge_coincident = true): vertices with exactly equal
/// coordinates are one point of the reconstruction (writers that split vertices at seams,
/// as OpenMesh's halfedge meshes do on a Möbius band, are not penalised for that).
/// \throws InputError when the template does not parse.
[[nodiscard]] std::unique_ptr<Reconstructor> make_external_reconstructor(
    const std::string& command_template);

}  // namespace isopeel::audit
