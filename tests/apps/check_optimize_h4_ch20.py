#!/usr/bin/env python3
"""The Ch.20 H4 studies of docs/optimisation.md (Tables 1 and 3) through the binary, on a tiny
budget.

  check_optimize_h4_ch20.py PKMFE EXAMPLES_DIR WORKDIR

examples/optimize_h4_volume.yaml (maximum workspace volume) and examples/optimize_h4_mixed.yaml
(the mixed index w_d GDI + (1 - w_d) V / V*, here with w_d = 0.25 by --set) are copied with
their `algorithm` line cut to population 4 and 1 generation, then:
1. `pkmfe optimize` exits 0 or 1; optimize.json holds 4 x 2 evaluations, the volume's unit
   (m^3 rad) next to the objective and the best design's value;
2. `pkmfe sweep best.yaml` (the best design written into the file) reaches N poses of the
   grid: the best design's workspace_volume is N x 0.1^3 m^3 x 0.2 rad (the grid's cell), and
   its GDI is the sweep's;
3. the mixed objective equals w_d GDI + (1 - w_d) V / V*, V* recomputed here from the best
   design's d, h, Qz: the shoelace area of eq 25's guide points times the stroke 1 m.
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

CELL = 0.1 ** 3 * 0.2  # the examples' grid: steps 0.1 m in x, y, z and 0.2 rad


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(args, rcs):
    p = subprocess.run(args, capture_output=True, text=True, timeout=300)
    print("$", " ".join(args), "->", p.returncode)
    if p.returncode not in rcs:
        print(p.stdout)
        print(p.stderr)
        fail(f"exit {p.returncode}, expected one of {rcs}")
    return p


def tiny_copy(example, work):
    text = open(example).read()
    pattern = r"algorithm: \{name: (\w+), population: \d+, generations: \d+, seed: (\d+)\}"
    if len(re.findall(pattern, text)) != 1:
        fail(f"{example}: expected one 'algorithm: {{name, population, generations, seed}}' line")
    small = re.sub(pattern, r"algorithm: {name: \1, population: 4, generations: 1, seed: \2}", text)
    path = os.path.join(work, os.path.basename(example))
    open(path, "w").write(small)
    return path


def guide_area(d, h, qz):
    pts = [(-h - qz, -d - qz), (-h - qz, d + qz), (h, d + qz), (h + qz, -d)]
    s = 0.0
    for i in range(4):
        (x1, y1), (x2, y2) = pts[i], pts[(i + 1) % 4]
        s += x1 * y2 - x2 * y1
    return abs(s) / 2


def close(a, b, what, rel=1e-9):
    if abs(a - b) > rel * max(abs(a), abs(b)):
        fail(f"{what}: {a} != {b}")
    print(f"{what}: {a} == {b}")


def sweep_best(pkmfe, out, work):
    sweep_out = os.path.join(work, "sweep_best")
    run([pkmfe, "sweep", os.path.join(out, "best.yaml"), "--out", sweep_out, "--threads", "2"],
        [0])
    js = [f for f in os.listdir(sweep_out) if f.endswith(".json")]
    cs = [f for f in os.listdir(sweep_out) if f.endswith(".csv")]
    s = json.load(open(os.path.join(sweep_out, js[0])))
    rows = list(csv.DictReader(open(os.path.join(sweep_out, cs[0]))))
    if len(rows) != 7 * 7 * 14 * 5:
        fail(f"sweep of best.yaml: {len(rows)} poses, expected 3430")
    return sum(1 for r in rows if r["reachable"] == "1"), s["kinematics"]["gdi"]


def study(pkmfe, example, work, extra):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "opt")
    run([pkmfe, "optimize", tiny_copy(example, work), "--out", out, "--threads", "2"] + extra,
        [0, 1])
    d = json.load(open(os.path.join(out, "optimize.json")))
    if d["evaluations"] != 8 or len(d["history"]) != 8:
        fail(f"{d['evaluations']} evaluations, expected 8")
    best = d["best"]
    if best["status"] != "ok":
        fail(f"best design not analysed: {best}")
    n, gdi = sweep_best(pkmfe, out, work)
    return d, best, n, gdi


def main():
    pkmfe, examples, work = sys.argv[1:4]
    d, best, n, _ = study(pkmfe, os.path.join(examples, "optimize_h4_volume.yaml"),
                          os.path.join(work, "volume"), [])
    if d["objectives"][0].get("unit") != "m^3 rad" or best["units"]["workspace_volume"] != "m^3 rad":
        fail(f"the volume's unit: {d['objectives'][0]}, {best.get('units')}")
    close(best["objectives"]["workspace_volume"], n * CELL, "volume = reachable poses x cell")

    w_d = 0.25
    d, best, n, gdi = study(pkmfe, os.path.join(examples, "optimize_h4_mixed.yaml"),
                            os.path.join(work, "mixed"), ["--set", f"w_d={w_d}"])
    name = d["objectives"][0]["quantity"]
    if name != "w_d*gdi + w_v*workspace_volume":
        fail(f"mixed objective named '{name}'")
    p = best["parameters"]
    v_star = guide_area(p["d"], p["h"], p["Qz"]) * 1.0
    close(best["terms"]["workspace_volume"], n * CELL, "V = reachable poses x cell")
    close(best["terms"]["gdi"], gdi, "GDI = the sweep's")
    close(best["objectives"][name], w_d * gdi + (1 - w_d) * n * CELL / v_star, "eq 36")
    print("OK")


if __name__ == "__main__":
    main()
