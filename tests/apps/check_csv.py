#!/usr/bin/env python3
"""Solves a model writing both JSON and CSV, parses the CSV tables with Python's csv module and
checks that they hold the same numbers as results.json (both are written with 17 significant
digits, so the values must be equal).

usage: check_csv.py PKMFE MODEL.yaml OUTDIR
"""
import csv
import json
import os
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def main():
    pkmfe, model, out = sys.argv[1:4]
    r = subprocess.run([pkmfe, "solve", model, "--out", out, "--format", "json,csv", "-q"])
    if r.returncode != 0:
        fail(f"pkmfe exited {r.returncode}")
    res = json.load(open(os.path.join(out, "results.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "frequencies.csv"), newline="")))
    if [float(r["frequency_hz"]) for r in rows] != res["modal"]["frequencies_hz"]:
        fail("frequencies.csv differs from results.json")
    if [int(r["mode"]) for r in rows] != list(range(1, len(rows) + 1)):
        fail("frequencies.csv: mode numbers")
    keys = ["ux", "uy", "uz", "rx", "ry", "rz"]
    n = 0
    for r in csv.DictReader(open(os.path.join(out, "displacements.csv"), newline="")):
        group = "displacements" if r["kind"] == "node" else "bodies"
        ref = res["static"][r["load_case"]][group][r["name"]]
        if [float(r[k]) for k in keys] != ref:
            fail(f"displacements.csv {r['load_case']} {r['name']}: {r} vs {ref}")
        n += 1
    expected = sum(len(c["displacements"]) + len(c["bodies"]) for c in res["static"].values())
    if n != expected:
        fail(f"displacements.csv has {n} rows, expected {expected}")
    for r in csv.DictReader(open(os.path.join(out, "reactions.csv"), newline="")):
        ref = res["static"][r["load_case"]]["reactions"][r["name"]]
        if [float(r[k]) for k in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]] != ref:
            fail(f"reactions.csv {r}")
    for r in csv.DictReader(open(os.path.join(out, "joints.csv"), newline="")):
        ref = res["static"][r["load_case"]]["joints"][r["joint"]][int(r["coordinate"]) - 1]
        if float(r["value"]) != ref:
            fail(f"joints.csv {r}")
    print(f"OK: {len(rows)} frequencies, {n} displacement rows")


if __name__ == "__main__":
    main()
