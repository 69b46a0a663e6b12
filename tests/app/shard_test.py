#!/usr/bin/env python3
"""Sweeps split, interrupted and put back together, through the program.

    python3 tests/app/shard_test.py /path/to/railwave

The whole sweep's bytes are the reference every time: --out writes them;
the shards of --shard I/N, merged in any order, give them back; a sweep
killed with SIGKILL part-way (and one stopped by SIGINT, which must stop
within a second) and started again with --resume gives them back, having
recomputed only what its journal did not hold; so does the Slurm example
run as a job array would. Everything that does not fit (a shard missing
or twice, another sweep's file, a cut or padded shard, another sweep's
journal, bad --shard values) is refused with exit 2, one line, and nothing
written. Standard library only.
"""
import fcntl
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

RAILWAVE = None  # set from argv in main
HERE = os.path.dirname(os.path.abspath(__file__))
SLURM = os.path.join(HERE, "..", "..", "assets", "slurm", "sweep-array.sh")

QUICK = ["--speeds", "60:120:10"]  # exact solver: 42 cases in a blink
# the coupled vehicle in the time domain: 16 units of about 0.3 s each
SLOW = ["--model", "vehicle", "--vehicles", "A,D", "--speeds", "60:120:20", "--distance", "30"]


def rw(*args, cwd=None, env=None, timeout=300):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, cwd=cwd, env=env,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr.decode()


def journal_lines(path):
    with open(path, "rb") as f:
        return f.read().count(b"\n")


