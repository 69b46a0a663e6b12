#!/usr/bin/env python3
"""The real program with its k-th allocation refused, for every k.

    python3 tests/app/oom_program_test.py /path/to/railwave /path/to/failmalloc.so

failmalloc.so (tests/app/failmalloc.c, preloaded) refuses the k-th
allocation of the process, the core's, the program's and libc's alike, alone
or with every one after it. Each command is run once to count its
allocations N, then for every k in 1..N both ways: it must exit 0 with the
very bytes of the run that had all its memory, or exit 1 with one line on
standard error that says it ran out of memory, leaving no file behind; never
exit 2 (the input was fine), never a crash. Not in a sanitizer build (its
runtime owns malloc). Standard library only.
"""
import os
import subprocess
import sys
import tempfile
import unittest

RAILWAVE = None
SHIM = None
ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets")


class ProgramOutOfMemory(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="railwave-oom-")
        self.dir = self.tmp.name
        profile = os.path.join(self.dir, "profile.csv")
        with open(profile, "w") as f:
            f.write("x_m,z_mm\n" + "".join("%d,%g\n" % (x, 0.1 * (x % 3))
                                            for x in range(-100, 100)))
        self.profile = profile
        self.count = os.path.join(self.dir, "count")

    def tearDown(self):
        self.tmp.cleanup()

    def run_with(self, args, fail_at=0, onward=False):
        env = dict(os.environ, LD_PRELOAD=SHIM, RW_COUNT_FILE=self.count,
                   RW_FAIL_AT=str(fail_at), RW_FAIL_ONWARD="1" if onward else "0")
        return subprocess.run([RAILWAVE, *args], env=env, capture_output=True, timeout=120)

    def files(self):
        return sorted(os.listdir(self.dir))

    def every_allocation(self, args, out=None):
        """args run with each allocation refused in turn; out: the file it writes."""
        base = self.run_with(args)
        self.assertEqual(base.returncode, 0, base.stderr)
        with open(self.count) as f:
            n = int(f.read())
        self.assertGreater(n, 0)
        written = None
        if out:
            with open(out, "rb") as f:
                written = f.read()
            os.unlink(out)
        before = self.files()
        failures = 0
        for k in range(1, n + 1):
            for onward in (False, True):
                what = "%s with allocation %d of %d%s refused" % (
                    " ".join(args[:1]), k, n, " and those after" if onward else "")
                r = self.run_with(args, k, onward)
                err = r.stderr.decode(errors="replace")
                self.assertIn(r.returncode, (0, 1), "%s: exit %d: %s" % (what, r.returncode, err))
                if r.returncode == 0:
                    self.assertEqual(r.stdout, base.stdout, what)
                    if out:
                        with open(out, "rb") as f:
                            self.assertEqual(f.read(), written, what)
                        os.unlink(out)
                else:
                    failures += 1
                    self.assertTrue(err.startswith("railwave: ") and err.count("\n") == 1,
                                    "%s: %r" % (what, err))
                    self.assertIn("memory", err, what)
                    self.assertEqual(r.stdout, b"", what)
                self.assertEqual(self.files(), before, what + ": files left behind")
        self.assertGreater(failures, 0)

    def test_profile_with_files(self):
        vehicle = os.path.join(self.dir, "D.ini")
        with open(os.path.join(ASSETS, "vehicles", "D.ini")) as src, open(vehicle, "w") as f:
            f.write(src.read())
        self.every_allocation(["profile", "--vehicle", vehicle, "--speed", "100"])

    def test_coupled_fe_profile(self):
        # the settle's plan needs the vehicle's modes: out of memory there is
        # exit 1, not the budget's refusal with "nan s" (exit 2)
        self.every_allocation(["profile", "--model", "vehicle", "--method", "fe", "--vehicle",
                               "quarter"])

    def test_scenario_file_out_of_memory_is_not_bad_input(self):
        # the explorer reads its scenario before it looks for a terminal
        scenario = os.path.join(self.dir, "s.ini")
        with open(scenario, "w") as f:
            f.write("[scenario]\nspeed = 120\n")
        if b"built without the terminal explorer" in self.run_with(["tui", "--scenario",
                                                                     scenario]).stderr:
            self.skipTest("built without the explorer")
        said = 0
        for k in range(1, 40):
            r = self.run_with(["tui", "--scenario", scenario], k)
            err = r.stderr.decode(errors="replace")
            if "memory" in err:
                said += 1
                self.assertEqual(r.returncode, 1, "allocation %d: %s" % (k, err))
        self.assertGreater(said, 0)

    def test_coupled_run_on_a_measured_profile(self):
        out = os.path.join(self.dir, "run.csv")
        self.every_allocation(["run", "--model", "vehicle", "--vehicle", "D", "--speed", "60",
                               "--distance", "10", "--irregularity", self.profile,
                               "--out", out], out)

    def test_modes(self):
        self.every_allocation(["modes", "--vehicle", "D"])

    def test_sweep_on_two_threads(self):
        self.every_allocation(["sweep", "--vehicles", "D", "--speeds", "60:100:20",
                               "--threads", "2"])

    def test_coupled_sweep(self):
        # the settling time comes from the vehicle's modes: without memory
        # for them, no other settling (and other numbers) with exit 0
        self.every_allocation(["sweep", "--model", "vehicle", "--vehicles", "quarter",
                               "--speeds", "60", "--seasons", "summer", "--distance", "5",
                               "--threads", "1"])

    def test_merge(self):
        shards = []
        for i in range(2):
            shards.append(os.path.join(self.dir, "shard%d.csv" % i))
            subprocess.run([RAILWAVE, "sweep", "--vehicles", "D", "--speeds", "60:100:20",
                            "--shard", "%d/2" % i, "--out", shards[-1]], check=True)
        out = os.path.join(self.dir, "merged.csv")
        self.every_allocation(["merge", "--out", out, *shards], out)


def main():
    global RAILWAVE, SHIM
    RAILWAVE, SHIM = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1] + sys.argv[3:], verbosity=2)


if __name__ == "__main__":
    main()
