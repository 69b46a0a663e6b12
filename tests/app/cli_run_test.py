#!/usr/bin/env python3
"""railwave run: its rows, identical reruns, and its refusals.

    python3 tests/app/cli_run_test.py /path/to/railwave

Drives the real program: an interval longer than the run gives a row at
each end; identical runs give identical bytes; a refusal is exit status 2,
one line naming the value and nothing on standard output. The files run
writes are cli_output_files_test.py's. Standard library only; the shared
helpers are in cli_common.py.
"""
import os
import sys
import unittest

import cli_common as cli
from cli_common import ScratchTest, rows, rw, rw_bytes


class RunTest(unittest.TestCase):
    def test_an_interval_longer_than_the_run_gives_a_row_at_each_end(self):
        # 1000 s over a 1e-20 s step does not fit a long: lround gave
        # LONG_MIN, so a row every step (101 rows instead of 2)
        for dt in ("1e-20", "1e-3"):
            code, out, err = rw("run", "--duration", "1e-18" if dt == "1e-20" else "0.01",
                                "--dt", dt, "--interval", "1000")
            self.assertEqual(code, 0, err)
            self.assertEqual(len(rows(out)[1:]), 2, out)

    def test_the_summary_counts_what_the_solver_did(self):
        """--summary's counts are the run's: its time steps are the duration
        over the step; a linear support iterates no step and a tensionless
        one iterates every step, each at least once, at most the most in a
        step; constant loads solve no contact, a coupled vehicle on a linear
        support once a step, each solve at least one iteration."""
        import json
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            def summary(*args):
                path = os.path.join(tmp, "s.json")
                code, _, err = rw("run", "--distance", "3", "--interval", "0.01",
                                  "--summary", path, *args)
                self.assertEqual(code, 0, err)
                with open(path) as f:
                    return json.load(f)
            lin = summary()
            steps = round(lin["duration_s"] / lin["inputs"]["dt_s"])
            self.assertEqual(lin["time_steps"], steps)
            self.assertEqual([lin[k] for k in ("support_steps", "support_iterations",
                                               "support_iterations_most", "statics_iterations",
                                               "contact_solves", "contact_iterations")],
                             [0, 0, 0, 0, 0, 0])
            ten = summary("--support", "tensionless")
            self.assertEqual(ten["support_steps"], ten["time_steps"])
            self.assertGreaterEqual(ten["support_iterations"], ten["support_steps"])
            self.assertLessEqual(ten["support_iterations"],
                                 ten["support_steps"] * ten["support_iterations_most"])
            self.assertGreater(ten["statics_iterations"], 0)
            veh = summary("--model", "vehicle", "--vehicle", "D")
            self.assertEqual(veh["contact_solves"], veh["time_steps"])
            self.assertGreaterEqual(veh["contact_iterations"], veh["contact_solves"])
            self.assertLessEqual(veh["contact_iterations"],
                                 veh["contact_solves"] * veh["contact_iterations_most"])

    def test_run_is_deterministic(self):
        args = ["run", "--random-stiffness", "55:236:3:42", "--joints", "25", "--distance", "30",
                "--vehicle", "D", "--speed", "90"]
        a, b = rw_bytes(*args), rw_bytes(*args)
        self.assertEqual(a[0], 0)
        self.assertEqual(a, b)
        self.assertGreater(len(a[1]), 1000)


class RunBadInputTest(ScratchTest):
    """What run refuses: exit 2, one line naming the value."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = os.path.join(cls.s.path, "never.csv")

    def test_bad_run_options(self):
        self.check_bad(["run", "--snapshot", "0.5"], "--snapshot")
        self.check_bad(["run", "--distance", "10", "--duration", "1"], "--distance", "--duration")
        self.check_bad(["run", "--modulus-profile", "0:24,x:50"], "--modulus-profile", "'x'")
        self.check_bad(["run", "--joints", "0"], "--joints", "'0'")
        self.check_bad(["run", "--duration", "0.1", "--snapshot", "5", self.out], "--snapshot 5")

    def test_undamped_run_above_critical_speed(self):
        self.check_bad(["run", "--track", "soft", "--damping", "0", "--speed", "250",
                        "--distance", "10"], "250 km/h", "critical speed")

    def test_undamped_run_checks_where_the_trailing_wheels_pass(self):
        # 10 MPa behind x = 0 (v_cr 1858 km/h), 56 MPa from 0 on: the leading
        # wheel stays on the stiff part, the trailing ones start on the soft
        self.check_bad(["run", "--damping", "0", "--modulus", "10", "--modulus-profile", "0:56",
                        "--speed", "2000", "--distance", "10"], "2000 km/h", "1858.")

    def test_run_too_long_is_refused(self):
        self.check_bad(["run", "--dt", "1e-12", "--duration", "1000", "--interval", "1000"],
                       "--dt 1e-12", "--duration 1000", "1e+09")
        self.check_bad(["run", "--speed", "0.0001", "--interval", "1000"], "--speed 0.0001",
                       "--distance", "1e+09")
        # fewer than 1e9 steps, but steps x nodes beyond the work budget
        self.check_bad(["run", "--dt", "1e-6", "--duration", "100", "--interval", "100"],
                       "--dt 1e-06", "nodes", "4e+09")

    def test_joint_spacing_below_the_zone(self):
        self.check_bad(["run", "--joints", "2"], "joint spacing 2 m", "zone 2.55 m")
        zone = self.s.file("zone.ini", "[track]\nmodulus_MPa = 30\n[joints]\nspacing_m = 25\n"
                           "zone_m = 1.2\nbar_length_m = 0.5\n")
        code, _, err = rw("run", "--track", zone, "--joints", "2", "--distance", "1")
        self.assertEqual(code, 0, err)
        self.check_bad(["run", "--track", zone, "--joints", "1"], "joint spacing 1 m",
                       "zone 1.2 m")

    def test_modulus_profile_with_random_stiffness(self):
        self.check_bad(["run", "--modulus-profile", "0:50", "--random-stiffness", "55:236:3:1"],
                       "--modulus-profile '0:50'", "--random-stiffness '55:236:3:1'")


if __name__ == "__main__":
    sys.exit(cli.main())
