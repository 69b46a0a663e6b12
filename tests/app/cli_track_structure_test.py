#!/usr/bin/env python3
"""The track's structure on the command line: [rail], [pad], [sleeper],
[ballast], [subgrade], [pasternak] and [support] in a track file,
--rail-model and --sleepers, what they refuse and what the inputs report.

    python3 tests/app/cli_track_structure_test.py /path/to/railwave

Drives the real program. Every refusal is exit status 2, one line naming
the key or option with its unit and range, nothing on standard output and
no file written. The static modulus of a layered track is checked against
the series formula of PHYSICS.md section 5, computed here from the layers
the program reports (pads and ballast, and subgrade, in series per metre
over the sleeper spacing), and the presets against the values their files
give. What the layers do to the rail's deflection is the core's (the
frequency- and time-domain tests); nothing here asserts it. Standard
library only; the shared helpers are in cli_common.py.
"""
import json
import os
import sys
import unittest

import cli_common as cli
from cli_common import rw

LAYERED = """[track]
name = layered
rail = R65
sleeper_spacing_m = 0.55
[pad]
stiffness_MN_per_m = 150
damping_kNs_per_m = 30
[sleeper]
mass_kg = 135
[ballast]
stiffness_MN_per_m = 90
damping_kNs_per_m = 50
"""

THREE_LAYERS = """[track]
rail = UIC60
sleeper_spacing_m = 0.6
[pad]
stiffness_MN_per_m = 65
damping_kNs_per_m = 75
[sleeper]
mass_kg = 125.5
[ballast]
stiffness_MN_per_m = 137.75
damping_kNs_per_m = 58.8
mass_kg = 531.4
[subgrade]
stiffness_MN_per_m = 77.5
damping_kNs_per_m = 31.15
"""

# the same with a hysteretic pad: for the frequency domain only
LOSSY = LAYERED.replace("damping_kNs_per_m = 30", "loss_factor = 0.25")


def series(*k):
    """Springs in series: 1 / (1/k1 + 1/k2 + ...)."""
    return 1.0 / sum(1.0 / x for x in k)


def inputs(*args):
    code, out, err = rw("profile", *args, "--format", "json")
    assert code == 0, (args, err)
    return json.loads(out)


def static_modulus_mpa(i):
    """The static modulus of the layers the inputs report, MPa: pads and
    ballast (and subgrade) in series over the spacing (MN/m per m)."""
    k = [i["pad_stiffness_MN_per_m"], i["ballast_stiffness_MN_per_m"]]
    if "subgrade_stiffness_MN_per_m" in i:
        k.append(i["subgrade_stiffness_MN_per_m"])
    return series(*k) / i["sleeper_spacing_m"]


class TrackStructureTest(cli.ScratchTest):
    def track(self, name, text):
        return self.s.file(name, text)

    def bad_track(self, text, *needles, command=("profile",)):
        path = self.track("bad.ini", text)
        return self.check_bad([*command, "--track", path], *needles)


