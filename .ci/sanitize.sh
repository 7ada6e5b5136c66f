#!/usr/bin/env bash
# Builds the pkmfe command alone under AddressSanitizer and UndefinedBehaviorSanitizer (with
# float-cast-overflow named explicitly: GCC's `undefined` group does not include it) and runs
# the command-line tests that feed it input: the examples (info), every bad-input file and
# option (exit 2 with one message line), the input limits. Any sanitizer report fails the run:
# -fno-sanitize-recover=all stops at the first one, and the exit codes 98 (UBSan) and 99 (ASan)
# are never an expected exit code of a test.
#
# A Debug build (assertions on) at -O0 with clang++: about 3x less compile time than g++ at -O1
# (the build is most of the cost; the tests run on small models), warnings not errors (the
# Release build enforces them); no unit tests, benchmarks or validation cases (the unit tests
# run in the Release build of scripts/test.sh, the reader is fuzzed by .ci/fuzz.sh).
#
# usage: .ci/sanitize.sh [BUILD_DIR]    (default build-sanitize)
#   PKMFE_SANITIZE_CXX   the compiler (default clang++, else g++)
#   PKMFE_SANITIZE_TESTS the ctest -R regular expression of the cli tests to run
#   PKMFE_JOBS           parallel jobs (default: nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build-sanitize}"
cxx="${PKMFE_SANITIZE_CXX:-clang++}"
if ! command -v "$cxx" >/dev/null; then cxx=g++; fi
jobs="${PKMFE_JOBS:-$(nproc)}"
tests="${PKMFE_SANITIZE_TESTS:-^cli\.(bad|input|info|solve\.cantilever|simulate\.overrides)}"
sanitize="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
start=$(date +%s)
cmake -S . -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$cxx" \
  "${launcher[@]}" -DPKMFE_BUILD_BENCH=OFF -DPKMFE_WERROR=OFF \
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O0 -fno-omit-frame-pointer $sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" >/dev/null
cmake --build "$out" -j"$jobs" --target pkmfe_cli
built=$(date +%s)
echo "sanitize.sh: pkmfe built with $cxx $sanitize in $((built - start)) s"
export ASAN_OPTIONS="detect_leaks=1:exitcode=99:abort_on_error=0:allocator_may_return_null=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=98"
ctest --test-dir "$out" -L cli -R "$tests" --output-on-failure -j"$jobs"
echo "sanitize.sh: no sanitizer report; tests in $(($(date +%s) - built)) s"
