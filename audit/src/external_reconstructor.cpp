#include <cstring>
#include <fstream>
#include <string>
#include <utility>

#include <isopeel/audit/command_template.hpp>
#include <isopeel/audit/external_reconstructor.hpp>
#include <isopeel/core/errors.hpp>
#include <isopeel/verify/mesh_reader.hpp>
#include <isopeel/verify/point_io.hpp>
#include <isopeel/verify/polygon_mesh.hpp>

namespace isopeel::audit {

namespace {

/// The last non-empty line of the log (at most 200 characters), for failure details.
std::string last_log_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  if (last.size() > 200) {
    last.resize(200);  // in place (cppcheck uselessCallsSubstr on the substr copy)
    last += "…";
  }
  return last;
}

class ExternalReconstructor final : public Reconstructor {
 public:
  explicit ExternalReconstructor(CommandTemplate templ) : templ_(std::move(templ)) {}

  [[nodiscard]] const std::string& name() const override { return templ_.text; }

  [[nodiscard]] RunOutput run(const std::vector<Point3>& points,
                              const std::filesystem::path& work_dir,
                              const ProcessLimits& limits) const override {
    const auto input = work_dir / "points.xyz";
    const auto output = work_dir / ("mesh" + templ_.output_extension);
    const auto log = work_dir / "log.txt";
    verify::write_points(input, points);

    RunOutput out;
    const auto process = run_process(instantiate(templ_, input, output), limits, log);
    out.seconds = process.seconds;
    const auto with_log = [&](const std::string& what) {
      const auto line = last_log_line(log);
      return line.empty() ? what : what + ": " + line;
    };
    if (process.timed_out) {
      out.failure = Failure::Timeout;
      out.detail = "killed after " + std::to_string(limits.timeout_seconds) + " s";
      return out;
    }
    if (!process.started) {
      out.failure = Failure::Crash;
      out.detail =
          "cannot execute '" + templ_.words.front() + "': " + std::strerror(process.exec_error);
      return out;
    }
    if (process.signaled) {
      out.failure = Failure::Crash;
      out.detail = with_log("killed by " + signal_name(process.signal));
      return out;
    }
    if (process.exit_code != 0) {
      out.failure = Failure::Crash;
      out.detail = with_log("exit status " + std::to_string(process.exit_code));
      return out;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(output, ec)) {
      out.failure = Failure::NoOutput;
      out.detail = with_log("exit status 0 but no " + output.filename().string());
      return out;
    }
    try {
      const auto mesh = verify::read_polygon_mesh(output);
      verify::TriangulatedMesh triangulated =
          verify::to_triangle_complex(mesh, /*merge_coincident=*/true);
      out.mesh =
          verify::TriangleMesh{std::move(triangulated.positions), std::move(triangulated.complex)};
    } catch (const InputError& e) {
      out.failure = Failure::UnreadableOutput;
      // The reader names the temporary file; the work folder is removed, so keep only the
      // problem after the file name.
      std::string message = e.what();
      const auto prefix = output.string() + ": ";
      if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
      out.detail = output.filename().string() + ": " + message;
    }
    return out;
  }

 private:
  CommandTemplate templ_;
};

}  // namespace

std::unique_ptr<Reconstructor> make_external_reconstructor(const std::string& command_template) {
  return std::make_unique<ExternalReconstructor>(parse_command_template(command_template));
}

}  // namespace isopeel::audit
