#!/usr/bin/env bash
# Builds the given CMake targets in one sanitized clang++ build directory, shared by
# .ci/fuzz.sh (the model reader's fuzzer) and .ci/sanitize.sh (the command under ASan and UBSan):
# the libraries are compiled once for both.
#
# Every object is compiled with
#   -O1 -gline-tables-only -fno-omit-frame-pointer
#   -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all
# (clang 14's `undefined` group includes float-cast-overflow, GCC's does not: it is named so the
# check stays whatever the group holds). fuzzer-no-link only adds the coverage counters libFuzzer
# reads; the command itself is linked without libFuzzer. A Debug build (assertions on), warnings
# not errors (the Release build enforces them), no benchmarks. -O1, not -O0: at -O0 the reader
# took 46 s under the sanitizers on tests/apps/bad/mechanism_trajectory_mid.yaml (0.11 s in
# Release; Eigen's small fixed-size products are not inlined), past the fuzzer's 10 s timeout.
# Line tables only: enough for the reports' stack traces, and cheaper to compile (measured on
# solver/eigen_solver.cpp, CPU: -O1 -g 34.6 s, -O1 -gline-tables-only 30.7 s, -O0 -g 19.2 s).
#
# usage: .ci/clang-build.sh BUILD_DIR TARGET...
#   PKMFE_SANITIZE_CXX   the compiler (default clang++)
#   PKMFE_JOBS           parallel jobs (default: nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
out="$1"
shift
cxx="${PKMFE_SANITIZE_CXX:-clang++}"
jobs="${PKMFE_JOBS:-$(nproc)}"
if ! command -v "$cxx" >/dev/null; then
  echo "clang-build.sh: $cxx not found (apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
fi
mkdir -p "$out"
# libFuzzer and the sanitizer runtimes come with libclang-rt-14-dev, which clang only
# recommends: install it when missing (CI runs as root).
probe() {
  echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
    > "$out/probe.cpp"
  "$cxx" -fsanitize=fuzzer,address,undefined "$out/probe.cpp" -o "$out/probe" 2>/dev/null
}
if ! probe; then
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libclang-rt-14-dev >/dev/null
  fi
  probe || { echo "clang-build.sh: $cxx cannot link -fsanitize=fuzzer (libclang-rt-14-dev?)" >&2; exit 1; }
fi
sanitize="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$cxx" \
  "${launcher[@]}" -DPKMFE_BUILD_BENCH=OFF -DPKMFE_WERROR=OFF -DPKMFE_BUILD_FUZZER=ON \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=fuzzer-no-link $sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" >/dev/null
cmake --build "$out" -j"$jobs" --target "$@"
