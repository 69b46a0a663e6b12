#!/usr/bin/env python3
"""The railwave Python module against the command line.

    PYTHONPATH=build/app/python /usr/bin/python3 tests/python/python_test.py build/app/railwave

The module runs the same code as the program, so every number it returns,
printed as the program prints it, must be the program's to the last digit;
every refusal must carry the program's message and map its exit status to
the exception's type; keyword arguments must mean what the long options
mean. The example script must draw its figure.
"""
import csv
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy

import railwave

RAILWAVE = None


def cli(*args):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, timeout=120,
                       errors="backslashreplace")
    return p.returncode, p.stdout, p.stderr


def number(v):
    """A number as the program prints it (report_number: %.6g, no -0)."""
    v = float(v)
    return "%.6g" % (0.0 if v == 0.0 else v)


def table(text):
    return list(csv.reader(io.StringIO(text)))


PROFILE_CASES = [
    [],
    ["--vehicle", "D", "--modulus", "24", "--speed", "100"],
    ["--vehicle", "C", "--season", "winter", "--speed", "60", "--from", "-10", "--to", "5",
     "--step", "0.1"],
    ["--track", "soft", "--vehicle", "C", "--speed", "200", "--method", "fe"],
    ["--loads", "0:115,-2.5:90", "--damping", "60", "--rail", "UIC60"],
]


def kwargs(args):
    """The keywords that stand for a list of long options and values."""
    out = {}
    for i in range(0, len(args), 2):
        key = args[i][2:].replace("-", "_")
        out["from_" if key == "from" else key] = args[i + 1]
    return out


class Profile(unittest.TestCase):
    def test_columns_match_the_csv_to_the_last_digit(self):
        for args in PROFILE_CASES:
            with self.subTest(args=args):
                rc, out, err = cli("profile", *args)
                self.assertEqual(rc, 0, err)
                rows = table(out)
                r = railwave.profile(**kwargs(args))
                self.assertEqual(rows[0], ["xi_m", "w_mm", "moment_kNm", "foot_stress_MPa",
                                           "head_stress_MPa", "pressure_kN_per_m"])
                self.assertEqual(len(rows) - 1, len(r["xi_m"]))
                for k, key in enumerate(rows[0]):
                    self.assertIsInstance(r[key], numpy.ndarray)
                    got = [number(v) for v in r[key]]
                    want = [row[k] for row in rows[1:]]
                    self.assertEqual(got, want, key)

    def test_metrics_and_inputs_match_the_json(self):
        for args in PROFILE_CASES:
            with self.subTest(args=args):
                rc, out, err = cli("profile", "--format", "json", *args)
                self.assertEqual(rc, 0, err)
                doc = json.loads(out)
                r = railwave.profile(**kwargs(args))
                for key, value in r["metrics"].items():
                    if key == "lag_wheel":
                        self.assertEqual(value, doc[key])
                    else:
                        self.assertEqual(float(number(value)), doc[key], key)
                self.assertEqual(set(r["metrics"]), set(doc) - {"model", "method", "inputs"})
                self.assertEqual(r["inputs"], doc["inputs"])
                self.assertEqual((r["model"], r["method"]), (doc["model"], doc["method"]))
                self.assertEqual(r["model"], railwave.MODEL)

    def test_the_paper_case_of_the_brief(self):
        r = railwave.profile(vehicle="D", modulus=24, speed=100)
        self.assertEqual(r["inputs"]["vehicle"], "D")
        self.assertEqual(r["inputs"]["modulus_MPa"], 24)
        self.assertEqual(r["inputs"]["speed_kmh"], 100)
        # the deepest point of the array is the metric, to the grid's spacing
        i = int(numpy.argmax(r["w_mm"]))
        self.assertLess(abs(r["xi_m"][i] - r["metrics"]["max_deflection_xi_m"]), 0.05)
        self.assertLessEqual(r["w_mm"][i], r["metrics"]["max_deflection_mm"] * (1 + 1e-12))


