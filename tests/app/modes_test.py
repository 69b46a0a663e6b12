#!/usr/bin/env python3
"""railwave modes against independent solutions, and what its user sees.

    python3 tests/app/modes_test.py /path/to/railwave

Drives the real program. The natural frequencies on rigid track are checked
against a generalised eigenproblem written out here from the preset files'
numbers (the vehicle on one rail: half of every mass, inertia and spring;
the contact springs linearised at the static wheel load with Zhai's
constant), within 0.1 % (the program prints 6 significant digits, and both
sides solve the same linear model exactly, so 0.1 % leaves room only for
printing), the damping ratios within 1 %; P2 against a bisection of its
equation written here, within 0.1 %; coincidence speeds recomputed by hand.
Then the formats, the refusals (exit 2, one line, nothing on standard
output) and --out (whole or not at all). The eigenvalue checks need numpy
(Debian's python3-numpy) and are skipped without it; the rest uses the
standard library only.
"""
import configparser
import csv
import io
import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import unittest

try:
    import numpy
except ImportError:  # the eigenvalue checks are skipped
    numpy = None

RAILWAVE = None  # set from argv in main
ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets",
                      "vehicles")

GRAVITY = 9.80665
# The rails and seasons of the presets: R65 (GOST 8161-75, E = 2.1e11 Pa,
# I = 3540 cm^4) and UIC60 (EN 13674-1, I = 3055 cm^4); paper Table 1's
# season defaults, the lower ends of their ranges.
RAILS = {"R65": (2.1e11 * 3540e-8, 64.72), "UIC60": (2.1e11 * 3055e-8, 60.21)}
SEASONS = {"summer": 24e6, "winter": 92e6}
KMH = 3.6  # km/h per m/s

FREQ_TOL = 1e-3
DAMPING_TOL = 1e-2
P2_TOL = 1e-3
# a speed printed with 6 significant digits, recomputed from printed values
SPEED_TOL = 1e-5


def rw(*args, cwd=None, env=None):
    """Runs railwave; returns (exit status, stdout, stderr) as text."""
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, cwd=cwd, env=env,
                       timeout=60)
    return p.returncode, p.stdout, p.stderr


def modes_json(*args):
    code, out, err = rw("modes", "--format", "json", *args)
    assert code == 0, (args, err)
    return json.loads(out)


class Vehicle:
    """A preset's numbers from its INI file, whole-vehicle SI values."""

    def __init__(self, name):
        ini = configparser.ConfigParser(inline_comment_prefixes=(";",))
        with open(os.path.join(ASSETS, name + ".ini"), encoding="utf-8") as f:
            ini.read_file(f)
        f = ini["formula"]
        self.sections = int(f["sections"])
        self.bogies = int(f["bogies_per_section"])
        self.axles = int(f["axles_per_bogie"])
        self.base = float(f["bogie_base_m"])
        self.centres = float(f["bogie_centres_m"])

        def num(section, key, scale, default=None):
            if default is not None and not ini.has_option(section, key):
                return default
            return float(ini[section][key]) * scale

        self.body = num("body", "mass_t", 1e3)
        self.body_j = num("body", "pitch_inertia_tm2", 1e3, 0.0)
        self.bogie = num("bogie", "mass_t", 1e3)
        self.bogie_j = num("bogie", "pitch_inertia_tm2", 1e3, 0.0)
        self.wheelset = num("wheelset", "mass_t", 1e3)
        self.radius = num("wheelset", "radius_m", 1.0)
        self.kp = num("primary", "stiffness_kN_per_mm", 1e6)
        self.cp = num("primary", "damping_kNs_per_m", 1e3, 0.0)
        self.ks = num("secondary", "stiffness_kN_per_mm", 1e6)
        self.cs = num("secondary", "damping_kNs_per_m", 1e3, 0.0)
        # none of the presets has a motor or its own Hertz constant
        assert not ini.has_section("motor") and not ini.has_section("contact"), name

    def wheel_load(self):
        """The static load of one wheel, N: the weight on one rail over
        the wheels of that rail (the presets are symmetric)."""
        s, b, a = self.sections, self.bogies, self.axles
        mass = s * self.body + s * b * self.bogie + s * b * a * self.wheelset
        return mass * GRAVITY / (s * b * a) / 2

    def hertz_stiffness(self):
        """Zhai: G = 4.57e-8 R^-0.149, C_H = G^-1.5; k_H = 1.5 C_H^(2/3) P0^(1/3)."""
        g = 4.57e-8 * self.radius ** -0.149
        ch = g ** -1.5
        return 1.5 * ch ** (2 / 3) * self.wheel_load() ** (1 / 3)

    def unsprung(self):
        """The wheelset's mass on one rail, kg."""
        return self.wheelset / 2


