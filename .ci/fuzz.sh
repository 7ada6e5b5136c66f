#!/usr/bin/env bash
# Builds the model-reader fuzzer (tests/fuzz/model_reader_fuzz.cpp, CMake target
# pkmfe_model_reader_fuzz: libFuzzer with ASan and UBSan) in the sanitized clang++ build that
# .ci/sanitize.sh shares (.ci/clang-build.sh), and runs it for a fixed time (PKMFE_FUZZ_SECONDS,
# default 60) on a seed corpus made of the examples and the bad-input files. Exits non-zero on a
# crash, hang (timeout), leak, sanitizer report or an exception other than pkmfe::InputError.
#
# usage: .ci/fuzz.sh [BUILD_DIR]        (default build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build-sanitize}"
seconds="${PKMFE_FUZZ_SECONDS:-60}"
start=$(date +%s)
bash .ci/clang-build.sh "$out" pkmfe_model_reader_fuzz
echo "fuzz.sh: fuzzer built in $(($(date +%s) - start)) s"
fuzz="$out/fuzz"
mkdir -p "$fuzz/corpus" "$fuzz/seeds" "$fuzz/artifacts"
cp examples/*.yaml tests/apps/bad/*.yaml "$fuzz/seeds/"
echo "fuzz.sh: running the model reader fuzzer for ${seconds} s"
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
  "$out/tests/pkmfe_model_reader_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -dict=tests/fuzz/model.dict -artifact_prefix="$fuzz/artifacts/" \
  -print_final_stats=1 "$fuzz/corpus" "$fuzz/seeds"
echo "fuzz.sh: no crash, hang or sanitizer report in ${seconds} s"
