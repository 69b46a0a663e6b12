#!/usr/bin/env python3
"""What a user of the railwave command line sees.

    python3 tests/app/cli_test.py /path/to/railwave

Drives the real program: every bad input gives exit status 2, exactly one
line on standard error naming the offending value, and nothing on standard
output; the outputs have the documented columns and keys; the exact and the
finite-element profiles agree within the 1 % of the peak the core promises;
files are written whole; and identical runs give identical bytes.
Standard library only.
"""
import csv
import io
import json
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import time
import unittest

RAILWAVE = None  # set from argv in main

PROFILE_HEADER = "xi_m,w_mm,moment_kNm,foot_stress_MPa,head_stress_MPa,pressure_kN_per_m"
JSON_KEYS = ["max_deflection_mm", "max_uplift_mm", "lag_m", "critical_speed_kmh",
             "max_moment_kNm", "max_foot_stress_MPa"]
MODEL = "constant moving loads on Euler-Bernoulli beam on viscoelastic Winkler foundation"


def rw(*args, cwd=None, timeout=60):
    """Runs railwave; returns (exit status, stdout, stderr) as text."""
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, cwd=cwd,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def rw_bytes(*args):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, timeout=60)
    return p.returncode, p.stdout


def rows(text):
    return list(csv.reader(io.StringIO(text)))


def profile_columns(text):
    """The profile CSV as a list of float rows (header dropped)."""
    r = rows(text)
    return [[float(v) for v in row] for row in r[1:]]


class Scratch:
    """A temporary directory with a few user files in it."""

    def __init__(self):
        self.dir = tempfile.TemporaryDirectory(prefix="railwave-cli-")
        self.path = self.dir.name

    def file(self, name, text):
        p = os.path.join(self.path, name)
        with open(p, "w") as f:
            f.write(text)
        return p

    def close(self):
        self.dir.cleanup()


class ScratchTest(unittest.TestCase):
    """A scratch directory for the class (self.s) and check_bad."""

    @classmethod
    def setUpClass(cls):
        cls.s = Scratch()

    @classmethod
    def tearDownClass(cls):
        cls.s.close()

    def check_bad(self, args, *needles):
        """Exit 2, one line on stderr naming each needle, empty stdout."""
        return BadInputTest.check_bad(self, args, *needles)