def vehicle_matrices(v):
    """M, C, K of the vehicle on one rail, written out by degree of freedom.

    Per section: body bounce z_c and, on two or more bogies, pitch phi_c;
    per bogie: bounce z_b and, with two or more axles, pitch phi_b; per
    wheelset: bounce z_w. z down, pitch nose-down, so a point x ahead of a
    centre moves z + x phi. A secondary spring ks/2 joins the body at the
    bogie centre (x = lc ahead of the body's centre) to the bogie: it adds
    ks/2 [1, lc, -1] [1, lc, -1]' over (z_c, phi_c, z_b); a primary spring
    kp/2 joins the bogie at the axle (x = la) to the wheelset, kp/2 [1, la,
    -1] [1, la, -1]' over (z_b, phi_b, z_w); each wheelset stands on its
    contact spring k_H to rigid ground."""
    s_n, b_n, a_n = v.sections, v.bogies, v.axles
    dofs = []

    def dof(kind):
        dofs.append(kind)
        return len(dofs) - 1

    mass = {}
    body_z, body_p, bog_z, bog_p, wheel = [], [], [], [], []
    for s in range(s_n):
        body_z.append(dof("body bounce"))
        mass[body_z[-1]] = v.body / 2
        body_p.append(dof("body pitch") if b_n > 1 else None)
        if b_n > 1:
            mass[body_p[-1]] = v.body_j / 2
    for g in range(s_n * b_n):
        bog_z.append(dof("bogie bounce"))
        mass[bog_z[-1]] = v.bogie / 2
        bog_p.append(dof("bogie pitch") if a_n > 1 else None)
        if a_n > 1:
            mass[bog_p[-1]] = v.bogie_j / 2
    for w in range(s_n * b_n * a_n):
        wheel.append(dof("wheelset bounce"))
        mass[wheel[-1]] = v.unsprung()
    n = len(dofs)
    M = numpy.diag([mass[i] for i in range(n)])
    K = numpy.zeros((n, n))
    C = numpy.zeros((n, n))

    def spring(idx, coef, k, c):
        for i, ci in zip(idx, coef):
            if i is None:
                continue
            for j, cj in zip(idx, coef):
                if j is None:
                    continue
                K[i, j] += k * ci * cj
                C[i, j] += c * ci * cj

    for g in range(s_n * b_n):
        s, b = divmod(g, b_n)
        lc = (0.5 * (b_n - 1) - b) * v.centres  # the leading bogie ahead
        spring((body_z[s], body_p[s], bog_z[g]), (1.0, lc, -1.0), v.ks / 2, v.cs / 2)
        for a in range(a_n):
            la = (0.5 * (a_n - 1) - a) * (v.base / (a_n - 1) if a_n > 1 else 0.0)
            spring((bog_z[g], bog_p[g], wheel[g * a_n + a]), (1.0, la, -1.0), v.kp / 2,
                   v.cp / 2)
    kh = v.hertz_stiffness()
    for w in wheel:
        K[w, w] += kh
    return M, C, K


