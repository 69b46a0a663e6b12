/* The receptance of a track: the rail's displacement per unit harmonic
 * force, for the smeared track in closed form and for the discrete one by
 * periodic-structure theory.
 *
 * Smeared (the Winkler layer, or the seat's layers over the spacing): with
 * a stationary force, omega = Omega, so D(kappa) depends on kappa^2 alone,
 * D = P(kappa^2) / N(kappa^2) with P a quadratic:
 *   Euler-Bernoulli  P = EI mu^2 + G_p mu + e,  N = 1,
 *   Timoshenko       P = EI (kGA + G_p) mu^2 + (e EI + G_p b - kGA rho I Omega^2) mu + e b,
 *                    N = EI mu + b,   b = kGA - rho I Omega^2,
 * e = s(Omega) - m Omega^2, mu = kappa^2. Its two roots mu give four
 * kappa = +-sqrt(mu), and alpha(x) = (1/2 pi) int e^(i kappa x) / D dkappa
 * = i sum N(kappa) e^(i kappa |x|) / P'(kappa) over the two in the upper
 * half plane.
 *
 * Discrete: between sleepers the bare rail, y' = A y with y = (w, psi, M,
 * Q) (tests/track/reference.py's equations), its transfer matrix over a
 * length the exponential of A times it; at a sleeper the shear force jumps
 * by the seat's k(Omega) w. One bay, from just after a sleeper to just
 * after the next, is C = S T(d). Its eigenvalues come in pairs mu, 1/mu
 * (det C = 1 and reciprocity: the characteristic polynomial is
 * palindromic), so they follow from nu = mu + 1/mu, the roots of
 * nu^2 - tr C nu + (t2 - 2), t2 the sum of C's principal 2 x 2 minors.
 * The Floquet waves of |mu| < 1 decay to the right, the others to the
 * left; a force F at a in a bay joins two of each, continuous in w, psi
 * and M with Q jumping by -F there. The state is scaled (lengths in
 * ell = min(d, 1 / beta), beta^4 = m Omega^2 / EI, forces in EI / ell^2)
 * so the exponential's matrix is of order one. */
#include "railwave/railwave.h"

#include "freq/receptance.h"
#include "model/check.h"
#include "numeric/cdense.h"

#include <math.h>
#include <string.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

/* A wave this near the unit circle (|mu| - 1), or a wavenumber this near
 * the real axis (relative), propagates: it is placed by the limit of
 * vanishing damping. */
#define PROPAGATING 1e-9

/* The limit of vanishing damping for a smeared track's real kappa: a small
 * dashpot c adds i Omega c to D, which moves a root by -i Omega c N / P';
 * the root that goes up (Re(N / P') < 0, Omega > 0) is the one of x > 0. */
static double complex smeared(const rw_local *l, double omega, double x)
{
	const double complex e = rw_local_support(l, omega) - l->mass * omega * omega;
	double complex a2, a1, a0, n1 = 0.0, n0 = 1.0;
	if (!l->timoshenko) {
		a2 = l->ei;
		a1 = l->pasternak;
		a0 = e;
	} else {
		const double b = l->kga - l->rhoi * omega * omega;
		a2 = l->ei * (l->kga + l->pasternak);
		a1 = e * l->ei + l->pasternak * b - l->kga * l->rhoi * omega * omega;
		a0 = e * b;
		n1 = l->ei;
		n0 = b;
	}
	/* the quadratic's roots without cancellation */
	double complex sq = csqrt(a1 * a1 - 4.0 * a2 * a0);
	if (creal(conj(a1) * sq) < 0.0)
		sq = -sq;
	const double complex q = -0.5 * (a1 + sq);
	const double complex mu[2] = {q / a2, q != 0.0 ? a0 / q : 0.0};
	double complex sum = 0.0;
	for (int j = 0; j < 2; j++) {
		if (mu[j] == 0.0)
			continue; /* Timoshenko's second cut-off: the term's limit is 0 */
		double complex k = csqrt(mu[j]);
		double complex ratio = (n1 * mu[j] + n0) / (2.0 * k * (2.0 * a2 * mu[j] + a1));
		if (fabs(cimag(k)) > PROPAGATING * cabs(k) ? cimag(k) < 0.0 : creal(ratio) > 0.0) {
			k = -k; /* N / P' is odd in kappa */
			ratio = -ratio;
		}
		sum += ratio * cexp(J * k * fabs(x));
	}
	return J * sum;
}

