#!/usr/bin/env bash
# Builds the model-reader fuzzer (tests/fuzz/model_reader_fuzz.cpp) with clang++ and
# -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all (clang 14's
# `undefined` group includes float-cast-overflow, GCC's does not: it is named explicitly so the
# check stays whatever the group holds), compiling the library sources it needs directly, and
# runs it for a fixed time (PKMFE_FUZZ_SECONDS, default 60) on a seed corpus made of the
# examples and the bad-input files. Exits non-zero on a crash, hang (timeout), leak, sanitizer
# report or an exception other than pkmfe::InputError.
#
# usage: .ci/fuzz.sh [BUILD_DIR]        (default build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build-fuzz}"
seconds="${PKMFE_FUZZ_SECONDS:-60}"
cxx="${PKMFE_FUZZ_CXX:-clang++}"
if ! command -v "$cxx" >/dev/null; then
  echo "fuzz.sh: $cxx not found (apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
fi
mkdir -p "$out/obj" "$out/corpus" "$out/seeds" "$out/artifacts"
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
  probe || { echo "fuzz.sh: $cxx cannot link -fsanitize=fuzzer (libclang-rt-14-dev?)" >&2; exit 1; }
fi
# The code includes its headers as <pkmfe/...>: a prefix directory whose pkmfe entry is the
# source root, and the version header generated beside it (as CMake does).
mkdir -p "$out/include" "$out/generated/pkmfe"
[ -e "$out/include/pkmfe" ] || ln -s "$PWD" "$out/include/pkmfe"
version=$(sed -n 's/^project(pkmfe VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
sed "s/@PROJECT_VERSION@/$version/g" cmake/version.hpp.in > "$out/generated/pkmfe/version.hpp.new"
cmp -s "$out/generated/pkmfe/version.hpp.new" "$out/generated/pkmfe/version.hpp" ||
  mv "$out/generated/pkmfe/version.hpp.new" "$out/generated/pkmfe/version.hpp"
sanitize=address,undefined,float-cast-overflow
flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,$sanitize
       -fno-sanitize-recover=all -I"$out/include" -I"$out/generated" -isystem /usr/include/eigen3
       -isystem /usr/include/suitesparse)
# The reader builds family models and validates sweep grids: it needs the whole library.
sources=(io/input/*.cpp models/*.cpp models/detail/*.cpp elements/*.cpp solver/*.cpp
         solver/detail/*.cpp studies/*.cpp
         kinematics/*.cpp
         tests/fuzz/model_reader_fuzz.cpp)
objects=()
pids=()
for src in "${sources[@]}"; do
  obj="$out/obj/$(echo "$src" | tr / _).o"
  objects+=("$obj")
  if [ ! -f "$obj" ] || [ "$src" -nt "$obj" ] ||
     [ -n "$(find io models elements solver studies kinematics -name '*.hpp' -newer "$obj" -print -quit)" ]; then
    "$cxx" "${flags[@]}" -c "$src" -o "$obj" &
    pids+=($!)
    # at most two compilers at a time
    if [ "${#pids[@]}" -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
  fi
done
for p in "${pids[@]}"; do wait "$p"; done
"$cxx" -fsanitize=fuzzer,$sanitize -fno-sanitize-recover=all "${objects[@]}" -lyaml-cpp -lmuparser -lcholmod \
  -lsundials_ida -lsundials_cvode -lsundials_nvecserial -lcrypto -lpthread \
  -o "$out/model_reader_fuzz"

cp examples/*.yaml tests/apps/bad/*.yaml "$out/seeds/"
echo "fuzz.sh: running the model reader fuzzer for ${seconds} s"
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
  "$out/model_reader_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -dict=tests/fuzz/model.dict -artifact_prefix="$out/artifacts/" \
  -print_final_stats=1 "$out/corpus" "$out/seeds"
echo "fuzz.sh: no crash, hang or sanitizer report in ${seconds} s"