def quarter_matrices(v):
    """The quarter car's 3 x 3 matrices in full: body, bogie, wheelset."""
    ks, kp, kh = v.ks / 2, v.kp / 2, v.hertz_stiffness()
    cs, cp = v.cs / 2, v.cp / 2
    M = numpy.diag([v.body / 2, v.bogie / 2, v.unsprung()])
    K = numpy.array([[ks, -ks, 0.0], [-ks, ks + kp, -kp], [0.0, -kp, kp + kh]])
    C = numpy.array([[cs, -cs, 0.0], [-cs, cs + cp, -cp], [0.0, -cp, cp]])
    return M, C, K


def natural_modes(M, C, K):
    """(frequency Hz, damping ratio) of K phi = w^2 M phi, ascending."""
    # M is diagonal and positive: the symmetric form M^-1/2 K M^-1/2
    r = 1.0 / numpy.sqrt(numpy.diag(M))
    w2, vec = numpy.linalg.eigh(K * r[:, None] * r[None, :])
    out = []
    for i in numpy.argsort(w2):
        phi = vec[:, i] * r
        w = math.sqrt(w2[i])
        zeta = (phi @ C @ phi) / (2 * w * (phi @ M @ phi))
        out.append((w / (2 * math.pi), zeta))
    return out


def p2_bisection(ei, mass, modulus, unsprung, k_contact):
    """The root of m w^2 = (1 / (8 EI beta^3) + 1 / k_H)^-1, beta^4 =
    (k - m_r w^2) / (4 EI), below the foundation's frequency sqrt(k / m_r):
    the left side rises from 0, the right falls to 0 there."""
    def gap(w):
        beta = ((modulus - mass * w * w) / (4 * ei)) ** 0.25
        k_track = 8 * ei * beta ** 3
        return unsprung * w * w - 1 / (1 / k_track + 1 / k_contact)

    lo, hi = 0.0, math.sqrt(modulus / mass)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if gap(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi) / (2 * math.pi)


def close(a, b, tol):
    return abs(a - b) <= tol * abs(b)


@unittest.skipIf(numpy is None, "numpy is not installed (python3-numpy)")
class RigidTrackEigenvalues(unittest.TestCase):
    def compare(self, vehicle, M, C, K):
        expected = natural_modes(M, C, K)
        got = modes_json("--vehicle", vehicle)["rigid_track"]
        self.assertEqual(len(got), len(expected))
        freqs = [m["frequency_Hz"] for m in got]
        self.assertEqual(freqs, sorted(freqs), "ascending")
        for i, (m, (f, zeta)) in enumerate(zip(got, expected)):
            with self.subTest(vehicle=vehicle, mode=i + 1, name=m["name"]):
                self.assertTrue(close(m["frequency_Hz"], f, FREQ_TOL),
                                "%g Hz, expected %g" % (m["frequency_Hz"], f))
                self.assertTrue(close(m["damping_ratio"], zeta, DAMPING_TOL),
                                "damping %g, expected %g" % (m["damping_ratio"], zeta))
        return got

    def test_quarter_car_frequencies_within_0_1_percent_of_the_3x3_eigenproblem(self):
        got = self.compare("quarter", *quarter_matrices(Vehicle("quarter")))
        self.assertEqual([m["name"] for m in got],
                         ["body bounce", "bogie bounce", "wheelset bounce"])

    def test_locomotive_D_all_20_frequencies_within_0_1_percent(self):
        M, C, K = vehicle_matrices(Vehicle("D"))
        self.assertEqual(M.shape, (20, 20))  # 2 x (2 + 2 x (2 + 2 x 1))
        got = self.compare("D", M, C, K)
        # PHYSICS.md 4: body modes 1-2 Hz, bogie modes 3-12 Hz
        for m in got:
            if m["name"].startswith("bod"):
                self.assertTrue(1.0 <= m["frequency_Hz"] <= 2.0, m)
            elif m["name"].startswith("bogie"):
                self.assertTrue(3.0 <= m["frequency_Hz"] <= 12.0, m)

    def test_locomotives_A_and_C_within_0_1_percent(self):
        # A: three-axle bogies (a middle axle at the bogie centre)
        for name in ("A", "C"):
            self.compare(name, *vehicle_matrices(Vehicle(name)))

    def test_the_quarter_matrices_agree_with_the_general_ones(self):
        v = Vehicle("quarter")
        for a, b in zip(quarter_matrices(v), vehicle_matrices(v)):
            self.assertTrue(numpy.allclose(a, b, rtol=1e-14, atol=0.0))

    def test_axle_load_scales_the_body_mass(self):
        # 250 kN instead of 230: the body takes the whole difference
        v = Vehicle("D")
        axles = v.sections * v.bogies * v.axles
        body = (250e3 * axles / GRAVITY - axles * v.wheelset
                - v.sections * v.bogies * v.bogie) / v.sections
        v.body_j *= body / v.body
        v.body = body
        expected = natural_modes(*vehicle_matrices(v))
        got = modes_json("--vehicle", "D", "--axle-load", "250")["rigid_track"]
        for m, (f, _) in zip(got, expected):
            self.assertTrue(close(m["frequency_Hz"], f, FREQ_TOL), (m, f))