static void rail_matrix(const rw_local *l, double omega, double ell, double a[16])
{
	const double e = l->timoshenko ? l->ei / (l->kga * ell * ell) : 0.0;
	const double r = l->timoshenko ? l->rhoi * omega * omega * ell * ell / l->ei : 0.0;
	const double q = l->mass * omega * omega * ell * ell * ell * ell / l->ei;
	const double m[16] = {0, 1, 0, e, 0, 0, 1, 0, 0, -r, 0, -1, -q, 0, 0, 0};
	memcpy(a, m, sizeof m);
}

static void transfer(const double a[16], double h, double t[16])
{
	double b[16];
	for (int k = 0; k < 16; k++)
		b[k] = a[k] * h;
	rw_expm(4, b, t);
}

/* The bay's matrix C = S T(d) in the scaled state. */
static void cell(const rw_local *l, double omega, double ell, double complex c[16])
{
	double a[16], t[16];
	rail_matrix(l, omega, ell, a);
	transfer(a, l->spacing / ell, t);
	const double complex ks = rw_local_seat(l, omega) * ell * ell * ell / l->ei;
	for (int k = 0; k < 16; k++)
		c[k] = t[k];
	for (int j = 0; j < 4; j++)
		c[12 + j] += ks * t[j];
}

/* C's four eigenvalues, as two pairs mu, 1/mu with |mu[2p]| >= 1. */
static void eigenvalues(const double complex c[16], double complex mu[4])
{
	double complex t1 = 0.0, tr2 = 0.0;
	for (int i = 0; i < 4; i++) {
		t1 += c[5 * i];
		for (int j = 0; j < 4; j++)
			tr2 += c[4 * i + j] * c[4 * j + i];
	}
	const double complex t2 = 0.5 * (t1 * t1 - tr2);
	/* nu^2 - t1 nu + (t2 - 2) = 0 */
	double complex sq = csqrt(t1 * t1 - 4.0 * (t2 - 2.0));
	if (creal(conj(t1) * sq) < 0.0)
		sq = -sq;
	const double complex nu0 = 0.5 * (t1 + sq);
	const double complex nu[2] = {nu0, nu0 != 0.0 ? (t2 - 2.0) / nu0 : 0.0};
	for (int p = 0; p < 2; p++) {
		/* mu^2 - nu mu + 1 = 0 */
		double complex s = csqrt(nu[p] * nu[p] - 4.0);
		if (creal(conj(nu[p]) * s) < 0.0)
			s = -s;
		const double complex big = 0.5 * (nu[p] + s);
		mu[2 * p] = big;
		mu[2 * p + 1] = 1.0 / big;
	}
}

static double complex det3(const double complex m[16], int r0, int r1, int r2, int c0, int c1,
                           int c2)
{
#define M(r, c) m[4 * (r) + (c)]
	return M(r0, c0) * (M(r1, c1) * M(r2, c2) - M(r1, c2) * M(r2, c1)) -
	       M(r0, c1) * (M(r1, c0) * M(r2, c2) - M(r1, c2) * M(r2, c0)) +
	       M(r0, c2) * (M(r1, c0) * M(r2, c1) - M(r1, c1) * M(r2, c0));
#undef M
}

/* A null vector of C - mu I: the largest column of its adjugate (false
 * when every column vanishes: a double eigenvalue with two vectors, which
 * only the pinned-pinned frequency itself can give). */
static bool eigenvector(const double complex c[16], double complex mu, double complex v[4])
{
	double complex m[16];
	for (int k = 0; k < 16; k++)
		m[k] = c[k] - (k % 5 == 0 ? mu : 0.0);
	double best = -1.0;
	for (int j = 0; j < 4; j++) {
		/* column j of adj(m): the cofactors of row j */
		double complex col[4];
		int rows[3], n = 0;
		for (int r = 0; r < 4; r++)
			if (r != j)
				rows[n++] = r;
		double norm = 0.0;
		for (int i = 0; i < 4; i++) {
			int cols[3], k = 0;
			for (int cc = 0; cc < 4; cc++)
				if (cc != i)
					cols[k++] = cc;
			const double sign = (i + j) % 2 ? -1.0 : 1.0;
			col[i] = sign * det3(m, rows[0], rows[1], rows[2], cols[0], cols[1], cols[2]);
			norm += cabs(col[i]) * cabs(col[i]);
		}
		if (norm > best) {
			best = norm;
			memcpy(v, col, sizeof col);
		}
	}
	if (!(best > 0.0) || !isfinite(best))
		return false;
	const double scale = 1.0 / sqrt(best);
	for (int i = 0; i < 4; i++)
		v[i] *= scale;
	return true;
}