class Run(unittest.TestCase):
    def test_rows_and_snapshot_match_the_files(self):
        with tempfile.TemporaryDirectory() as d:
            snap_cli = os.path.join(d, "cli-snap.csv")
            args = ["--distance", "3", "--joints", "25", "--interval", "0.005"]
            rc, out, err = cli("run", *args, "--snapshot", "0.02", snap_cli)
            self.assertEqual(rc, 0, err)
            snap_py = os.path.join(d, "py-snap.csv")
            out_py = os.path.join(d, "py.csv")
            r = railwave.run(distance=3, joints=25, interval=0.005, snapshot=(0.02, snap_py),
                             out=out_py)
            rows = table(out)
            self.assertEqual(len(rows) - 1, len(r["t_s"]))
            self.assertEqual(["%.9g" % v for v in r["t_s"]], [row[0] for row in rows[1:]])
            self.assertEqual(["%.9g" % v for v in r["x_m"]], [row[1] for row in rows[1:]])
            self.assertEqual([number(v) for v in r["w_mm"]], [row[2] for row in rows[1:]])
            with open(out_py) as f:
                self.assertEqual(f.read(), out)
            with open(snap_cli) as a, open(snap_py) as b:
                self.assertEqual(a.read(), b.read())
            with open(snap_cli) as f:
                snap = table(f.read())
            self.assertEqual(["%.9g" % v for v in r["snapshot"]["x_m"]], [s[0] for s in snap[1:]])
            self.assertEqual([number(v) for v in r["snapshot"]["w_mm"]], [s[1] for s in snap[1:]])

    def test_snapshot_in_memory_writes_no_file(self):
        with tempfile.TemporaryDirectory() as d:
            cwd = os.getcwd()
            os.chdir(d)
            try:
                r = railwave.run(distance=1, snapshot=0.01)
            finally:
                os.chdir(cwd)
            self.assertEqual(os.listdir(d), [])
            self.assertGreater(len(r["snapshot"]["x_m"]), 10)


class Coupled(unittest.TestCase):
    def test_the_vehicle_model_matches_the_command_line(self):
        with tempfile.TemporaryDirectory() as d:
            cli_summary = os.path.join(d, "cli.json")
            args = ["--model", "vehicle", "--vehicle", "quarter", "--distance", "5",
                    "--interval", "0.01", "--wheel-harmonics", "1:0.3,2:0.1:45"]
            rc, out, err = cli("run", *args, "--summary", cli_summary)
            self.assertEqual(rc, 0, err)
            py_summary = os.path.join(d, "py.json")
            r = railwave.run(model="vehicle", vehicle="quarter", distance=5, interval=0.01,
                             wheel_harmonics="1:0.3,2:0.1:45", summary=py_summary)
            rows = table(out)
            for k, key in enumerate(rows[0][2:], start=2):
                self.assertEqual([number(v) for v in r[key]], [row[k] for row in rows[1:]], key)
            with open(cli_summary) as a, open(py_summary) as b:
                self.assertEqual(a.read(), b.read())
            with open(py_summary) as f:
                self.assertEqual(r["summary"], json.load(f))
            self.assertIn("coupled vehicle", r["model"])
            self.assertEqual(railwave.run(distance=1)["model"], railwave.MODEL)

    def test_a_vehicle_sweep_has_the_force_columns(self):
        r = railwave.sweep(model="vehicle", vehicles=["quarter"], seasons=["winter"],
                           speeds=80, distance=10)
        for key in ("max_force_kN", "min_force_kN", "dynamic_factor", "contact_loss_s"):
            self.assertEqual(len(r[key]), 1, key)
        self.assertIn("coupled vehicle", r["model"])

    def test_a_vehicle_without_masses_is_an_input_error(self):
        with self.assertRaises(railwave.InputError) as e:
            railwave.run(model="vehicle", vehicle="single")
        self.assertIn("single", str(e.exception))


class Sweep(unittest.TestCase):
    def test_columns_match_the_csv(self):
        args = ["--vehicles", "A,D", "--moduli", "24,56", "--speeds", "60:120:30"]
        rc, out, err = cli("sweep", *args)
        self.assertEqual(rc, 0, err)
        rows = table(out)
        r = railwave.sweep(vehicles=["A", "D"], moduli=[24, 56], speeds=(60, 120, 30))
        for k, key in enumerate(rows[0]):
            want = [row[k] for row in rows[1:]]
            got = r[key] if key in ("vehicle", "season") else [number(v) for v in r[key]]
            self.assertEqual(list(got), want, key)
        self.assertEqual(r["method"], "exact")

    def test_fe_sweep_matches_too(self):
        rc, out, err = cli("sweep", "--method", "fe", "--vehicle", "C", "--speeds", "80")
        self.assertEqual(rc, 0, err)
        rows = table(out)
        r = railwave.sweep(method="fe", vehicle="C", speeds=80)
        self.assertEqual([number(v) for v in r["max_deflection_mm"]],
                         [row[rows[0].index("max_deflection_mm")] for row in rows[1:]])