class P2Frequency(unittest.TestCase):
    def check(self, vehicle, rail, modulus, added, *args):
        v = Vehicle(vehicle)
        ei, mass = RAILS[rail]
        f = p2_bisection(ei, mass + added, modulus, v.unsprung(), v.hertz_stiffness())
        d = modes_json("--vehicle", vehicle, *args)
        self.assertTrue(close(d["track"]["ei_MNm2"], ei * 1e-6, 1e-5), d["track"])
        self.assertTrue(close(d["track"]["mass_kg_per_m"], mass + added, 1e-5), d["track"])
        self.assertTrue(close(d["p2_frequency_Hz"], f, P2_TOL),
                        "%s %s: %g Hz, expected %g" % (vehicle, args, d["p2_frequency_Hz"], f))
        # one wheelset mass and one static load: one P2 for every wheelset
        axles = v.sections * v.bogies * v.axles
        self.assertEqual(len(d["p2"]), 1)
        p = d["p2"][0]
        self.assertEqual(p["wheelsets"], list(range(1, axles + 1)))
        self.assertTrue(close(p["unsprung_mass_kg"], v.unsprung(), 1e-5))
        self.assertTrue(close(p["wheel_load_kN"], v.wheel_load() * 1e-3, 1e-5))
        self.assertTrue(close(p["contact_stiffness_MN_per_m"], v.hertz_stiffness() * 1e-6, 1e-5))
        return f

    def test_p2_within_0_1_percent_of_an_independent_bisection(self):
        for vehicle in ("quarter", "A", "C", "D"):
            for season, modulus in SEASONS.items():
                with self.subTest(vehicle=vehicle, season=season):
                    self.check(vehicle, "R65", modulus, 0.0, "--season", season)

    def test_p2_with_the_rail_the_modulus_and_the_added_mass_given(self):
        self.check("D", "UIC60", 50e6, 300.0, "--rail", "UIC60", "--modulus", "50",
                   "--added-mass", "300")

    def test_p2_rises_with_the_modulus_and_falls_with_the_added_mass(self):
        f = [modes_json("--modulus", k)["p2_frequency_Hz"] for k in ("24", "56", "92")]
        self.assertLess(f[0], f[1])
        self.assertLess(f[1], f[2])
        self.assertLess(modes_json("--added-mass", "500")["p2_frequency_Hz"],
                        modes_json()["p2_frequency_Hz"])

    def test_a_track_whose_modulus_varies_gives_the_range(self):
        code, out, err = rw("modes", "--vehicle", "C", "--track", "transition")
        self.assertEqual(code, 0, err)
        self.assertIn("varies from 24 to 150 MPa", out)
        d = modes_json("--vehicle", "C", "--track", "transition")
        self.assertTrue(d["track"]["modulus_varies"])
        v = Vehicle("C")
        lo, hi = (p2_bisection(*RAILS["R65"], k, v.unsprung(), v.hertz_stiffness())
                  for k in (24e6, 150e6))
        self.assertTrue(close(d["p2_range_Hz"][0], lo, P2_TOL))
        self.assertTrue(close(d["p2_range_Hz"][1], hi, P2_TOL))


