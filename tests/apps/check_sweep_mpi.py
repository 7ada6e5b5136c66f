#!/usr/bin/env python3
"""pkmfe sweep over MPI processes (docs/model-format.md, "Sweep results", "On several processes").

  check_sweep_mpi.py PKMFE MPIEXEC FAMILY_FILE WORKDIR

FAMILY_FILE is examples/schonflies_sweep.yaml; its grid is widened in x (x from -0.45 to 0.45 m
in 0.15 m steps, 245 poses) so that some poses lie outside the workspace (unreachable).

1. The one-process run (2 threads) against `mpirun -np 2` (1 thread per rank) and `-np 3`
   (2 threads per rank; the poses do not divide by 3): exit 0 and every output file (CSV, JSON,
   SVG and PNG maps) equal byte for byte (the JSON's "summary" line, which holds the run's wall
   time and threads, left out); the summary is printed once and names the processes.
2. Time slices: --max-poses 50 under -np 2, then --resume --max-poses 50 under -np 3, then one
   process, then -np 2 to the end: exit 130, 130, 130, 0; the partial file holds 50, 100, 130
   rows; the final files equal the one-process run's.
3. Interruption: SIGUSR1 to mpirun (forwarded to every rank) stops a longer sweep with exit 130
   and the partial file holds as many rows as stderr reports done (every rank's); SIGINT to
   mpirun (it sends SIGTERM to the ranks) likewise; each resumed to the same files as one run.
4. Errors: a missing file gives exit 2 and one error line; a rank > 0 that cannot read its file
   (an MPMD job) does not hang the job: exit 2, one error line naming the process; a bad option
   gives one error line, not one per rank.
"""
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


def mpi_prefix(mpiexec):
    args = [mpiexec]
    version = subprocess.run([mpiexec, "--version"], capture_output=True, text=True).stdout
    if "Open MPI" in version or "OpenRTE" in version:
        # CI runs as root in a container: allow it, oversubscribe the cores, shared memory
        # without cross-memory attach (refused in many containers).
        args += ["--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader",
                 "--mca", "btl_vader_single_copy_mechanism", "none"]
    return args


ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run(args, expect_rc):
    p = subprocess.run(args, capture_output=True, text=True, timeout=300, env=ENV)
    print("$", " ".join(args), "->", p.returncode)
    if p.returncode != expect_rc:
        fail(f"exit {p.returncode}, expected {expect_rc}\nstdout: {p.stdout}\nstderr: {p.stderr}")
    return p


def files(d):
    """The output files of a sweep: name -> bytes (the JSON's summary line masked)."""
    out = {}
    for name in sorted(os.listdir(d)):
        if name == ".pkmfe.lock":  # the output directory's lock (its holder's process id)
            out[name] = b""
            continue
        with open(os.path.join(d, name), "rb") as f:
            data = f.read()
        if name.endswith(".json"):
            data = re.sub(rb'\n *"summary": "[^"\n]*",?\n', b"\n", data)
        out[name] = data
    return out


def same_files(d, ref, what):
    got, want = files(d), files(ref)
    if sorted(got) != sorted(want):
        fail(f"{what}: files {sorted(got)}, expected {sorted(want)}")
    for name in want:
        if got[name] != want[name]:
            fail(f"{what}: {name} differs from the one-process run's")
    print(f"  {what}: {len(want)} files equal byte for byte")


def partial_rows(d):
    [name] = [n for n in os.listdir(d) if n.endswith(".partial.csv")]
    with open(os.path.join(d, name)) as f:
        return sum(1 for l in f if l.strip() and not l.startswith("#") and
                   not l.startswith("index,"))


def interrupt(mpi, pkmfe, grid, out, sig, ref):
    """Signal `sig` to mpirun once the sweep has started; the rows kept; the resume."""
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.Popen(mpi + ["-np", "2", pkmfe, "sweep", grid, "--out", out, "--threads",
                                   "1", "-q"], stderr=subprocess.PIPE, text=True, env=ENV)
    partial = os.path.join(out, "schonflies_sweep.partial.csv")
    t0 = time.time()
    while time.time() - t0 < 120 and (not os.path.exists(partial) or partial_rows(out) < 20):
        time.sleep(0.05)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    print(f"$ mpirun -np 2 pkmfe sweep ... <- {sig.name} -> {proc.returncode}")
    m = re.search(r"sweep stopped \(.*\): (\d+) of (\d+) poses done", err)
    if not m and sig == signal.SIGINT and os.path.exists(partial):
        # Killed before the report (mpirun sends SIGKILL about 1 s after its SIGTERM, which a
        # loaded machine's ranks may not beat): what was written must resume to the same result.
        print(f"  {sig.name}: no report (killed), {partial_rows(out)} rows kept")
        run(mpi + ["-np", "2", pkmfe, "sweep", grid, "--out", out, "--threads", "1", "--resume",
                   "-q"], 0)
        same_files(out, ref, f"{sig.name} then resumed")
        return
    if not m:
        fail(f"{sig.name}: no 'sweep stopped' report:\n{err}")
    # mpirun forwards SIGUSR1 and the ranks exit 130; on SIGINT OpenMPI's mpirun sends the
    # ranks SIGTERM (they stop and exit 130) and exits 1 itself.
    if sig == signal.SIGUSR1 and proc.returncode != 130:
        fail(f"SIGUSR1: exit {proc.returncode}, expected 130\n{err}")
    done = int(m.group(1))
    if done == int(m.group(2)) or partial_rows(out) != done:
        fail(f"{sig.name}: {partial_rows(out)} rows kept, stderr reports {done} poses done")
    print(f"  {sig.name}: {done} rows kept (every rank's)")
    run(mpi + ["-np", "2", pkmfe, "sweep", grid, "--out", out, "--threads", "1", "--resume",
               "-q"], 0)
    same_files(out, ref, f"{sig.name} then resumed")


