"""Independent reference solutions for the track structure (PHYSICS.md section 5).

The tests of the layered, discrete and Timoshenko track compare railwave
against these. They share no method with the core: where the core sums
residues at the roots of the dispersion polynomial, these integrate the
wavenumber transform by adaptive quadrature (scipy's QUADPACK); where the
core uses periodic-structure theory or moving-window finite elements for a
discrete track, these solve a long finite track in the frequency domain by
multiple shooting with exact transfer matrices (the matrix exponential of
the rail's first-order equations over short pieces, assembled into one
sparse system with pivoting).

Conventions as PHYSICS.md: SI units, w positive downward, a harmonic load
P e^{i Omega t}; a field e^{i(kappa x + omega t)}; in the frame moving at v,
omega = Omega - v kappa. One rail, one rail seat (half a sleeper) per
sleeper spacing d.

    rail  = dict(ei=N m^2, mass=kg/m, timoshenko=bool, kga=N, rhoi=kg m)
    seat  = dict(kp, cp, etap, ms, kb, cb, etab, mb, kf, cf, etaf)   N/m, N s/m, -, kg
            (hysteretic k (1 + i eta sign(omega)) where eta is given, viscous k + i omega c)
"""
import numpy as np
import scipy.integrate
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg


def layer(k, c, eta, omega):
    """k + i omega c, or k (1 + i eta sign omega): a spring's dynamic stiffness."""
    if eta:
        return k * (1.0 + 1j * eta * np.sign(omega))
    return k + 1j * omega * c


def seat_stiffness(seat, omega):
    """The rail seat's point dynamic stiffness, N/m: pad in series with the
    sleeper on the ballast (on the ballast mass on the subgrade)."""
    g = seat.get
    below = layer(g("kb", 0.0), g("cb", 0.0), g("etab", 0.0), omega)
    if g("kf"):
        sub = layer(g("kf"), g("cf", 0.0), g("etaf", 0.0), omega) - g("mb", 0.0) * omega ** 2
        below = below * sub / (below + sub)
    sleeper = below - g("ms", 0.0) * omega ** 2
    pad = layer(g("kp"), g("cp", 0.0), g("etap", 0.0), omega)
    return pad * sleeper / (pad + sleeper)


def rail_stiffness(rail, kappa, omega):
    """The bare rail's part of D(kappa, omega), N/m^2."""
    if not rail.get("timoshenko"):
        return rail["ei"] * kappa ** 4 - rail["mass"] * omega ** 2
    ei, kga, rhoi = rail["ei"], rail["kga"], rail["rhoi"]
    bend = ei * kappa ** 2 - rhoi * omega ** 2
    return kga * kappa ** 2 * bend / (bend + kga) - rail["mass"] * omega ** 2


def dispersion(rail, support, kappa, Omega, v=0.0, pasternak=0.0):
    """D(kappa, Omega) of a smeared track: support(omega) is the support's
    dynamic stiffness per metre of rail."""
    omega = Omega - v * kappa
    return rail_stiffness(rail, kappa, omega) + pasternak * kappa ** 2 + support(omega)


def _fourier(f_re, f_im, x, scale):
    """(1/pi) int_0^inf [f_re cos(kappa x) - f_im sin(kappa x)] dkappa, for
    x >= 0, and its error estimate; scale: the size of the answer (QUADPACK's
    Fourier integrals take an absolute tolerance only)."""
    a, ea = _even(f_re, x, scale)
    if x == 0.0:
        return a, ea
    b, eb = scipy.integrate.quad(lambda k: f_im(k) / scale, 0.0, np.inf, weight="sin", wvar=x,
                                 limlst=400, epsabs=1e-13)
    return a - b * scale / np.pi, ea + eb * scale / np.pi


def smeared_receptance(rail, support, freq, x=0.0, pasternak=0.0, full=False):
    """The receptance w(x)/P, m/N, of a smeared track under a stationary
    harmonic load at 0, by quadrature of (1/2 pi) int e^{i kappa x} / D.
    D is even in kappa for v = 0, so the integral is twice its half.
    full: (the receptance, QUADPACK's error estimate of it, m/N)."""
    Omega = 2.0 * np.pi * freq
    inv = lambda k: 1.0 / dispersion(rail, support, k, Omega, 0.0, pasternak)
    scale = abs(inv(0.0)) + 1.0 / abs(support(Omega))
    re, ere = _even(lambda k: inv(k).real, abs(x), scale)
    im, eim = _even(lambda k: inv(k).imag, abs(x), scale)
    return (re + 1j * im, ere + eim) if full else re + 1j * im


def _even(f, x, scale):
    """(1/pi) int_0^inf f(kappa) cos(kappa x) dkappa and its error estimate;
    scale as _fourier's."""
    g = lambda k: f(k) / scale
    if x == 0.0:
        a, e = scipy.integrate.quad(g, 0.0, np.inf, limit=4000, epsabs=1e-13, epsrel=1e-11)
    else:
        a, e = scipy.integrate.quad(g, 0.0, np.inf, weight="cos", wvar=x, limlst=400,
                                    epsabs=1e-13)
    return a * scale / np.pi, e * scale / np.pi


