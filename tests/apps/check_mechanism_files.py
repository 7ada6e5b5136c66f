#!/usr/bin/env python3
"""Mechanism files through the binary, against the built-in family they rewrite:

- `pkmfe sweep examples/mechanism_delta.yaml` and `pkmfe sweep examples/delta.yaml` (the same
  grid, the same --set actuator_stiffness): the CSV (header, one row per pose), the JSON
  (omega_1 = the mean f1 over the reachable cells, recomputed; omega_k; meta.parameters with the
  --set value and the written configuration's arm angle q0 equal to the Delta's closed form) and
  the f1 and 1/kappa maps (SVG and PNG per z-slice) are written, and every pose's frequencies
  and kmin equal the family's (the two are the same model at every pose: 1e-9);
- `pkmfe simulate examples/mechanism_delta_move.yaml` and the family file with the same move and
  settings: the same times and path, the deviation the same within the integrator's tolerance,
  meta.parameters in results.json;
- `pkmfe simulate` of a frozen transient of a parametric file with --set: meta.parameters.

usage: check_mechanism_files.py PKMFE EXAMPLES_DIR OUT_DIR
"""
import csv
import json
import math
import os
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(pkmfe, *args):
    r = subprocess.run([pkmfe, *args], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"pkmfe {' '.join(args)} exited {r.returncode}: {r.stderr[-2000:]}")
    return r


def close(a, b, tol):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def delta_q0(R=0.20, r=0.05, L=0.35, l=0.80, z=-0.80):
    """The Delta's closed-form arm angle below the horizontal at the platform (0, 0, z)."""
    X, Z = r - R, z
    rho = math.hypot(X, Z)
    return -math.atan2(Z, X) - math.acos((L * L + rho * rho - l * l) / (2 * L * rho))


def check_sweep(pkmfe, examples, out):
    mech_dir, fam_dir = os.path.join(out, "sweep_mechanism"), os.path.join(out, "sweep_family")
    k = "actuator_stiffness=1.5e5"
    r = run(pkmfe, "sweep", os.path.join(examples, "mechanism_delta.yaml"), "--out", mech_dir,
            "--threads", "2", "--set", k)
    if "75 poses (75 reachable, 0 singular, 0 failed)" not in r.stdout or "Omega_1" not in r.stdout:
        fail(f"sweep summary: {r.stdout}")
    run(pkmfe, "sweep", os.path.join(examples, "delta.yaml"), "--out", fam_dir, "--threads", "2",
        "--set", k, "-q")
    stem = "delta-mechanism"
    with open(os.path.join(mech_dir, stem + ".csv"), newline="") as f:
        rows = list(csv.reader(f))
    if rows[0][:8] != ["index", "x", "y", "z", "rot_z", "reachable", "singular", "f1"]:
        fail(f"CSV header {rows[0]}")
    if len(rows) != 76:
        fail(f"CSV has {len(rows) - 1} rows, expected 75")
    for name in ["_z0", "_z1", "_z2", "_dexterity_z0", "_dexterity_z1", "_dexterity_z2"]:
        for ext in (".svg", ".png"):
            path = os.path.join(mech_dir, stem + name + ext)
            if not os.path.isfile(path) or os.path.getsize(path) == 0:
                fail(f"missing map {path}")
    a = json.load(open(os.path.join(mech_dir, stem + ".json")))
    b = json.load(open(os.path.join(fam_dir, "delta.json")))
    f1 = [p["frequencies_hz"][0] for p in a["points"] if p["reachable"] and p["ok"]]
    if len(f1) != 75 or not close(a["omega_1"], sum(f1) / len(f1), 1e-12):
        fail(f"omega_1 {a['omega_1']} is not the mean f1 {sum(f1) / max(len(f1), 1)}")
    if not (a["omega_k"] and a["omega_k"] > 0):
        fail(f"omega_k {a['omega_k']}")
    for key in ("omega_1", "omega_k"):
        if not close(a[key], b[key], 1e-9):
            fail(f"{key}: mechanism {a[key]}, family {b[key]}")
    for p, q in zip(a["points"], b["points"]):
        if p["position"] != q["position"]:
            fail(f"grid differs: {p['position']} {q['position']}")
        for x, y in zip(p["frequencies_hz"], q["frequencies_hz"]):
            if not close(x, y, 1e-9):
                fail(f"f at {p['position']}: mechanism {x}, family {y}")
        if not close(p["kmin"], q["kmin"], 1e-9):
            fail(f"kmin at {p['position']}: mechanism {p['kmin']}, family {q['kmin']}")
    mp = a["meta"]["parameters"]
    if mp.get("actuator_stiffness") != 1.5e5 or b["meta"]["parameters"].get(
            "actuator_stiffness") != 1.5e5:
        fail(f"--set not in meta.parameters: {mp} / {b['meta']['parameters']}")
    if not close(mp["q0"], delta_q0(), 1e-12) or mp["forearm_length"] != 0.8:
        fail(f"meta.parameters q0 {mp['q0']} (closed form {delta_q0()})")


