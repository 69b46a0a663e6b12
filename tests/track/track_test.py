#!/usr/bin/env python3
"""The core's frequency domain and exact steady state of the track
structure against reference.py's independent solutions.

    track_test.py PROBE

PROBE is tests/track/probe.c built (the core's calls, one result a line).
reference.py shares no method with the core: where the core sums residues
at the roots of the dispersion polynomial these integrate the wavenumber
transform by adaptive quadrature; where the core takes a discrete track's
Floquet waves these solve a long finite track by multiple shooting; the
critical speed here comes from the eigenvalues of the free waves'
stiffness and mass matrices at each wavenumber, the resonances from a
dense scan. Needs numpy and scipy (Debian's python3-numpy, python3-scipy);
skipped (77) without them.
"""
import os
import subprocess
import sys
import unittest
import warnings

try:
    import numpy as np
    import scipy.linalg
    import scipy.optimize
except ImportError:
    print("skipped: numpy and scipy are needed")
    sys.exit(77)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference  # noqa: E402

PROBE = None

EI = 2.1e11 * 3540e-8  # R65
MASS = 64.72
AREA = 82.65e-4
KGA = 0.4 * 81e9 * AREA
RHOI = MASS * (EI / 2.1e11) / AREA
SPACING = 0.55

# PHYSICS.md section 5's example seat, and Zhai, Wang & Lin 2004's three
# layers (on R65 here, at their 0.6 m)
TWO = dict(kp=150e6, cp=30e3, ms=135.0, kb=60e6, cb=50e3)
ZHAI = dict(kp=65e6, cp=75e3, ms=125.5, kb=137.75e6, cb=58.8e3, mb=531.4, kf=77.5e6, cf=31.15e3)


def rail(timoshenko):
    r = dict(ei=EI, mass=MASS)
    if timoshenko:
        r.update(timoshenko=True, kga=KGA, rhoi=RHOI)
    return r


def track_args(seat, timoshenko, sleepers="smeared", spacing=SPACING, extra=()):
    args = ["model=timoshenko" if timoshenko else "model=eb", "spacing=%r" % spacing]
    if seat is not None:
        args.append("sleepers=" + sleepers)
        args += ["%s=%r" % kv for kv in seat.items()]
    return args + list(extra)


def probe(command, *args, raw=False):
    out = subprocess.run([PROBE, command] + list(args), capture_output=True, text=True)
    if out.returncode:
        raise AssertionError("probe %s %s: %s" % (command, " ".join(args), out.stderr))
    lines = out.stdout.splitlines()
    return lines if raw else [line.split() for line in lines]


def receptance(track, f, xf, xr):
    rows = probe("receptance", "f=" + ",".join("%.17g" % x for x in f), "xf=%.17g" % xf,
                 "xr=" + ",".join("%.17g" % x for x in xr), *track)
    return np.array([float(r[2]) + 1j * float(r[3]) for r in rows]).reshape(len(f), len(xr))


class SmearedReceptance(unittest.TestCase):
    """Residues in closed form against the integral (1/2 pi) int e^{i kappa x}
    / D dkappa by QUADPACK: agreement within twice its error estimate and
    the residues' rounding, 1e-13 of the point receptance (observed: 1e-15,
    but 5e-10 where QUADPACK's Fourier integral errs by that, inside its
    estimate: 60 Hz at 0.4 m on the two layers, against 3e-16 from a finer
    quadrature)."""

    def check(self, seat, timoshenko, spacing=SPACING, pasternak=0.0):
        d = spacing
        support = lambda w: reference.seat_stiffness(seat, w) / d
        extra = ["pasternak=%r" % pasternak] if pasternak else []
        track = track_args(seat, timoshenko, spacing=spacing, extra=extra)
        fs, xs = [5.0, 60.0, 250.0, 700.0, 1500.0, 4000.0], [0.0, 0.4, 1.7]
        got = receptance(track, fs, 0.0, xs)
        worst = 0.0
        for i, f in enumerate(fs):
            for j, x in enumerate(xs):
                want, est = reference.smeared_receptance(rail(timoshenko), support, f, x,
                                                         pasternak, full=True)
                err = abs(got[i, j] - want)
                worst = max(worst, err / abs(got[i, 0]))
                self.assertLess(err, 2.0 * est + 1e-13 * abs(got[i, 0]),
                                "f %g Hz, x %g m: %s against %s" % (f, x, got[i, j], want))
        return worst

    def test_two_layers_euler_bernoulli(self):
        self.check(TWO, False)

    def test_two_layers_timoshenko_with_a_pad_loss_factor(self):
        seat = dict(TWO, cp=0.0, etap=0.25)
        self.check(seat, True)

    def test_three_layers_with_ballast_mass_and_subgrade(self):
        self.check(ZHAI, False, spacing=0.6)
        self.check(ZHAI, True, spacing=0.6)

    def test_pasternak_layer_on_pads(self):
        self.check(TWO, True, pasternak=5e6)


