#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`, clang + libclang-rt-14-dev) and fuzzes each
# reader for SECONDS_PER_TARGET seconds (default 60) starting from its seed corpus. New inputs found go to
# build/fuzz/corpus/<target>/ (the committed seeds under tests/fuzz/corpus/ are not modified);
# crashes are written to build/fuzz/crashes/ and make the script exit non-zero.
# Longer campaigns: SECONDS_PER_TARGET=3600 tests/fuzz/run.sh, or one target with -jobs/-workers
# (tests/fuzz/README.md). Not part of ./run.sh test; CI replays the seeds (fuzz_replay_tests).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${SECONDS_PER_TARGET:-${1:-60}}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
mkdir -p build/fuzz/crashes
status=0
for target in off ply obj stl xyz sequence; do
  work=build/fuzz/corpus/$target
  mkdir -p "$work"
  echo "== fuzz_$target for ${seconds}s"
  build/fuzz/tests/fuzz/fuzz_$target "$work" "tests/fuzz/corpus/$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
    -artifact_prefix="build/fuzz/crashes/$target-" -print_final_stats=1 2>&1 | tail -n 4 || status=1
done
exit $status