class Shards(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rc, cls.whole, err = rw("sweep", *QUICK)
        assert rc == 0, err
        rc, cls.slow_whole, err = rw("sweep", *SLOW)
        assert rc == 0, err

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="railwave-shard-")
        self.addCleanup(self.tmp.cleanup)
        self.dir = self.tmp.name

    def path(self, name):
        return os.path.join(self.dir, name)

    def read(self, name):
        with open(self.path(name), "rb") as f:
            return f.read()

    def write(self, name, data):
        with open(self.path(name), "wb") as f:
            f.write(data)

    def refused(self, rc, err, status=2):
        self.assertEqual(rc, status, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)

    def shards(self, n, args=QUICK):
        for i in range(n):
            rc, out, err = rw("sweep", *args, "--shard", "%d/%d" % (i, n))
            self.assertEqual(rc, 0, err)
            self.write("s%d.csv" % i, out)
        return [self.path("s%d.csv" % i) for i in range(n)]

    def test_out_writes_the_bytes_of_standard_output_and_no_journal_stays(self):
        rc, out, err = rw("sweep", *QUICK, "--out", self.path("w.csv"))
        self.assertEqual((rc, out, err), (0, b"", ""))
        self.assertEqual(self.read("w.csv"), self.whole)
        self.assertEqual(os.listdir(self.dir), ["w.csv"])

    def test_shards_merge_into_the_whole_sweep_in_any_order(self):
        for n in (1, 3, 5, 42, 50):  # 50 > 42 units: some shards are empty
            files = self.shards(n)
            rc, out, err = rw("merge", *files)
            self.assertEqual((rc, err), (0, ""), n)
            self.assertEqual(out, self.whole, n)
            rc, out, err = rw("merge", *reversed(files), "--out", self.path("m.csv"))
            self.assertEqual(rc, 0, err)
            self.assertEqual(self.read("m.csv"), self.whole)
            with open(files[0]) as f:
                first = f.readline()
            self.assertTrue(first.startswith("# railwave sweep shard 0/%d of " % n), first)

    def test_merge_refuses_what_is_not_one_whole_sweep(self):
        files = self.shards(3)
        rc, out, err = rw("sweep", "--speeds", "60:120:20", "--shard", "1/3")
        self.write("foreign.csv", out)
        data = self.read("s2.csv")
        self.write("cut.csv", data[:len(data) // 2])
        self.write("short.csv", data[:data.rindex(b"\n", 0, len(data) - 1) + 1])
        self.write("padded.csv", data + data.splitlines(True)[-1])
        self.write("plain.csv", self.whole)
        cases = {
            "missing": ([files[0], files[1]], "shard 2/3"),
            "twice": ([files[0], files[1], files[1]], "twice"),
            "foreign": ([files[0], self.path("foreign.csv"), files[2]], "different sweeps"),
            "cut": ([files[0], files[1], self.path("cut.csv")], "cut off"),
            "short": ([files[0], files[1], self.path("short.csv")], "rows missing"),
            "padded": ([files[0], files[1], self.path("padded.csv")], "more than"),
            "plain": ([self.path("plain.csv")], "does not start with"),
            "absent": ([self.path("absent.csv")], "cannot open"),
        }
        for name, (args, why) in cases.items():
            rc, out, err = rw("merge", *args, "--out", self.path("m.csv"))
            self.refused(rc, err)
            self.assertIn(why, err, name)
            self.assertEqual(out, b"", name)
            self.assertFalse(os.path.exists(self.path("m.csv")), name)
        self.refused(*rw("merge")[0::2])
        # a header claiming more than a sweep can have: refused, not allocated
        for units in ("2305843009213693952", "9223372036854775807", "1000000000"):
            self.write("huge.csv", b"# railwave sweep shard 0/1 of 0123456789abcdef; units "
                       + units.encode() + b"\nh\n1\n2\n")
            rc, out, err = rw("merge", self.path("huge.csv"))
            self.refused(rc, err)
            self.assertIn("claims", err)

    def test_bad_shard_and_resume_options_are_refused_before_any_case_runs(self):
        for bad in ("3/3", "-1/3", "1/0", "1", "a/3", "1/3x", "0x1/3", "1/1000001", " 1/3"):
            rc, out, err = rw("sweep", *QUICK, "--shard", bad)
            self.refused(rc, err)
            self.assertIn("--shard", err)
        self.refused(*rw("sweep", *QUICK, "--resume")[0::2])
        rc, _, err = rw("sweep", *QUICK, "--shard", "0/2", "--png", self.path("p.png"))
        self.refused(rc, err)
        rc, _, err = rw("sweep", *QUICK, "--resume", "--out", "/dev/null")
        self.refused(rc, err)
        # a directory: refused before the work, not after it
        os.mkdir(self.path("d"))
        rc, _, err = rw("sweep", *QUICK, "--out", self.path("d"))
        self.refused(rc, err)
        self.assertIn("a directory", err)
        self.assertEqual(os.listdir(self.dir), ["d"])

    def start_and_kill(self, sig, out):
        """Starts the slow sweep to `out`, waits for 3 units in its journal,
        sends sig; returns (exit status, stderr, seconds it took to exit)."""
        journal = out + ".journal"
        p = subprocess.Popen([RAILWAVE, "sweep", *SLOW, "--out", out],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            if os.path.exists(journal) and journal_lines(journal) >= 4:
                break
            time.sleep(0.05)
        t0 = time.monotonic()
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
        return p.returncode, err.decode(), time.monotonic() - t0

    def test_a_killed_sweep_resumes_to_the_same_bytes(self):
        out = self.path("r.csv")
        rc, err, _ = self.start_and_kill(signal.SIGKILL, out)
        self.assertEqual(rc, -signal.SIGKILL)
        self.assertFalse(os.path.exists(out))
        done = journal_lines(out + ".journal") - 1
        self.assertTrue(3 <= done < 16, done)
        # the same command without --resume would throw the journal away
        rc, _, err = rw("sweep", *SLOW, "--out", out)
        self.refused(rc, err)
        self.assertIn("--resume", err)
        # a torn last line (the kill hit a write) is recomputed, not kept
        with open(out + ".journal", "ab") as f:
            f.write(b"13,A,sum")
        rc, _, err = rw("sweep", *SLOW, "--out", out, "--resume", "--progress")
        self.assertEqual(rc, 0, err)
        self.assertEqual(self.read("r.csv"), self.slow_whole)
        self.assertFalse(os.path.exists(out + ".journal"))
        # it did only what was left: its progress counts the units left
        self.assertIn("%d/%d units" % (16 - done, 16 - done), err)

    def test_a_resumed_sweep_draws_the_same_plot(self):
        whole_png, out = self.path("whole.png"), self.path("p.csv")
        rc, _, err = rw("sweep", *SLOW, "--png", whole_png)
        if rc == 1 and "renderer" in err:
            self.skipTest("built without the renderer")
        self.assertEqual(rc, 0, err)
        rc, err, _ = self.start_and_kill(signal.SIGKILL, out)
        png = self.path("resumed.png")
        rc, _, err = rw("sweep", *SLOW, "--out", out, "--resume", "--png", png)
        self.assertEqual(rc, 0, err)
        self.assertEqual(self.read("resumed.png"), self.read("whole.png"))

    def test_a_journal_in_use_or_cut_in_its_header(self):
        out = self.path("h.csv")
        rc, _, err = self.start_and_kill(signal.SIGKILL, out)
        journal = out + ".journal"
        # another sweep holds it: refused, not written by two
        with open(journal, "rb") as f:
            fcntl.flock(f, fcntl.LOCK_EX)
            rc, _, err = rw("sweep", *SLOW, "--out", out, "--resume")
            self.refused(rc, err)
            self.assertIn("in use", err)
        # cut in its header (a crash as it was made): it holds no unit
        with open(journal, "rb") as f:
            head = f.readline()
        with open(journal, "wb") as f:
            f.write(head[:20])
        rc, _, err = rw("sweep", *SLOW, "--out", out, "--resume")
        self.assertEqual(rc, 0, err)
        self.assertEqual(self.read("h.csv"), self.slow_whole)

    def test_a_run_beyond_its_profile_is_refused_also_on_resume(self):
        prof = self.path("prof.csv")
        with open(prof, "w") as f:
            f.write("x_m,z_mm\n")
            for i in range(-30, 41):
                f.write("%d,0\n" % i)
        args = ["--model", "vehicle", "--vehicles", "A", "--seasons", "summer", "--speeds",
                "20:100:80", "--distance", "20", "--irregularity", prof]
        out = self.path("r.csv")
        rc, _, err = rw("sweep", *args, "--out", out)
        self.refused(rc, err)
        self.assertIn("--irregularity", err)
        rc, _, err = rw("sweep", *args, "--out", out, "--resume")
        self.refused(rc, err)
        self.assertIn("--irregularity", err)
        self.assertFalse(os.path.exists(out))

    def test_sigint_stops_within_a_second_and_keeps_the_finished_units(self):
        out = self.path("i.csv")
        rc, err, took = self.start_and_kill(signal.SIGINT, out)
        self.assertEqual(rc, 1, err)
        self.assertLess(took, 1.0)
        self.assertIn("interrupted", err)
        self.assertIn("--resume", err)
        self.assertFalse(os.path.exists(out))
        # another sweep may not take the journal over
        rc, _, err = rw("sweep", *QUICK, "--out", out, "--resume")
        self.refused(rc, err)
        self.assertIn("another sweep", err)
        rc, _, err = rw("sweep", *SLOW, "--out", out, "--resume")
        self.assertEqual(rc, 0, err)
        self.assertEqual(self.read("i.csv"), self.slow_whole)

    def test_threads_change_nothing_but_the_speed(self):
        for n in ("1", "2", "7"):
            rc, out, err = rw("sweep", *QUICK, "--threads", n)
            self.assertEqual((rc, err), (0, ""), n)
            self.assertEqual(out, self.whole, n)
        for bad in ("0", "257", "1.5", "x"):
            self.refused(*rw("sweep", *QUICK, "--threads", bad)[0::2])
        # and a journal does not care how many worked on it
        files = self.shards(2)
        rc, out, err = rw("sweep", *QUICK, "--shard", "0/2", "--threads", "1")
        self.assertEqual(out, self.read("s0.csv"))

    def test_progress_only_when_asked_off_a_terminal(self):
        rc, _, err = rw("sweep", *QUICK)
        self.assertEqual((rc, err), (0, ""))
        rc, _, err = rw("sweep", *QUICK, "--progress")
        self.assertEqual(rc, 0, err)
        self.assertIn("42/42 units", err)

    def test_the_slurm_example_as_a_job_array(self):
        n = 3
        for i in range(n):
            env = dict(os.environ, RAILWAVE=RAILWAVE, SWEEP_ARGS=" ".join(QUICK),
                       SLURM_ARRAY_TASK_ID=str(i), SLURM_ARRAY_TASK_COUNT=str(n))
            p = subprocess.run(["bash", SLURM], cwd=self.dir, env=env, capture_output=True,
                               text=True, timeout=120)
            self.assertEqual(p.returncode, 0, p.stderr)
        env = dict(os.environ, RAILWAVE=RAILWAVE, SWEEP_ARGS=" ".join(QUICK))
        p = subprocess.run(["bash", SLURM, "merge"], cwd=self.dir, env=env,
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(self.read("sweep.csv"), self.whole)
        with open(SLURM) as f:
            self.assertIn("#SBATCH --array=", f.read())


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        sys.exit("usage: shard_test.py /path/to/railwave")
    RAILWAVE = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)


if __name__ == "__main__":
    main()