class BadInputTest(unittest.TestCase):
    """Every bad input: exit 2, one line on stderr naming the value, empty stdout."""

    @classmethod
    def setUpClass(cls):
        cls.s = Scratch()
        # line 5 holds the bad number
        cls.bad_number = cls.s.file("badnum.ini",
                                    "[vehicle]\nname = X\n[formula]\nsections = 1\n"
                                    "bogie_base_m = abc\n")
        # line 3 is not INI at all
        cls.bad_syntax = cls.s.file("badsyntax.ini",
                                    "[vehicle]\nname = X\nthis is not ini\n[wheels]\n"
                                    "wheel_m_kN = 0 : 100\n")
        # line 4: a segment with a malformed modulus
        cls.bad_track = cls.s.file("badtrack.ini",
                                   "[track]\nmodulus_MPa = 30\n[segments]\n50 = 8o\n")
        cls.bad_key = cls.s.file("badkey.ini", "[track]\nmodulus_MPa = 30\nstiffness = 4\n")
        cls.missing = os.path.join(cls.s.path, "does-not-exist.ini")
        cls.out = os.path.join(cls.s.path, "never.csv")

    @classmethod
    def tearDownClass(cls):
        cls.s.close()

    def check_bad(self, args, *needles):
        code, out, err = rw(*args)
        self.assertEqual(code, 2, f"exit status of {args}: stderr {err!r}")
        self.assertEqual(out, "", f"stdout of {args} must be empty")
        lines = err.splitlines()
        self.assertEqual(len(lines), 1, f"stderr of {args} must be one line: {err!r}")
        self.assertTrue(lines[0].startswith("railwave: "), lines[0])
        for n in needles:
            self.assertIn(n, lines[0], f"message of {args} must name {n!r}")
        return lines[0]

    def test_unknown_option(self):
        self.check_bad(["profile", "--bogus"], "--bogus")
        self.check_bad(["run", "--frobnicate=3"], "--frobnicate")
        self.check_bad(["sweep", "-x"], "-x")
        self.check_bad(["presets", "--all"], "--all")
        self.check_bad(["--bogus"], "--bogus")

    def test_unknown_subcommand(self):
        self.check_bad(["frobnicate"], "frobnicate")

    def test_missing_value(self):
        self.check_bad(["profile", "--speed"], "--speed")

    def test_stray_operand(self):
        self.check_bad(["profile", "extra"], "extra")

    def test_malformed_numbers(self):
        self.check_bad(["profile", "--speed", "abc"], "--speed", "'abc'", "km/h")
        self.check_bad(["profile", "--speed", "12x"], "'12x'")
        self.check_bad(["profile", "--speed", ""], "--speed", "''")
        self.check_bad(["profile", "--speed", " 5"], "' 5'")
        self.check_bad(["profile", "--axle-load", "1,5"], "'1,5'")
        # hexadecimal, other blanks, underflow: refused, not read as 16, 5 or 0
        self.check_bad(["profile", "--speed", "0x1p4"], "'0x1p4'", "not a number")
        self.check_bad(["profile", "--speed", "-0X10"], "'-0X10'")
        self.check_bad(["profile", "--speed", "\n5"], "not a number")
        self.check_bad(["profile", "--speed", "1e-400"], "'1e-400'", "too close to 0")
        self.check_bad(["profile", "--damping", "4e-320"], "too close to 0")
        # a value of hundreds of digits is shown by its first 40
        line = self.check_bad(["profile", "--speed", "1" + "0" * 300], "--speed", "...'")
        self.assertLess(len(line), 200, line)

    def test_nan_and_infinity(self):
        for v in ["nan", "NaN", "inf", "-inf", "infinity", "1e999"]:
            self.check_bad(["profile", "--modulus", v], f"'{v}'", "MPa")
        self.check_bad(["run", "--start", "nan"], "--start", "'nan'")

    def test_zero_or_negative_stiffness(self):
        self.check_bad(["profile", "--modulus", "0"], "--modulus", "'0'")
        self.check_bad(["profile", "--modulus", "-24"], "--modulus", "'-24'")
        self.check_bad(["profile", "--ei", "0"], "--ei", "'0'")
        self.check_bad(["sweep", "--moduli", "24,-1"], "--moduli", "'-1'")

    def test_zero_or_negative_mass(self):
        self.check_bad(["profile", "--rail-mass", "0"], "--rail-mass", "'0'")
        self.check_bad(["profile", "--added-mass", "-1"], "--added-mass", "'-1'")
        self.check_bad(["profile", "--axle-load", "0"], "--axle-load", "'0'")
        self.check_bad(["profile", "--loads", "0:115,-2:0"], "--loads", "'0'")

    def test_zero_element_and_step(self):
        self.check_bad(["profile", "--method", "fe", "--element", "0"], "--element", "'0'")
        self.check_bad(["run", "--element", "-0.1"], "--element", "'-0.1'")
        self.check_bad(["profile", "--method", "fe", "--dt", "0"], "--dt", "'0'")
        self.check_bad(["run", "--dt", "-1e-3"], "--dt", "'-1e-3'")
        self.check_bad(["profile", "--step", "0"], "--step", "'0'")
        self.check_bad(["sweep", "--speeds", "60:120:0"], "--speeds", "'0'")
        self.check_bad(["run", "--distance", "0"], "--distance", "'0'")

    def test_inverted_ranges(self):
        self.check_bad(["profile", "--from", "5", "--to", "1"], "--from 5", "--to 1")
        self.check_bad(["profile", "--from", "2", "--to", "2"], "--from 2", "--to 2")
        self.check_bad(["sweep", "--speeds", "120:60:10"], "--speeds", "120", "60")
        self.check_bad(["run", "--random-stiffness", "200:55:3:1"], "--random-stiffness", "200")
        # a correlation length far below a sleeper spacing: refused with its
        # range, where it asked for a window of 1e300 elements
        self.check_bad(["run", "--random-stiffness", "20:30:1e-300:1"], "CORR_M '1e-300'",
                       "0.05 to 10000")

    def test_unknown_presets(self):
        self.check_bad(["profile", "--rail", "R99"], "'R99'", "R65", "UIC60")
        self.check_bad(["profile", "--vehicle", "Z"], "'Z'", "A, C, D")
        self.check_bad(["profile", "--season", "spring"], "'spring'", "summer", "winter")
        self.check_bad(["profile", "--track", "swamp"], "'swamp'", "soft")
        self.check_bad(["profile", "--method", "magic"], "'magic'", "exact", "fe")
        self.check_bad(["profile", "--format", "xml"], "'xml'", "csv", "json")
        self.check_bad(["sweep", "--vehicles", "A,Q"], "'Q'")
        self.check_bad(["sweep", "--seasons", "summer,autumn"], "'autumn'")

    def test_modulus_outside_season(self):
        self.check_bad(["profile", "--season", "winter", "--modulus", "50"], "'50'", "92", "100")

    def test_unreadable_files(self):
        self.check_bad(["profile", "--vehicle", self.missing], self.missing)
        self.check_bad(["run", "--track", self.missing], self.missing)
        self.check_bad(["profile", "--vehicle", self.s.path + "/"], self.s.path)

    def test_malformed_files_name_the_line(self):
        self.check_bad(["profile", "--vehicle", self.bad_number], self.bad_number, "line 5",
                       "'abc'")
        self.check_bad(["profile", "--vehicle", self.bad_syntax], self.bad_syntax, "line 3")
        self.check_bad(["run", "--track", self.bad_track], self.bad_track, "line 4", "'8o'")
        self.check_bad(["run", "--track", self.bad_key], self.bad_key, "line 3", "stiffness")

    def test_undamped_at_critical_speed(self):
        # R65 at the summer default: v_cr about 2313 km/h
        for method in ["exact", "fe"]:
            line = self.check_bad(["profile", "--method", method, "--damping", "0",
                                   "--speed", "2500"], "2500 km/h", "critical speed")
            self.assertRegex(line, r"2312\.\d km/h")
        self.check_bad(["sweep", "--damping", "0", "--speeds", "2000:3000:500"], "2500",
                       "critical speed")

    def test_soft_track_undamped_at_critical_speed(self):
        line = self.check_bad(["profile", "--track", "soft", "--damping", "0", "--speed", "240"],
                              "240 km/h")
        self.assertRegex(line, r"23\d\.\d km/h")

    def test_bad_run_options(self):
        self.check_bad(["run", "--snapshot", "0.5"], "--snapshot")
        self.check_bad(["run", "--distance", "10", "--duration", "1"], "--distance", "--duration")
        self.check_bad(["run", "--modulus-profile", "0:24,x:50"], "--modulus-profile", "'x'")
        self.check_bad(["run", "--joints", "0"], "--joints", "'0'")
        self.check_bad(["run", "--duration", "0.1", "--snapshot", "5", self.out], "--snapshot 5")

    def test_bad_input_writes_no_file(self):
        self.check_bad(["run", "--speed", "fast", "--out", self.out], "'fast'")
        self.assertFalse(os.path.exists(self.out))

    def test_undamped_run_above_critical_speed(self):
        self.check_bad(["run", "--track", "soft", "--damping", "0", "--speed", "250",
                        "--distance", "10"], "250 km/h", "critical speed")

    def test_undamped_run_checks_where_the_trailing_wheels_pass(self):
        # 10 MPa behind x = 0 (v_cr 1858 km/h), 56 MPa from 0 on: the leading
        # wheel stays on the stiff part, the trailing ones start on the soft
        self.check_bad(["run", "--damping", "0", "--modulus", "10", "--modulus-profile", "0:56",
                        "--speed", "2000", "--distance", "10"], "2000 km/h", "1858.")

    def test_fe_sweep_undamped_at_critical_speed_refused_at_once(self):
        line = self.check_bad(["sweep", "--method", "fe", "--damping", "0", "--speeds", "2400"],
                              "2400 km/h", "critical speed", "2312.")
        _, _, exact = rw("sweep", "--method", "exact", "--damping", "0", "--speeds", "2400")
        self.assertEqual(line, exact.strip(), "one message for both methods")

    def test_run_too_long_is_refused(self):
        self.check_bad(["run", "--dt", "1e-12", "--duration", "1000", "--interval", "1000"],
                       "--dt 1e-12", "--duration 1000", "1e+09")
        self.check_bad(["run", "--speed", "0.0001", "--interval", "1000"], "--speed 0.0001",
                       "--distance", "1e+09")
        # fewer than 1e9 steps, but steps x nodes beyond the work budget
        self.check_bad(["run", "--dt", "1e-6", "--duration", "100", "--interval", "100"],
                       "--dt 1e-06", "nodes", "4e+09")

    def test_coarse_element_or_step_names_the_limit(self):
        self.check_bad(["profile", "--method", "fe", "--vehicle", "single", "--element", "2"],
                       "--element 2 m", "at most --element 0.")
        self.check_bad(["run", "--dt", "0.5"], "--dt 0.5 s", "at most", "--dt 0.00")

    def test_device_or_pipe_as_a_file(self):
        self.check_bad(["profile", "--vehicle", "/dev/zero"], "/dev/zero", "not a regular file")
        self.check_bad(["profile", "--track", "/dev/urandom"], "/dev/urandom",
                       "not a regular file")
        fifo = os.path.join(self.s.path, "fifo.ini")
        os.mkfifo(fifo)
        try:
            self.check_bad(["profile", "--track", fifo], fifo, "not a regular file")
        finally:
            os.unlink(fifo)
        big = self.s.file("big.ini", "[track]\nmodulus_MPa = 30\n" + ";\n" * (600 * 1024))
        self.check_bad(["profile", "--track", big], big, "1 MiB")

    def test_output_files_that_cannot_be_written_are_refused_before_the_work(self):
        """Each file a command writes: a directory, a name ending in '/', a
        missing or non-directory parent: exit 2 at once, nothing made."""
        here = self.s.path
        plain = self.s.file("plain.txt", "x\n")
        cases = [(["run", "--distance", "5", "--out"], "--out"),
                 (["run", "--distance", "5", "--summary"], "--summary"),
                 (["run", "--distance", "5", "--png"], "--png"),
                 (["run", "--distance", "5", "--snapshot", "0.1"], "--snapshot"),
                 (["sweep", "--speeds", "60", "--out"], "--out"),
                 (["sweep", "--speeds", "60", "--stats"], "--stats"),
                 (["sweep", "--speeds", "60", "--png"], "--png"),
                 (["modes", "--out"], "--out"),
                 (["render", "--frames", "2", "--apng"], "--apng"),
                 (["merge", "x.csv", "--out"], "merge: --out")]
        for args, name in cases:
            self.check_bad(args + [here], name, "a directory (expected the name of a file)")
            self.check_bad(args + [here + "/new/"], name, "a directory")
            missing = os.path.join(here, "missing", "f")
            self.check_bad(args + [missing], name,
                           "its directory '%s' does not exist" % os.path.dirname(missing))
            self.check_bad(args + [plain + "/f"], name, "'%s' is not a directory" % plain)
        self.assertFalse(os.path.exists(os.path.join(here, "missing")))
        self.assertFalse(os.path.exists(os.path.join(here, "new")))

    def test_settling_beyond_the_step_budget_is_refused_at_once(self):
        # 3.45e7 steps of 1 ns to the 0.0345 s the field needs: known before
        # the first step (it used to compute for 17 s, then fail with exit 1)
        line = self.check_bad(["profile", "--method", "fe", "--dt", "1e-9"], "--dt",
                              "1e-09 s", "no less than 0.0345 s", "3.45e+07 time steps")
        self.assertIn("--method exact", line)
        # a sweep refuses its case the same way at once, naming the step
        self.check_bad(["sweep", "--method", "fe", "--dt", "1e-9", "--speeds", "100",
                        "--vehicles", "A", "--seasons", "summer"],
                       "sweep case vehicle A, summer 24 MPa, 100 km/h",
                       "more time steps than the solver's budget with --dt 1e-09 s")
        # undamped near the critical speed: the gentle start alone is 50 s
        self.check_bad(["profile", "--method", "fe", "--damping", "0", "--speed", "2300"],
                       "the automatic step", "no less than 51.8 s")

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

    def test_extreme_counts_are_refused_not_overflowed(self):
        # Monte Carlo sweeps of constant loads had no up-front check: their
        # step counts (lround of 2e20 and of infinity) did not fit a long,
        # came out negative, and the sweep printed the static field with
        # exit 0; a long one ran for hours
        mc = ["sweep", "--method", "fe", "--realisations", "2", "--vehicles", "A",
              "--random-stiffness", "20:30:5:1"]
        cases = [
            (mc + ["--speeds", "100", "--dt", "1e-20"],
             "--dt 1e-20 s", "7.3e+20 time steps", "more than 1e+09"),
            (mc + ["--speeds", "0:100:50"],
             "--speeds: 0 km/h with --realisations", "needs a speed above 0"),
            (mc + ["--speeds", "100", "--dt", "1e-6", "--distance", "1e5"],
             "--distance 100000 m at 100 km/h", "3.6e+09 time steps"),
        ]
        for args, *needles in cases:
            with self.subTest(args=args):
                self.check_bad(args, *needles)

    def test_huge_row_count_is_short(self):
        line = self.check_bad(["profile", "--step", "1e-300"], "--step 1e-300", "4.5e+301")
        self.assertLess(len(line), 200)

    def test_conflicting_options(self):
        self.check_bad(["profile", "--vehicle", "A", "--loads", "0:100"], "--loads", "--vehicle")
        self.check_bad(["profile", "--loads", "0:100", "--axle-load", "200"], "--axle-load")
        self.check_bad(["sweep", "--seasons", "summer", "--moduli", "30"], "--seasons", "--moduli")
        self.check_bad(["sweep", "--vehicles", "A", "--vehicle", "C"], "--vehicles", "--vehicle")

    def test_profile_needs_uniform_track(self):
        self.check_bad(["profile", "--track", "transition"], "transition", "uniform")