/* Whether wave mu decays to the right. A propagating one (|mu| = 1, no
 * damping reaches it) is placed by the limit of vanishing damping: at
 * Omega - i eps its mu is mu (1 + eps dtheta/dOmega), mu = e^(i theta),
 * so it decays to the right when its phase falls as the frequency rises
 * (measured on C at a frequency higher by 1e-7, the nearest wave there). */
static bool decays_right(const rw_local *l, double omega, double ell, double complex mu)
{
	const double am = cabs(mu);
	if (fabs(am - 1.0) > PROPAGATING || omega == 0.0)
		return am < 1.0;
	double complex c[16], other[4];
	cell(l, omega * (1.0 + 1e-7), ell, c);
	eigenvalues(c, other);
	int near = 0;
	for (int k = 1; k < 4; k++)
		if (cabs(other[k] - mu) < cabs(other[near] - mu))
			near = k;
	return carg(other[near] / mu) < 0.0;
}

static double complex power(double complex z, long n)
{
	if (n < 0) {
		z = 1.0 / z;
		n = -n;
	}
	double complex r = 1.0;
	for (; n; n >>= 1, z *= z)
		if (n & 1)
			r *= z;
	return r;
}

static rw_status discrete(const rw_local *l, double omega, double x_force, double x_response,
                          double complex *alpha)
{
	const double d = l->spacing;
	const double beta = pow(l->mass * omega * omega / l->ei, 0.25);
	const double ell = d / fmax(1.0, beta * d);
	/* the force's bay starts at the sleeper x0 */
	const double nf = floor((x_force - l->offset) / d);
	const double x0 = l->offset + nf * d;
	const double a = x_force - x0;
	const double r = x_response - x0;
	const double nr = floor(r / d);
	if (!(fabs(nr) < 1e15))
		return RW_ERR_NONFINITE;
	const long n = (long)nr;
	const double b = r - nr * d;

	double complex c[16], mu[4], v[4][4];
	cell(l, omega, ell, c);
	eigenvalues(c, mu);
	/* columns: the two right-decaying waves, then minus the two left ones */
	double complex sys[16], rhs[4];
	int right[2], left[2];
	for (int k = 0; k < 4; k++)
		if (!eigenvector(c, mu[k], v[k]))
			return RW_ERR_NONFINITE;
	for (int p = 0; p < 2; p++) {
		/* of a pair mu, 1/mu one wave decays (or goes) each way */
		const bool small = decays_right(l, omega, ell, mu[2 * p + 1]);
		right[p] = small ? 2 * p + 1 : 2 * p;
		left[p] = small ? 2 * p : 2 * p + 1;
	}
	for (int i = 0; i < 4; i++) {
		sys[4 * i + 0] = v[right[0]][i];
		sys[4 * i + 1] = v[right[1]][i];
		sys[4 * i + 2] = -v[left[0]][i];
		sys[4 * i + 3] = -v[left[1]][i];
	}
	/* V_R alpha - V_L beta = T(-a) (0, 0, 0, -F), F = 1 N scaled */
	double ar[16], t[16];
	rail_matrix(l, omega, ell, ar);
	transfer(ar, -a / ell, t);
	const double force = ell * ell / l->ei;
	for (int i = 0; i < 4; i++)
		rhs[i] = -force * t[4 * i + 3];
	if (!rw_csolve(4, sys, rhs))
		return RW_ERR_NONFINITE;
	/* the state at x0 + n d (after its sleeper), then along the bay to b */
	const bool ahead = r >= a;
	double complex y[4] = {0.0};
	for (int w = 0; w < 2; w++) {
		const int k = ahead ? right[w] : left[w];
		const double complex amp = rhs[ahead ? w : 2 + w] * power(mu[k], n);
		for (int i = 0; i < 4; i++)
			y[i] += amp * v[k][i];
	}
	transfer(ar, b / ell, t);
	double complex w = 0.0;
	for (int j = 0; j < 4; j++)
		w += t[j] * y[j];
	*alpha = ell * w;
	return isfinite(creal(*alpha)) && isfinite(cimag(*alpha)) ? RW_OK : RW_ERR_NONFINITE;
}

