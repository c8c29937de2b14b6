/// The CLI contract every subcommand shares (README, issue "Foundation"): --help and --version
/// succeed, usage errors exit 2 with a message.

#include <gtest/gtest.h>

#include "cli_config.hpp"
#include "cli_runner.hpp"

using isopeel::tests::isopeel_executable;
using isopeel::tests::run_command;

TEST(Cli, HelpListsEverySubcommand) {
  const auto r = run_command(isopeel_executable() + " --help");
  EXPECT_EQ(r.exit_status, 0);
  for (const char* sub : ISOPEEL_SUBCOMMANDS) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << "--help does not list " << sub;
    const auto sub_help = run_command(isopeel_executable() + " " + sub + " --help");
    EXPECT_EQ(sub_help.exit_status, 0) << sub;
    EXPECT_NE(sub_help.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, VersionMatchesProject) {
  const auto r = run_command(isopeel_executable() + " --version");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_EQ(r.out, std::string("isopeel ") + ISOPEEL_PROJECT_VERSION + "\n");
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_command(isopeel_executable()).exit_status, 2);  // no subcommand
  const auto r = run_command(isopeel_executable() + " no-such-command");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_FALSE(r.err.empty());
}

// The brief: bad options get a one-line error naming the problem; usage errors are no
// exception. The line names the subcommand the user typed, so the hint is the right --help.
TEST(Cli, UsageErrorIsOneLineNamingTheSubcommand) {
  for (const char* sub : ISOPEEL_SUBCOMMANDS) {
    const auto r = run_command(isopeel_executable() + " " + sub + " --no-such-option");
    EXPECT_EQ(r.exit_status, 2) << sub;
    EXPECT_TRUE(r.out.empty()) << sub << ": " << r.out;
    ASSERT_FALSE(r.err.empty()) << sub;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << sub << ": " << r.err;
    const std::string prefix = std::string("isopeel ") + sub + ": ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(std::string("'isopeel ") + sub + " --help'"), std::string::npos) << r.err;
  }
}