class IniStrictnessTest(ScratchTest):
    """INI files: what inih would let pass silently is refused with its line."""

    def write(self, name, data):
        p = os.path.join(self.s.path, name)
        with open(p, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode())
        return p

    def test_key_given_twice(self):
        # inih let the last one win: the vehicle was named b
        veh = self.write("twice.ini", "[vehicle]\nname = a\nname = b\n[wheels]\n"
                                      "wheel_m_kN = 0 : 100\n")
        self.check_bad(["profile", "--vehicle", veh], veh, "line 3:", "name given twice",
                       "[vehicle]", "first on line 2")
        trk = self.write("twice-track.ini", "[track]\nmodulus_MPa = 30\nrail = R65\n"
                                            "modulus_MPa = 60\n")
        self.check_bad(["profile", "--track", trk], trk, "line 4:", "modulus_MPa given twice",
                       "first on line 2")
        seg = self.write("twice-segment.ini", "[segments]\n50 = 40\n70 = 30\n50 = 41\n")
        self.check_bad(["run", "--track", seg], seg, "line 4:", "50 given twice",
                       "[segments]", "first on line 2")
        # inih keeps 49 characters of a name; keys that differ after them differ
        zeros = "0" * 55
        long = self.write("long-keys.ini", f"[segments]\n{zeros}10 = 40\n{zeros}20 = 41\n")
        code, _, err = rw("run", "--track", long, "--distance", "5")
        self.assertEqual(code, 0, err)

    def test_section_given_twice(self):
        # the second [body] would have overwritten the first one's keys
        veh = self.write("twice-section.ini", "[body]\nmass_t = 10\n[bogie]\nmass_t = 2\n"
                                              "[body]\npitch_inertia_tm2 = 5\n")
        self.check_bad(["profile", "--vehicle", veh], veh, "line 5:", "[body] given twice",
                       "first on line 1")
        # even with nothing between them, and after a byte order mark
        trk = self.write("twice-track-section.ini", "\ufeff[track]\n[track]\nrail = R65\n")
        self.check_bad(["profile", "--track", trk], trk, "line 2:", "[track] given twice",
                       "first on line 1")

    def test_wheels_repeat_their_key(self):
        # one wheel_m_kN line per wheel is the format, not a duplicate
        veh = self.write("pair.ini", "[vehicle]\nname = pair\n[wheels]\n"
                                     "wheel_m_kN = 0 : 100\nwheel_m_kN = -1.8 : 120\n")
        code, out, err = rw("profile", "--vehicle", veh, "--format", "json")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(json.loads(out)["inputs"]["wheels"]), 2)

    def test_nul_byte_in_a_line(self):
        # fgets stopped at the NUL: "name = a" was read and the rest dropped
        veh = self.write("nul.ini", b"[vehicle]\nname = a\x00b\n[wheels]\n"
                                    b"wheel_m_kN = 0 : 100\n")
        self.check_bad(["profile", "--vehicle", veh], veh, "line 2:", "a NUL byte in the line")
        trk = self.write("nul-comment.ini", b"[track]\n; \x00\nmodulus_MPa = 30\n")
        self.check_bad(["profile", "--track", trk], trk, "line 2:", "a NUL byte")

    def test_line_length_limit_is_what_the_message_says(self):
        def line(n, end="\n"):
            text = "; " + "x" * (n - 2)
            self.assertEqual(len(text), n)
            return "[track]" + end + text + end + "rail = R65" + end
        for end in ("\n", "\r\n"):
            with self.subTest(line_break=repr(end)):
                longest = self.write("longest.ini", line(197, end))
                code, _, err = rw("profile", "--track", longest)
                self.assertEqual(code, 0, err)
                shortest = self.write("too-long.ini", line(198, end))
                self.check_bad(["profile", "--track", shortest], shortest, "line 2:",
                               "line too long (at most 197 characters)")
        # the last line, without a line break
        last = self.write("too-long-last.ini", "[track]\n; " + "x" * 196)
        self.check_bad(["profile", "--track", last], last, "line 2:", "at most 197")

    def test_indented_line_continues_no_value(self):
        # inih read the indented line as modulus_MPa's value continued
        trk = self.write("indented.ini", "[track]\nmodulus_MPa = 30\n  rail = UIC60\n")
        self.check_bad(["profile", "--track", trk], trk, "line 3:", "indented line",
                       "'modulus_MPa'")


