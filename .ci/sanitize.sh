#!/usr/bin/env bash
# Builds the pkmfe command alone under AddressSanitizer and UndefinedBehaviorSanitizer (with
# float-cast-overflow named explicitly: GCC's `undefined` group does not include it) and runs
# the command-line tests that feed it input: the examples (info), every bad-input file and
# option (exit 2 with one message line), the input limits. Any sanitizer report fails the run:
# -fno-sanitize-recover=all stops at the first one, and the exit codes 98 (UBSan) and 99 (ASan)
# are never an expected exit code of a test.
#
# The build is .ci/clang-build.sh's (Debug, -O1, clang++), shared with the fuzzer of .ci/fuzz.sh:
# the libraries are compiled once for both. No unit tests, benchmarks or validation cases (the
# unit tests run in the Release build of scripts/test.sh, the reader is fuzzed by .ci/fuzz.sh).
#
# usage: .ci/sanitize.sh [BUILD_DIR]    (default build-sanitize)
#   PKMFE_SANITIZE_CXX   the compiler (default clang++)
#   PKMFE_SANITIZE_TESTS the ctest -R regular expression of the cli tests to run
#   PKMFE_JOBS           parallel jobs (default: nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build-sanitize}"
jobs="${PKMFE_JOBS:-$(nproc)}"
tests="${PKMFE_SANITIZE_TESTS:-^cli\.(bad|input|info|solve\.cantilever|simulate\.overrides)}"
start=$(date +%s)
bash .ci/clang-build.sh "$out" pkmfe_cli
built=$(date +%s)
echo "sanitize.sh: pkmfe built (ASan, UBSan) in $((built - start)) s"
export ASAN_OPTIONS="detect_leaks=1:exitcode=99:abort_on_error=0:allocator_may_return_null=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=98"
ctest --test-dir "$out" -L cli -R "$tests" --output-on-failure -j"$jobs"
echo "sanitize.sh: no sanitizer report; tests in $(($(date +%s) - built)) s"
