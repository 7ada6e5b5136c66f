#!/usr/bin/env python3
"""No wrong answer with exit 0, no lost work, no file outside --out: pkmfe through the binary.

  check_reliability.py PKMFE EXAMPLES_DIR WORKDIR CASE

CASE is one of:
  names        a family file named "../../x" (and one with a line break) sweeps into --out only;
               solve --vtk and simulate with hostile load case / output names likewise
  no_success   a sweep whose every pose would fail (--modes beyond the dofs) exits 2 before any
               pose, with one "modal:" prefix at most; a grid without a reachable pose exits 2;
               the summary and the JSON count failures
  options      absurd option values (--modes 1e9, --threads 1e5, --t-end nan/inf, ...) exit 2
               at once, without reading or computing anything
  lock         two runs on one --out: the second fails at once with exit 2 naming the lock file
               and the first run's pid, the first run is not disturbed (also for solve)
  partial      a partial file with a changed digit, an inconsistent row and a torn row followed
               by a line end resumes (one warning with the count) to the reference result; a
               symlink to /dev/zero, a directory or an oversized file is refused at once
  temporaries  stale temporaries and a longer mode series of an earlier run are removed; a
               SIGTERM during simulate leaves no temporary
  schedule     the sweep CSV and JSON (without the timing summary) are byte-identical with
               --threads 1, --threads 2, and --max-poses + --resume
"""
import fcntl
import json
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


def run(args, expect_rc=None, timeout=300):
    t0 = time.time()
    p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    print("$", " ".join(args), "->", p.returncode, f"({time.time() - t0:.1f} s)")
    if p.stderr.strip():
        print(" ", p.stderr.strip().replace("\r", "\n  ")[-800:])
    if expect_rc is not None and p.returncode != expect_rc:
        fail(f"exit {p.returncode}, expected {expect_rc}\nstdout: {p.stdout}\nstderr: {p.stderr}")
    return p


def all_files(root):
    out = []
    for d, _, files in os.walk(root):
        out += [os.path.relpath(os.path.join(d, f), root) for f in files]
    return sorted(out)


def family_copy(examples, path, name=None, step=None):
    """examples/schonflies_sweep.yaml with another name and/or grid step."""
    with open(os.path.join(examples, "schonflies_sweep.yaml")) as f:
        text = f.read()
    if name is not None:
        text = re.sub(r"^name: .*$", "name: " + name, text, flags=re.M)
    if step is not None:
        text = text.replace("0.05]", f"{step}]")
    with open(path, "w") as f:
        f.write(text)
    return path


def case_names(pkmfe, examples, work):
    for i, name in enumerate(['"../../x"', '"a\\nb/../c"', '"/tmp/abs"', '".."']):
        root = os.path.join(work, f"n{i}")
        os.makedirs(root)
        model = family_copy(examples, os.path.join(root, "model.yaml"), name)
        out = os.path.join(root, "a", "b", "out")
        run([pkmfe, "-q", "sweep", model, "--out", out, "--max-poses", "3"], 130)
        run([pkmfe, "-q", "sweep", model, "--out", out, "--resume"], 0)
        outside = [f for f in all_files(root) if not f.startswith("a/b/out/") and f != "model.yaml"]
        if outside:
            fail(f"name {name}: files outside --out: {outside}")
        inside = all_files(out)
        bad = [f for f in inside if "\n" in f or "/" in f]
        if bad or not any(f.endswith(".csv") for f in inside):
            fail(f"name {name}: unexpected files {inside}")
        print(f"  {name}: {len(inside)} files, all in --out: {inside[:3]}...")
    if os.path.exists("/tmp/abs.csv") and os.path.getmtime("/tmp/abs.csv") > time.time() - 600:
        fail("/tmp/abs.csv written")
    # solve --vtk and simulate with hostile load case and output names: files inside --out.
    root = os.path.join(work, "solve")
    os.makedirs(root)
    with open(os.path.join(examples, "cantilever_step.yaml")) as f:
        text = f.read()
    text = text.replace("name: tip_load", 'name: "../../evil\\ncase"')
    text = text.replace("tip_load", '"../../evil\\ncase"')
    model = os.path.join(root, "model.yaml")
    with open(model, "w") as f:
        f.write(text)
    out = os.path.join(root, "a", "b", "out")
    run([pkmfe, "-q", "solve", model, "--out", out, "--vtk"], 0)
    run([pkmfe, "-q", "simulate", model, "--out", out + "2", "--t-end", "0.01", "--vtk"], 0)
    outside = [f for f in all_files(root) if not f.startswith("a/b/out") and f != "model.yaml"]
    if outside:
        fail(f"solve/simulate: files outside --out: {outside}")
    bad = [f for f in all_files(root) if "\n" in f]
    if bad:
        fail(f"file names with line breaks: {bad}")