class HelpTest(unittest.TestCase):
    def test_help_of_each_subcommand(self):
        for sub in ["profile", "run", "sweep", "presets"]:
            for flag in ["--help", "-h"]:
                code, out, err = rw(sub, flag)
                self.assertEqual(code, 0, f"{sub} {flag}: {err}")
                self.assertIn("Usage: railwave " + sub, out)
                self.assertEqual(err, "")

    def test_top_level(self):
        for args in [["--help"], []]:
            code, out, err = rw(*args)
            self.assertEqual(code, 0)
            for sub in ["profile", "run", "sweep", "presets"]:
                self.assertIn(sub, out)
        code, out, _ = rw("--version")
        self.assertEqual(code, 0)
        self.assertRegex(out, r"^railwave \d+\.\d+")

    def test_help_and_version_on_a_full_disk_fail(self):
        # stdio's buffer reaches the disk only at exit: its error must count
        for args in (["--help"], ["--version"], ["profile", "--help"], ["render", "--help"],
                     ["merge", "--help"]):
            with open("/dev/full", "w") as full:
                p = subprocess.run([RAILWAVE, *args], stdout=full, stderr=subprocess.PIPE,
                                   text=True, timeout=60)
            self.assertEqual(p.returncode, 1, args)
            self.assertEqual(p.stderr, "railwave: cannot write to standard output: %s\n"
                             % os.strerror(28), args)  # ENOSPC

    def test_help_documents_the_options(self):
        _, out, _ = rw("profile", "--help")
        for opt in ["--method", "--rail", "--ei", "--rail-mass", "--modulus", "--season",
                    "--damping", "--vehicle", "--axle-load", "--loads", "--speed", "--from",
                    "--to", "--step", "--element", "--dt", "--format", "--added-mass", "--track"]:
            self.assertIn(opt, out)
        _, out, _ = rw("run", "--help")
        for opt in ["--track", "--modulus-profile", "--joints", "--random-stiffness", "--start",
                    "--distance", "--duration", "--out", "--snapshot", "--interval"]:
            self.assertIn(opt, out)


