/// run_process: the wall-clock timeout kills the child's whole process group (process.hpp).

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include <isopeel/audit/process.hpp>

namespace audit = isopeel::audit;
namespace fs = std::filesystem;

// The shell starts a background `sleep 60` (the grandchild writes its pid first) and waits on
// it; the 0.5 s timeout must kill both, the sleep included.
TEST(AuditProcess, TimeoutKillsTheWholeProcessGroup) {
  const auto out =
      fs::temp_directory_path() / ("isopeel-process-test-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const auto pid_file = out / "pid";
  const auto result = audit::run_process(
      {"sh", "-c", "sleep 60 & echo $! > '" + pid_file.string() + "'; wait"},
      {.timeout_seconds = 0.5, .address_space_bytes = 0, .cpu_seconds = 0}, out / "log");
  EXPECT_TRUE(result.timed_out);
  std::ifstream in(pid_file);
  long pid = 0;
  ASSERT_TRUE(in >> pid);
  // SIGKILL is delivered asynchronously: right after the kill the process may still show as
  // running ("R") until it is scheduled to die. So wait up to 5 s (the unkilled sleep would
  // live 60 s) for it to be gone (ESRCH) or a zombie waiting for its new parent to reap it.
  const auto state_of = [&] {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string ignored, name, state;
    return (stat >> ignored >> name >> state) ? state : std::string("gone");
  };
  std::string state = state_of();
  for (int i = 0; i < 100 && state != "gone" && state != "Z"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    state = state_of();
  }
  EXPECT_TRUE(state == "gone" || state == "Z") << "sleep " << pid << " survived: " << state;
  fs::remove_all(out);
}
