#pragma once
/// \file exit_codes.hpp
/// The exit statuses every `isopeel` subcommand uses.

namespace isopeel::cli {

/// 0: everything ran and every check passed.
inline constexpr int kExitOk = 0;
/// 1: the command ran but a check failed (expectation mismatch, invalid or incompatible
/// sequence, audit mismatch).
inline constexpr int kExitCheckFailed = 1;
/// 2: bad input or usage (unreadable file, malformed data, bad option).
inline constexpr int kExitBadInput = 2;

}  // namespace isopeel::cli
