#!/usr/bin/env python3
"""The paper's vehicles on the paper's track, against the paper's claims.

Paper section 2.4 quotes the literature's 1.5-3.0 mm for the largest rail
deflection under freight rolling stock and reports 1.8-2.6 mm for its own
model, for summer moduli of 24-56 MPa and winter moduli of 92-100 MPa
(Table 1). With constant wheel loads on the Euler-Bernoulli beam on a
Winkler foundation (the model railwave computes), deflection scales as
k^(-3/4) and hardly depends on speed, since v/v_cr < 0.06 at 60-120 km/h
(PHYSICS.md section 2). So:

* at the soft end of summer (24 MPa) every preset lands inside 1.5-3.0 mm;
* at the stiff end of summer (56 MPa) every preset falls below 1.5 mm: the
  2.3 times stiffer foundation gives 0.53 of the deflection;
* in winter (92 and 100 MPa) every preset is far below, under 1 mm;
* between 60 and 120 km/h the deflection changes by less than 0.5 %: the
  model shows no resonance at 60 or 80 km/h. The paper's peaks need the
  vehicle's masses, suspension and irregularities, which this model does
  not include; railwave does not tune its results towards them.

The assertions are on those bands, not on railwave's own numbers, so they
test the model's physics rather than repeat its output.
"""
import csv
import io
import subprocess
import sys
import unittest

EXE = None


def sweep(*args):
    out = subprocess.run([EXE, "sweep", *args], capture_output=True, text=True, check=True)
    return list(csv.DictReader(io.StringIO(out.stdout)))


class PresetsAgainstPaperRange(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rows = sweep("--method", "exact", "--vehicles", "A,C,D",
                         "--moduli", "24,56,92,100", "--speeds", "60:120:20")

    def cases(self, modulus):
        return [r for r in self.rows if float(r["modulus_MPa"]) == modulus]

    def test_soft_summer_lands_in_the_literature_range(self):
        for r in self.cases(24):
            with self.subTest(vehicle=r["vehicle"], speed=r["speed_kmh"]):
                self.assertTrue(1.5 <= float(r["max_deflection_mm"]) <= 3.0, r)

    def test_stiff_summer_falls_below_the_range(self):
        for r in self.cases(56):
            with self.subTest(vehicle=r["vehicle"], speed=r["speed_kmh"]):
                w = float(r["max_deflection_mm"])
                self.assertLess(w, 1.5, r)
                # k^(-3/4) between 24 and 56 MPa, within the few per cent that
                # neighbouring wheels shift as the line shortens
                soft = next(s for s in self.cases(24) if s["vehicle"] == r["vehicle"]
                            and s["speed_kmh"] == r["speed_kmh"])
                ratio = w / float(soft["max_deflection_mm"])
                self.assertAlmostEqual(ratio, (24 / 56) ** 0.75, delta=0.05)

    def test_winter_is_far_below_the_range(self):
        for m in (92, 100):
            for r in self.cases(m):
                with self.subTest(vehicle=r["vehicle"], modulus=m, speed=r["speed_kmh"]):
                    self.assertLess(float(r["max_deflection_mm"]), 1.0, r)

    def test_no_resonance_between_60_and_120_kmh(self):
        for r in self.rows:
            self.assertLess(float(r["speed_ratio"]), 0.06, r)
        for v in ("A", "C", "D"):
            for m in (24, 56, 92, 100):
                w = [float(r["max_deflection_mm"]) for r in self.rows
                     if r["vehicle"] == v and float(r["modulus_MPa"]) == m]
                self.assertEqual(len(w), 4)
                self.assertLess((max(w) - min(w)) / max(w), 0.005, (v, m, w))

    def test_time_domain_agrees_with_exact_on_these_cases(self):
        fe = sweep("--method", "fe", "--vehicles", "A,C,D", "--moduli", "24,92",
                   "--speeds", "120")
        for r in fe:
            ex = next(x for x in self.rows if x["vehicle"] == r["vehicle"]
                      and float(x["modulus_MPa"]) == float(r["modulus_MPa"])
                      and float(x["speed_kmh"]) == 120)
            w_fe, w_ex = float(r["max_deflection_mm"]), float(ex["max_deflection_mm"])
            self.assertLess(abs(w_fe - w_ex), 0.01 * w_ex, (r, ex))


class LayeredPresetsAgainstTheirRanges(unittest.TestCase):
    """The layered presets' static moduli (pads and ballast, and subgrade, in
    series over the sleeper spacing: the modulus a sweep of the track alone
    runs at) inside the ranges their files claim: Zhai, Wang & Lin's track
    in the paper's summer range (Table 1: 24-56 MPa), the concrete-sleeper
    tracks in the 98-108 MPa of the Russian design tables for R65 on
    concrete sleepers (PHYSICS.md section 3)."""

    def modulus(self, track):
        rows = sweep("--track", track, "--vehicles", "A", "--speeds", "60")
        self.assertEqual(len(rows), 1, rows)
        return float(rows[0]["modulus_MPa"])

    def test_zhai_in_the_summer_range(self):
        self.assertTrue(24 <= self.modulus("zhai") <= 56)

    def test_concrete_in_the_design_tables_range(self):
        for track in ("concrete", "concrete-timoshenko"):
            with self.subTest(track=track):
                self.assertTrue(98 <= self.modulus(track) <= 108)


if __name__ == "__main__":
    EXE = sys.argv.pop(1)
    unittest.main(verbosity=2)
