#!/usr/bin/env python3
"""pkmfe optimize through the binary.

  check_optimize.py PKMFE EXAMPLE WORKDIR

EXAMPLE is examples/optimize_cantilever.yaml: a steel tube cantilever (L = 1 m, t = 2 mm) of
minimum mass with f1 >= 50 Hz over its outer diameter d.

1. A run on 1 thread: exit 0; optimize.json has best (feasible, f1 >= 50, d within 0.5% of the
   closed form d* = t + sqrt(8 c^2 - t^2), c = 2 pi L^2 f_min / (beta1^2 sqrt(E / rho))),
   history (as many entries as evaluations), algorithm; best.yaml, history.csv, history.svg,
   history.png exist; `pkmfe solve best.yaml` reports f1 = the best's f1 (the design written in exactly).
2. The same on 3 threads: optimize.json byte for byte equal.
3. --max-generations 5: exit 130, a checkpoint, the resume command on stderr; a run without
   --resume is refused (exit 2); resumed in two slices (130, then 0) the optimize.json equals
   the uninterrupted one and the checkpoint is gone.
4. SIGINT during a longer run: exit 130 with a checkpoint; --resume ends with exit 0 and the
   same optimize.json as an uninterrupted run of that file.
5. An impossible constraint (f1 >= 1e5 Hz): exit 1, best.feasible false.
"""
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(args, expect_rc):
    p = subprocess.run(args, capture_output=True, text=True, timeout=300)
    print("$", " ".join(args), "->", p.returncode)
    if p.returncode != expect_rc:
        fail(f"exit {p.returncode}, expected {expect_rc}\nstdout: {p.stdout}\nstderr: {p.stderr}")
    return p


def load(d):
    with open(os.path.join(d, "optimize.json")) as f:
        return f.read()


def main():
    pkmfe, example, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # 1. one thread
    a = os.path.join(work, "a")
    run([pkmfe, "optimize", example, "--out", a, "--threads", "1"], 0)
    j = json.loads(load(a))
    best = j["best"]
    if not best["feasible"] or best["constraints"]["f1"] < 50.0:
        fail(f"best not feasible: {best}")
    E, rho, L, t, fmin, beta1 = 210e9, 7850.0, 1.0, 0.002, 50.0, 1.875104068711961
    c = 2 * math.pi * L * L * fmin / (beta1 ** 2 * math.sqrt(E / rho))
    dstar = t + math.sqrt(8 * c * c - t * t)
    d = best["parameters"]["d"]
    if abs(d - dstar) > 5e-3 * dstar:
        fail(f"d = {d}, closed form {dstar}")
    if len(j["history"]) != j["evaluations"] or j["algorithm"]["name"] != "pso":
        fail("history / algorithm")
    for f in ("best.yaml", "history.csv", "history.svg", "history.png"):
        if not os.path.exists(os.path.join(a, f)):
            fail(f"missing {f}")
    p = run([pkmfe, "solve", os.path.join(a, "best.yaml"), "--out", os.path.join(work, "solve"),
             "--format", "json"], 0)
    with open(os.path.join(work, "solve", "results.json")) as f:
        f1 = json.load(f)["modal"]["frequencies_hz"][0]
    if f1 != best["constraints"]["f1"]:
        fail(f"best.yaml solves to f1 = {f1!r}, optimize.json says {best['constraints']['f1']!r}")
    # 2. three threads: the same file
    b = os.path.join(work, "b")
    run([pkmfe, "optimize", example, "--out", b, "--threads", "3"], 0)
    if load(a) != load(b):
        fail("optimize.json differs between 1 and 3 threads")
    # 3. time slices
    s = os.path.join(work, "s")
    p = run([pkmfe, "optimize", example, "--out", s, "--threads", "2", "--max-generations", "5"],
            130)
    if "--resume" not in p.stderr or not os.path.exists(os.path.join(s, "optimize.checkpoint.json")):
        fail(f"no resume command or checkpoint: {p.stderr}")
    p = run([pkmfe, "optimize", example, "--out", s], 2)
    if "--resume" not in p.stderr:
        fail(f"refusal does not name --resume: {p.stderr}")
    run([pkmfe, "optimize", example, "--out", s, "--resume", "--max-generations", "10"], 130)
    run([pkmfe, "optimize", example, "--out", s, "--resume"], 0)
    if load(s) != load(a):
        fail("resumed optimize.json differs from the uninterrupted run")
    if os.path.exists(os.path.join(s, "optimize.checkpoint.json")):
        fail("checkpoint left after a complete run")
    # 4. SIGINT during a longer run (more generations, the same problem)
    with open(example) as f:
        text = f.read()
    longer = os.path.join(work, "longer.yaml")
    with open(longer, "w") as f:
        f.write(re.sub(r"generations: \d+", "generations: 200", text))
    ref = os.path.join(work, "ref")
    run([pkmfe, "optimize", longer, "--out", ref, "--threads", "2"], 0)
    g = os.path.join(work, "sig")
    proc = subprocess.Popen([pkmfe, "optimize", longer, "--out", g, "--threads", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    print("SIGINT ->", proc.returncode)
    if proc.returncode != 130 or not os.path.exists(os.path.join(g, "optimize.checkpoint.json")):
        fail(f"SIGINT: exit {proc.returncode}, stderr {err[-400:]}")
    run([pkmfe, "optimize", longer, "--out", g, "--threads", "3", "--resume"], 0)
    if load(g) != load(ref):
        fail("optimize.json after SIGINT and --resume differs from the uninterrupted run")
    # 5. nothing feasible
    impossible = os.path.join(work, "impossible.yaml")
    with open(impossible, "w") as f:
        f.write(text.replace('{f1: ">= 50"}', '{f1: ">= 1e5"}'))
    run([pkmfe, "optimize", impossible, "--out", os.path.join(work, "imp")], 1)
    if json.loads(load(os.path.join(work, "imp")))["best"]["feasible"]:
        fail("an impossible constraint reported feasible")
    print("OK")


if __name__ == "__main__":
    main()