def smeared_moving(rail, support, v, loads, xi, pasternak=0.0):
    """The steady deflection w(xi), m, under constant loads [(offset, N)]
    moving at v on a smeared track, by quadrature: w = (1/2 pi) int P
    e^{i kappa (xi - a)} / D(kappa, 0) over kappa, a real field, so
    (1/pi) int_0^inf Re[...]."""
    total = 0.0
    for a, p in loads:
        inv = lambda k: 1.0 / dispersion(rail, support, k, 0.0, v, pasternak)
        r = xi - a
        s = 1.0 if r >= 0 else -1.0
        # Re[e^{i k r} / D] = cos(k r) Re(1/D) - sin(k r) Im(1/D), r = s |r|
        w, _ = _fourier(lambda k: inv(k).real, lambda k: s * inv(k).imag, abs(r),
                        1.0 / abs(support(0.0)))
        total += p * w
    return total


def _rail_matrix(rail, omega, s):
    """The rail's first-order equations y' = A y, y = [w, psi, M, Q] (psi the
    section's rotation, w' for Euler-Bernoulli), with a support of s per
    metre between the points where forces act."""
    ei, m = rail["ei"], rail["mass"]
    if rail.get("timoshenko"):
        kga, rhoi = rail["kga"], rail["rhoi"]
        return np.array([[0, 1, 0, 1 / kga], [0, 0, 1 / ei, 0], [0, rhoi * omega ** 2 * -1, 0, -1],
                         [s - m * omega ** 2, 0, 0, 0]], dtype=complex)
    return np.array([[0, 1, 0, 0], [0, 0, 1 / ei, 0], [0, 0, 0, -1],
                     [s - m * omega ** 2, 0, 0, 0]], dtype=complex)


def finite_track(rail, freq, spacing, bays, x_force, x_resp, seat=None, support=None,
                 pieces=8, pasternak=0.0):
    """A finite track of `bays` sleeper bays either side of x = 0 (sleepers at
    n * spacing), free at both ends, under a harmonic unit load at x_force:
    the displacement at each of x_resp (m/N), by multiple shooting. Each bay
    is cut into `pieces` equal parts (and at the load and response points);
    across a piece the state is carried by exp(A h); at a sleeper the shear
    force jumps by the seat's k(omega) w, at the load by -1. seat: the
    discrete rail seats; support: a smeared support per metre instead."""
    if pasternak:
        raise ValueError("the finite model carries no Pasternak layer")
    omega = 2.0 * np.pi * freq
    s = support(omega) if support else 0.0
    A = _rail_matrix(rail, omega, s)
    k_seat = seat_stiffness(seat, omega) if seat else 0.0
    x0, x1 = -bays * spacing, bays * spacing
    pts = set(np.round(np.linspace(x0, x1, 2 * bays * pieces + 1), 12))
    pts.update([round(x_force, 12)] + [round(x, 12) for x in x_resp])
    xs = np.array(sorted(pts))
    n = len(xs)
    # unknowns: the state just right of each point, 4 n; equations: the
    # two free-end conditions at each end and 4 jumps between points
    rows, cols, vals, rhs = [], [], [], np.zeros(4 * n, dtype=complex)

    def put(r, c, v):
        rows.append(r)
        cols.append(c)
        vals.append(v)

    def jump(i):
        """y(x_i+) = (I + K) y(x_i-) + f: K adds k w to Q at a sleeper."""
        J = np.eye(4, dtype=complex)
        if seat is not None and abs(xs[i] / spacing - round(xs[i] / spacing)) < 1e-9:
            J[3, 0] += k_seat
        f = np.zeros(4, dtype=complex)
        if abs(xs[i] - x_force) < 1e-12:
            f[3] = -1.0
        return J, f

    # left end: y(x0-) has M = Q = 0; y(x0+) = J y(x0-) + f, with
    # y(x0-) = [a, b, 0, 0]: eliminate by asking M and Q of J^{-1}(y+ - f) to vanish
    J, f = jump(0)
    Ji = np.linalg.inv(J)
    eq = 0
    for r in (2, 3):
        for c in range(4):
            put(eq, c, Ji[r, c])
        rhs[eq] = (Ji @ f)[r]
        eq += 1
    for i in range(n - 1):
        T = scipy.linalg.expm(A * (xs[i + 1] - xs[i]))
        J, f = jump(i + 1)
        G = J @ T
        for r in range(4):
            put(eq + r, 4 * (i + 1) + r, 1.0)
            for c in range(4):
                put(eq + r, 4 * i + c, -G[r, c])
            rhs[eq + r] = f[r]
        eq += 4
    # right end: y(x1+) has M = Q = 0
    for r in (2, 3):
        put(eq, 4 * (n - 1) + r, 1.0)
        eq += 1
    assert eq == 4 * n
    mat = scipy.sparse.csc_matrix((vals, (rows, cols)), shape=(4 * n, 4 * n))
    y = scipy.sparse.linalg.spsolve(mat, rhs)
    where = {round(x, 12): i for i, x in enumerate(xs)}
    return np.array([y[4 * where[round(x, 12)]] for x in x_resp])