class Coincidences(unittest.TestCase):
    def test_wheel_harmonic_on_p2_at_the_speed_computed_by_hand(self):
        # D on summer track: P2 from the bisection; the 4th wheel harmonic
        # has the wavelength 2 pi R / 4, so it meets P2 at v = f 2 pi R / 4
        v = Vehicle("D")
        f = p2_bisection(*RAILS["R65"], SEASONS["summer"], v.unsprung(), v.hertz_stiffness())
        speed = f * 2 * math.pi * v.radius / 4 * KMH
        self.assertTrue(60 <= speed <= 160, speed)  # about 74 km/h
        d = modes_json("--vehicle", "D")
        hits = [c for c in d["coincidences"]
                if c["excitation"] == "wheel harmonic 4" and c["mode"] == "P2"]
        self.assertEqual(len(hits), 1, d["coincidences"])
        self.assertTrue(close(hits[0]["speed_kmh"], speed, P2_TOL), (hits, speed))

    def test_first_wheel_harmonic_on_the_bogie_bounce_of_the_quarter_car(self):
        if numpy is None:
            self.skipTest("numpy is not installed")
        v = Vehicle("quarter")
        f_bogie = natural_modes(*quarter_matrices(v))[1][0]
        speed = f_bogie * 2 * math.pi * v.radius * KMH  # about 80 km/h
        d = modes_json("--vehicle", "quarter")
        hits = [c for c in d["coincidences"]
                if c["excitation"] == "wheel harmonic 1" and c["mode"] == "bogie bounce"]
        self.assertEqual(len(hits), 1)
        self.assertTrue(close(hits[0]["speed_kmh"], speed, FREQ_TOL), (hits, speed))

    def test_every_meeting_in_the_range_is_listed_sorted_and_no_other(self):
        for args in (["--vehicle", "D"], ["--vehicle", "A", "--track", "jointed"],
                     ["--vehicle", "C", "--season", "winter", "--speeds", "20:250",
                      "--harmonics", "20"]):
            with self.subTest(args=args):
                d = modes_json(*args)
                vmin, vmax = d["speed_range_kmh"]
                # the targets: body and bogie modes (one per frequency) and P2
                targets = {}
                for m in d["rigid_track"]:
                    if not m["name"].startswith("wheelset"):
                        targets.setdefault(round(m["frequency_Hz"], 9), m)
                freqs = [m["frequency_Hz"] for m in targets.values()]
                freqs.append(d["p2_frequency_Hz"])
                expected = sorted(f * e["wavelength_m"] * KMH for e in d["excitations"]
                                  for f in freqs
                                  if vmin <= f * e["wavelength_m"] * KMH <= vmax)
                got = [c["speed_kmh"] for c in d["coincidences"]]
                self.assertEqual(got, sorted(got))
                self.assertEqual(len(got), len(expected))
                for g, e in zip(got, expected):
                    self.assertTrue(close(g, e, SPEED_TOL), (g, e))
                for c in d["coincidences"]:
                    self.assertTrue(close(c["speed_kmh"],
                                          c["frequency_Hz"] * c["wavelength_m"] * KMH,
                                          SPEED_TOL), c)

    def test_the_excitations_and_their_wavelengths(self):
        v = Vehicle("A")
        d = modes_json("--vehicle", "A")
        e = {x["name"]: x["wavelength_m"] for x in d["excitations"]}
        turn = 2 * math.pi * v.radius
        for k in range(1, 11):
            self.assertTrue(close(e.pop("wheel harmonic %d" % k), turn / k, 1e-5))
        self.assertEqual(e, {"sleeper passing": 0.55, "bogie base passing": 4.6,
                             "axle spacing passing": 2.3, "bogie centres passing": 10.4})
        # a quarter car has no bogie base, nor bogie centres
        names = [x["name"] for x in modes_json("--vehicle", "quarter")["excitations"]]
        self.assertEqual(names[10:], ["sleeper passing"])
        self.assertEqual(len(modes_json("--harmonics", "3")["excitations"]), 3 + 4)

    def test_joint_passing_only_with_joints(self):
        def joints(*args):
            d = modes_json(*args)
            return ([x["wavelength_m"] for x in d["excitations"] if x["name"] == "joint passing"],
                    d["track"]["joint_spacing_m"])

        self.assertEqual(joints(), ([], None))
        self.assertEqual(joints("--track", "jointed"), ([25], 25))
        self.assertEqual(joints("--track", "jointed", "--joints", "12.5"), ([12.5], 12.5))
        self.assertEqual(joints("--joints", "12.5"), ([12.5], 12.5))
        code, out, _ = rw("modes")
        self.assertIn("no joint passing: welded rail", out)

    def test_sleeper_spacing_sets_the_sleeper_passing(self):
        d = modes_json("--sleeper-spacing", "0.6")
        self.assertIn({"name": "sleeper passing", "wavelength_m": 0.6}, d["excitations"])

    def test_modes_of_one_frequency_are_one_row(self):
        # D's two sections are alike and not coupled: every body mode twice,
        # each bogie's pitch four times, and each once in the coincidences
        d = modes_json("--vehicle", "D", "--speeds", "1:1000")
        names = [c["mode"] for c in d["coincidences"]
                 if c["excitation"] == "wheel harmonic 1"]
        self.assertIn("bodies 1-2 bounce", names)
        self.assertIn("bogies 1-4 pitch", names)
        self.assertEqual(len(names), len(set(names)))


