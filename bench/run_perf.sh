#!/usr/bin/env bash
# Runs pkmfe_bench_frame for docs/performance.md: each part starts only when the machine is quiet
# (1-minute load average below 1.0, checked every 30 s for up to WAIT_MAX seconds), with
# 3 repetitions and median aggregates, JSON results in OUT_DIR. The load average before and
# after each part goes to OUT_DIR/load.log.
#
#   bench/run_perf.sh BUILD_DIR OUT_DIR [PART ...]
# PART: small (N = 1e2..1e4, both shapes), bar1e5, block1e5, variants (modal options, 1e3 and
# 1e4). Default: all four, in that order. Environment: WAIT_MAX (s, default 3600), EXTRA (more
# arguments for the benchmark, e.g. a --benchmark_filter that overrides the stage filter).
set -euo pipefail
build=${1:?build dir}
out=${2:?output dir}
shift 2
parts=("$@")
[ ${#parts[@]} -eq 0 ] && parts=(small bar1e5 block1e5 variants)
bench="$build/bench/pkmfe_bench_frame"
mkdir -p "$out"
stages='/(setup|refill|analyze|factorize|opsolve|modal)/'
common=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true
        --benchmark_out_format=json)

wait_quiet() {
  local waited=0
  while awk '{exit !($1 >= 1.0)}' /proc/loadavg; do
    if [ "$waited" -ge "${WAIT_MAX:-3600}" ]; then
      echo "$(date +%T) still busy after ${waited}s: $(cat /proc/loadavg)" >>"$out/load.log"
      return 0
    fi
    sleep 30
    waited=$((waited + 30))
  done
}

run() {  # name, benchmark arguments...
  local name=$1
  shift
  wait_quiet
  echo "$(date +%T) start $name: $(cat /proc/loadavg)" >>"$out/load.log"
  "$bench" "$@" "${common[@]}" --benchmark_out="$out/$name.json" ${EXTRA:-} >"$out/$name.txt" 2>&1
  echo "$(date +%T) end   $name: $(cat /proc/loadavg)" >>"$out/load.log"
}

for p in "${parts[@]}"; do
  case $p in
    small) run small --sizes=100,1000,10000 --shapes=block,bar --benchmark_filter="$stages" ;;
    bar1e5) run bar1e5 --sizes=100000 --shapes=bar --benchmark_filter="$stages" ;;
    block1e5) run block1e5 --sizes=100000 --shapes=block --benchmark_filter="$stages" ;;
    variants) run variants --sizes=1000,10000 --shapes=block,bar --benchmark_filter='modal' ;;
    *) echo "unknown part $p" >&2; exit 2 ;;
  esac
done