class ProfileTest(unittest.TestCase):
    def test_csv_header_and_sign(self):
        code, out, err = rw("profile")
        self.assertEqual(code, 0, err)
        self.assertEqual(out.splitlines()[0], PROFILE_HEADER)
        data = profile_columns(out)
        self.assertGreater(len(data), 100)
        peak = max(data, key=lambda r: r[1])
        # w positive downward: the deepest point is positive and much larger
        # than the largest uplift
        self.assertGreater(peak[1], 1.0)
        self.assertLess(-min(r[1] for r in data), 0.1 * peak[1])
        # and it lies near a wheel of locomotive A (offsets from the JSON)
        _, js, _ = rw("profile", "--format", "json")
        offsets = [w["offset_m"] for w in json.loads(js)["inputs"]["wheels"]]
        self.assertLess(min(abs(peak[0] - o) for o in offsets), 0.3)

    def test_single_wheel_peak_is_under_the_wheel(self):
        _, out, _ = rw("profile", "--vehicle", "single", "--step", "0.01")
        data = profile_columns(out)
        peak = max(data, key=lambda r: r[1])
        self.assertLess(abs(peak[0]), 0.05)
        # PHYSICS.md: one 115 kN wheel on R65 at 24 MPa deflects 2.271 mm statically
        self.assertAlmostEqual(peak[1], 2.271, delta=0.01)

    def test_json_keys_and_inputs(self):
        code, out, err = rw("profile", "--format", "json", "--vehicle", "D", "--speed", "120")
        self.assertEqual(code, 0, err)
        j = json.loads(out)
        for k in JSON_KEYS:
            self.assertIsInstance(j[k], (int, float), k)
        self.assertEqual(j["model"], MODEL)
        self.assertEqual(j["method"], "exact")
        inp = j["inputs"]
        self.assertEqual(inp["vehicle"], "D")
        self.assertEqual(inp["rail"], "R65")
        self.assertEqual(inp["speed_kmh"], 120)
        self.assertEqual(len(inp["wheels"]), 8)
        for k in ["ei_MNm2", "rail_mass_kg_per_m", "added_mass_kg_per_m", "modulus_MPa",
                  "damping_kNs_per_m2"]:
            self.assertIn(k, inp)
        self.assertGreater(j["max_deflection_mm"], 0)

    def test_fe_json_reports_discretisation(self):
        code, out, err = rw("profile", "--format", "json", "--method", "fe")
        self.assertEqual(code, 0, err)
        j = json.loads(out)
        self.assertEqual(j["method"], "fe")
        self.assertGreater(j["inputs"]["element_m"], 0)
        self.assertGreater(j["inputs"]["dt_s"], 0)

    def assert_exact_fe_agree(self, *args):
        _, ex, err = rw("profile", *args, "--method", "exact", "--step", "0.1")
        self.assertEqual(err, "")
        code, fe, err = rw("profile", *args, "--method", "fe", "--step", "0.1")
        self.assertEqual(code, 0, err)
        a, b = profile_columns(ex), profile_columns(fe)
        by_xi = {round(r[0], 6): r[1] for r in a}
        peak = max(abs(r[1]) for r in a)
        common = [(by_xi[round(r[0], 6)], r[1]) for r in b if round(r[0], 6) in by_xi]
        self.assertGreater(len(common), 0.5 * len(a))
        err_max = max(abs(x - y) for x, y in common)
        self.assertLess(err_max, 0.01 * peak, f"{args}: exact vs fe differ by {err_max} mm "
                                              f"at a peak of {peak} mm")

    def test_exact_and_fe_agree_within_one_percent(self):
        self.assert_exact_fe_agree()  # locomotive A, 100 km/h, summer
        self.assert_exact_fe_agree("--vehicle", "C", "--season", "winter", "--speed", "120")
        # soft ground at alpha 0.64 with damping: the lag and the wave ahead matter
        self.assert_exact_fe_agree("--track", "soft", "--vehicle", "single", "--speed", "150")

    def test_overrides_change_the_answer(self):
        def peak(*args):
            _, out, _ = rw("profile", "--format", "json", *args)
            return json.loads(out)["max_deflection_mm"]
        base = peak()
        self.assertLess(peak("--season", "winter"), base)
        self.assertGreater(peak("--axle-load", "300"), base)
        self.assertAlmostEqual(peak("--loads", "0:115"), peak("--vehicle", "single"), places=6)
        self.assertLess(peak("--rail", "UIC60", "--modulus", "24"), base * 1.1)

    def test_section_moduli_scale_the_stresses(self):
        def stress(*args):
            _, out, _ = rw("profile", "--format", "json", *args)
            j = json.loads(out)
            return j["max_foot_stress_MPa"], j["max_head_stress_MPa"], j["max_moment_kNm"]
        foot, head, moment = stress()
        foot2, head2, moment2 = stress("--w-foot", "870", "--w-head", "179")
        self.assertAlmostEqual(moment2, moment, places=9)
        self.assertAlmostEqual(foot2, foot / 2, delta=1e-4 * foot)  # R65: 435 cm^3
        self.assertAlmostEqual(head2, head * 2, delta=1e-4 * head)  # R65: 358 cm^3


class PresetsTest(unittest.TestCase):
    def test_lists_rails_vehicles_seasons(self):
        code, out, err = rw("presets")
        self.assertEqual(code, 0, err)
        for name in ["R65", "UIC60", "summer", "winter", "soft", "default"]:
            self.assertIn(name, out)
        for v in ["A", "C", "D"]:
            self.assertRegex(out, rf"(?m)^\s+{v}: ")

    def test_presets_do_not_depend_on_the_working_directory(self):
        here = rw("presets")
        there = rw("presets", cwd="/")
        self.assertEqual(here, there)
        code, _, err = rw("profile", "--track", "soft", "--vehicle", "c", cwd="/")
        self.assertEqual(code, 0, err)

    def test_soft_track_critical_speed(self):
        _, out, _ = rw("profile", "--track", "soft", "--format", "json")
        v = json.loads(out)["critical_speed_kmh"]
        # v_cr = (4 k EI / m^2)^(1/4) from the preset's numbers: k 10 MPa, R65
        # (EI 7.434 MN m^2, 64.72 kg/m) plus 4000 kg/m of ground
        k, ei, m = 10e6, 7.434e6, 64.72 + 4000.0
        expected = (4.0 * k * ei / m ** 2) ** 0.25 * 3.6
        self.assertAlmostEqual(v, expected, delta=0.1)


# A quarter car with masses (the quarter preset's numbers), for the tests of
# the vehicle files' masses sections; {load} is the [formula]'s axle load line.
QUARTER = """[vehicle]
name = q
[formula]
sections = 1
bogies_per_section = 1
axles_per_bogie = 1
bogie_base_m = 0
bogie_centres_m = 0
section_pitch_m = 0
{load}
[body]
mass_t = 13.4
[bogie]
mass_t = 4.53
[wheelset]
mass_t = 5.52
radius_m = 0.625
[primary]
stiffness_kN_per_mm = 2.275
damping_kNs_per_m = 60
[secondary]
stiffness_kN_per_mm = 2.84
damping_kNs_per_m = 45
friction_kN = 0
"""
QUARTER_TONNES = 13.4 + 4.53 + 5.52
GRAVITY = 9.80665


def line_of(text, key):
    """The 1-based line of the first line of text that starts with key."""
    return next(i for i, ln in enumerate(text.splitlines(), 1) if ln.startswith(key))