def case_no_success(pkmfe, examples, work):
    family = os.path.join(examples, "schonflies_sweep.yaml")
    out = os.path.join(work, "m200")
    t0 = time.time()
    p = run([pkmfe, "sweep", family, "--out", out, "--modes", "200"], 2)
    if "--modes" not in p.stderr or "independent dofs" not in p.stderr:
        fail("the --modes error does not name the option and the dofs")
    if "modal: modal:" in p.stderr + p.stdout:
        fail("doubled 'modal:' prefix")
    if os.path.exists(out) and any(f.endswith(".partial.csv") for f in all_files(out)):
        fail("a partial file was written before the check")
    if time.time() - t0 > 20:
        fail("the modes check took too long (the sweep ran?)")
    # A grid entirely outside the workspace gives no answer: an input error, not exit 0.
    far = os.path.join(work, "far.yaml")
    with open(os.path.join(examples, "schonflies_sweep.yaml")) as f:
        text = f.read()
    with open(far, "w") as f:
        f.write(re.sub(r"z: \[[^]]*\]", "z: [5.0, 5.1, 0.05]", text))
    p = run([pkmfe, "-q", "sweep", far, "--out", os.path.join(work, "far")], 2)
    if "no pose of the grid is reachable" not in p.stderr:
        fail("an all-unreachable sweep not reported as such")
    # Every summary counts the failed poses.
    out = os.path.join(work, "ok")
    p = run([pkmfe, "sweep", family, "--out", out, "--threads", "1"], 0)
    if not re.search(r"\d+ failed", p.stdout):
        fail("stdout summary without the count of failed poses")
    with open(os.path.join(out, "schonflies_sweep.json")) as f:
        j = json.load(f)
    for key in ("computed", "reachable", "failed", "singular"):
        if key not in j:
            fail(f"sweep JSON without '{key}'")
    if j["failed"] != 0 or j["computed"] != 245:
        fail(f"JSON counts {j['computed']} computed, {j['failed']} failed")


def case_options(pkmfe, examples, work):
    family = os.path.join(examples, "schonflies_sweep.yaml")
    step = os.path.join(examples, "cantilever_step.yaml")
    canti = os.path.join(examples, "cantilever.yaml")
    out = os.path.join(work, "o")
    cases = [
        ["sweep", family, "--out", out, "--modes", "1000000000"],
        ["sweep", family, "--out", out, "--threads", "100000"],
        ["sweep", family, "--out", out, "--max-poses", "-1"],
        ["solve", canti, "--modes", "1000000000"],
        ["solve", canti, "--threads", "1000000"],
        ["simulate", step, "--t-end", "nan"],
        ["simulate", step, "--t-end", "inf"],
        ["simulate", step, "--dt-out", "nan"],
        ["simulate", step, "--dt-out", "1e-300"],
        ["simulate", step, "--modes", "1000000000", "--method", "modal"],
    ]
    for c in cases:
        t0 = time.time()
        p = run([pkmfe] + c, 2, timeout=60)
        if time.time() - t0 > 10:
            fail(f"{c}: took {time.time() - t0:.1f} s")
        if "Run with --help" not in p.stderr and "error" not in p.stderr:
            fail(f"{c}: no message")
    if os.path.exists(out) and all_files(out):
        fail(f"files written for refused options: {all_files(out)}")


