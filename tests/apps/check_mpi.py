#!/usr/bin/env python3
"""pkmfe optimize over MPI processes (docs/optimisation.md, "On several machines").

  check_mpi.py PKMFE MPIEXEC EXAMPLE WORKDIR

EXAMPLE is examples/optimize_cantilever.yaml, run with a budget of 4 generations (pso, a
population of 16: every generation is one batch, split over the ranks).

1. The threaded run (1 thread) against `mpirun -np 2` (1 thread per rank) and `-np 3` (2
   threads per rank; 16 designs do not divide by 3, so the blocks are uneven): exit 0 and
   optimize.json byte for byte equal; the summary is printed once (rank 0 alone prints) and
   names the processes; only rank 0 writes files (the output directory holds the same files).
2. Exit codes reach every rank: an impossible constraint gives exit 1 from mpirun, a file that
   does not exist exit 2 with one error line.
"""
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def mpi_prefix(mpiexec, n):
    args = [mpiexec]
    version = subprocess.run([mpiexec, "--version"], capture_output=True, text=True).stdout
    if "Open MPI" in version or "OpenRTE" in version:
        # CI runs as root in a container: allow it, oversubscribe the cores, shared memory
        # without cross-memory attach (refused in many containers).
        args += ["--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader",
                 "--mca", "btl_vader_single_copy_mechanism", "none"]
    return args + ["-np", str(n)]


def run(args, expect_rc):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(args, capture_output=True, text=True, timeout=300, env=env)
    print("$", " ".join(args), "->", p.returncode)
    if p.returncode != expect_rc:
        fail(f"exit {p.returncode}, expected {expect_rc}\nstdout: {p.stdout}\nstderr: {p.stderr}")
    return p


def load(d):
    with open(os.path.join(d, "optimize.json"), "rb") as f:
        return f.read()


def main():
    pkmfe, mpiexec, example, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with open(example) as f:
        text = f.read()
    if "generations: 30" not in text:
        fail("the example's budget changed: update this test")
    small = os.path.join(work, "opt.yaml")
    with open(small, "w") as f:
        f.write(text.replace("generations: 30", "generations: 4"))

    # 1. threaded vs 2 and 3 processes
    ref_dir = os.path.join(work, "threads")
    run([pkmfe, "optimize", small, "--out", ref_dir, "--threads", "1", "-q"], 0)
    ref = load(ref_dir)
    for n, threads in ((2, 1), (3, 2)):
        out = os.path.join(work, f"np{n}")
        p = run(mpi_prefix(mpiexec, n) + [pkmfe, "optimize", small, "--out", out, "--threads",
                                          str(threads)], 0)
        if load(out) != ref:
            fail(f"optimize.json of -np {n} differs from the threaded run")
        if p.stdout.count("best feasible design") != 1:
            fail(f"-np {n}: the summary should be printed once:\n{p.stdout}")
        if f"x {n} processes" not in p.stdout:
            fail(f"-np {n}: the summary does not name the processes:\n{p.stdout}")
        if sorted(os.listdir(out)) != sorted(os.listdir(ref_dir)):
            fail(f"-np {n}: files {sorted(os.listdir(out))}, expected {sorted(os.listdir(ref_dir))}")
        print(f"-np {n} x {threads} threads: optimize.json equal ({len(ref)} bytes)")

    # 2. exit codes: no feasible design (1), bad input (2)
    bad = os.path.join(work, "impossible.yaml")
    with open(bad, "w") as f:
        f.write(text.replace("generations: 30", "generations: 2").replace('">= 50"', '">= 1e5"'))
    run(mpi_prefix(mpiexec, 2) + [pkmfe, "optimize", bad, "--out", os.path.join(work, "inf"),
                                  "--threads", "1", "-q"], 1)
    p = run(mpi_prefix(mpiexec, 2) + [pkmfe, "optimize", os.path.join(work, "missing.yaml"),
                                      "--out", os.path.join(work, "missing")], 2)
    if p.stderr.count("pkmfe: error:") != 1 or "cannot read model file" not in p.stderr:
        fail(f"a missing file should give one error line:\n{p.stderr}")
    print("OK")


if __name__ == "__main__":
    main()