class Errors(unittest.TestCase):
    CASES = [
        ("profile", ["--speed", "abc"], {"speed": "abc"}),
        ("profile", ["--speed", "-1"], {"speed": -1}),
        ("profile", ["--modulus", "30", "--season", "winter"], {"modulus": 30, "season": "winter"}),
        ("profile", ["--track", "jointed"], {"track": "jointed"}),
        ("profile", ["--vehicle", "/nonexist.ini"], {"vehicle": "/nonexist.ini"}),
        ("profile", ["--damping", "0", "--speed", "3000"], {"damping": 0, "speed": 3000}),
        ("run", ["--distance", "1", "--duration", "1"], {"distance": 1, "duration": 1}),
        ("run", ["--distance", "1", "--out", "/nonexistdir/x.csv"],
         {"distance": 1, "out": "/nonexistdir/x.csv"}),
        ("sweep", ["--speeds", "60:x:10"], {"speeds": "60:x:10"}),
        ("sweep", ["--track", "jointed"], {"track": "jointed"}),
    ]

    def test_same_message_and_the_exception_for_the_exit_status(self):
        for command, args, kw in self.CASES:
            with self.subTest(command=command, args=args):
                rc, out, err = cli(command, *args)
                self.assertIn(rc, (1, 2))
                fn = getattr(railwave, command)
                kind = railwave.InputError if rc == 2 else railwave.ComputeError
                with self.assertRaises(kind) as e:
                    fn(**kw)
                self.assertEqual(err, "railwave: %s\n" % e.exception)
                self.assertIsInstance(e.exception, railwave.Error)
                self.assertIsInstance(e.exception, ValueError if rc == 2 else RuntimeError)

    def test_a_monte_carlo_sweep_has_its_realisations_and_seeds(self):
        kw = dict(method="fe", vehicle="A", speeds=60, distance=5, realisations=3,
                  random_stiffness="50:150:3:1", seed=9)
        r = railwave.sweep(**kw)
        rc, out, err = cli("sweep", "--method", "fe", "--vehicle", "A", "--speeds", "60",
                           "--distance", "5", "--realisations", "3", "--random-stiffness",
                           "50:150:3:1", "--seed", "9")
        self.assertEqual(rc, 0, err)
        rows = [line.split(",") for line in out.splitlines()[1:]]
        self.assertEqual(list(r["realisation"]), [0, 1, 2])
        self.assertEqual(r["seed"], [int(row[5]) for row in rows])
        for got, row in zip(r["max_deflection_mm"], rows):
            self.assertEqual("%.6g" % got, row[6])

    def test_the_command_lines_files_and_shards_are_refused(self):
        # the module returns the table: files, journals and shards are the
        # command line's, and asking for them here is an input error, not
        # silently ignored
        for kw in ({"out": "x.csv"}, {"shard": "0/2"}):
            with self.subTest(kw=kw), self.assertRaises(railwave.InputError) as e:
                railwave.sweep(speeds=60, **kw)
            self.assertIn("command line", str(e.exception))


