#!/usr/bin/env python3
"""railwave profile: the columns and keys of its CSV and JSON, the exact and
the finite-element profiles against each other, and its refusals.

    python3 tests/app/cli_profile_test.py /path/to/railwave

Drives the real program: the exact and the finite-element profiles agree
within the 1 % of the peak the core promises; overrides and section moduli
move the answer as they must; a refusal is exit status 2 and one line
naming the value. Standard library only; the shared helpers are in
cli_common.py.
"""
import json
import sys
import unittest

import cli_common as cli
from cli_common import JSON_KEYS, CliTest, rows, rw


PROFILE_HEADER = "xi_m,w_mm,moment_kNm,foot_stress_MPa,head_stress_MPa,pressure_kN_per_m"
MODEL = "constant moving loads on Euler-Bernoulli beam on viscoelastic Winkler foundation"


def profile_columns(text):
    """The profile CSV as a list of float rows (header dropped)."""
    r = rows(text)
    return [[float(v) for v in row] for row in r[1:]]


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


class ProfileBadInputTest(CliTest):
    """What profile refuses: exit 2, one line naming the value."""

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

    def test_huge_row_count_is_short(self):
        line = self.check_bad(["profile", "--step", "1e-300"], "--step 1e-300", "4.5e+301")
        self.assertLess(len(line), 200)

    def test_profile_needs_uniform_track(self):
        self.check_bad(["profile", "--track", "transition"], "transition", "uniform")


if __name__ == "__main__":
    sys.exit(cli.main())
