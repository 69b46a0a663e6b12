#!/usr/bin/env python3
"""Vehicle files with masses ([body] ... [motor]), and the presets' masses.

    python3 tests/app/cli_vehicle_test.py /path/to/railwave

Drives the real program: a bad value is exit status 2 and one line naming
the file, its line, the key and what is allowed; the constant loads of a
vehicle of masses are its weight, and the presets' static axle loads are
the weight of their printed masses. Standard library only; the shared
helpers are in cli_common.py.
"""
import json
import re
import sys

import cli_common as cli
from cli_common import ScratchTest, rw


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


if __name__ == "__main__":
    sys.exit(cli.main())
