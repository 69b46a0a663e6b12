#!/usr/bin/env python3
"""Benchmark: Monte Carlo sweeps, units (runs) per second; prints figures only.

    python3 tests/app/bench_montecarlo.py build/app/railwave [build-mpi/app/railwave]

The study of issue 10: A, C, D x summer, winter x 60-120 km/h every 20 x 20
realisations. With the coupled vehicle on an FRA class 4 profile (the
seasons are the foundations); with constant loads on a random modulus field
of 55-236 MPa, 3 m correlation (the field is the foundation, so one
"random" foundation instead of two seasons). Each on 1 thread and on 2,
the efficiency of 2 over 1 (target 1.8 or more); with an MPI build, also
mpirun -n 2 against the 2-thread sweep (target within 10 %)."""
import shutil
import subprocess
import sys
import time

exe = sys.argv[1]
mpi_exe = sys.argv[2] if len(sys.argv) > 2 else None
COMMON = ["--vehicles", "A,C,D", "--speeds", "60:120:20", "--realisations", "20",
          "--distance", "50"]
STUDIES = {
    "coupled vehicle, FRA4": ["--model", "vehicle", "--seasons", "summer,winter",
                              "--track-class", "FRA4"],
    "constant loads, random modulus": ["--method", "fe", "--random-stiffness",
                                       "55:236:3:1"],
}


def timed(cmd):
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    elapsed = time.monotonic() - t0
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        sys.exit(1)
    return elapsed, len(p.stdout.strip().splitlines()) - 1, p.stdout


for name, args in STUDIES.items():
    base = ["sweep", *COMMON, *args]
    t1, units, out1 = timed([exe, *base, "--threads", "1"])
    t2, _, out2 = timed([exe, *base, "--threads", "2"])
    assert out1 == out2, "threads changed the output"
    print(f"{name}: {units} units; 1 thread {units / t1:.2f} units/s, 2 threads "
          f"{units / t2:.2f} units/s, efficiency {t1 / t2:.2f} (target 1.8)")
    if mpi_exe and shutil.which("mpirun"):
        tm, _, outm = timed(["mpirun", "--oversubscribe", "--allow-run-as-root", "-n", "2",
                             mpi_exe, *base])
        assert outm == out1, "MPI changed the output"
        print(f"{name}: mpirun -n 2 {units / tm:.2f} units/s, "
              f"{100 * (tm / t2 - 1):+.1f} % time against 2 threads (target within 10 %)")
    print("command: railwave " + " ".join(base))
