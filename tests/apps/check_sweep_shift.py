#!/usr/bin/env python3
"""`pkmfe sweep` honours analysis.modal.shift: the one-pose sweep of schonflies_sweep_shift.yaml
(shift 5000 rad^2/s^2, at the home pose) gives the frequencies `pkmfe solve` gives for the same
file (same pose, same shift) to 1e-9, and the same file with a shift above the lowest
eigenvalue (schonflies_sweep_shift_high.yaml) makes both commands refuse the modes with the
same reason (K - sigma M not positive definite, naming sigma).

usage: check_sweep_shift.py PKMFE TESTS_APPS_DIR OUTDIR
"""
import json
import os
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(pkmfe, *args):
    return subprocess.run([pkmfe, *args], capture_output=True, text=True)


def main():
    pkmfe, here, out = sys.argv[1:4]
    model = os.path.join(here, "schonflies_sweep_shift.yaml")
    r = run(pkmfe, "solve", model, "--out", os.path.join(out, "solve"), "--format", "json", "-q")
    if r.returncode != 0:
        fail(f"solve exited {r.returncode}: {r.stderr}")
    solved = json.load(open(os.path.join(out, "solve", "results.json")))["modal"]["frequencies_hz"]
    r = run(pkmfe, "sweep", model, "--out", os.path.join(out, "sweep"), "-q", "--images", "svg")
    if r.returncode != 0:
        fail(f"sweep exited {r.returncode}: {r.stderr}")
    swept = json.load(open(os.path.join(out, "sweep", "schonflies_sweep_shift.json")))
    point = swept["points"][0]
    if point["position"] != [0.0, 0.0, -0.7] or not point["ok"]:
        fail(f"unexpected sweep point {point}")
    f = point["frequencies_hz"]
    if len(f) != 4 or len(solved) != 4:
        fail(f"expected 4 frequencies, got {f} and {solved}")
    for k, (a, b) in enumerate(zip(f, solved)):
        if abs(a - b) > 1e-9 * abs(b):
            fail(f"f{k + 1}: sweep {a} Hz, solve {b} Hz")

    high = os.path.join(here, "schonflies_sweep_shift_high.yaml")
    reason = "K - sigma M is not positive definite (sigma = 1e+06)"
    r = run(pkmfe, "solve", high, "-q")
    if r.returncode == 0 or reason not in r.stderr:
        fail(f"solve with a shift above f1: exit {r.returncode}, stderr {r.stderr!r}")
    r = run(pkmfe, "sweep", high, "--out", os.path.join(out, "sweep_high"), "-q", "--images",
            "svg")
    if r.returncode != 1 or reason not in r.stderr or "all 1 reachable poses failed" not in r.stderr:
        fail(f"sweep with a shift above f1: exit {r.returncode}, stderr {r.stderr!r}")
    print(f"ok: f = {f} Hz on both; the shift above f1 refused by both")


if __name__ == "__main__":
    main()