rw_status rw_local_receptance(const rw_local *l, double f, double x_force, double x_response,
                              double complex *alpha)
{
	const double omega = 2.0 * M_PI * f;
	if (l->discrete)
		return discrete(l, omega, x_force, x_response, alpha);
	*alpha = smeared(l, omega, x_response - x_force);
	return isfinite(creal(*alpha)) && isfinite(cimag(*alpha)) ? RW_OK : RW_ERR_NONFINITE;
}

double rw_local_pinned_pinned(const rw_local *l)
{
	const double k = M_PI / l->spacing, k2 = k * k;
	if (!l->timoshenko)
		return k2 * sqrt(l->ei / l->mass) / (2.0 * M_PI);
	/* rho I m w^4 - (m (EI k^2 + kGA) + rho I k^2 kGA) w^2 + EI kGA k^4 = 0,
	 * its lower root in w^2 without cancellation */
	const double qa = l->rhoi * l->mass;
	const double qb = l->mass * (l->ei * k2 + l->kga) + l->rhoi * k2 * l->kga;
	const double qc = l->ei * l->kga * k2 * k2;
	const double w2 = 2.0 * qc / (qb + sqrt(qb * qb - 4.0 * qa * qc));
	return sqrt(w2) / (2.0 * M_PI);
}

/* The checks every public call of the frequency domain makes. */
static rw_status check_track(const rw_track *t)
{
	if (!rw_track_is_uniform(t))
		return RW_ERR_NOT_UNIFORM;
	if (!rw_track_is_linear(t))
		return RW_ERR_NONLINEAR;
	return RW_OK;
}

static rw_status check_positions(double x_force, double x_response)
{
	if (rw_need_finite(x_force, "force position, m") ||
	    rw_need_finite(x_response, "response position, m"))
		return RW_ERR_RANGE;
	return RW_OK;
}

rw_status rw_receptance(const rw_track *t, double frequency, double x_force, double x_response,
                        double *re, double *im)
{
	rw_status st = check_track(t);
	if (st || (st = check_positions(x_force, x_response)))
		return st;
	if (!(frequency >= 0.0 && frequency <= RW_RECEPTANCE_MAX_FREQUENCY))
		return rw_range("frequency %g Hz: 0 to %g", frequency, RW_RECEPTANCE_MAX_FREQUENCY);
	rw_local l;
	rw_local_at(t, 0.0, &l);
	double complex a;
	st = rw_local_receptance(&l, frequency, x_force, x_response, &a);
	if (st == RW_OK) {
		*re = creal(a);
		*im = cimag(a);
	}
	return st;
}

rw_status rw_receptance_sweep(const rw_track *t, double from, double to, int count,
                              double x_force, double x_response, double *frequency, double *re,
                              double *im)
{
	rw_status st = check_track(t);
	if (st || (st = check_positions(x_force, x_response)))
		return st;
	if (count < 1 || count > RW_RECEPTANCE_MAX_POINTS)
		return rw_range("frequencies %d: 1 to %d", count, RW_RECEPTANCE_MAX_POINTS);
	if (!(from > 0.0 && to <= RW_RECEPTANCE_MAX_FREQUENCY && (count == 1 ? from <= to : from < to)))
		return rw_range("frequencies %g to %g Hz: above 0, upward, at most %g", from, to,
		                RW_RECEPTANCE_MAX_FREQUENCY);
	rw_local l;
	rw_local_at(t, 0.0, &l);
	const double ratio = log(to / from);
	for (int i = 0; i < count; i++) {
		const double f = count == 1   ? from
		                 : i == count - 1 ? to
		                                  : from * exp(ratio * (double)i / (double)(count - 1));
		double complex a;
		st = rw_local_receptance(&l, f, x_force, x_response, &a);
		if (st)
			return st;
		frequency[i] = f;
		re[i] = creal(a);
		im[i] = cimag(a);
	}
	return RW_OK;
}

double rw_track_pinned_pinned(const rw_track *t)
{
	rw_local l;
	rw_local_at(t, 0.0, &l);
	return l.discrete ? rw_local_pinned_pinned(&l) : 0.0;
}