class DiscreteReceptance(unittest.TestCase):
    """Floquet waves against a finite track of N bays either side, free at
    both ends, by multiple shooting with exact transfer matrices: as N
    doubles the finite track converges (its ends' reflections die out as
    the waves decay over N bays), and the core's infinite track lies within
    the last doubling's change of it (geometric convergence at a ratio
    below 1/2 puts the limit there), or within 1e-10 of |alpha| once the
    finite track has converged to its own rounding."""

    def check(self, timoshenko, seat, fs, places):
        track = track_args(seat, timoshenko, "discrete")
        for f in fs:
            for xf, xr in places:
                core = receptance(track, [f], xf, [xr])[0, 0]
                finite = [reference.finite_track(rail(timoshenko), f, SPACING, n, xf, [xr],
                                                 seat=seat, pieces=6)[0] for n in (20, 40, 80)]
                errs = [abs(core - x) / abs(core) for x in finite]
                change = abs(finite[2] - finite[1]) / abs(core)
                where = "f %g Hz, force %g m, response %g m: errors %s" % (f, xf, xr, errs)
                self.assertLess(errs[2], max(change, 1e-10), where)
                if errs[1] > 1e-9:
                    self.assertLess(errs[2], 0.5 * errs[1], where)

    def test_euler_bernoulli_at_a_sleeper_at_mid_span_and_between(self):
        self.check(False, TWO, [0.0, 40.0, 200.0, 600.0, 1000.0, 3000.0],
                   [(0.0, 0.0), (SPACING / 2, SPACING / 2), (0.0, SPACING / 2), (0.1, 1.3)])

    def test_timoshenko_with_a_loss_factor(self):
        seat = dict(TWO, cb=0.0, etab=0.4)
        self.check(True, seat, [70.0, 500.0, 1100.0, 2500.0],
                   [(0.0, 0.0), (SPACING / 2, SPACING / 2), (1.2, -0.3)])


class MovingSteadyState(unittest.TestCase):
    """The residues of the moving-frame polynomial against the quadrature of
    (1/2 pi) int P e^{i kappa xi} / D(kappa, 0) dkappa, to 1e-9 of the peak
    (observed: 1e-14)."""

    def check(self, seat, timoshenko, speeds, spacing=SPACING, pasternak=0.0, damping=None):
        xs = [-4.0, -1.1, -0.3, 0.0, 0.25, 0.9, 3.0]
        extra = ["pasternak=%r" % pasternak] if pasternak else []
        if seat is None:
            k, c = 40e6, damping
            support = lambda w: k + 1j * w * c
            extra += ["modulus=%r" % k, "damping=%r" % c]
        else:
            support = lambda w: reference.seat_stiffness(seat, w) / spacing
        track = track_args(seat, timoshenko, spacing=spacing, extra=extra)
        for v in speeds:
            rows = probe("steady", "v=%r" % v, "xi=" + ",".join(map(repr, xs)), *track)
            peak = max(abs(float(r[1])) for r in rows)
            for r in rows:
                xi, w = float(r[0]), float(r[1])
                want = reference.smeared_moving(rail(timoshenko), support, v, [(0.0, 1.0)], xi,
                                                pasternak)
                self.assertLess(abs(w - want), 1e-9 * peak, "v %g m/s, xi %g m" % (v, xi))

    def test_two_layers_both_rails(self):
        self.check(TWO, False, [0.0, 20.0, 150.0, 500.0, 1000.0])
        self.check(TWO, True, [0.0, 20.0, 150.0, 500.0, 1000.0])

    def test_three_layers_both_rails(self):
        self.check(ZHAI, False, [30.0, 300.0], spacing=0.6)
        self.check(ZHAI, True, [30.0, 300.0], spacing=0.6)

    def test_timoshenko_on_a_winkler_layer_with_a_pasternak_layer(self):
        self.check(None, True, [50.0, 400.0, 900.0], pasternak=2e6, damping=60e3)


