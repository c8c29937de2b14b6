#!/usr/bin/env bash
# Static analysis for CI, called by `./run.sh test` after ctest when CI=true:
#  1. cppcheck over every project source (warning, performance, portability; findings fail).
#     Suppressions only inline (// cppcheck-suppress <id>) with a comment saying why.
#  2. clang-tidy (the repo's .clang-tidy, WarningsAsErrors '*') over the C++ files changed
#     since the merge base with origin's default branch, else since HEAD~1, else (a clean
#     clone with one commit) over all files; headers are checked through the files including
#     them (HeaderFilterRegex). Restriction, for a runtime of a few minutes on 2 cores:
#     translation units that include CGAL (alpha complex, Delaunay-based reconstructions,
#     the CLI commands built on them) are skipped by clang-tidy — each takes 1–3 min to parse
#     because of CGAL/Boost templates — set ISOPEEL_TIDY_ALL=1 to include them. cppcheck
#     still sees those files.
# Needs build/asan/compile_commands.json (the asan preset exports it).
# Usage: .ci/static-analysis.sh [BUILD_DIR]   (default build/asan)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/asan}
jobs=$(nproc 2>/dev/null || echo 2)
status=0

# Project sources, listed by git (so build folders and others' scratch files are never read).
mapfile -t sources < <(git ls-files -- '*.cpp' '*.hpp' | grep -E '^(core|verify|generators|reference|audit|cli|tests|property_tests|bench)/')

echo "== cppcheck (${#sources[@]} files)"
includes=(-I core/include -I verify/include -I generators/include -I reference/include -I audit/include -I cli/src)
if ! cppcheck --quiet --std=c++20 --language=c++ --enable=warning,performance,portability \
     --error-exitcode=1 --inline-suppr -j "$jobs" "${includes[@]}" \
     --library=googletest --library=.ci/cppcheck-macros.cfg \
     --suppress=unknownMacro --suppress=preprocessorErrorDirective \
     "${sources[@]}"; then
  status=1
fi
# unknownMacro / preprocessorErrorDirective: cppcheck does not see the build's definitions
# (ISOPEEL_VERSION, ISOPEEL_FUZZ_EXTENSION, ... are given by CMake and guarded by #error), nor
# the macros of third-party headers it is not given (gtest's TEST, RapidCheck's RC_GTEST_PROP).

echo "== clang-tidy"
if [ ! -f "$build/compile_commands.json" ]; then
  echo "static-analysis: $build/compile_commands.json missing (configure the asan preset first)" >&2
  exit 2
fi
base=""
if git rev-parse -q --verify origin/HEAD >/dev/null; then
  base=$(git merge-base HEAD origin/HEAD)
elif git rev-parse -q --verify HEAD~1 >/dev/null; then
  base=HEAD~1
fi
if [ -n "$base" ]; then
  mapfile -t changed < <(git diff --name-only --diff-filter=d "$base" -- '*.cpp')
else
  mapfile -t changed < <(git ls-files -- '*.cpp')
fi
tidy=()
for f in "${changed[@]}"; do
  [ -f "$f" ] || continue
  # Only files the build compiles (compile_commands.json knows them).
  grep -q "\"file\": \"$(pwd)/$f\"" "$build/compile_commands.json" || continue
  if [ "${ISOPEEL_TIDY_ALL:-0}" != 1 ] && grep -q '#include <CGAL/' "$f"; then
    echo "clang-tidy: skipping $f (includes CGAL; ISOPEEL_TIDY_ALL=1 to include)"
    continue
  fi
  tidy+=("$f")
done
echo "clang-tidy on ${#tidy[@]} changed file(s) since ${base:-the first commit}"
if [ ${#tidy[@]} -gt 0 ]; then
  if ! printf '%s\n' "${tidy[@]}" | xargs -P "$jobs" -n 1 clang-tidy --quiet -p "$build" \
       --extra-arg=-Wno-unknown-warning-option; then
    status=1
  fi
fi
exit $status