def family_move(path, examples):
    """The family file with the trajectory and transient settings of mechanism_delta_move.yaml."""
    text = open(os.path.join(examples, "mechanism_delta_move.yaml")).read()
    tail = text[text.index("analysis:\n"):text.index("mechanism:\n")]
    move = text[text.index("pose: {position"):]
    with open(path, "w") as f:
        f.write("pkmfe: 1\nname: delta-move\nfamily: delta\n"
                "parameters: {arm_elements: 3, rod_elements: 2}\n" + tail + move)


def check_trajectory(pkmfe, examples, out):
    mech_dir, fam_dir = os.path.join(out, "move_mechanism"), os.path.join(out, "move_family")
    r = run(pkmfe, "simulate", os.path.join(examples, "mechanism_delta_move.yaml"), "--out",
            mech_dir)
    for needle in ["trajectory (ida", "peak deviation", "residual amplitude"]:
        if needle not in r.stdout:
            fail(f"simulate stdout lacks '{needle}': {r.stdout}")
    os.makedirs(fam_dir, exist_ok=True)
    fam_file = os.path.join(fam_dir, "delta_move.yaml")
    family_move(fam_file, examples)
    run(pkmfe, "simulate", fam_file, "--out", fam_dir, "-q")
    a = json.load(open(os.path.join(mech_dir, "results.json")))
    b = json.load(open(os.path.join(fam_dir, "results.json")))
    ta, tb = a["trajectory"], b["trajectory"]
    if ta["time_s"] != tb["time_s"]:
        fail("time_s differs from the family's")
    if max(abs(x - y) for p, q in zip(ta["path"], tb["path"]) for x, y in zip(p, q)) > 1e-12:
        fail("path differs from the family's")
    peak = tb["summary"]["peak_deviation_m"]
    worst = max(abs(x - y) for p, q in zip(ta["deviation"], tb["deviation"]) for x, y in
                zip(p[:3], q[:3]))
    # Same model, the unknowns in another order: the adaptive integrator (rtol 1e-6) takes other
    # steps, so the histories agree to its tolerance, not to round-off.
    if not (peak > 0 and worst <= 2e-4 * peak):
        fail(f"deviation differs from the family's by {worst} m (peak {peak} m)")
    for k in ("move_end_s", "updates"):
        if ta["summary"][k] != tb["summary"][k]:
            fail(f"summary {k}: {ta['summary'][k]} vs {tb['summary'][k]}")
    if not close(ta["summary"]["peak_deviation_m"], peak, 2e-4):
        fail(f"peak deviation {ta['summary']['peak_deviation_m']} vs {peak}")
    # The static deflection under gravity at the end pose: no integrator, the same model.
    sa, sb = ta["summary"]["end_static_m"], tb["summary"]["end_static_m"]
    size = math.sqrt(sum(x * x for x in sb))
    if not (size > 0 and max(abs(x - y) for x, y in zip(sa, sb)) <= 1e-9 * size):
        fail(f"static deflection at the end pose: mechanism {sa}, family {sb}")
    mp = a["meta"]["parameters"]
    if not close(mp.get("q0", 0.0), delta_q0(), 1e-12) or mp.get("arm_elements") != 3:
        fail(f"simulate meta.parameters: {mp}")


def check_transient_parameters(pkmfe, examples, out):
    text = open(os.path.join(examples, "param_cantilever.yaml")).read()
    text = text.replace("  modal: {modes: 6}\n  cartesian_stiffness: {node: tip}\n",
                        "  transient:\n    t_end: 0.02\n    dt_out: 1.0e-3\n"
                        "    loads: [{load: tip_load, history: step}]\n")
    if "transient:" not in text:
        fail("could not add a transient block to param_cantilever.yaml")
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "param_step.yaml")
    with open(path, "w") as f:
        f.write(text)
    run(pkmfe, "simulate", path, "--out", os.path.join(out, "param_step"), "--set", "F=20", "-q")
    res = json.load(open(os.path.join(out, "param_step", "results.json")))
    mp = res["meta"]["parameters"]
    if "transient" not in res or mp.get("F") != 20 or mp.get("L") != 1 or mp.get("n") != 20:
        fail(f"transient results.json meta.parameters: {mp}")


def main():
    pkmfe, examples, out = sys.argv[1:4]
    check_sweep(pkmfe, examples, out)
    check_trajectory(pkmfe, examples, out)
    check_transient_parameters(pkmfe, examples, out)
    print("OK: mechanism files sweep and simulate as their family does; meta.parameters recorded")


if __name__ == "__main__":
    main()
