# Whole-program tests: the CLI as a user runs it, and an installed-package consumer.

# The subcommands `isopeel --help` must list (grows as subcommands land).
set(ISOPEEL_SUBCOMMANDS demo)
list(TRANSFORM ISOPEEL_SUBCOMMANDS PREPEND "\"" OUTPUT_VARIABLE _quoted)
list(TRANSFORM _quoted APPEND "\"")
list(JOIN _quoted ", " ISOPEEL_SUBCOMMAND_LIST)
configure_file(cli_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/cli_config.hpp.in @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/cli_config.hpp
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/cli_config.hpp.in)

isopeel_gtest(cli_tests LABELS cli SOURCES
  cli_runner.cpp
  cli_basics_test.cpp
  LIBS isopeel::verify)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(cli_tests isopeel)