class Keywords(unittest.TestCase):
    def test_numbers_lists_and_numpy_values_mean_what_the_options_mean(self):
        rc, out, err = cli("profile", "--format", "json", "--vehicle", "C", "--speed", "87.5",
                           "--modulus", "31", "--damping", "45")
        want = json.loads(out)
        for kw in ({"vehicle": "C", "speed": 87.5, "modulus": 31, "damping": 45},
                   {"vehicle": "C", "speed": numpy.float64(87.5), "modulus": numpy.int64(31),
                    "damping": 45.0}):
            r = railwave.profile(**kw)
            self.assertEqual(r["inputs"], want["inputs"])
            self.assertEqual(float(number(r["metrics"]["max_deflection_mm"])),
                             want["max_deflection_mm"])
        a = railwave.sweep(vehicles=["A", "D"], seasons=("summer",), speeds=numpy.array([60, 90, 30]))
        b = railwave.sweep(vehicles="A,D", seasons="summer", speeds="60:90:30")
        self.assertEqual(a["vehicle"], b["vehicle"])
        self.assertTrue(numpy.array_equal(a["max_deflection_mm"], b["max_deflection_mm"]))
        self.assertEqual(len(a["vehicle"]), 4)
        # a negative value and a tiny one reach the parser as written
        r = railwave.profile(from_=-3, to=-1, step=1e-1)
        self.assertEqual(len(r["xi_m"]), 21)
        self.assertEqual(r["xi_m"][0], -3.0)

    def test_a_keyword_is_a_whole_option_name(self):
        with self.assertRaises(railwave.InputError) as e:
            railwave.profile(spe=120)  # the command line would take --spe for --speed
        self.assertIn("'spe'", str(e.exception))
        with self.assertRaises(railwave.InputError):
            railwave.sweep(help=True)

    def test_numbers_read_alike_in_any_locale(self):
        # a decimal comma locale, made for the test (LOCPATH), in a child
        with tempfile.TemporaryDirectory() as d:
            made = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8",
                                   os.path.join(d, "de_DE.UTF-8")], capture_output=True)
            if made.returncode not in (0, 1) or not os.path.isdir(os.path.join(d, "de_DE.UTF-8")):
                self.skipTest("cannot make a de_DE locale here (localedef, Debian's locales)")
            code = ("import locale, railwave; locale.setlocale(locale.LC_ALL, 'de_DE.UTF-8'); "
                    "assert locale.localeconv()['decimal_point'] == ','; "
                    "r = railwave.profile(vehicle='single', speed=120.5); "
                    "print('%.6g' % r['metrics']['max_deflection_mm'])")
            p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                               env=dict(os.environ, LOCPATH=d), timeout=60)
            self.assertEqual(p.returncode, 0, p.stderr)
        rc, out, err = cli("profile", "--format", "json", "--vehicle", "single", "--speed",
                           "120.5")
        self.assertEqual(float(p.stdout), json.loads(out)["max_deflection_mm"])

    def test_messages_keep_the_bytes_they_quote(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.ini")
            with open(bad, "wb") as f:
                f.write(b"[formula]\nbogie_base_m = \xe9\n")
            rc, out, err = cli("profile", "--vehicle", bad)
            self.assertEqual(rc, 2)
            with self.assertRaises(railwave.InputError) as e:
                railwave.profile(vehicle=bad)
            self.assertEqual(err, "railwave: %s\n" % e.exception)
            self.assertIn("'\\xe9'", str(e.exception))
            self.assertIn("line 2", str(e.exception))
            with self.assertRaises(railwave.InputError) as e:
                railwave.profile(vehicle=os.fsdecode(os.fsencode(d) + b"/\xff.ini"))
            self.assertIn("cannot open", str(e.exception))

    def test_png_finds_the_renderer(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "fig4.png")
            try:
                railwave.sweep(speeds=60, png=out)
            except railwave.ComputeError as e:
                if "without the renderer" in str(e):
                    self.skipTest("built without the renderer")
                raise
            with open(out, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            # run(png=...) draws the run and still returns its columns
            out = os.path.join(d, "run.png")
            r = railwave.run(model="vehicle", vehicle="quarter", distance=2, png=out)
            self.assertIn("force_kN_1", r)
            with open(out, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_lists_and_tuples_are_written_as_the_options_are(self):
        a = railwave.profile(loads=[(0, 115), (-2.5, 90)])
        b = railwave.profile(loads="0:115,-2.5:90")
        self.assertEqual(a["inputs"]["wheels"], b["inputs"]["wheels"])
        self.assertEqual(len(a["inputs"]["wheels"]), 2)
        c = railwave.run(distance=2, random_stiffness=(55, 236, 3, 7), interval=0.01)
        d = railwave.run(distance=2, random_stiffness="55:236:3:7", interval=0.01)
        self.assertTrue(numpy.array_equal(c["w_mm"], d["w_mm"]))

    def test_from_is_from_(self):
        r = railwave.profile(from_=-2, to=2, step=0.5)
        self.assertEqual(list(r["xi_m"]), [-2 + 0.5 * i for i in range(9)])

    def test_the_help_is_the_command_lines(self):
        rc, out, err = cli("profile", "--help")
        self.assertEqual(rc, 0)
        for line in out.splitlines():
            self.assertIn(line.rstrip(), railwave.profile.__doc__)


class Example(unittest.TestCase):
    def test_fig4_example_draws_a_png(self):
        script = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "examples",
                              "fig4.py")
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            self.skipTest("matplotlib is not installed (Debian: python3-matplotlib)")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "fig4.png")
            p = subprocess.run([sys.executable, script, out], capture_output=True, text=True,
                               timeout=300, env=dict(os.environ, MPLBACKEND="Agg"))
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(out, "rb") as f:
                head = f.read(24)
            self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
            width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
            self.assertEqual((width, height), (960, 600))


if __name__ == "__main__":
    RAILWAVE = sys.argv.pop(1)
    unittest.main(verbosity=1)