class KeysRefused(TrackStructureTest):
    """Every new key's value out of its range, with its name, unit and range."""

    def test_stiffness_zero_or_negative(self):
        for section in ("pad", "ballast"):
            for v in ("0", "-5"):
                text = LAYERED.replace(
                    "[%s]\nstiffness_MN_per_m = %s" % (section, "150" if section == "pad"
                                                       else "90"),
                    "[%s]\nstiffness_MN_per_m = %s" % (section, v))
                with self.subTest(section=section, value=v):
                    self.bad_track(text, "[%s] stiffness_MN_per_m '%s'" % (section, v),
                                   "MN/m", "greater than 0 up to 10000")
        self.bad_track(THREE_LAYERS.replace("77.5", "0"), "[subgrade] stiffness_MN_per_m '0'",
                       "MN/m", "greater than 0 up to 10000")

    def test_damping_negative_and_loss_factor_out_of_range(self):
        self.bad_track(LAYERED.replace("damping_kNs_per_m = 50", "damping_kNs_per_m = -1"),
                       "[ballast] damping_kNs_per_m '-1'", "kN s/m", "0 to 10000")
        self.bad_track(LAYERED.replace("damping_kNs_per_m = 30", "loss_factor = 3"),
                       "[pad] loss_factor '3'", "a loss factor", "greater than 0 up to 2")

    def test_a_mass_of_zero(self):
        self.bad_track(LAYERED.replace("mass_kg = 135", "mass_kg = 0"),
                       "[sleeper] mass_kg '0'", "kg", "greater than 0 up to 10000")
        self.bad_track(THREE_LAYERS.replace("mass_kg = 531.4", "mass_kg = 0"),
                       "[ballast] mass_kg '0'", "kg", "greater than 0 up to 100000")

    def test_the_rail(self):
        self.bad_track("[rail]\nshear_coefficient = 1.5\n", "[rail] shear_coefficient '1.5'",
                       "a shear coefficient", "greater than 0 up to 1")
        self.bad_track("[rail]\nshear_modulus_GPa = 0\n", "[rail] shear_modulus_GPa '0'",
                       "GPa", "greater than 0 up to 1000")
        self.bad_track("[rail]\nmodel = bernoulli\n", "[rail] model 'bernoulli'",
                       "euler-bernoulli or timoshenko")

    def test_a_timoshenko_rail_without_an_area(self):
        self.bad_track("[rail]\nmodel = timoshenko\narea_cm2 = 0\n", "line 3",
                       "[rail] area_cm2 '0'", "cm^2", "greater than 0 up to 1000")

    def test_shear_layer_and_support(self):
        self.bad_track("[pasternak]\nshear_MN = 0\n", "[pasternak] shear_MN '0'", "MN",
                       "greater than 0 up to 10000")
        self.bad_track(LAYERED + "[support]\nsleepers = sometimes\n",
                       "[support] sleepers 'sometimes'", "smeared or discrete")
        self.bad_track(LAYERED + "[support]\noffset_m = nan\n", "[support] offset_m 'nan'",
                       "m, -1e+07 to 1e+07")

    def test_unknown_keys_and_sections_list_what_there_is(self):
        self.bad_track("[pad]\nstiff = 1\n", "unknown key 'stiff' in [pad]",
                       "stiffness_MN_per_m, damping_kNs_per_m, loss_factor")
        self.bad_track("[ballast]\nweight = 1\n", "unknown key 'weight' in [ballast]",
                       "stiffness_MN_per_m, damping_kNs_per_m, loss_factor, mass_kg")
        self.bad_track("[pads]\nstiffness_MN_per_m = 1\n", "unknown section [pads]",
                       "[rail], [pad], [sleeper], [ballast], [subgrade], [pasternak] or "
                       "[support]")


class WholeFileRefused(TrackStructureTest):
    """What only the whole file shows, with the line or section."""

    def test_a_layered_track_needs_all_three(self):
        self.bad_track("[track]\n[pad]\nstiffness_MN_per_m = 150\n", "[sleeper] is missing",
                       "[pad] on line 2", "[pad], [sleeper] and [ballast]")
        self.bad_track(LAYERED.replace("[ballast]\nstiffness_MN_per_m = 90\n", "[ballast]\n"),
                       "[ballast] on line 10", "stiffness_MN_per_m is missing", "MN/m")

    def test_damping_and_loss_factor_not_both(self):
        self.bad_track(LAYERED.replace("damping_kNs_per_m = 30",
                                       "damping_kNs_per_m = 30\nloss_factor = 0.2"),
                       "line 8", "[pad] loss_factor with damping_kNs_per_m (line 7)",
                       "give one of them")

    def test_subgrade_and_ballast_mass_together(self):
        self.bad_track(LAYERED + "[subgrade]\nstiffness_MN_per_m = 80\n",
                       "[subgrade] without mass_kg in [ballast]")
        self.bad_track(LAYERED + "mass_kg = 500\n", "line 13",
                       "[ballast] mass_kg without [subgrade]")

    def test_sleepers_need_layers(self):
        self.bad_track("[support]\nsleepers = discrete\n", "line 1", "[support]",
                       "Winkler layer has no sleepers")

    def test_a_shear_layer_needs_a_continuous_support(self):
        self.bad_track(LAYERED + "[pasternak]\nshear_MN = 5\n[support]\nsleepers = discrete\n",
                       "[pasternak] shear_MN", "sleepers = discrete", "continuous support")

    def test_winkler_damping_on_a_layered_track(self):
        self.bad_track(LAYERED.replace("rail = R65", "rail = R65\ndamping_kNs_per_m2 = 40"),
                       "line 4: damping_kNs_per_m2", "give damping_kNs_per_m in [pad] and "
                       "[ballast]")
        self.bad_track(LAYERED + "[segments]\n0 = 60\n30 = 80 : 60\n", "line 15",
                       "segment's damping", "give damping_kNs_per_m in [pad] and [ballast]")