class VehicleMassesTest(ScratchTest):
    """The [body] ... [motor] sections of vehicle files, and the presets' masses."""

    def quarter(self, name, old=None, new=None, load="axle_load_kN = 230", extra=""):
        text = QUARTER.format(load=load) + extra
        if old is not None:
            self.assertEqual(text.count(old), 1, old)
            text = text.replace(old, new)
        return self.s.file(name, text), text

    def check_bad_value(self, old, new, section_key, value, allowed):
        path, text = self.quarter("bad.ini", old, new)
        self.check_bad(["profile", "--vehicle", path], path, f"line {line_of(text, new)}",
                       section_key, f"'{value}'", allowed)

    def test_a_refusal_by_the_core_names_its_reason(self):
        # a primary spring of 1e-300 kN/mm beside the others leaves the
        # suspension's stiffness matrix singular: the core says so, not just
        # "a parameter is outside its physical range"
        path, _ = self.quarter("soft.ini", "stiffness_kN_per_mm = 2.275",
                               "stiffness_kN_per_mm = 1e-300")
        self.check_bad(["run", "--model", "vehicle", "--vehicle", path, "--duration", "0.1"],
                       path, "a parameter is outside its physical range: the suspension's "
                       "stiffness matrix is singular")

    def test_zero_or_negative_mass_stiffness_or_radius(self):
        cases = [
            ("mass_t = 13.4", "mass_t = 0", "[body] mass_t", "0"),
            ("mass_t = 4.53", "mass_t = -4.53", "[bogie] mass_t", "-4.53"),
            ("mass_t = 5.52", "mass_t = 0", "[wheelset] mass_t", "0"),
            ("stiffness_kN_per_mm = 2.275", "stiffness_kN_per_mm = 0",
             "[primary] stiffness_kN_per_mm", "0"),
            ("stiffness_kN_per_mm = 2.84", "stiffness_kN_per_mm = -2.84",
             "[secondary] stiffness_kN_per_mm", "-2.84"),
        ]
        for old, new, key, value in cases:
            with self.subTest(key=key, value=value):
                self.check_bad_value(old, new, key, value, "greater than 0")
        # a wheel or a Hertz constant far outside rolling stock's: a radius of
        # 1e-300 m used to sink the wheelset by 2e34 mm, with exit 0
        for value in ("0", "1e-300", "0.05", "2.5"):
            self.check_bad_value("radius_m = 0.625", "radius_m = " + value,
                                 "[wheelset] radius_m", value, "0.1 to 2")
        for value in ("1e-300", "0.5"):
            line = "hertz_GN_per_m1_5 = " + value
            path, text = self.quarter("hertz.ini", extra="[contact]\n" + line + "\n")
            self.check_bad(["profile", "--vehicle", path], path, f"line {line_of(text, line)}",
                           "[contact] hertz_GN_per_m1_5", f"'{value}'", "1 to 10000")

    def test_negative_damping_or_friction(self):
        self.check_bad_value("damping_kNs_per_m = 60", "damping_kNs_per_m = -1",
                             "[primary] damping_kNs_per_m", "-1", "kN s/m, 0 to")
        self.check_bad_value("friction_kN = 0", "friction_kN = -3", "[secondary] friction_kN",
                             "-3", "kN, 0 to")

    def test_motor_share_outside_0_to_1(self):
        for share in ["1.5", "-0.1", "nan"]:
            with self.subTest(share=share):
                path, text = self.quarter("motor.ini", extra="[motor]\nmass_t = 4.5\n"
                                          f"axle_share = {share}\n")
                self.check_bad(["profile", "--vehicle", path], path,
                               f"line {line_of(text, 'axle_share')}", "[motor] axle_share",
                               f"'{share}'", "0 to 1")

    def test_a_share_of_0_or_1_is_a_share(self):
        for share in ["0", "1"]:
            with self.subTest(share=share):
                path, _ = self.quarter("motor.ini", extra="[motor]\nmass_t = 1\n"
                                       f"axle_share = {share}\n",
                                       old="mass_t = 5.52", new="mass_t = 4.52")
                code, _, err = rw("profile", "--vehicle", path)
                self.assertEqual(code, 0, err)

    def test_masses_in_a_wheels_file(self):
        # a list of wheel loads has no masses, in either order of the sections
        after = self.s.file("after.ini", "[vehicle]\nname = w\n[wheels]\nwheel_m_kN = 0 : 115\n"
                            "[body]\nmass_t = 13.4\n")
        self.check_bad(["profile", "--vehicle", after], after, "line 6", "[body]", "[wheels]",
                       "no masses")
        before = self.s.file("before.ini", "[vehicle]\nname = w\n[primary]\n"
                             "stiffness_kN_per_mm = 2\n[wheels]\nwheel_m_kN = 0 : 115\n")
        self.check_bad(["profile", "--vehicle", before], before, "line 6", "[primary]",
                       "[wheels]", "no masses")

    def test_axle_load_that_disagrees_with_the_masses(self):
        # the masses weigh 23.45 t: 230.0 kN on the one axle
        path, _ = self.quarter("heavy.ini", load="axle_load_kN = 240")
        self.check_bad(["profile", "--vehicle", path], path, "axle_load_kN 240",
                       "the masses' 230.0 kN", "more than 1 %")
        path, _ = self.quarter("light.ini", load="axle_load_kN = 227.5")
        self.check_bad(["profile", "--vehicle", path], path, "axle_load_kN 227.5", "230.0 kN")
        for load in ["228", "232"]:  # within 1 % of 229.97 kN
            with self.subTest(load=load):
                path, _ = self.quarter("near.ini", load=f"axle_load_kN = {load}")
                code, _, err = rw("profile", "--vehicle", path)
                self.assertEqual(code, 0, err)

    def test_unknown_key_in_a_masses_section_lists_the_keys(self):
        path, text = self.quarter("key.ini", "radius_m = 0.625", "radius = 0.625")
        self.check_bad(["profile", "--vehicle", path], path,
                       f"line {line_of(text, 'radius =')}", "'radius'", "[wheelset]",
                       "mass_t, radius_m")
        path, text = self.quarter("key2.ini", "friction_kN = 0", "friction_N = 0")
        self.check_bad(["profile", "--vehicle", path], path, "'friction_N'",
                       "stiffness_kN_per_mm, damping_kNs_per_m, friction_kN")

    def test_incomplete_masses_still_need_the_axle_load(self):
        path, _ = self.quarter("part.ini", "mass_t = 4.53", "; no bogie mass", load="")
        self.check_bad(["profile", "--vehicle", path], path, "axle_load_kN is missing")

    def peak(self, *args):
        code, out, err = rw("profile", "--format", "json", *args)
        self.assertEqual(code, 0, err)
        return json.loads(out)["max_deflection_mm"]

    def test_masses_without_axle_load_give_the_axle_load(self):
        # 23.45 t on one axle: the constant load is half its weight per rail
        path, _ = self.quarter("noload.ini", load="")
        wheel_kn = QUARTER_TONNES * GRAVITY / 2
        self.assertAlmostEqual(self.peak("--vehicle", path),
                               self.peak("--loads", f"0:{wheel_kn:.9f}"), places=6)

    def test_quarter_car_and_presets_parse(self):
        # the quarter preset carries 230 kN on its one axle: D's and single's wheel
        self.assertAlmostEqual(self.peak("--vehicle", "quarter"),
                               self.peak("--vehicle", "single"), places=9)
        for v in ["A", "C", "D"]:
            with self.subTest(vehicle=v):
                self.assertGreater(self.peak("--vehicle", v), 0.0)

    def preset_blocks(self):
        code, out, err = rw("presets")
        self.assertEqual(code, 0, err)
        blocks, name = {}, None
        for ln in out.split("\nVehicles")[1].splitlines()[1:]:
            m = re.match(r"  (\S+): ", ln)
            if m:
                name = m.group(1)
                blocks[name] = []
            elif name:
                blocks[name].append(ln.strip())
        return blocks

    def test_presets_static_axle_loads_agree_with_their_axle_loads(self):
        blocks = self.preset_blocks()
        for v in ["A", "C", "D", "quarter"]:
            with self.subTest(vehicle=v):
                text = "\n".join(blocks[v])
                given = float(re.search(r"; axle load ([\d.]+) kN", text).group(1))
                masses = float(re.search(r"static axle load from the masses ([\d.]+) kN",
                                         text).group(1))
                self.assertLessEqual(abs(given - masses), 0.01 * masses, text)
        self.assertNotIn("masses:", "\n".join(blocks["single"]))

    def test_presets_static_axle_loads_are_the_weight_of_their_masses(self):
        # recomputed from the printed masses: sections x body + bogies x bogie
        # + axles x (wheelset + motor), times g, over the axles
        for v, lines in self.preset_blocks().items():
            text = "\n".join(lines)
            if "masses:" not in text:
                continue
            with self.subTest(vehicle=v):
                s, b, a = map(int, re.search(r"(\d+) section\(s\) x (\d+) bogies x (\d+) axles",
                                             text).groups())
                body = float(re.search(r"masses: body ([\d.]+) t", text).group(1))
                bogie = float(re.search(r"; bogie ([\d.]+) t", text).group(1))
                wheelset = float(re.search(r"; wheelset ([\d.]+) t", text).group(1))
                motor = re.search(r"; motor ([\d.]+) t per axle", text)
                axle_mass = wheelset + (float(motor.group(1)) if motor else 0.0)
                weight = (s * body + s * b * bogie + s * b * a * axle_mass) * GRAVITY / (s * b * a)
                printed = float(re.search(r"from the masses ([\d.]+) kN", text).group(1))
                self.assertAlmostEqual(printed, weight, delta=0.05)


