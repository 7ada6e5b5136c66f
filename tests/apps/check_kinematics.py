#!/usr/bin/env python3
"""Kinematic indices through the binary (docs/indices.md): `pkmfe solve` of a family file
writes results.json "kinematics" (the inverse Jacobian actuators x task, kappa = the ratio of
the singular values, the indices), and `pkmfe sweep` writes the index columns to the CSV, the
points' and the global indices (GDI = mean of 1/kappa over equal cells) to the JSON, and the
1/kappa maps; the CSV and JSON agree to the last digit.

usage: check_kinematics.py PKMFE FAMILY_HOME.yaml SWEEP.yaml OUTDIR
"""
import csv
import json
import math
import os
import subprocess
import sys

COLUMNS = ["manipulability", "condition_number", "inverse_condition", "dexterity",
           "displacement_sensitivity", "rotation_sensitivity", "direct_distance",
           "inverse_distance", "direct_singular", "inverse_singular"]


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check_solve(pkmfe, model, out):
    r = subprocess.run([pkmfe, "solve", model, "--out", out, "-q"])
    if r.returncode != 0:
        fail(f"pkmfe solve exited {r.returncode}")
    k = json.load(open(os.path.join(out, "results.json")))["kinematics"]
    if k["status"] != "ok":
        fail(f"kinematics status {k['status']}: {k['message']}")
    jinv = k["inverse_jacobian"]
    if len(jinv) != len(k["actuators"]) or any(len(row) != len(k["task"]) for row in jinv):
        fail("inverse_jacobian is not actuators x task")
    s = k["singular_values"]
    if abs(k["condition_number"] - s[0] / s[-1]) > 1e-12 * k["condition_number"]:
        fail("condition_number is not s_max / s_min")
    if not 0 < k["indices"]["dexterity"] <= 1 or k["condition_number"] < 1:
        fail("dexterity outside (0, 1] or kappa < 1")
    if len(k["pose"]["rotation"]) != 3 or len(k["pose"]["position"]) != 3:
        fail("pose")
    for key in ("direct", "inverse"):
        if not 0 <= k["singularity"][key]["distance"]:
            fail(f"singularity.{key}.distance")
    # A 6-dof family needs no constraint wrench: a constraint singularity cannot occur there.
    if k["singularity"]["constraint"] != {"distance": 1.0, "singular": False}:
        fail(f"constraint singularity {k['singularity']['constraint']}")


def check_sweep(pkmfe, model, out):
    r = subprocess.run([pkmfe, "sweep", model, "--out", out, "-q", "--threads", "2"])
    if r.returncode != 0:
        fail(f"pkmfe sweep exited {r.returncode}")
    stem = json.load(open(os.path.join(out, "stewart_small.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "stewart_small.csv"), newline="")))
    for c in COLUMNS:
        if c not in rows[0]:
            fail(f"CSV column {c} missing")
    inv = []
    for row, p in zip(rows, stem["points"]):
        if row["reachable"] != "1":
            continue
        kappa, ic = float(row["condition_number"]), float(row["inverse_condition"])
        if kappa < 1 or abs(kappa * ic - 1) > 1e-12:
            fail(f"row {row['index']}: kappa {kappa}, 1/kappa {ic}")
        for c in COLUMNS[:8]:
            if row[c] and float(row[c]) != p["kinematics"][c]:
                fail(f"row {row['index']}: {c} CSV {row[c]} JSON {p['kinematics'][c]}")
        inv.append(ic)
    if len(inv) != 9:
        fail(f"{len(inv)} reachable poses, expected 9")
    g = stem["kinematics"]
    if not g["available"] or abs(g["gdi"] - sum(inv) / len(inv)) > 1e-12:
        fail(f"gdi {g.get('gdi')} is not the mean of 1/kappa {sum(inv) / len(inv)}")
    if g["indices"]["condition_number"]["worst"] != max(1 / x for x in inv) and \
            abs(g["indices"]["condition_number"]["worst"] - max(1 / x for x in inv)) > 1e-9:
        fail("worst kappa")
    if not math.isfinite(g["homogenising_length"]) or g["homogenising_length"] <= 0:
        fail("homogenising_length")
    for ext in ("svg", "png"):
        if not os.path.isfile(os.path.join(out, f"stewart_small_dexterity_z0.{ext}")):
            fail(f"no 1/kappa map .{ext}")
    if "GDI = " not in open(os.path.join(out, "stewart_small_dexterity_z0.svg")).read():
        fail("the 1/kappa map has no GDI in its title")


def main():
    pkmfe, home, sweep, out = sys.argv[1:5]
    check_solve(pkmfe, home, os.path.join(out, "solve"))
    check_sweep(pkmfe, sweep, os.path.join(out, "sweep"))
    print("OK")


if __name__ == "__main__":
    main()
