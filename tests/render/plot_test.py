#!/usr/bin/env python3
"""The figures of run --png and sweep --png, through the real program.

    python3 tests/render/plot_test.py /path/to/railwave

Where the lines fall is checked pixel by pixel in test_plot.c; here: a run
with the coupled vehicle draws one palette colour per wheel and leaves its
CSV byte for byte as without --png; a constant-load run and a coupled
sweep (three panels, one colour per vehicle) draw too; the same command
gives the same bytes; and an unwritable or empty file name, or a missing
renderer, fails with one line, the documented exit status and nothing
written (bad input still refused as bad input first).
"""
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_test import decode, read  # noqa: E402  (the PNG decoder)

RAILWAVE = None  # set from argv in main

# render/image/plot.c's palette, in order: series k takes colour k
PALETTE = [(31, 96, 180), (214, 80, 30), (40, 150, 70), (140, 70, 170), (180, 140, 20),
           (20, 150, 160), (200, 50, 120), (110, 110, 110), (120, 170, 40), (90, 60, 30),
           (240, 150, 40), (60, 200, 220)]

FLAT = ["--model", "vehicle", "--vehicle", "D", "--speed", "100", "--wheel-flat", "1:40",
        "--distance", "12"]


def rw(*args, env=None, cwd=None):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, timeout=300,
                       env=env, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def palette_used(png):
    """The palette colours found in the image, as indices."""
    w, h, rows, ch = decode(read(png))
    seen = set()
    for y in range(0, h, 2):
        row = rows[y]
        for x in range(0, w, 2):
            seen.add((row[x * ch], row[x * ch + 1], row[x * ch + 2]))
    return (w, h), {i for i, c in enumerate(PALETTE) if c in seen}


class Plots(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def one_line_error(self, rc, err, status):
        self.assertEqual(rc, status, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)

    def test_run_png_draws_every_wheel_and_keeps_the_csv(self):
        rc, plain, err = rw("run", *FLAT)
        self.assertEqual(rc, 0, err)
        png = self.path("run.png")
        rc, out, err = rw("run", *FLAT, "--png", png)
        self.assertEqual(rc, 0, err)
        self.assertEqual(out, plain)
        size, used = palette_used(png)
        self.assertEqual(size, (1600, 1000))
        wheels = sum(1 for c in plain.splitlines()[0].split(",") if c.startswith("force_kN_"))
        self.assertEqual(wheels, 8)
        self.assertEqual(used, set(range(wheels)))
        again = self.path("again.png")
        self.assertEqual(rw("run", *FLAT, "--png", again)[0], 0)
        self.assertEqual(read(png), read(again))

    def test_constant_loads_run_and_coupled_sweep_draw(self):
        png = self.path("loads.png")
        rc, out, err = rw("run", "--vehicle", "A", "--distance", "10", "--png", png)
        self.assertEqual(rc, 0, err)
        size, used = palette_used(png)
        self.assertEqual(size, (1600, 1000))
        self.assertTrue(used)  # the six constant loads lie on one line: the last drawn shows
        png = self.path("sweep.png")
        rc, out, err = rw("sweep", "--model", "vehicle", "--vehicles", "A,D", "--seasons",
                          "summer", "--speeds", "60:100:40", "--distance", "20", "--png", png)
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(out.splitlines()), 1 + 2 * 2)
        size, used = palette_used(png)
        self.assertEqual(size, (2400, 1000))
        self.assertEqual(used, {0, 1})  # one colour per vehicle

    def test_failures_are_one_line_and_write_nothing(self):
        rc, out, err = rw("run", *FLAT, "--png", "")
        self.one_line_error(rc, err, 2)
        # a missing directory: bad input, known before the run
        rc, out, err = rw("run", *FLAT, "--png", "/nonexistent-dir/run.png")
        self.one_line_error(rc, err, 2)
        self.assertIn("--png '/nonexistent-dir/run.png': its directory", err)
        # a directory no file can be made in: found when written
        rc, out, err = rw("run", *FLAT, "--png", "/proc/run.png")
        self.one_line_error(rc, err, 1)
        self.assertIn("--png '/proc/run.png'", err)
        self.assertEqual(out, "")  # the plot comes first: no CSV after a failed one
        summary = self.path("summary.json")
        rc, out, err = rw("run", *FLAT, "--summary", summary, "--png", "/proc/r.png")
        self.one_line_error(rc, err, 1)
        self.assertFalse(os.path.exists(summary))
        # without the module: bad input is still bad input, good input exit 1
        env = dict(os.environ, RAILWAVE_RENDER_MODULE="/nonexistent/railwave-render.so")
        png = self.path("no-module.png")
        rc, out, err = rw("run", "--season", "summer", "--modulus", "500", "--png", png, env=env)
        self.one_line_error(rc, err, 2)
        rc, out, err = rw("run", "--distance", "5", "--png", png, env=env)
        self.one_line_error(rc, err, 1)
        self.assertEqual(out, "")
        self.assertEqual(os.listdir(self.tmp.name), [])


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        sys.exit("usage: plot_test.py /path/to/railwave")
    RAILWAVE = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)


if __name__ == "__main__":
    main()