class Formats(unittest.TestCase):
    def test_json_keys_and_units(self):
        d = modes_json("--vehicle", "D")
        for key in ("rigid_track", "p2_frequency_Hz", "coincidences", "p2", "excitations",
                    "speed_range_kmh", "track", "vehicle"):
            self.assertIn(key, d)
        self.assertEqual(set(d["rigid_track"][0]), {"name", "frequency_Hz", "damping_ratio"})
        self.assertTrue({"excitation", "mode", "speed_kmh"} <= set(d["coincidences"][0]))
        self.assertEqual(d["speed_range_kmh"], [60, 160])
        self.assertEqual(d["vehicle"], "D")
        # the masses' weight over the axles (229.99 kN), not the file's 230
        self.assertTrue(close(d["axle_load_kN"], 2 * Vehicle("D").wheel_load() * 1e-3, 1e-5))
        self.assertEqual(d["wheel_radius_m"], 0.625)
        self.assertTrue(close(modes_json("--vehicle", "D", "--axle-load", "250")["axle_load_kN"],
                              250.0, 1e-5))

    def test_csv_is_one_table_with_the_json_numbers(self):
        code, out, err = rw("modes", "--vehicle", "D", "--format", "csv")
        self.assertEqual(code, 0, err)
        r = list(csv.reader(io.StringIO(out)))
        self.assertEqual(r[0], ["table", "mode", "frequency_Hz", "damping_ratio", "excitation",
                                "wavelength_m", "speed_kmh"])
        self.assertTrue(all(len(row) == 7 for row in r))
        d = modes_json("--vehicle", "D")
        by = {}
        for row in r[1:]:
            by.setdefault(row[0], []).append(row)
        self.assertEqual(set(by), {"rigid_track", "p2", "excitation", "coincidence"})
        self.assertEqual([(x[1], float(x[2]), float(x[3])) for x in by["rigid_track"]],
                         [(m["name"], m["frequency_Hz"], m["damping_ratio"])
                          for m in d["rigid_track"]])
        self.assertEqual(float(by["p2"][0][2]), d["p2_frequency_Hz"])
        self.assertEqual([(x[4], float(x[5])) for x in by["excitation"]],
                         [(e["name"], e["wavelength_m"]) for e in d["excitations"]])
        self.assertEqual([(x[4], x[1], float(x[6])) for x in by["coincidence"]],
                         [(c["excitation"], c["mode"], c["speed_kmh"])
                          for c in d["coincidences"]])

    def test_text_is_a_readable_table(self):
        code, out, err = rw("modes", "--vehicle", "D")
        self.assertEqual(code, 0, err)
        self.assertTrue(out.startswith("Vehicle D (axle load 230.0 kN) on track default: R65, "
                                       "summer, modulus 24 MPa\n"), out[:80])
        for heading in ("Rigid track", "P2: the wheelset on the track", "Excitations",
                        "Coincidences within 60-160 km/h", "frequency Hz", "damping ratio",
                        "speed km/h", "wavelength m"):
            self.assertIn(heading, out)
        self.assertNotIn("\t", out)
        self.assertTrue(all(len(line) <= 100 for line in out.splitlines()))
        d = modes_json("--vehicle", "D")
        table = out[out.index("Coincidences"):].splitlines()[2:]
        self.assertEqual(len(table), len(d["coincidences"]))
        for line, c in zip(table, d["coincidences"]):
            self.assertEqual(float(line.split()[0]), round(c["speed_kmh"], 1))
            self.assertIn(c["excitation"], line)
            self.assertIn(c["mode"], line)

    def test_numbers_in_the_c_locale_whatever_the_environment(self):
        base = rw("modes", "--format", "csv", env=dict(os.environ, LC_ALL="C"))
        for loc in ("de_DE.UTF-8", "fr_FR.UTF-8"):
            env = dict(os.environ, LC_ALL=loc, LANG=loc, LC_NUMERIC=loc)
            self.assertEqual(rw("modes", "--format", "csv", env=env), base, loc)

    def test_identical_runs_give_identical_bytes(self):
        for fmt in ("text", "csv", "json"):
            self.assertEqual(rw("modes", "--vehicle", "C", "--format", fmt),
                             rw("modes", "--vehicle", "C", "--format", fmt))

    def test_help(self):
        code, out, err = rw("modes", "--help")
        self.assertEqual((code, err), (0, ""))
        self.assertTrue(out.startswith("Usage: railwave modes [OPTIONS]"))
        for opt in ("--speeds", "--harmonics", "--joints", "--format", "--out", "--vehicle",
                    "--axle-load", "--track", "--season", "--modulus", "--added-mass",
                    "--sleeper-spacing"):
            self.assertIn(opt, out)
        code, out, _ = rw("--help")
        self.assertIn("  modes ", out)


