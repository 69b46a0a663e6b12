#!/usr/bin/env python3
"""The command line in general: the top level, the help texts, and the
refusal of bad options and numbers whatever the command.

    python3 tests/app/cli_general_test.py /path/to/railwave

Drives the real program: every bad input gives exit status 2, exactly one
line on standard error naming the offending value, and nothing on standard
output; the help goes to standard output and fails on a full disk.
Standard library only; the shared helpers are in cli_common.py.
"""
import os
import subprocess
import sys
import unittest

import cli_common as cli
from cli_common import CliTest, rw


class BadInputTest(CliTest):
    """Every bad input: exit 2, one line on stderr naming the value, empty stdout."""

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

    def test_coarse_element_or_step_names_the_limit(self):
        self.check_bad(["profile", "--method", "fe", "--vehicle", "single", "--element", "2"],
                       "--element 2 m", "at most --element 0.")
        self.check_bad(["run", "--dt", "0.5"], "--dt 0.5 s", "at most", "--dt 0.00")

    def test_conflicting_options(self):
        self.check_bad(["profile", "--vehicle", "A", "--loads", "0:100"], "--loads", "--vehicle")
        self.check_bad(["profile", "--loads", "0:100", "--axle-load", "200"], "--axle-load")
        self.check_bad(["sweep", "--seasons", "summer", "--moduli", "30"], "--seasons", "--moduli")
        self.check_bad(["sweep", "--vehicles", "A", "--vehicle", "C"], "--vehicles", "--vehicle")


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
                p = subprocess.run([cli.RAILWAVE, *args], stdout=full, stderr=subprocess.PIPE,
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


if __name__ == "__main__":
    sys.exit(cli.main())
