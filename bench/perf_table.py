#!/usr/bin/env python3
"""Markdown tables of medians from pkmfe_bench_frame JSON output (docs/performance.md).

Usage: perf_table.py [--cpu] RESULT.json [RESULT.json ...]
--cpu: CPU times instead of wall-clock times (a proxy for a quiet machine when it is shared).
Reads the "median" aggregates (run with --benchmark_repetitions=3); later files override
earlier ones for the same benchmark. Prints one stage table per shape and, if modal variants
were run, a table of them.
"""
import json
import re
import sys

NAME = re.compile(r"^(?P<shape>\w+)/N:(?P<target>\d+)/(?P<stage>[\w:=.+-]+?)(/.*)?$")


def load(paths):
    rows = {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("aggregate_name") != "median":
                continue
            m = NAME.match(b["run_name"])
            if not m:
                continue
            key = (m["shape"], int(m["target"]), m["stage"])
            rows[key] = b
    return rows


TIME = "real_time"
RATIO = "ratio"


def ms(b):
    if b is None:
        return "-"
    t = b[TIME]
    unit = b.get("time_unit", "ms")
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[unit]
    v = t * scale
    return f"{v:.3g}" if v < 100 else f"{v:.0f}"


def main(paths):
    rows = load(paths)
    shapes = sorted({k[0] for k in rows})
    for shape in shapes:
        targets = sorted({k[1] for k in rows if k[0] == shape})
        print(f"\n{shape}:\n")
        print("| N | dofs | nnz(K) | nnz(L) | setup ms | refill ms | analyze ms | factorize ms "
              "| op-solve ms | modal ms | solves | restarts | modal / factorize |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for t in targets:
            g = lambda s: rows.get((shape, t, s))
            ref = g("factorize") or g("setup") or g("modal")
            if ref is None:
                continue
            mod = g("modal")
            solves = f"{int(mod['solves'])}" if mod else "-"
            restarts = f"{int(mod['restarts'])}" if mod and "restarts" in mod else "-"
            ratio = f"{mod[RATIO]:.2f}" if mod else "-"
            print(f"| {int(ref['N'])} | {int(ref['dofs'])} | {ref['nnzK'] / 1e6:.3g}M | "
                  f"{ref['nnzL'] / 1e6:.3g}M | {ms(g('setup'))} | {ms(g('refill'))} | "
                  f"{ms(g('analyze'))} | {ms(g('factorize'))} | {ms(g('opsolve'))} | "
                  f"{ms(mod)} | {solves} | {restarts} | {ratio} |")
    variants = sorted({k for k in rows if k[2].startswith("modal")})
    if any(k[2] != "modal" for k in variants):
        print("\nmodal variants:\n")
        print("| shape | N | variant | modal ms | solves | restarts | passes | modal / factorize |")
        print("|---|---:|---|---:|---:|---:|---:|---:|")
        for k in variants:
            b = rows[k]
            print(f"| {k[0]} | {int(b['N'])} | {k[2]} | {ms(b)} | {int(b['solves'])} | "
                  f"{int(b['restarts'])} | {int(b['passes'])} | {b[RATIO]:.2f} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--cpu":
        TIME = "cpu_time"
        RATIO = "ratio_cpu"
        args = args[1:]
    main(args)