class Refusals(unittest.TestCase):
    """Bad input: exit 2, one line naming the value and what is allowed, and
    nothing on standard output."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory(prefix="railwave-modes-")
        cls.nomass = os.path.join(cls.dir.name, "nomass.ini")
        with open(cls.nomass, "w") as f:
            f.write("[vehicle]\nname = X\n[formula]\nsections = 1\nbogies_per_section = 2\n"
                    "axles_per_bogie = 2\nbogie_base_m = 3\nbogie_centres_m = 7.5\n"
                    "section_pitch_m = 16\naxle_load_kN = 200\n")
        cls.nopitch = os.path.join(cls.dir.name, "nopitch.ini")
        with open(os.path.join(ASSETS, "D.ini"), encoding="utf-8") as f:
            text = f.read()
        with open(cls.nopitch, "w") as f:
            f.write(text.replace("pitch_inertia_tm2 = 1204\n", ""))

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def check_bad(self, args, *needles):
        code, out, err = rw("modes", *args)
        self.assertEqual(code, 2, "%s: %r" % (args, err))
        self.assertEqual(out, "", args)
        lines = err.splitlines()
        self.assertEqual(len(lines), 1, err)
        self.assertTrue(lines[0].startswith("railwave: "), lines[0])
        for n in needles:
            self.assertIn(n, lines[0])

    def test_a_vehicle_without_masses(self):
        self.check_bad(["--vehicle", self.nomass], self.nomass, "no [body]", "has no masses")
        self.check_bad(["--vehicle", self.nopitch], self.nopitch,
                       "[body] pitch_inertia_tm2 is missing")

    def test_a_wheels_list(self):
        self.check_bad(["--vehicle", "single"], "'single'", "[wheels]", "[formula]")

    def test_unknown_format(self):
        self.check_bad(["--format", "xml"], "'xml'", "text, csv or json")

    def test_bad_numbers(self):
        self.check_bad(["--speeds", "100:60"], "'100:60'", "MIN 100 must be below MAX 60")
        self.check_bad(["--speeds", "90"], "'90'", "MIN:MAX")
        self.check_bad(["--speeds", "60:fast"], "'fast'", "not a number", "km/h")
        self.check_bad(["--harmonics", "0"], "'0'", "1 to 50")
        self.check_bad(["--harmonics", "2.5"], "'2.5'", "whole number")
        self.check_bad(["--joints", "0"], "--joints '0'", "greater than 0")
        self.check_bad(["--modulus", "-5"], "--modulus '-5'", "MPa")
        self.check_bad(["--axle-load", "nan"], "--axle-load 'nan'")
        self.check_bad(["--sleeper-spacing", "x"], "--sleeper-spacing 'x'")

    def test_an_axle_load_below_the_running_gear(self):
        self.check_bad(["--vehicle", "D", "--axle-load", "50"], "--axle-load '50'", "98.6 kN")

    def test_options_that_do_not_apply(self):
        # the modes depend on no speed, damping or FE option; explicit loads
        # have no masses
        for opt in ("--damping", "--loads", "--element", "--dt", "--w-foot", "--method"):
            self.check_bad([opt, "1"], opt)
        self.check_bad(["--speed", "100"], "--speeds '100'", "MIN:MAX")

    def test_unknown_track_and_vehicle(self):
        self.check_bad(["--vehicle", "E"], "'E'")
        self.check_bad(["--track", "nowhere"], "'nowhere'")
        self.check_bad(["--season", "spring"], "'spring'", "summer or winter")

    def test_a_bad_option_leaves_an_existing_out_file_alone(self):
        out = os.path.join(self.dir.name, "keep.txt")
        with open(out, "w") as f:
            f.write("old\n")
        self.check_bad(["--out", out, "--vehicle", "single"])
        with open(out) as f:
            self.assertEqual(f.read(), "old\n")


class OutFile(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory(prefix="railwave-modes-out-")
        self.addCleanup(self.dir.cleanup)

    def test_out_holds_what_stdout_would(self):
        for fmt in ("text", "csv", "json"):
            path = os.path.join(self.dir.name, "modes." + fmt)
            code, out, err = rw("modes", "--vehicle", "A", "--format", fmt, "--out", path)
            self.assertEqual((code, out, err), (0, "", ""))
            with open(path) as f:
                self.assertEqual(f.read(), rw("modes", "--vehicle", "A", "--format", fmt)[1])
        self.assertEqual(sorted(os.listdir(self.dir.name)),
                         ["modes.csv", "modes.json", "modes.text"])

    def test_out_into_a_missing_directory_is_refused_and_leaves_nothing(self):
        path = os.path.join(self.dir.name, "no", "such", "modes.txt")
        code, out, err = rw("modes", "--out", path)
        self.assertEqual(code, 2)
        self.assertIn("does not exist", err)
        self.assertEqual(out, "")
        self.assertEqual(len(err.splitlines()), 1, err)
        self.assertIn(path, err)
        self.assertEqual(os.listdir(self.dir.name), [])

    def test_a_file_size_limit_fails_the_write_and_leaves_nothing(self):
        def limit():  # ulimit -f: 1 KiB, less than the text
            resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))

        p = subprocess.run([RAILWAVE, "modes", "--vehicle", "D", "--out", "modes.txt"],
                           capture_output=True, text=True, cwd=self.dir.name, preexec_fn=limit,
                           timeout=60)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(p.stdout, "")
        self.assertEqual(len(p.stderr.splitlines()), 1, p.stderr)
        self.assertIn(os.strerror(27), p.stderr)  # EFBIG
        self.assertEqual(os.listdir(self.dir.name), [])


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        print("usage: modes_test.py /path/to/railwave [unittest options]", file=sys.stderr)
        return 2
    RAILWAVE = os.path.abspath(sys.argv[1])
    prog = unittest.main(argv=[sys.argv[0], *sys.argv[2:]], exit=False, verbosity=1)
    return 0 if prog.result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