class OptionsRefused(TrackStructureTest):
    def test_unknown_values(self):
        self.check_bad(["run", "--rail-model", "beam"], "--rail-model 'beam'",
                       "euler-bernoulli or timoshenko")
        self.check_bad(["profile", "--sleepers", "some"], "--sleepers 'some'",
                       "smeared or discrete")

    def test_sleepers_only_on_a_layered_track(self):
        out = os.path.join(self.s.path, "frames")
        for args in (["profile"], ["run"], ["sweep"], ["render", "--out", out]):
            with self.subTest(args=args):
                self.check_bad([*args, "--sleepers", "discrete"], "--sleepers discrete",
                               "track 'default'", "Winkler layer")

    def test_damping_with_layers(self):
        path = self.track("layered.ini", LAYERED)
        for command in ("profile", "run", "sweep"):
            with self.subTest(command=command):
                self.check_bad([command, "--track", path, "--damping", "40"], "--damping 40",
                               "give damping_kNs_per_m in [pad] and [ballast]")

    def test_an_element_longer_than_a_bay_of_discrete_sleepers(self):
        path = self.track("layered.ini", LAYERED)
        self.check_bad(["run", "--track", path, "--sleepers", "discrete", "--element", "0.6"],
                       "--element 0.6", "every 0.55 m", "expected m, greater than 0 up to 0.55")

    def test_discrete_sleepers_under_a_shear_layer(self):
        path = self.track("shear.ini", LAYERED + "[pasternak]\nshear_MN = 5\n")
        self.check_bad(["run", "--track", path, "--sleepers", "discrete"],
                       "--sleepers discrete", "[pasternak] shear_MN (line 14", "continuous")

    def test_a_modulus_the_pads_cannot_give(self):
        # zhai's pads are 65 MN/m at 0.6 m: below 65 / 0.6 = 108.3 MPa
        self.check_bad(["profile", "--track", "zhai", "--modulus", "120"], "--modulus 120",
                       "stiffness_MN_per_m in [pad]", "track 'zhai'", "below 108.3 MPa")
        soft = self.track("soft_pads.ini", LAYERED.replace("= 150", "= 45"))
        self.check_bad(["run", "--track", soft, "--season", "winter"], "--season winter",
                       "92 MPa", "line 6", "below 81.82 MPa")
        self.check_bad(["sweep", "--track", "zhai", "--moduli", "40,110"],
                       "--moduli '40,110': item 2", "stiffness_MN_per_m in [pad]")
        self.check_bad(["run", "--track", "zhai", "--modulus-profile", "0:50,30:115"],
                       "largest modulus", "115 MPa", "below 108.3 MPa")

    def test_the_exact_method_on_discrete_sleepers(self):
        self.check_bad(["profile", "--track", "concrete", "--sleepers", "discrete"],
                       "discrete sleepers", "no steady state", "--method fe")


class LossFactorsInTheTimeDomain(TrackStructureTest):
    """A loss factor is refused by profile and the time domain, with the key,
    its file and line; nothing is written. modes takes it."""

    def test_refused_naming_the_key_and_the_line(self):
        path = self.track("lossy.ini", LOSSY)
        out = os.path.join(self.s.path, "never.csv")
        for args in (["profile"], ["profile", "--method", "fe"], ["run", "--out", out],
                     ["sweep", "--out", out], ["render", "--out", out + ".d"]):
            with self.subTest(args=args):
                self.check_bad([*args, "--track", path], "--track '%s'" % path, "line 7",
                               "loss_factor in [pad]", "frequency domain only",
                               "give damping_kNs_per_m")
                self.assertFalse(os.path.exists(out))
                self.assertFalse(os.path.exists(out + ".d"))

    def test_refused_by_the_explorer_before_its_screen(self):
        code, _, _ = rw("tui", "--help")
        if code != 0:
            self.skipTest("built without the explorer")
        path = self.track("lossy.ini", LOSSY)
        self.check_bad(["tui", "--track", path], "loss_factor in [pad]")

    def test_modes_takes_it(self):
        path = self.track("lossy.ini", LOSSY)
        code, out, err = rw("modes", "--track", path, "--vehicle", "D")
        self.assertEqual(code, 0, err)
        self.assertIn("P2", out)


