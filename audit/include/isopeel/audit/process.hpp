#pragma once
/// \file process.hpp
/// Running an external reconstructor: fork/exec (no shell), its own process group, a wall
/// clock timeout that kills the whole group, and resource limits.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace isopeel::audit {

/// Limits applied to the child (setrlimit before exec) and by the parent (wall clock).
struct ProcessLimits {
  double timeout_seconds = 0.0;           ///< wall clock; 0 = none. On expiry: SIGKILL to the group
  std::uint64_t address_space_bytes = 0;  ///< RLIMIT_AS; 0 = unlimited (ASan binaries need 0)
  std::uint64_t cpu_seconds = 0;          ///< RLIMIT_CPU (the kernel sends SIGXCPU); 0 = unlimited
};

/// How the process ended.
struct ProcessResult {
  bool started = false;    ///< false when exec failed (e.g. no such program)
  int exec_error = 0;      ///< errno of the failed exec, when !started
  bool timed_out = false;  ///< killed by us at the wall-clock timeout
  bool signaled = false;   ///< ended by a signal (also true when timed_out)
  int signal = 0;          ///< the signal, when signaled
  int exit_code = -1;      ///< the exit status, when it exited normally
  double seconds = 0.0;    ///< wall time from fork to reaping
};

/// Runs `argv` (argv[0] looked up in PATH like execvp) with stdin from /dev/null and
/// stdout+stderr appended to `log`. The child calls setpgid(0, 0), so the timeout kill
/// (kill(-pgid, SIGKILL)) also reaches its children; after the child ends, whatever is left
/// of its group is killed too, so no stray grandchildren outlive a case. Only
/// async-signal-safe calls run between fork and exec (the argv is prepared before forking), so
/// this is safe to call from several threads at once.
/// \pre `argv` non-empty. Waits by polling waitpid every ≤ 5 ms. Never throws on the child's
/// behaviour; throws std::system_error when fork itself fails.
[[nodiscard]] ProcessResult run_process(const std::vector<std::string>& argv,
                                        const ProcessLimits& limits,
                                        const std::filesystem::path& log);

/// "SIGSEGV" for 11 etc.; "signal N" for others.
[[nodiscard]] std::string signal_name(int signal);

}  // namespace isopeel::audit
