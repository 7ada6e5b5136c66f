#!/usr/bin/env python3
"""What pkmfe solve writes when one analysis fails after another succeeded.

  check_outcomes.py PKMFE OUTCOMES_DIR WORKDIR CASE

CASE is one of:
  modal_fails  a cantilever whose modal shift lies above its lowest eigenvalue: exit 1, the
               error on stderr, results.json holds the static case and the Cartesian stiffness
               (their analytic values) and "modal": {"status": "not_positive_definite",
               "message": ...}; the CSV of the static case is written
"""
import json
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def case_modal_fails(pkmfe, outcomes, work):
    out = os.path.join(work, "modal_fails")
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.run([pkmfe, "solve", os.path.join(outcomes, "modal_fails.yaml"), "--out", out],
                       capture_output=True, text=True, timeout=120)
    print(p.stdout, p.stderr)
    if p.returncode != 1:
        fail(f"exit {p.returncode}, expected 1")
    if "pkmfe: error: " not in p.stderr or "modal analysis: K - sigma M is not positive" not in p.stderr:
        fail("the modal failure is not on stderr")
    with open(os.path.join(out, "results.json")) as f:
        r = json.load(f)
    modal = r.get("modal")
    if modal != {"status": "not_positive_definite", "message": modal and modal.get("message")}:
        fail(f"modal entry: {modal}")
    if "sigma = 10000" not in modal["message"]:
        fail("the message does not give the shift")
    # w = F L^3 / (3 E I) = 10 / (3 * 210e9 * 8.3333e-10) = 1.90476e-2 m; K_zz = 12 E I / L^3.
    w = r["static"]["tip_load"]["displacements"]["tip"][2]
    if abs(w + 10.0 / (3 * 210e9 * 1e-8 / 12)) > 1e-6:
        fail(f"tip deflection {w}")
    kzz = r["cartesian_stiffness"]["K"][2][2]
    if abs(kzz - 12 * 210e9 * 1e-8 / 12) > 1e-6 * kzz:
        fail(f"K_zz {kzz}")
    if not os.path.exists(os.path.join(out, "displacements.csv")):
        fail("displacements.csv not written")
    print("ok")


def main():
    pkmfe, outcomes, work, case = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    {"modal_fails": case_modal_fails}[case](pkmfe, outcomes, work)


if __name__ == "__main__":
    main()
