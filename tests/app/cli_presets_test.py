#!/usr/bin/env python3
"""railwave presets: what it lists, from any working directory, and the soft
track's critical speed from its numbers.

    python3 tests/app/cli_presets_test.py /path/to/railwave

Drives the real program. The presets against the paper are
presets_test.py's, their masses cli_vehicle_test.py's. Standard library
only; the shared helpers are in cli_common.py.
"""
import json
import sys
import unittest

import cli_common as cli
from cli_common import rw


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


if __name__ == "__main__":
    sys.exit(cli.main())
