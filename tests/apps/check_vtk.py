#!/usr/bin/env python3
"""Solves a model with --vtk, parses the .pvd and .vtu files back with an XML parser
(xml.etree) and compares them with results.json and the model file: point count and
coordinates, cell connectivity and types, and the displacement/rotation point data of every
mode and static load case.

usage: check_vtk.py PKMFE MODEL.yaml OUTDIR
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def model_nodes(path):
    """User nodes 'name: [x, y, z]' of the nodes: section (the examples' style)."""
    nodes, inside = {}, False
    for line in open(path, encoding="utf-8"):
        if re.match(r"^\S", line):
            inside = line.startswith("nodes:")
            continue
        m = re.match(r"^\s+([\w.-]+):\s*\[([^\]]+)\]", line)
        if inside and m:
            nodes[m.group(1)] = [float(v) for v in m.group(2).split(",")]
    return nodes


def array(piece, section, name):
    for da in piece.find(section).findall("DataArray"):
        if da.get("Name") == name or (name is None and da.get("Name") is None):
            return da
    fail(f"no DataArray {name} in {section}")


def numbers(da, conv=float):
    return [conv(v) for v in da.text.split()]


def close(a, b, scale):
    return abs(a - b) <= 1e-7 * scale + 1e-300


def check_vtu(path, res, node_names, body_names, values, label):
    root = ET.parse(path).getroot()
    if root.get("type") != "UnstructuredGrid":
        fail(f"{path}: not an UnstructuredGrid")
    piece = root.find("UnstructuredGrid/Piece")
    nn, nb = len(node_names), len(body_names)
    npts, ncells = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
    if npts != nn + nb:
        fail(f"{path}: {npts} points, expected {nn} nodes + {nb} bodies")
    pts = numbers(array(piece, "Points", None))
    if len(pts) != 3 * npts:
        fail(f"{path}: {len(pts)} coordinates")
    conn = numbers(array(piece, "Cells", "connectivity"), int)
    offsets = numbers(array(piece, "Cells", "offsets"), int)
    types = numbers(array(piece, "Cells", "types"), int)
    parts = numbers(array(piece, "CellData", "part"), int)
    if not (len(offsets) == len(types) == len(parts) == ncells):
        fail(f"{path}: cell arrays disagree with NumberOfCells")
    if offsets[-1] != len(conn) or any(b <= a for a, b in zip([0] + offsets, offsets)):
        fail(f"{path}: bad offsets")
    beams = res["model"]["beam_elements"]
    if parts.count(0) != beams or parts.count(1) != nb:
        fail(f"{path}: {parts.count(0)} beam cells / {parts.count(1)} body vertices")
    cells = [conn[(offsets[i - 1] if i else 0):offsets[i]] for i in range(ncells)]
    # Union-find over the beam lines: one connected piece per user beam (members are joined
    # only by joints and bodies, which are not beam cells).
    parent = list(range(npts))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    beam_points = set()
    for c, t, p in zip(cells, types, parts):
        if p == 0:
            if t != 3 or len(c) != 2 or c[0] == c[1] or max(c) >= nn:
                fail(f"{path}: bad beam cell {c}")
            beam_points.update(c)
            parent[find(c[0])] = find(c[1])
        elif p == 1:
            if t != 1 or len(c) != 1 or not nn <= c[0] < nn + nb:
                fail(f"{path}: bad body vertex {c}")
        else:
            if t != 3 or len(c) != 2 or not (nn <= c[0] < nn + nb and c[1] < nn):
                fail(f"{path}: bad body link {c}")
    pieces = len({find(i) for i in beam_points})
    if pieces != res["model"]["beams"]:
        fail(f"{path}: beam cells form {pieces} pieces, expected {res['model']['beams']}")
    # Point data against results.json.
    disp = numbers(array(piece, "PointData", "displacement"))
    rot = numbers(array(piece, "PointData", "rotation"))
    scale = max([abs(v) for vv in values.values() for v in vv] + [1e-300])
    for i, name in enumerate(node_names + body_names):
        ref = values[name]
        got = disp[3 * i:3 * i + 3] + rot[3 * i:3 * i + 3]
        if not all(close(a, b, scale) for a, b in zip(got, ref)):
            fail(f"{path}: {label} {name}: vtu {got} vs json {ref}")
    return pts


def main():
    pkmfe, model, out = sys.argv[1:4]
    r = subprocess.run([pkmfe, "solve", model, "--out", out, "--vtk", "--mode-shapes", "-q"])
    if r.returncode != 0:
        fail(f"pkmfe exited {r.returncode}")
    res = json.load(open(os.path.join(out, "results.json")))
    modes = res["modal"]["modes"]
    freqs = res["modal"]["frequencies_hz"]
    node_names = list(modes[0]["displacements"].keys())   # model order
    body_names = list(modes[0]["bodies"].keys())
    if len(node_names) != res["model"]["nodes"]:
        fail("results.json mode shape misses nodes")

    pvd = ET.parse(os.path.join(out, "modes.pvd")).getroot()
    sets = pvd.findall("Collection/DataSet")
    if pvd.get("type") != "Collection" or len(sets) != len(freqs):
        fail(f"modes.pvd lists {len(sets)} data sets for {len(freqs)} modes")
    coords = None
    for k, ds in enumerate(sets):
        if not math.isclose(float(ds.get("timestep")), freqs[k], rel_tol=1e-8):
            fail(f"modes.pvd: timestep {ds.get('timestep')} != f{k + 1} = {freqs[k]}")
        values = dict(modes[k]["displacements"])
        values.update(modes[k]["bodies"])
        coords = check_vtu(os.path.join(out, ds.get("file")), res, node_names, body_names,
                           values, f"mode {k + 1}")
    # Coordinates of the user nodes, as written in the model file.
    for name, x in model_nodes(model).items():
        i = node_names.index(name)
        if not all(math.isclose(a, b, abs_tol=1e-9) for a, b in zip(coords[3 * i:3 * i + 3], x)):
            fail(f"point of node {name}: {coords[3 * i:3 * i + 3]} vs {x}")

    spvd = ET.parse(os.path.join(out, "static.pvd")).getroot()
    ssets = spvd.findall("Collection/DataSet")
    cases = list(res["static"].keys())
    if len(ssets) != len(cases):
        fail("static.pvd does not list every load case")
    for ds, case in zip(ssets, cases):
        values = dict(res["static"][case]["displacements"])
        values.update(res["static"][case]["bodies"])
        check_vtu(os.path.join(out, ds.get("file")), res, node_names, body_names, values,
                  f"static {case}")
    print(f"OK: {len(sets)} modes and {len(ssets)} static cases, {len(node_names)} nodes, "
          f"{len(body_names)} bodies")


if __name__ == "__main__":
    main()