class LayeredModulus(TrackStructureTest):
    """def.modulus of a layered track: the layers' own, or the season's or
    option's with the ballast scaled to it (PHYSICS.md section 5)."""

    def test_the_layers_own_static_modulus(self):
        i = inputs("--track", self.track("layered.ini", LAYERED))["inputs"]
        own = series(150.0, 90.0) / 0.55
        self.assertAlmostEqual(i["modulus_MPa"], own, delta=own * 1e-5)
        self.assertAlmostEqual(i["layers_modulus_MPa"], own, delta=own * 1e-5)
        self.assertEqual(i["ballast_stiffness_MN_per_m"], 90)
        self.assertNotIn("ballast_scaled_from_MN_per_m", i)
        self.assertEqual(i["damping_kNs_per_m2"], 0)  # the layers' damping acts
        self.assertEqual((i["pad_damping_kNs_per_m"], i["ballast_damping_kNs_per_m"]), (30, 50))

    def test_winter_scales_the_ballast_to_the_winter_modulus(self):
        # the program prints 6 significant digits: the series of the
        # reported stiffnesses must give the season's modulus to that
        winter = 92.0
        path = self.track("layered.ini", LAYERED)
        for args in (["--track", path, "--season", "winter"],
                     ["--track", path, "--modulus", "92"],
                     ["--track", "concrete", "--season", "winter"]):
            with self.subTest(args=args):
                i = inputs(*args)["inputs"]
                self.assertEqual(i["modulus_MPa"], winter)
                self.assertAlmostEqual(static_modulus_mpa(i), winter, delta=winter * 2e-5)
                self.assertEqual(i["ballast_scaled_from_MN_per_m"], 90)
                self.assertEqual(i["pad_stiffness_MN_per_m"], 150)  # the pads are not scaled
                self.assertLess(i["ballast_stiffness_MN_per_m"], 90)

    def test_three_layers_scale_ballast_and_subgrade_by_one_factor(self):
        path = self.track("three.ini", THREE_LAYERS)
        i = inputs("--track", path, "--season", "summer")["inputs"]
        self.assertEqual(i["modulus_MPa"], 24)
        self.assertAlmostEqual(static_modulus_mpa(i), 24.0, delta=24.0 * 2e-5)
        f_ballast = i["ballast_stiffness_MN_per_m"] / i["ballast_scaled_from_MN_per_m"]
        f_subgrade = i["subgrade_stiffness_MN_per_m"] / i["subgrade_scaled_from_MN_per_m"]
        self.assertAlmostEqual(f_ballast, f_subgrade, delta=f_ballast * 2e-5)
        self.assertEqual((i["ballast_mass_kg"], i["sleeper_mass_kg"]), (531.4, 125.5))

    def test_the_season_in_the_file_and_the_spacing(self):
        path = self.track("winter.ini", LAYERED.replace("rail = R65", "rail = R65\nseason = winter"))
        self.assertEqual(inputs("--track", path)["inputs"]["modulus_MPa"], 92)
        # without a season the layers' own modulus follows the spacing given
        i = inputs("--track", self.track("layered.ini", LAYERED), "--sleeper-spacing",
                   "0.6")["inputs"]
        own = series(150.0, 90.0) / 0.6
        self.assertAlmostEqual(i["modulus_MPa"], own, delta=own * 1e-5)

    def test_a_varying_layered_track_is_taken(self):
        path = self.track("varying.ini", LAYERED + "[segments]\n0 = 60\n30 = 80\n"
                          "[joints]\nspacing_m = 25\n")
        code, _, err = rw("run", "--track", path, "--distance", "1", "--interval", "1")
        self.assertEqual(code, 0, err)

    def test_run_summary_and_a_timoshenko_rail_report_their_inputs(self):
        summary = os.path.join(self.s.path, "summary.json")
        code, _, err = rw("run", "--track", "concrete", "--rail-model", "timoshenko",
                          "--sleepers", "discrete", "--distance", "1", "--interval", "1",
                          "--summary", summary)
        self.assertEqual(code, 0, err)
        with open(summary) as f:
            doc = json.load(f)
        i = doc["inputs"]
        self.assertEqual((i["rail_model"], i["sleepers"]), ("timoshenko", "discrete"))
        self.assertEqual((i["shear_modulus_GPa"], i["shear_coefficient"], i["rail_area_cm2"]),
                         (81, 0.4, 82.65))
        self.assertEqual(i["sleeper_offset_m"], 0)
        self.assertIn("Timoshenko beam", doc["model"])
        self.assertIn("on discrete layered support (pads, sleepers, ballast)", doc["model"])

    def test_render_frames_json_holds_the_layers_as_used(self):
        out = os.path.join(self.s.path, "zhai_frames")
        code, _, err = rw("render", "--track", "zhai", "--season", "winter", "--out", out,
                          "--duration", "0.05", "--size", "320x180")
        if code == 1 and "render" in err:
            self.skipTest("no renderer here: " + err.strip())
        self.assertEqual(code, 0, err)
        with open(os.path.join(out, "frames.json")) as f:
            doc = json.load(f)
        k = [doc[n + "_stiffness_MN_per_m"] for n in ("pad", "ballast", "subgrade")]
        self.assertAlmostEqual(series(*k) / 0.6, 92.0, delta=92.0 * 2e-5)  # zhai: 0.6 m
        self.assertEqual(doc["ballast_scaled_from_MN_per_m"], 137.75)
        self.assertIn("smeared layered support (pads, sleepers, ballast, subgrade)", doc["model"])

    def test_plain_tracks_gain_no_keys(self):
        doc = inputs()
        for key in ("rail_model", "sleepers", "pad_stiffness_MN_per_m", "layers_modulus_MPa",
                    "pasternak_shear_MN"):
            self.assertNotIn(key, doc["inputs"])
        self.assertIn("Euler-Bernoulli beam on viscoelastic Winkler foundation", doc["model"])