def free_wave_speeds(kappa, seat, timoshenko, spacing, pasternak=0.0, modulus=None):
    """The undamped smeared track's free waves at real kappa: the eigenvalues
    omega^2 of K(kappa) x = omega^2 M x, degrees of freedom w (psi as
    i phi on a Timoshenko rail), the sleeper, the ballast mass; their phase
    speeds ascending."""
    d = spacing
    dofs = ["w"] + (["phi"] if timoshenko else [])
    if seat is not None:
        dofs.append("s")
        if seat.get("mb"):
            dofs.append("b")
    n = len(dofs)
    K, M = np.zeros((n, n)), np.zeros((n, n))
    iw = 0
    if timoshenko:
        K[0, 0] = KGA * kappa ** 2
        K[0, 1] = K[1, 0] = -KGA * kappa
        K[1, 1] = EI * kappa ** 2 + KGA
        M[1, 1] = RHOI
    else:
        K[0, 0] = EI * kappa ** 4
    K[iw, iw] += pasternak * kappa ** 2
    M[iw, iw] = MASS
    if seat is None:
        K[iw, iw] += modulus
    else:
        s = dofs.index("s")
        kp, kb = seat["kp"] / d, seat["kb"] / d
        K[iw, iw] += kp
        K[iw, s] = K[s, iw] = -kp
        K[s, s] += kp + kb
        M[s, s] = seat["ms"] / d
        if "b" in dofs:
            b = dofs.index("b")
            K[s, b] = K[b, s] = -kb
            K[b, b] = kb + seat["kf"] / d
            M[b, b] = seat["mb"] / d
    w2 = scipy.linalg.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.maximum(w2, 0.0)) / kappa


class CriticalSpeed(unittest.TestCase):
    """The lowest local minimum over kappa of a free wave's phase speed,
    from the eigenvalues on a dense grid refined by a bounded scalar
    minimisation, against the core's polynomial branches: to 1e-7."""

    def lowest_minimum(self, *args):
        ks = np.logspace(-2.5, 2.5, 3000)
        c = np.array([free_wave_speeds(k, *args) for k in ks])
        best = np.inf
        for j in range(c.shape[1]):
            for i in range(1, len(ks) - 1):
                if c[i, j] < c[i - 1, j] and c[i, j] <= c[i + 1, j]:
                    r = scipy.optimize.minimize_scalar(
                        lambda x: free_wave_speeds(np.exp(x), *args)[j],
                        bounds=(np.log(ks[i - 1]), np.log(ks[i + 1])), method="bounded",
                        options=dict(xatol=1e-10))
                    best = min(best, r.fun)
        return best

    def check(self, seat, timoshenko, spacing=SPACING, pasternak=0.0, modulus=40e6):
        extra = ["pasternak=%r" % pasternak] if pasternak else []
        if seat is None:
            extra.append("modulus=%r" % modulus)
        got = float(probe("critical", *track_args(seat, timoshenko, spacing=spacing,
                                                  extra=extra))[0][0])
        want = self.lowest_minimum(seat, timoshenko, spacing, pasternak, modulus)
        if timoshenko:
            want = min(want, np.sqrt((KGA + pasternak) / MASS), np.sqrt(EI / RHOI))
        self.assertLess(abs(got - want), 1e-7 * want, "%g against %g m/s" % (got, want))

    def test_two_layers(self):
        self.check(TWO, False)
        self.check(TWO, True)

    def test_three_layers(self):
        self.check(ZHAI, False, spacing=0.6)
        self.check(ZHAI, True, spacing=0.6)

    def test_timoshenko_on_the_winkler_layer_with_a_pasternak_layer(self):
        self.check(None, True, pasternak=3e6)


