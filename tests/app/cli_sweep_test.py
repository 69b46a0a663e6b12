#!/usr/bin/env python3
"""railwave sweep: its rows and columns against profile, identical reruns,
and its refusals.

    python3 tests/app/cli_sweep_test.py /path/to/railwave

Drives the real program: the rows of every case, the keys of profile's
JSON with its values; identical reruns; a refusal is exit status 2 and one
line naming the value. Shards, merge and resume are shard_test.py's, Monte
Carlo montecarlo_test.py's. Standard library only; the shared helpers are
in cli_common.py.
"""
import json
import sys
import unittest

import cli_common as cli
from cli_common import JSON_KEYS, CliTest, rows, rw, rw_bytes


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


class SweepBadInputTest(CliTest):
    """What sweep refuses: exit 2, one line naming the value."""

    def test_fe_sweep_undamped_at_critical_speed_refused_at_once(self):
        line = self.check_bad(["sweep", "--method", "fe", "--damping", "0", "--speeds", "2400"],
                              "2400 km/h", "critical speed", "2312.")
        _, _, exact = rw("sweep", "--method", "exact", "--damping", "0", "--speeds", "2400")
        self.assertEqual(line, exact.strip(), "one message for both methods")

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


if __name__ == "__main__":
    sys.exit(cli.main())
