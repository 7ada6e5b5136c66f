#!/usr/bin/env python3
"""Runs `pkmfe simulate MODEL --out OUT --vtk` and checks what it wrote against itself and
against the physics of the two cantilever examples:

- results.json "transient": time_s from 0 to t_end by dt_out; per output a [6 values] row per
  time, for displacements and velocities; kinetic and strain energy per time; method, stats;
- transient.csv (parsed with the csv module): the same numbers as results.json (both written
  with 17 significant digits);
- transient_<name>.svg: well-formed XML with three polylines (ux, uy, uz) and a legend (and
  transient_<name>.png, when the build writes it, a PNG file);
- transient.pvd: well-formed, its time steps increasing, every .vtu it names exists and parses;
- cantilever_step (10 N step, 2 % damping): starts at rest at 0, the tip's peak deflection is
  close to twice the static w = F L^3 / (3 E I) (1.7 .. 2.0 times, damping and the higher modes
  take a little), never beyond 2.05 times;
- cantilever_release (from the static deflection, undamped): the tip starts at w, at rest,
  with strain energy F |w| / 2; it swings to about -w; the total energy stays constant.

usage: check_transient.py PKMFE MODEL.yaml OUTDIR
"""
import csv
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

W_STATIC = 10.0 * 1.0**3 / (3 * 210e9 * 0.01**4 / 12)  # F L^3 / (3 E I), m


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def close(a, b, tol):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def main():
    pkmfe, model, out = sys.argv[1:4]
    r = subprocess.run([pkmfe, "simulate", model, "--out", out, "--vtk", "-q"])
    if r.returncode != 0:
        fail(f"pkmfe exited {r.returncode}")
    res = json.load(open(os.path.join(out, "results.json")))
    if "transient" not in res or "meta" not in res or "model" not in res:
        fail(f"results.json keys: {list(res)}")
    tr = res["transient"]
    for key in ["time_s", "displacements", "velocities", "energy", "method", "stats"]:
        if key not in tr:
            fail(f"transient.{key} missing")
    for key in ["kinetic", "strain"]:
        if key not in tr["energy"]:
            fail(f"transient.energy.{key} missing")
    if "transient" not in res["meta"]["timings_s"]:
        fail("meta.timings_s.transient missing")
    t = tr["time_s"]
    n = round(tr["t_end"] / tr["dt_out"]) + 1
    if len(t) != n or t[0] != 0.0 or not close(t[-1], tr["t_end"], 1e-12):
        fail(f"time_s: {len(t)} times from {t[0]} to {t[-1]}, expected {n} to {tr['t_end']}")
    if any(b <= a for a, b in zip(t, t[1:])):
        fail("time_s not increasing")
    names = list(tr["displacements"])
    if not names or list(tr["velocities"]) != names:
        fail(f"outputs: {names} / {list(tr['velocities'])}")
    for name in names:
        for key in ["displacements", "velocities"]:
            rows = tr[key][name]
            if len(rows) != n or any(len(row) != 6 for row in rows):
                fail(f"{key}.{name}: expected {n} rows of 6 values")
    for key in ["kinetic", "strain"]:
        if len(tr["energy"][key]) != n:
            fail(f"energy.{key}: {len(tr['energy'][key])} values, expected {n}")

    # CSV: header and the same numbers.
    rows = list(csv.reader(open(os.path.join(out, "transient.csv"), newline="")))
    header = ["t"] + [f"{nm}_{c}" for nm in names for c in ["ux", "uy", "uz", "rx", "ry", "rz"]]
    header += ["kinetic", "strain"]
    if rows[0] != header:
        fail(f"transient.csv header {rows[0]}")
    if len(rows) != n + 1:
        fail(f"transient.csv: {len(rows) - 1} rows, expected {n}")
    for i in [0, n // 2, n - 1]:
        row = [float(v) for v in rows[i + 1]]
        want = [t[i]] + [v for nm in names for v in tr["displacements"][nm][i]]
        want += [tr["energy"]["kinetic"][i], tr["energy"]["strain"][i]]
        if row != want:
            fail(f"transient.csv row {i} differs from results.json")

    # SVG plots.
    for name in names:
        path = os.path.join(out, f"transient_{name.replace('.', '_')}.svg")
        root = ET.parse(path).getroot()
        ns = "{http://www.w3.org/2000/svg}"
        lines = root.findall(f".//{ns}polyline")
        if [p.get("class") for p in lines] != ["ux", "uy", "uz"]:
            fail(f"{path}: polylines {[p.get('class') for p in lines]}")
        texts = [e.text for e in root.iter(f"{ns}text")]
        for label in ["t (s)", "displacement (m)", "ux", "uy", "uz"]:
            if label not in texts:
                fail(f"{path}: no text '{label}'")
        png = path[:-4] + ".png"  # written beside each SVG (io/output/png.hpp)
        if os.path.exists(png) and open(png, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
            fail(f"{png}: not a PNG file")

    # VTK time series.
    pvd = ET.parse(os.path.join(out, "transient.pvd")).getroot()
    sets = pvd.findall(".//DataSet")
    if len(sets) < 2:
        fail(f"transient.pvd: {len(sets)} data sets")
    steps = [float(d.get("timestep")) for d in sets]
    if any(b <= a for a, b in zip(steps, steps[1:])) or steps[0] != 0.0:
        fail(f"transient.pvd: time steps {steps[:5]}...")
    for d in sets:
        vtu = ET.parse(os.path.join(out, d.get("file"))).getroot()
        if vtu.find(".//Piece") is None:
            fail(f"{d.get('file')}: no Piece")

    # Physics.
    tip = tr["displacements"]["tip"]
    uz = [row[2] for row in tip]
    name = os.path.basename(model)
    if name == "cantilever_step.yaml":
        if uz[0] != 0.0 or tr["velocities"]["tip"][0][2] != 0.0:
            fail(f"step: not at rest at t = 0: {uz[0]}")
        peak = -min(uz)
        if not 1.7 * W_STATIC < peak < 2.05 * W_STATIC:
            fail(f"step: peak {peak} m, expected about 2 w = {2 * W_STATIC} m")
        print(f"step: peak tip deflection {peak:.5g} m = {peak / W_STATIC:.4f} x static")
    elif name == "cantilever_release.yaml":
        # Modal superposition represents the initial shape by its first `modes` modes: with 20
        # modes of the cantilever that is within 1e-4 of the static deflection (IDA: exact).
        tol = 1e-4 if tr["method"] == "modal" else 1e-8
        if not close(uz[0], -W_STATIC, tol):
            fail(f"release: tip starts at {uz[0]}, expected {-W_STATIC}")
        if abs(tr["velocities"]["tip"][0][2]) > 1e-12:
            fail("release: not at rest at t = 0")
        e0 = 0.5 * 10.0 * W_STATIC
        if not close(tr["energy"]["strain"][0], e0, 2 * tol):
            fail(f"release: strain energy {tr['energy']['strain'][0]} J, expected {e0} J")
        total = [k + s for k, s in zip(tr["energy"]["kinetic"], tr["energy"]["strain"])]
        drift = max(abs(e - e0) for e in total) / e0
        if drift > 1e-3:
            fail(f"release: total energy drifts by {drift:.3g} (undamped, unloaded)")
        if not 0.9 * W_STATIC < max(uz) < 1.05 * W_STATIC:
            fail(f"release: the tip swings to {max(uz)}, expected about {W_STATIC}")
        print(f"release: energy drift {drift:.3g}, swing to {max(uz) / W_STATIC:.4f} w")
    print(f"OK: {len(names)} outputs, {n} times, {len(sets)} VTK frames")


if __name__ == "__main__":
    main()
