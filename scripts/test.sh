#!/usr/bin/env bash
# Builds pkmfe (Release) and runs the whole test suite: unit, validation, CLI and install tests
# (ctest), then the model-reader fuzzer for a short fixed time when .ci/fuzz.sh exists, then the
# command-line input tests once under ASan and UBSan when .ci/sanitize.sh exists.
# Usage: bash scripts/test.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
JOBS="${PKMFE_JOBS:-$(nproc)}"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD" -j"$JOBS"
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS"
if [ -f .ci/fuzz.sh ]; then
  bash .ci/fuzz.sh
fi
if [ -f .ci/sanitize.sh ]; then
  bash .ci/sanitize.sh
fi
