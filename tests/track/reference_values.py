"""The reference values the core's time-domain tests of the track structure
read (tests/core/test_structure_fe.c), computed by reference.py's methods,
which share nothing with the core: a long finite track by multiple shooting
with exact transfer matrices (finite_track, at 0 Hz: the static discrete
solution), and the moving load's steady state on a smeared track by
wavenumber quadrature (smeared_moving).

    reference_values.py write FILE   compute them and write FILE
    reference_values.py check FILE   compute them again and compare with FILE

`check` is the meson test 'track reference values': the stored numbers are
what this script computes (to 1e-9 of the largest of each set; QUADPACK's
tolerances). It exits 77 (meson's skip) without numpy and scipy.

The tracks (SI), as the C test builds them:
  rail R65: EI = 2.1e11 x 3540e-8 N m^2 (7.434e6), 64.72 kg/m, A 82.65e-4 m^2;
    Timoshenko with G 81e9 Pa and kappa 0.4 (kGA = kappa G A, rho I = m I / A)
  discrete: pads 150e6 N/m, ballast 60e6 N/m per rail seat, 0.55 m spacing,
    sleepers at n * 0.55 m; a unit load at a sleeper (0) or at mid-span
    (0.275 m), the deflection per newton at 0, 0.275 and 0.55 m
  smeared: pads 60e6 N/m and 30e3 N s/m, sleeper 135 kg, ballast 20e6 N/m
    and 40e3 N s/m per seat over 0.55 m; a unit load moving at 150 m/s,
    the deflection per newton at xi = -8 .. 6 m every 0.5 m
  smeared3 (Zhai, Wang & Lin 2004's three layers, PHYSICS.md section 5):
    pads 65e6 N/m and 75e3 N s/m, sleeper 125.5 kg, ballast 137.75e6 N/m
    and 58.8e3 N s/m, ballast mass 531.4 kg, subgrade 77.5e6 N/m and
    31.15e3 N s/m per seat over 0.6 m, on the R65 Euler-Bernoulli rail; a
    unit load at 90 m/s, at the same places
"""
import sys

EI, MASS, AREA = 2.1e11 * 3540e-8, 64.72, 82.65e-4
KGA = 0.4 * 81e9 * AREA
RHOI = MASS * (EI / 2.1e11) / AREA
SPACING = 0.55
DISCRETE_SEAT = dict(kp=150e6, kb=60e6)
SMEARED_SEAT = dict(kp=60e6, cp=30e3, ms=135.0, kb=20e6, cb=40e3)
SPEED = 150.0
ZHAI_SEAT = dict(kp=65e6, cp=75e3, ms=125.5, kb=137.75e6, cb=58.8e3, mb=531.4, kf=77.5e6,
                 cf=31.15e3)
ZHAI_SPACING, ZHAI_SPEED = 0.6, 90.0
XI = [-8.0 + 0.5 * i for i in range(29)]


def rails():
    for name, timo in (("eb", False), ("timoshenko", True)):
        yield name, dict(ei=EI, mass=MASS, timoshenko=timo, kga=KGA, rhoi=RHOI)


def compute():
    """[(set, name, value)]: each set is compared to its own largest."""
    import reference as R
    out = []
    for rname, rail in rails():
        for load, xf in (("sleeper", 0.0), ("midspan", 0.5 * SPACING)):
            at = [0.0, 0.5 * SPACING, SPACING]
            w = R.finite_track(rail, 0.0, SPACING, 80, xf, at, seat=DISCRETE_SEAT, pieces=8)
            for x, v in zip(at, w):
                out.append(("discrete-" + rname, "discrete-%s-load-%s-at-%.3f" % (rname, load, x),
                            v.real))
        support = lambda omega: R.seat_stiffness(SMEARED_SEAT, omega) / SPACING
        for xi in XI:
            w = R.smeared_moving(rail, support, SPEED, [(0.0, 1.0)], xi)
            out.append(("smeared-" + rname, "smeared-%s-at-%+.2f" % (rname, xi), w))
        if rname == "eb":
            zhai = lambda omega: R.seat_stiffness(ZHAI_SEAT, omega) / ZHAI_SPACING
            for xi in XI:
                w = R.smeared_moving(rail, zhai, ZHAI_SPEED, [(0.0, 1.0)], xi)
                out.append(("smeared3-eb", "smeared3-eb-at-%+.2f" % xi, w))
    return out


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("write", "check"):
        sys.exit(__doc__)
    try:
        import numpy, scipy  # noqa: F401 (reference.py needs them)
    except ImportError:
        print("numpy or scipy is missing: skipped")
        sys.exit(77)
    values = compute()
    if sys.argv[1] == "write":
        with open(sys.argv[2], "w") as f:
            f.write("# tests/track/reference_values.py's reference values (m/N); see its head.\n")
            for _, name, v in values:
                f.write("%s %.12e\n" % (name, v))
        return
    stored = {}
    with open(sys.argv[2]) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                k, v = line.split()
                stored[k] = float(v)
    scale = {}
    for s, _, v in values:
        scale[s] = max(scale.get(s, 0.0), abs(v))
    bad = 0
    for s, name, v in values:
        if name not in stored:
            print("%s: not in %s" % (name, sys.argv[2]))
            bad += 1
        elif abs(stored[name] - v) > 1e-9 * scale[s]:
            print("%s: stored %.12e, computed %.12e" % (name, stored[name], v))
            bad += 1
    if len(stored) != len(values):
        print("%s holds %d values, the script computes %d" % (sys.argv[2], len(stored), len(values)))
        bad += 1
    print("%d reference values, %d differ" % (len(values), bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    sys.path.insert(0, __import__("os").path.dirname(__file__))
    main()