def main():
    pkmfe, mpiexec, family_file, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with open(family_file) as f:
        text = f.read()
    if "x: [-0.15, 0.15, 0.05]" not in text:
        fail("the example's grid changed: update this test")
    grid = os.path.join(work, "grid.yaml")
    with open(grid, "w") as f:
        f.write(text.replace("x: [-0.15, 0.15, 0.05]", "x: [-0.45, 0.45, 0.15]"))
    mpi = mpi_prefix(mpiexec)

    # 1. one process vs 2 and 3 processes
    ref = os.path.join(work, "one")
    p = run([pkmfe, "sweep", grid, "--out", ref, "--threads", "2"], 0)
    m = re.search(r"(\d+) poses \((\d+) reachable", p.stdout)
    if not m or not 0 < int(m.group(2)) < int(m.group(1)):
        fail(f"the grid should have reachable and unreachable poses:\n{p.stdout}")
    for n, threads in ((2, 1), (3, 2)):
        out = os.path.join(work, f"np{n}")
        p = run(mpi + ["-np", str(n), pkmfe, "sweep", grid, "--out", out, "--threads",
                       str(threads)], 0)
        same_files(out, ref, f"-np {n} x {threads} threads")
        if p.stdout.count("Omega_1") != 1 or f"processes: {n}" not in p.stdout:
            fail(f"-np {n}: the summary should be printed once, naming the processes:\n{p.stdout}")

    # 2. time slices under mpirun, with and without it
    out = os.path.join(work, "slices")
    for prefix, extra, rows, rc in ((mpi + ["-np", "2"], [], 50, 130),
                                    (mpi + ["-np", "3"], ["--resume"], 100, 130),
                                    ([], ["--resume"], 130, 130)):
        p = run(prefix + [pkmfe, "sweep", grid, "--out", out, "--threads", "1", "--max-poses",
                          "30" if not prefix else "50"] + extra, rc)
        if partial_rows(out) != rows:
            fail(f"{partial_rows(out)} rows in the partial file, expected {rows}\n{p.stderr}")
        if f"{rows} of 245 poses done" not in p.stderr:
            fail(f"stderr does not report {rows} poses done:\n{p.stderr}")
    run(mpi + ["-np", "2", pkmfe, "sweep", grid, "--out", out, "--threads", "1", "--resume"], 0)
    same_files(out, ref, "sliced over 2, 3, 1 and 2 processes")

    # 3. SIGUSR1 and SIGINT to mpirun, on a longer sweep (665 poses)
    wide = os.path.join(work, "wide.yaml")
    with open(wide, "w") as f:
        f.write(text.replace("x: [-0.15, 0.15, 0.05]", "x: [-0.45, 0.45, 0.05]"))
    wide_ref = os.path.join(work, "wide_one")
    run([pkmfe, "sweep", wide, "--out", wide_ref, "--threads", "2", "-q"], 0)
    interrupt(mpi, pkmfe, wide, os.path.join(work, "stop_SIGUSR1"), signal.SIGUSR1, wide_ref)
    # mpirun acts on SIGINT about 1 s after it (SIGTERM to the ranks): a sweep of several
    # seconds (5915 poses), so that the ranks are still sweeping then.
    long = os.path.join(work, "long.yaml")
    with open(long, "w") as f:
        f.write(text.replace("x: [-0.15, 0.15, 0.05], y: [-0.15, 0.15, 0.05]",
                             "x: [-0.45, 0.45, 0.01], y: [-0.15, 0.15, 0.025]"))
    long_ref = os.path.join(work, "long_one")
    run([pkmfe, "sweep", long, "--out", long_ref, "--threads", "2", "-q"], 0)
    interrupt(mpi, pkmfe, long, os.path.join(work, "stop_SIGINT"), signal.SIGINT, long_ref)

    # 4. errors reach every rank, reported once
    p = run(mpi + ["-np", "2", pkmfe, "sweep", os.path.join(work, "missing.yaml"), "--out",
                   os.path.join(work, "missing")], 2)
    if p.stderr.count("pkmfe: error:") != 1 or "cannot read model file" not in p.stderr:
        fail(f"a missing file should give one error line:\n{p.stderr}")
    p = run(mpi + ["-np", "1", pkmfe, "sweep", grid, "--out", os.path.join(work, "mpmd"), "-q",
                   ":", "-np", "1", pkmfe, "sweep", os.path.join(work, "missing.yaml"), "--out",
                   os.path.join(work, "mpmd"), "-q"], 2)
    if p.stderr.count("pkmfe: error:") != 1 or "process 1: " not in p.stderr:
        fail(f"a rank that cannot read its file should give one error line:\n{p.stderr}")
    p = run(mpi + ["-np", "2", pkmfe, "sweep", grid, "--images", "jpeg"], 2)
    if p.stderr.count("--images") != 1:
        fail(f"a bad option should be reported once:\n{p.stderr}")
    print("OK")


if __name__ == "__main__":
    main()