class Presets(TrackStructureTest):
    """The layered presets parse and their static modulus is what their
    files' comments claim, from the series formula on their own values."""

    def test_concrete(self):
        for name in ("concrete", "concrete-timoshenko"):
            with self.subTest(name=name):
                i = inputs("--track", name)["inputs"]
                own = series(150.0, 90.0) / 0.55  # "102.3 MPa"
                self.assertAlmostEqual(own, 102.3, delta=0.05)
                self.assertAlmostEqual(i["modulus_MPa"], own, delta=own * 1e-5)
                self.assertEqual((i["sleeper_mass_kg"], i["sleepers"]), (135, "smeared"))
        i = inputs("--track", "concrete-timoshenko")["inputs"]
        self.assertEqual((i["rail_model"], i["rail_area_cm2"]), ("timoshenko", 82.65))
        self.assertNotIn("rail_model", inputs("--track", "concrete")["inputs"])

    def test_zhai(self):
        i = inputs("--track", "zhai")["inputs"]
        own = series(65.0, 137.75, 77.5) / 0.6  # "46.9 MPa"
        self.assertAlmostEqual(own, 46.9, delta=0.05)
        self.assertAlmostEqual(i["modulus_MPa"], own, delta=own * 1e-5)
        self.assertEqual((i["rail"], i["sleeper_spacing_m"], i["ballast_mass_kg"]),
                         ("UIC60", 0.6, 531.4))

    def test_listed_with_their_layers(self):
        code, out, err = rw("presets")
        self.assertEqual(code, 0, err)
        for name in ("concrete", "concrete-timoshenko", "zhai"):
            self.assertRegex(out, r"(?m)^  %s( |$)" % name)
        self.assertIn("pad 65 MN/m, 75 kN*s/m; sleeper 125.5 kg", out)
        self.assertIn("rail: Timoshenko, shear modulus 81 GPa, shear coefficient 0.4", out)


class ScenarioFileKeys(TrackStructureTest):
    """--rail-model and --sleepers are option rows: a scenario file's keys."""

    def setUp(self):
        code, _, _ = rw("tui", "--help")
        if code != 0:
            self.skipTest("built without the explorer")

    def test_keys_taken_and_their_combination_checked(self):
        good = self.s.file("good.ini", "[scenario]\ntrack = concrete\nsleepers = discrete\n"
                                       "rail-model = timoshenko\n")
        code, out, err = rw("tui", "--scenario", good)
        # read and resolved: only the missing terminal stops it
        self.assertEqual(code, 2)
        self.assertIn("needs a terminal", err)
        bad = self.s.file("bad.ini", "[scenario]\nsleepers = discrete\n")
        self.check_bad(["tui", "--scenario", bad], "--sleepers discrete", "Winkler layer")
        worse = self.s.file("worse.ini", "[scenario]\nrail-model = rigid\n")
        self.check_bad(["tui", "--scenario", worse], "line 2", "rail-model 'rigid'")


if __name__ == "__main__":
    sys.exit(cli.main())
