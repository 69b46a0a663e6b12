#!/usr/bin/env python3
"""Monte Carlo sweeps over a random track, through the program.

    python3 tests/app/montecarlo_test.py /path/to/railwave

Realisation r's seed is splitmix64 of --seed and r alone (recomputed here),
so its row is the same whatever the grid, the number of realisations or
the shard; --stats is the statistics of the rows as printed (recomputed
here from them); and on a case whose variance is known, the mean
converges to the expectation within three standard errors sigma/sqrt(N)
(plus the finite-element solver's 1 % of the peak). That case: constant
loads on a random modulus field whose correlation length (10 km) is far
beyond the run, so each realisation is a uniform track of modulus k drawn
uniformly from LO..HI, and its max deflection is the steady state's w(k):
expectation and variance are integrals of w(k) over k, done here by
Simpson's rule on `railwave profile` (the exact solver). Standard library
only.
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile
import unittest

RAILWAVE = None  # set from argv in main
M64 = (1 << 64) - 1
LO, HI = 50.0, 150.0  # MPa
RANDOM = ["--method", "fe", "--vehicle", "A", "--speeds", "60", "--distance", "5",
          "--random-stiffness", "%g:%g:10000:7" % (LO, HI)]


def rw(*args, timeout=600):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def table(text):
    r = list(csv.reader(io.StringIO(text)))
    return r[0], r[1:]


def splitmix(seed, r):
    z = (seed + (r + 1) * 0x9E3779B97F4A7C15) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def w_exact(k):
    rc, out, err = rw("profile", "--vehicle", "A", "--speed", "60", "--modulus", "%.9g" % k,
                      "--format", "json")
    assert rc == 0, err
    import json
    return json.loads(out)["max_deflection_mm"]


class MonteCarlo(unittest.TestCase):
    def sweep(self, *args):
        rc, out, err = rw("sweep", *args)
        self.assertEqual(rc, 0, err)
        return table(out)

    def test_a_realisation_is_its_seed_whatever_the_grid(self):
        head, rows = self.sweep(*RANDOM, "--realisations", "3", "--seed", "42")
        self.assertEqual(head[:6], ["vehicle", "season", "modulus_MPa", "speed_kmh",
                                    "realisation", "seed"])
        self.assertEqual([r[4] for r in rows], ["0", "1", "2"])
        self.assertEqual([int(r[5]) for r in rows], [splitmix(42, i) for i in range(3)])
        self.assertEqual(rows[0][1:3], ["random", "%g" % ((LO + HI) / 2)])
        self.assertEqual(len({r[6] for r in rows}), 3)  # three different tracks
        # more realisations, another grid: the same rows for the same r
        _, more = self.sweep(*RANDOM[:-6], "--speeds", "60:80:20", "--distance", "5",
                             "--random-stiffness", RANDOM[-1], "--realisations", "5",
                             "--seed", "42")
        self.assertEqual(more[:3], rows)
        # another seed: other tracks
        _, other = self.sweep(*RANDOM, "--realisations", "3", "--seed", "43")
        self.assertNotEqual([r[6] for r in other], [r[6] for r in rows])

    def test_shards_of_a_monte_carlo_sweep_merge_to_it(self):
        args = [*RANDOM, "--realisations", "4"]
        rc, whole, err = rw("sweep", *args)
        self.assertEqual(rc, 0, err)
        with tempfile.TemporaryDirectory() as d:
            files = []
            for i in range(3):
                rc, out, err = rw("sweep", *args, "--shard", "%d/3" % i)
                self.assertEqual(rc, 0, err)
                files.append(os.path.join(d, "s%d.csv" % i))
                with open(files[-1], "w") as f:
                    f.write(out)
            rc, out, err = rw("merge", *files)
            self.assertEqual((rc, out), (0, whole), err)
            # the statistics of the merged shards are the whole sweep's
            mine, theirs = os.path.join(d, "m.csv"), os.path.join(d, "w.csv")
            rc, out, err = rw("merge", *files, "--stats", mine)
            self.assertEqual((rc, out), (0, whole), err)
            rc, _, err = rw("sweep", *args, "--stats", theirs)
            self.assertEqual(rc, 0, err)
            with open(mine) as f, open(theirs) as g:
                self.assertEqual(f.read(), g.read())
            # shards of a sweep without realisations have none to summarise
            plain = []
            for i in range(2):
                rc, out, err = rw("sweep", "--speeds", "60", "--shard", "%d/2" % i)
                plain.append(os.path.join(d, "p%d.csv" % i))
                with open(plain[-1], "w") as f:
                    f.write(out)
            rc, out, err = rw("merge", *plain, "--stats", os.path.join(d, "no.csv"))
            self.assertEqual((rc, out), (2, ""), err)
            self.assertIn("not a Monte Carlo sweep", err)
            self.assertFalse(os.path.exists(os.path.join(d, "no.csv")))

    def test_stats_are_those_of_the_rows(self):
        with tempfile.TemporaryDirectory() as d:
            stats = os.path.join(d, "stats.csv")
            rc, out, err = rw("sweep", "--model", "vehicle", "--vehicles", "A,D", "--seasons",
                              "summer", "--speeds", "60:100:40", "--distance", "10",
                              "--track-class", "FRA5", "--realisations", "4", "--stats", stats)
            self.assertEqual(rc, 0, err)
            head, rows = table(out)
            with open(stats) as f:
                shead, srows = table(f.read())
        keys = head[6:]
        self.assertEqual(shead[:5], ["vehicle", "season", "modulus_MPa", "speed_kmh",
                                     "realisations"])
        self.assertEqual(shead[5:], ["%s_%s" % (k, s) for k in keys
                                     for s in ("mean", "std", "min", "max", "design")])
        self.assertEqual(len(srows), 2 * 2)  # vehicles x speeds
        for i, srow in enumerate(srows):
            mine = rows[4 * i:4 * i + 4]
            self.assertEqual(srow[:4], mine[0][:4])
            self.assertEqual(srow[4], "4")
            self.assertEqual([r[4] for r in mine], ["0", "1", "2", "3"])
            for j, key in enumerate(keys):
                x = [float(r[6 + j]) for r in mine]
                mean = sum(x) / 4
                sd = math.sqrt(sum((v - mean) ** 2 for v in x) / 3)
                want = [mean, sd, min(x), max(x), mean + 2.5 * sd]
                got = [float(v) for v in srow[5 + 5 * j:10 + 5 * j]]
                for g, w in zip(got, want):
                    # printed to 6 significant digits
                    self.assertLessEqual(abs(g - w), 1e-5 * max(abs(w), abs(mean)) + 1e-12,
                                         (key, got, want))
        # the realisations differ (each its own profile): the forces do
        forces = [float(r[head.index("max_force_kN")]) for r in rows[:4]]
        self.assertEqual(len(set(forces)), 4)

    def test_the_mean_converges_on_a_case_of_known_variance(self):
        n = 20  # Simpson's rule on w(k), k uniform in LO..HI (w is smooth in k)
        ks = [LO + (HI - LO) * i / n for i in range(n + 1)]
        ws = [w_exact(k) for k in ks]
        c = [1 if i in (0, n) else 4 if i % 2 else 2 for i in range(n + 1)]
        e = sum(ci * w for ci, w in zip(c, ws)) / (3 * n)
        e2 = sum(ci * w * w for ci, w in zip(c, ws)) / (3 * n)
        sigma = math.sqrt(e2 - e * e)
        self.assertGreater(sigma, 0.1 * e)  # a real spread to converge through
        with tempfile.TemporaryDirectory() as d:
            for count in (16, 64):
                stats = os.path.join(d, "s%d.csv" % count)
                self.sweep(*RANDOM, "--realisations", str(count), "--stats", stats)
                with open(stats) as f:
                    head, rows = table(f.read())
                got = dict(zip(head, rows[0]))
                mean = float(got["max_deflection_mm_mean"])
                sd = float(got["max_deflection_mm_std"])
                tol = 3 * sigma / math.sqrt(count) + 0.01 * e
                self.assertLessEqual(abs(mean - e), tol, (count, mean, e, tol))
                # the sample deviation's standard error is about sigma/sqrt(2(N-1))
                self.assertLessEqual(abs(sd - sigma),
                                     3 * sigma / math.sqrt(2 * (count - 1)) + 0.01 * sigma,
                                     (count, sd, sigma))
                lo, hi = float(got["max_deflection_mm_min"]), float(got["max_deflection_mm_max"])
                self.assertTrue(min(ws) * 0.99 <= lo <= hi <= max(ws) * 1.01, (lo, hi, ws))

    def test_png_draws_the_mean_with_its_band(self):
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                        "render"))
        try:
            from render_test import decode  # the PNG decoder
        except ImportError:
            self.skipTest("no PNG decoder")
        with tempfile.TemporaryDirectory() as d:
            png = os.path.join(d, "mc.png")
            rc, out, err = rw("sweep", *RANDOM[:-6], "--speeds", "60:100:40", "--distance",
                              "5", "--random-stiffness", RANDOM[-1], "--realisations", "4",
                              "--png", png)
            if rc == 1 and "renderer" in err:
                self.skipTest("built without the renderer")
            self.assertEqual(rc, 0, err)
            with open(png, "rb") as f:
                w, h, rows, ch = decode(f.read())
        self.assertEqual((w, h), (1600, 1000))
        px = {bytes(rows[y][x * ch:x * ch + 3]) for y in range(0, h, 2) for x in range(0, w, 2)}
        # the line in the first palette colour, and its band: that colour at
        # alpha 56 over white
        a = 56 / 255
        shade = bytes(round(255 * (1 - a) + c * a) for c in (31, 96, 180))
        self.assertIn(bytes((31, 96, 180)), px)
        self.assertIn(shade, px)

    def test_what_cannot_be_a_monte_carlo_sweep_is_refused(self):
        base = ["--vehicle", "A", "--speeds", "60"]
        rnd = ["--random-stiffness", "50:150:3:1"]
        cases = [
            ([*base, *rnd, "--realisations", "4"], "--method"),  # the exact solver
            ([*base, "--method", "fe", "--realisations", "4"], "nothing in the track"),
            ([*base, "--method", "fe", *rnd], "--realisations"),
            ([*base, "--method", "fe", *rnd, "--realisations", "0"], "--realisations"),
            ([*base, "--method", "fe", *rnd, "--realisations", "2.5"], "whole number"),
            ([*base, "--method", "fe", *rnd, "--realisations", "1", "--stats", "s.csv"],
             "2 or more"),
            ([*base, "--method", "fe", *rnd, "--realisations", "4", "--stats", "s.csv",
              "--shard", "0/2"], "--shard"),
            ([*base, "--method", "fe", *rnd, "--realisations", "4", "--seasons", "summer"],
             "--seasons"),
        ]
        for args, why in cases:
            rc, out, err = rw("sweep", *args)
            self.assertEqual((rc, out), (2, ""), (args, err))
            self.assertEqual(len(err.strip().splitlines()), 1, err)
            self.assertIn(why, err, args)


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        sys.exit("usage: montecarlo_test.py /path/to/railwave")
    RAILWAVE = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)


if __name__ == "__main__":
    main()
