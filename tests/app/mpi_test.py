#!/usr/bin/env python3
"""Sweeps over MPI ranks (a build with -Dmpi=enabled), through mpirun.

    python3 tests/app/mpi_test.py /path/to/railwave

With 2 and 4 ranks on this 2-core machine (--oversubscribe) the output is
byte for byte the serial sweep's, to standard output and to --out; ranks
given different commands, or a rank whose command is bad input, end the
job at once with rank 0's one line naming the rank; a worker killed in
the middle of the run ends the job instead of leaving it waiting, and the
journal rank 0 kept lets a serial --resume finish the same bytes.
Standard library only.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

RAILWAVE = None  # set from argv in main
MPIRUN = shutil.which("mpirun")
QUICK = ["--speeds", "60:120:10"]
SLOW = ["--model", "vehicle", "--vehicles", "A,D", "--speeds", "60:120:20", "--distance", "30"]


def mpirun(n, *args, extra=(), timeout=300):
    cmd = [MPIRUN, "--oversubscribe", "--allow-run-as-root", "-n", str(n), RAILWAVE, *args,
           *extra]
    p = subprocess.run(cmd, capture_output=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr.decode()


def serial(*args):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def ranks_of(parent):
    """{rank: pid} of the railwave processes mpirun `parent` started."""
    out = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/environ" % pid, "rb") as f:
                env = dict(e.split(b"=", 1) for e in f.read().split(b"\0") if b"=" in e)
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                cmd = f.read().split(b"\0")
        except OSError:
            continue
        if os.path.basename(cmd[0]) == b"railwave" and b"OMPI_COMM_WORLD_RANK" in env:
            out[int(env[b"OMPI_COMM_WORLD_RANK"])] = int(pid)
    return out


@unittest.skipUnless(MPIRUN, "mpirun is not installed")
class Mpi(unittest.TestCase):
    def test_ranks_give_the_serial_bytes(self):
        for args in (QUICK, SLOW):
            whole = serial("sweep", *args)
            for n in (2, 4):
                rc, out, err = mpirun(n, "sweep", *args)
                self.assertEqual(rc, 0, err)
                self.assertEqual(out, whole, (n, args))
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "s.csv")
            rc, out, err = mpirun(4, "sweep", *QUICK, "--out", path)
            self.assertEqual((rc, out), (0, b""), err)
            with open(path, "rb") as f:
                self.assertEqual(f.read(), serial("sweep", *QUICK))
            self.assertEqual(os.listdir(d), ["s.csv"])

    def test_ranks_that_disagree_or_cannot_start_end_the_job(self):
        mixed = [MPIRUN, "--oversubscribe", "--allow-run-as-root", "-n", "2", RAILWAVE,
                 "sweep", "--speeds", "60", ":", "-n", "1", RAILWAVE, "sweep", "--speeds"]
        p = subprocess.run(mixed + ["70"], capture_output=True, text=True, timeout=120)
        self.assertNotEqual(p.returncode, 0)
        self.assertEqual(p.stdout, "")
        self.assertIn("railwave: rank 2 of 3 runs another sweep", p.stderr)
        p = subprocess.run(mixed + ["7x"], capture_output=True, text=True, timeout=120)
        self.assertNotEqual(p.returncode, 0)
        self.assertEqual(p.stdout, "")
        self.assertIn("railwave: rank 2: --speeds '7x'", p.stderr)
        self.assertIn("rank 2 of 3 could not start", p.stderr)
        # bad input on every rank: rank 0's one line, and only it, however
        # fast the others leave (mpirun ends the job at the first failure)
        for _ in range(5):
            rc, out, err = mpirun(4, "sweep", "--speeds", "60:x")
            self.assertEqual((rc, out), (2, b""), err)
            self.assertEqual(err.count("railwave:"), 1, err)

    def test_a_refusal_of_rank_0_alone_ends_the_job(self):
        # rank 0's own checks (a journal to resume) come before the ranks
        # agree: no worker is left waiting for units
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "j.csv")
            with open(path + ".journal", "w") as f:
                f.write("# an interrupted sweep\n")
            rc, out, err = mpirun(3, "sweep", *QUICK, "--out", path, timeout=60)
            self.assertEqual((rc, out), (2, b""), err)
            self.assertIn("--resume", err)
            rc, out, err = mpirun(3, "sweep", *QUICK, "--out", path, "--resume", timeout=60)
            self.assertEqual((rc, out), (2, b""), err)
            self.assertIn("another sweep", err)

    def test_a_worker_killed_mid_run_ends_the_job_and_the_journal_resumes(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "k.csv")
            p = subprocess.Popen([MPIRUN, "--oversubscribe", "--allow-run-as-root", "-n", "3",
                                  RAILWAVE, "sweep", *SLOW, "--out", path],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            deadline = time.monotonic() + 120
            journal = path + ".journal"
            while time.monotonic() < deadline:
                if os.path.exists(journal):
                    with open(journal, "rb") as f:
                        if f.read().count(b"\n") >= 3:
                            break
                time.sleep(0.05)
            ranks = ranks_of(p.pid)
            self.assertIn(1, ranks, ranks)
            os.kill(ranks[1], signal.SIGKILL)
            t0 = time.monotonic()
            p.communicate(timeout=120)  # it ends: nothing waits for the dead rank
            self.assertLess(time.monotonic() - t0, 60)
            self.assertNotEqual(p.returncode, 0)
            self.assertFalse(os.path.exists(path))
            self.assertTrue(os.path.exists(journal))
            out = subprocess.run([RAILWAVE, "sweep", *SLOW, "--out", path, "--resume"],
                                 capture_output=True, text=True, timeout=300)
            self.assertEqual(out.returncode, 0, out.stderr)
            with open(path, "rb") as f:
                self.assertEqual(f.read(), serial("sweep", *SLOW))


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        sys.exit("usage: mpi_test.py /path/to/railwave")
    RAILWAVE = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)


if __name__ == "__main__":
    main()