class RunTest(ScratchTest):
    def test_file_size_limit_fails_the_write_and_leaves_nothing(self):
        d = tempfile.mkdtemp(dir=self.s.path)

        def limit():  # ulimit -f 4
            resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

        p = subprocess.run([RAILWAVE, "run", "--distance", "100", "--out", "big.csv"],
                           capture_output=True, text=True, cwd=d, preexec_fn=limit, timeout=60)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(p.stdout, "")
        lines = p.stderr.splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn("'big.csv'", lines[0])
        self.assertIn(os.strerror(27), lines[0])  # EFBIG: File too large
        self.assertEqual(os.listdir(d), [])

    def test_an_interval_longer_than_the_run_gives_a_row_at_each_end(self):
        # 1000 s over a 1e-20 s step does not fit a long: lround gave
        # LONG_MIN, so a row every step (101 rows instead of 2)
        for dt in ("1e-20", "1e-3"):
            code, out, err = rw("run", "--duration", "1e-18" if dt == "1e-20" else "0.01",
                                "--dt", dt, "--interval", "1000")
            self.assertEqual(code, 0, err)
            self.assertEqual(len(rows(out)[1:]), 2, out)

    def test_interrupted_write_leaves_no_temporary_file(self):
        d = tempfile.mkdtemp(dir=self.s.path)
        # a few MB of rows, then Ctrl-C the moment the temporary file appears
        p = subprocess.Popen([RAILWAVE, "run", "--duration", "60", "--interval", "1e-9",
                              "--out", "run.csv"], cwd=d, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        seen = False
        end = time.monotonic() + 120
        while p.poll() is None and time.monotonic() < end:
            if any(n.startswith(".run.csv.part-") for n in os.listdir(d)):
                seen = True
                p.send_signal(signal.SIGINT)
                break
            time.sleep(0.0005)
        p.wait(timeout=60)
        self.assertEqual([n for n in os.listdir(d) if n != "run.csv"], [])
        if os.path.exists(os.path.join(d, "run.csv")):  # whole, if at all
            with open(os.path.join(d, "run.csv")) as f:
                last = f.read().splitlines()[-1]
            self.assertAlmostEqual(float(last.split(",")[0]), 60.0, places=6)
        if not seen:
            self.skipTest("the write finished before the temporary file was seen")

    def test_out_and_snapshot_write_through_links_devices_and_pipes(self):
        """Issue 11, item 2: run --out and --snapshot into /dev/stdout (a
        pipe), /dev/null, a FIFO and through a symlink: the bytes of a run to
        a plain file, and the link, device or FIFO left as it was."""
        import stat as st
        d = tempfile.mkdtemp(dir=self.s.path)
        base = ["run", "--distance", "5"]
        plain = os.path.join(d, "plain.csv")
        code, _, err = rw(*base, "--out", plain, "--snapshot", "0.05", plain + ".snap")
        self.assertEqual(code, 0, err)
        want, want_snap = rw_bytes(*base)[1], open(plain + ".snap", "rb").read()
        self.assertEqual(open(plain, "rb").read(), want)
        p = subprocess.run([RAILWAVE, *base, "--out", "/dev/stdout"], capture_output=True,
                           timeout=60)
        self.assertEqual((p.returncode, p.stdout), (0, want), p.stderr)
        code, _, err = rw(*base, "--out", "/dev/null", "--snapshot", "0.05", "/dev/null")
        self.assertEqual(code, 0, err)
        self.assertTrue(st.S_ISCHR(os.stat("/dev/null").st_mode))
        target, link = os.path.join(d, "t.csv"), os.path.join(d, "l.csv")
        os.symlink("t.csv", link)
        code, _, err = rw(*base, "--snapshot", "0.05", link)
        self.assertEqual(code, 0, err)
        self.assertTrue(os.path.islink(link))
        self.assertEqual(open(target, "rb").read(), want_snap)
        fifo = os.path.join(d, "f.csv")
        os.mkfifo(fifo)
        p = subprocess.Popen([RAILWAVE, *base, "--out", fifo], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE)
        with open(fifo, "rb") as f:
            got = f.read()
        self.assertEqual(p.wait(timeout=60), 0, p.stderr.read())
        p.stderr.close()
        self.assertEqual(got, want)
        self.assertTrue(st.S_ISFIFO(os.stat(fifo).st_mode))
        self.assertEqual([n for n in os.listdir(d) if ".part" in n], [])

    def test_out_is_written_whole(self):
        out = os.path.join(self.s.path, "run.csv")
        snap = os.path.join(self.s.path, "snap.csv")
        code, so, err = rw("run", "--track", "transition", "--start", "80", "--distance", "40",
                           "--speed", "144", "--out", out, "--snapshot", "0.5", snap)
        self.assertEqual(code, 0, err)
        self.assertEqual(so, "")
        with open(out) as f:
            r = rows(f.read())
        self.assertEqual(r[0], ["t_s", "x_m", "w_mm"])
        # 40 m at 40 m/s = 1 s, a row every ms plus the start
        self.assertEqual(len(r) - 1, 1001)
        self.assertAlmostEqual(float(r[-1][0]), 1.0, places=6)
        self.assertAlmostEqual(float(r[-1][1]), 120.0, places=6)
        for row in r[1:]:
            self.assertEqual(len(row), 3)
        # softer embankment before x = 100 m than on the bridge after 110 m
        w_before = float(r[100][2])
        w_after = float(r[-1][2])
        self.assertGreater(w_before, 1.5 * w_after)
        with open(snap) as f:
            sr = rows(f.read())
        self.assertEqual(sr[0], ["x_m", "w_mm"])
        self.assertGreater(len(sr), 50)
        leftovers = [n for n in os.listdir(self.s.path) if n.startswith(".railwave")]
        self.assertEqual(leftovers, [])

    def test_out_into_missing_directory_fails_cleanly(self):
        # refused as bad input before the run, naming the missing directory
        out = os.path.join(self.s.path, "no", "such", "dir", "run.csv")
        code, so, err = rw("run", "--distance", "5", "--out", out)
        self.assertEqual(code, 2, err)
        self.assertEqual(so, "")
        self.assertEqual(len(err.splitlines()), 1)
        self.assertIn("its directory '%s' does not exist" % os.path.dirname(out), err)
        self.assertFalse(os.path.exists(out))

    def test_user_files(self):
        veh = self.s.file("two.ini", "; two wheels, explicit\n[vehicle]\nname = pair\n"
                                     "[wheels]\nwheel_m_kN = 0 : 100\nwheel_m_kN = -1.8 : 100\n")
        trk = self.s.file("mine.ini", "[track]\nrail = UIC60\nmodulus_MPa = 40\n"
                                      "[segments]\n20 = 80 : 40\n[joints]\nspacing_m = 12.5\n"
                                      "[random]\nlo_MPa = 55\nhi_MPa = 236\ncorr_m = 3\n"
                                      "seed = 7\n")
        code, out, err = rw("run", "--track", trk, "--vehicle", veh, "--distance", "20")
        self.assertEqual(code, 0, err)
        self.assertEqual(out.splitlines()[0], "t_s,x_m,w_mm")
        code, out, err = rw("profile", "--vehicle", veh, "--format", "json")
        self.assertEqual(code, 0, err)
        j = json.loads(out)
        self.assertEqual(j["inputs"]["vehicle"], "pair")
        self.assertEqual([w["offset_m"] for w in j["inputs"]["wheels"]], [0, -1.8])

    def test_run_is_deterministic(self):
        args = ["run", "--random-stiffness", "55:236:3:42", "--joints", "25", "--distance", "30",
                "--vehicle", "D", "--speed", "90"]
        a, b = rw_bytes(*args), rw_bytes(*args)
        self.assertEqual(a[0], 0)
        self.assertEqual(a, b)
        self.assertGreater(len(a[1]), 1000)


class SweepTest(unittest.TestCase):
    ARGS = ["sweep", "--vehicles", "A,C,D", "--seasons", "summer,winter", "--speeds",
            "60:120:10", "--method", "fe"]

    def test_row_count_and_columns(self):
        code, out, err = rw(*self.ARGS)
        self.assertEqual(code, 0, err)
        r = rows(out)
        self.assertEqual(r[0][:4], ["vehicle", "season", "modulus_MPa", "speed_kmh"])
        for k in JSON_KEYS:
            self.assertIn(k, r[0])
        self.assertEqual(len(r) - 1, 3 * 2 * 7)
        self.assertEqual([row[0] for row in r[1:15]], ["A"] * 14)
        self.assertEqual({row[1] for row in r[1:]}, {"summer", "winter"})

    def test_sweep_keys_match_profile_json(self):
        _, out, _ = rw("sweep", "--vehicles", "A", "--speeds", "100", "--seasons", "summer")
        header, row = rows(out)[0], rows(out)[1]
        _, js, _ = rw("profile", "--format", "json")
        j = json.loads(js)
        for k, v in zip(header[4:], row[4:]):
            self.assertIn(k, j)
            self.assertAlmostEqual(float(v), j[k], delta=1e-5 * max(1.0, abs(j[k])))

    def test_sweep_is_deterministic(self):
        a, b = rw_bytes(*self.ARGS), rw_bytes(*self.ARGS)
        self.assertEqual(a[0], 0)
        self.assertEqual(a, b)

    def test_custom_moduli(self):
        code, out, err = rw("sweep", "--moduli", "24,56,92", "--vehicles", "A", "--speeds",
                            "80:100:10")
        self.assertEqual(code, 0, err)
        r = rows(out)
        self.assertEqual(len(r) - 1, 9)
        self.assertEqual({row[1] for row in r[1:]}, {"custom"})


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        print("usage: cli_test.py /path/to/railwave [unittest options]", file=sys.stderr)
        return 2
    RAILWAVE = os.path.abspath(sys.argv[1])
    prog = unittest.main(argv=[sys.argv[0], *sys.argv[2:]], exit=False, verbosity=1)
    return 0 if prog.result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
