/// The exit status of an exception that escapes a subcommand (cli/src/exit_codes.hpp): bad
/// input is 2, a broken invariant or any other exception is the internal error 70
/// (EX_SOFTWARE of sysexits.h), with a message asking for a report.

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <isopeel/core/errors.hpp>

#include "exit_codes.hpp"

namespace cli = isopeel::cli;

TEST(ExitStatus, InputErrorIsBadInputWithItsMessageAsIs) {
  const auto e = cli::error_exit(isopeel::InputError("mesh.off: line 3: expected 3 coordinates"));
  EXPECT_EQ(e.status, 2);
  EXPECT_EQ(e.message, "isopeel: mesh.off: line 3: expected 3 coordinates");
}

TEST(ExitStatus, LogicErrorIsAnInternalErrorThatAsksForAReport) {
  const auto e = cli::error_exit(std::logic_error("peel: χ changed"));
  EXPECT_EQ(e.status, 70);
  EXPECT_EQ(e.message.rfind("isopeel: internal error: peel: χ changed — please report this", 0), 0U)
      << e.message;
  // std::invalid_argument is a std::logic_error: a library precondition the CLI did not check.
  EXPECT_EQ(cli::error_exit(std::invalid_argument("remove_edge: edge 4 is not alive")).status, 70);
}

TEST(ExitStatus, AnyOtherExceptionIsAnInternalError) {
  EXPECT_EQ(cli::error_exit(std::runtime_error("unexpected")).status, 70);
  EXPECT_EQ(cli::error_exit(std::bad_alloc()).status, 70);
}
