#!/usr/bin/env python3
"""The design studies of docs/optimisation.md (Studies) through the binary, on a tiny budget.

  check_optimize_study.py PKMFE EXAMPLE WORKDIR ALGORITHM

EXAMPLE is examples/optimize_schonflies.yaml (ALGORITHM nsga2) or examples/optimize_h4.yaml
(sga). The example is copied with its `algorithm` line cut to population 8 and 1 generation,
then:
1. `pkmfe optimize` exits 0 or 1 (1: no feasible design, then best.feasible is false);
   optimize.json parses with the documented keys, names the example's algorithm, variables,
   objectives and constraints, holds population x (generations + 1) evaluations in its history,
   every one inside the variables' bounds; history.csv/.svg/.png and best.yaml exist; for
   several objectives the Pareto front is non-empty, feasible, mutually non-dominated, and
   pareto.csv/.svg/.png exist.
2. `pkmfe sweep best.yaml` (the best design written into the file) reproduces the best design's
   sweep objectives (omega_1 or gdi) to 1e-9 relative.
"""
import json
import os
import re
import shutil
import subprocess
import sys

KEYS = ["best", "history", "evaluations", "generations", "stopped", "algorithm", "variables",
        "objectives", "constraints"]
BEST_KEYS = ["parameters", "objectives", "constraints", "feasible", "status"]


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(args, rcs):
    p = subprocess.run(args, capture_output=True, text=True, timeout=120)
    print("$", " ".join(args), "->", p.returncode)
    if p.returncode not in rcs:
        print(p.stdout)
        print(p.stderr)
        fail(f"exit {p.returncode}, expected one of {rcs}")
    return p


def tiny_copy(example, work):
    text = open(example).read()
    pattern = r"algorithm: \{name: (\w+), population: \d+, generations: \d+, seed: (\d+)\}"
    found = re.findall(pattern, text)
    if len(found) != 1:
        fail(f"{example}: expected one 'algorithm: {{name, population, generations, seed}}' line")
    small = re.sub(pattern, r"algorithm: {name: \1, population: 8, generations: 1, seed: \2}", text)
    path = os.path.join(work, os.path.basename(example))
    open(path, "w").write(small)
    return path, found[0][0]


def dominates(a, b, senses):
    better = False
    for q, s in senses.items():
        x, y = (a[q], b[q]) if s == "minimize" else (-a[q], -b[q])
        if x > y:
            return False
        better = better or x < y
    return better


def check_json(d, algorithm, rc):
    for k in KEYS:
        if k not in d:
            fail(f"optimize.json has no '{k}'")
    if d["algorithm"]["name"] != algorithm:
        fail(f"algorithm {d['algorithm']['name']} != {algorithm}")
    n = 8 * (1 + 1)
    if d["evaluations"] != n or len(d["history"]) != n or d["generations"] != 1:
        fail(f"evaluations {d['evaluations']}, history {len(d['history'])}, expected {n}")
    for k in BEST_KEYS:
        if k not in d["best"]:
            fail(f"best has no '{k}'")
    if d["best"]["feasible"] != (rc == 0):
        fail(f"exit {rc} with best.feasible {d['best']['feasible']}")
    for e in d["history"]:
        for name, b in d["variables"].items():
            v = e["parameters"][name]
            if not b["min"] <= v <= b["max"]:
                fail(f"{name} = {v} outside [{b['min']}, {b['max']}]")
    return {o["quantity"]: o["sense"] for o in d["objectives"]}


def check_front(d, senses):
    front = d.get("pareto", [])
    if not front:
        fail("several objectives and no Pareto front")
    for a in front:
        if not a["feasible"]:
            fail("an infeasible design on the front")
        for b in front:
            if dominates(b["objectives"], a["objectives"], senses):
                fail(f"a front design is dominated: {a['objectives']} by {b['objectives']}")
    print(f"front of {len(front)} non-dominated feasible designs")


def check_best_reproduced(pkmfe, out, work, best, senses):
    sweep_out = os.path.join(work, "sweep_best")
    run([pkmfe, "sweep", os.path.join(out, "best.yaml"), "--out", sweep_out, "--threads", "1"],
        [0])
    js = [f for f in os.listdir(sweep_out) if f.endswith(".json")]
    s = json.load(open(os.path.join(sweep_out, js[0])))
    got = {"omega_1": s.get("omega_1"), "gdi": s.get("kinematics", {}).get("gdi")}
    for q in senses:
        if q not in got:
            continue
        want = best["objectives"][q]
        if abs(got[q] - want) > 1e-9 * abs(want):
            fail(f"sweep of best.yaml: {q} = {got[q]}, optimize.json {want}")
        print(f"best.yaml reproduces {q} = {want}")


def main():
    pkmfe, example, work, algorithm = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    path, name = tiny_copy(example, work)
    if name != algorithm:
        fail(f"{example} uses {name}, expected {algorithm}")
    out = os.path.join(work, "opt")
    p = run([pkmfe, "optimize", path, "--out", out, "--threads", "2"], [0, 1])
    d = json.load(open(os.path.join(out, "optimize.json")))
    senses = check_json(d, algorithm, p.returncode)
    files = ["best.yaml", "history.csv", "history.svg", "history.png"]
    if len(senses) > 1:
        check_front(d, senses)
        files += ["pareto.csv", "pareto.svg", "pareto.png"]
    for f in files:
        if not os.path.isfile(os.path.join(out, f)):
            fail(f"no {f}")
    if d["best"]["status"] == "ok":
        check_best_reproduced(pkmfe, out, work, d["best"], senses)
    print("OK")


if __name__ == "__main__":
    main()
