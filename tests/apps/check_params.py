#!/usr/bin/env python3
"""Runs examples/param_cantilever.yaml through the binary with and without --set and checks
results.json: meta.parameters holds the resolved values used, and the tip deflection follows
the closed form w = F L^3 / (3 E I) (w ~ L^3 at fixed F; I = b h^3 / 12).

usage: check_params.py PKMFE EXAMPLES_DIR OUTDIR
"""
import json
import os
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def solve(pkmfe, model, out, *extra):
    r = subprocess.run([pkmfe, "solve", model, "--out", out, "--format", "json", "-q", *extra])
    if r.returncode != 0:
        fail(f"pkmfe {' '.join(extra)} exited {r.returncode}")
    return json.load(open(os.path.join(out, "results.json")))


def tip_uz(res):
    return res["static"]["tip_load"]["displacements"]["tip"][2]


def main():
    pkmfe, examples, out = sys.argv[1:4]
    model = os.path.join(examples, "param_cantilever.yaml")
    base = solve(pkmfe, model, os.path.join(out, "base"))
    want = {"L": 1.0, "b": 0.01, "h": 0.01, "n": 20.0, "F": 10.0, "E": 210e9}
    if base["meta"]["parameters"] != want:
        fail(f"meta.parameters {base['meta']['parameters']} != {want}")
    E, b, h, F, L = 210e9, 0.01, 0.01, 10.0, 1.0
    w = -F * L**3 / (3 * E * b * h**3 / 12)
    if abs(tip_uz(base) / w - 1) > 1e-9:
        fail(f"tip uz {tip_uz(base)} != closed form {w}")
    long = solve(pkmfe, model, os.path.join(out, "long"), "--set", "L=2", "--set", "n=40")
    if long["meta"]["parameters"]["L"] != 2.0 or long["meta"]["parameters"]["n"] != 40.0:
        fail(f"--set not in meta.parameters: {long['meta']['parameters']}")
    if abs(tip_uz(long) / tip_uz(base) - 8.0) > 1e-9:
        fail(f"w(L=2) / w(L=1) = {tip_uz(long) / tip_uz(base)}, expected 8 (w ~ L^3)")
    # An expression as VALUE: h = 2 b doubles the height, I x 8, w / 8.
    tall = solve(pkmfe, model, os.path.join(out, "tall"), "--set", "h=2*b")
    if tall["meta"]["parameters"]["h"] != 0.02:
        fail(f"--set h=2*b: meta.parameters.h = {tall['meta']['parameters']['h']}")
    if abs(tip_uz(base) / tip_uz(tall) - 8.0) > 1e-9:
        fail(f"w(h=b) / w(h=2b) = {tip_uz(base) / tip_uz(tall)}, expected 8 (I ~ h^3)")
    print("OK: meta.parameters and --set follow the closed form")


if __name__ == "__main__":
    main()