class P2(unittest.TestCase):
    """The wheel's response z / F = 1 / (1 / (alpha + 1 / k_H) - M Omega^2)
    with alpha by quadrature, its peak by a bounded scalar search in log f:
    the core's P2 within 1e-5 of it (the peak is flat: a value accurate to
    1e-11 places it to about 1e-6)."""

    def test_p2_on_two_layers_smeared(self):
        mass, kh = 1380.0, 1.4e9
        for timoshenko in (False, True):
            support = lambda w: reference.seat_stiffness(TWO, w) / SPACING
            level = lambda x: -abs(1.0 / (1.0 / (reference.smeared_receptance(
                rail(timoshenko), support, np.exp(x)) + 1.0 / kh) - mass * (
                2 * np.pi * np.exp(x)) ** 2))
            fs = np.logspace(0.5, 3, 60)
            i = int(np.argmin([level(np.log(f)) for f in fs]))
            r = scipy.optimize.minimize_scalar(level, bounds=(np.log(fs[i - 1]), np.log(fs[i + 1])),
                                               method="bounded", options=dict(xatol=1e-9))
            want = np.exp(r.x)
            got = float(probe("p2", "mass=%r" % mass, "kc=%r" % kh,
                              *track_args(TWO, timoshenko))[0][0])
            self.assertLess(abs(got / want - 1.0), 1e-5, "%g against %g Hz" % (got, want))


class Resonances(unittest.TestCase):
    """Each resonance the core names is an extremum of |alpha| at the sleeper
    that a scan of 4000 log-spaced frequencies (the receptance checked above)
    brackets, within the scan's step; and the scan finds no peak or dip the
    core has not named below the pinned-pinned region but for those after
    the pad resonance."""

    def check(self, seat, timoshenko, sleepers, spacing=SPACING):
        track = track_args(seat, timoshenko, sleepers, spacing=spacing)
        named = [(line.split("|")[0], float(line.split("|")[1].split()[0]))
                 for line in probe("resonances", *track, raw=True)]
        fs = np.logspace(0, np.log10(5000), 4000)
        mags = []
        for chunk in np.array_split(fs, 20):
            mags += list(abs(receptance(track, list(chunk), 0.0, [0.0])[:, 0]))
        mags = np.array(mags)
        step = fs[1] / fs[0]
        peaks = [fs[i] for i in range(1, len(fs) - 1) if mags[i] > mags[i - 1] and mags[i] >= mags[i + 1]]
        dips = [fs[i] for i in range(1, len(fs) - 1) if mags[i] < mags[i - 1] and mags[i] <= mags[i + 1]]
        for name, f in named:
            if name == "pinned-pinned resonance":
                continue
            pool = peaks if "anti" not in name else dips
            near = min(pool, key=lambda x: abs(np.log(x / f)))
            self.assertLess(abs(np.log(near / f)), 1.01 * np.log(step), "%s at %g Hz" % (name, f))
        return named, peaks, dips

    def test_two_layers_smeared_and_discrete(self):
        for sleepers in ("smeared", "discrete"):
            named, peaks, dips = self.check(TWO, True, sleepers)
            names = [n for n, _ in named]
            self.assertEqual(names[:3], ["full-track resonance", "sleeper anti-resonance",
                                         "pad resonance"])
            pad = named[2][1]
            self.assertEqual(len([f for f in peaks + dips if f < 0.99 * pad]), 2)

    def test_winkler_layer_one_peak(self):
        named, peaks, dips = self.check(None, False, "smeared")
        self.assertEqual([n for n, _ in named], ["full-track resonance"])


if __name__ == "__main__":
    PROBE = sys.argv.pop(1)
    warnings.simplefilter("ignore")  # QUADPACK's notes on oscillatory tails
    unittest.main(verbosity=2, warnings="ignore")