def case_lock(pkmfe, examples, work):
    model = family_copy(examples, os.path.join(work, "dense.yaml"), step="0.01")
    out = os.path.join(work, "out")
    first = subprocess.Popen([pkmfe, "-q", "sweep", model, "--out", out, "--threads", "1"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    partial = os.path.join(out, "schonflies_sweep.partial.csv")
    for _ in range(600):
        if os.path.exists(partial) and os.path.getsize(partial) > 2000:
            break
        time.sleep(0.05)
    else:
        first.kill()
        fail("the first run wrote no partial file")
    t0 = time.time()
    p = run([pkmfe, "-q", "sweep", model, "--out", out, "--resume"], 2, timeout=60)
    if time.time() - t0 > 10:
        fail("the second run did not fail at once")
    lock = os.path.join(out, ".pkmfe.lock")
    if f"{lock}: in use by pid {first.pid}" not in p.stderr:
        fail(f"expected '{lock}: in use by pid {first.pid}' in stderr")
    run([pkmfe, "-q", "solve", os.path.join(examples, "cantilever.yaml"), "--out", out], 2)
    first.send_signal(signal.SIGINT)
    so, se = first.communicate(timeout=120)
    print("  first run:", first.returncode, se.strip()[-300:])
    if first.returncode != 130:
        fail(f"the first run exited {first.returncode}, expected 130")
    m = re.search(r"(\d+) of \d+ poses done", se)
    with open(partial) as f:
        rows = [l for l in f.read().split("\n") if l and l[0].isdigit()]
    if not m or int(m.group(1)) != len(rows):
        fail(f"the first run reports {m and m.group(1)} poses, the partial file has {len(rows)}")
    # The lock is released with the process: a next run on the same --out works.
    run([pkmfe, "-q", "sweep", model, "--out", out, "--resume", "--max-poses", "5"], 130)
    # A lock held by another process (here: this script) is refused for solve and simulate too.
    out2 = os.path.join(work, "held")
    os.makedirs(out2)
    with open(os.path.join(out2, ".pkmfe.lock"), "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        f.write(f"{os.getpid()}\n")
        f.flush()
        for cmd in (["solve", os.path.join(examples, "cantilever.yaml")],
                    ["simulate", os.path.join(examples, "cantilever_step.yaml"), "--t-end", "0.01"],
                    ["sweep", os.path.join(examples, "schonflies_sweep.yaml")]):
            p = run([pkmfe, "-q"] + cmd + ["--out", out2], 2)
            if f"in use by pid {os.getpid()}" not in p.stderr:
                fail(f"{cmd[0]}: the lock holder's pid not named")
    if [f for f in all_files(out2) if f != ".pkmfe.lock"]:
        fail(f"files written into a locked --out: {all_files(out2)}")


def data_rows(path):
    with open(path) as f:
        lines = f.read().split("\n")
    return [i for i, l in enumerate(lines) if l and l[0].isdigit()], lines


def case_partial(pkmfe, examples, work):
    family = os.path.join(examples, "schonflies_sweep.yaml")
    ref = os.path.join(work, "ref")
    run([pkmfe, "-q", "sweep", family, "--out", ref, "--threads", "1"], 0)
    out = os.path.join(work, "out")
    run([pkmfe, "-q", "sweep", family, "--out", out, "--max-poses", "40", "--threads", "1"], 130)
    partial = os.path.join(out, "schonflies_sweep.partial.csv")
    with open(partial) as f:
        head = f.read().split("index,")[0]
    for key in ("# pkmfe_version: ", "# parameters: ", "# input_sha256: "):
        if key not in head:
            fail(f"partial header without '{key}'")
    idx, lines = data_rows(partial)
    # 1. a changed digit in f1 of one row
    f = lines[idx[3]].split(",")
    f[8] = f[8][:-1] + ("1" if f[8][-1] != "1" else "2")
    lines[idx[3]] = ",".join(f)
    # 2. a row made inconsistent (unreachable, with its frequencies)
    f = lines[idx[5]].split(",")
    f[5] = "0"
    lines[idx[5]] = ",".join(f)
    # 3. a torn row followed by a line end (a write cut short, then another row after it)
    lines[idx[7]] = lines[idx[7]][: len(lines[idx[7]]) // 2]
    with open(partial, "w") as fh:
        fh.write("\n".join(lines))
    p = run([pkmfe, "sweep", family, "--out", out, "--resume", "--threads", "1"], 0)
    warnings = [l for l in p.stderr.splitlines() if "bad rows" in l]
    if len(warnings) != 1 or "3 bad rows" not in warnings[0]:
        fail(f"expected one warning line counting 3 bad rows, got {warnings}")
    for ext in (".csv", ".json"):
        a = open(os.path.join(ref, "schonflies_sweep" + ext)).read()
        b = open(os.path.join(out, "schonflies_sweep" + ext)).read()
        if ext == ".json":
            a, b = strip_timing(a), strip_timing(b)
        if a != b:
            fail(f"resumed {ext} differs from the reference")
    print("  3 bad rows recomputed; the final files equal the reference")
    # Not a regular file, or too large: refused at once, with a clear message.
    for what in ("devzero", "dir", "large", "fifo"):
        d = os.path.join(work, what)
        os.makedirs(d)
        path = os.path.join(d, "schonflies_sweep.partial.csv")
        if what == "devzero":
            os.symlink("/dev/zero", path)
        elif what == "dir":
            os.makedirs(path)
        elif what == "fifo":
            os.mkfifo(path)
        else:
            with open(path, "w") as fh:
                fh.write(head)
                fh.truncate(200 * 1024 * 1024)
        t0 = time.time()
        p = run([pkmfe, "-q", "sweep", family, "--out", d, "--resume"], 2, timeout=30)
        if time.time() - t0 > 10:
            fail(f"{what}: not refused at once")
        expect = "bytes, more than" if what == "large" else "not a regular file"
        if expect not in p.stderr:
            fail(f"{what}: expected '{expect}' in stderr")


def strip_timing(text):
    j = json.loads(text)
    j.pop("summary", None)
    return json.dumps(j, sort_keys=True)


def case_temporaries(pkmfe, examples, work):
    out = os.path.join(work, "out")
    os.makedirs(out)
    stale = [".results.json.tmp.Ab12Cd", ".mode_001.vtu.tmp.XyZ987", ".pkmfe-probe.q1w2e3"]
    for s in stale:
        open(os.path.join(out, s), "w").write("stale")
    open(os.path.join(out, "keep.tmp.txt"), "w").write("not ours")
    tripod = os.path.join(examples, "tripod_3rps.yaml")
    run([pkmfe, "-q", "solve", tripod, "--out", out, "--vtk", "--modes", "12"], 0)
    modes12 = sorted(f for f in os.listdir(out) if f.startswith("mode_"))
    run([pkmfe, "-q", "solve", tripod, "--out", out, "--vtk", "--modes", "4"], 0)
    left = [s for s in stale if os.path.exists(os.path.join(out, s))]
    if left:
        fail(f"stale temporaries not removed: {left}")
    if not os.path.exists(os.path.join(out, "keep.tmp.txt")):
        fail("a file not of pkmfe's temporary pattern was removed")
    modes = sorted(f for f in os.listdir(out) if f.startswith("mode_"))
    if len(modes12) != 12 or modes != [f"mode_{k:03d}.vtu" for k in range(1, 5)]:
        fail(f"mode files after 12 then 4 modes: {modes}")
    # SIGTERM while simulate writes: no temporary left behind.
    out = os.path.join(work, "sim")
    step = os.path.join(examples, "cantilever_step.yaml")
    for delay in (0.3, 0.6, 0.9, 1.2):
        shutil.rmtree(out, ignore_errors=True)
        p = subprocess.Popen([pkmfe, "-q", "simulate", step, "--out", out, "--vtk", "--dt-out",
                              "1e-4"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=120)
        tmp = [f for f in all_files(out)] if os.path.exists(out) else []
        tmp = [f for f in tmp if ".tmp." in f]
        print(f"  SIGTERM after {delay} s: exit {p.returncode}, temporaries {tmp}")
        if tmp:
            fail(f"temporaries left after SIGTERM: {tmp}")


def case_schedule(pkmfe, examples, work):
    family = os.path.join(examples, "schonflies_sweep.yaml")
    runs = {}
    for name, args in (("t1", ["--threads", "1"]), ("t2", ["--threads", "2"]),
                       ("t2b", ["--threads", "2"])):
        out = os.path.join(work, name)
        run([pkmfe, "-q", "sweep", family, "--out", out] + args, 0)
        runs[name] = out
    out = os.path.join(work, "resumed")
    run([pkmfe, "-q", "sweep", family, "--out", out, "--threads", "2", "--max-poses", "37"], 130)
    run([pkmfe, "-q", "sweep", family, "--out", out, "--threads", "1", "--max-poses", "101",
         "--resume"], 130)
    run([pkmfe, "-q", "sweep", family, "--out", out, "--threads", "2", "--resume"], 0)
    runs["resumed"] = out
    ref = runs["t1"]
    for name, d in runs.items():
        for ext in (".csv", ".json"):
            a = open(os.path.join(ref, "schonflies_sweep" + ext)).read()
            b = open(os.path.join(d, "schonflies_sweep" + ext)).read()
            if ext == ".json":
                a, b = strip_timing(a), strip_timing(b)
            if a != b:
                fail(f"{name}{ext} differs from t1{ext}")
    print(f"  {', '.join(runs)}: CSV and JSON byte-identical")


def main():
    pkmfe, examples, work, case = sys.argv[1:5]
    work = os.path.abspath(work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    globals()["case_" + case](os.path.abspath(pkmfe), os.path.abspath(examples), work)
    print("PASS")


if __name__ == "__main__":
    main()
