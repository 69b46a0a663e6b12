/* Polynomials with complex coefficients and their roots.
 *
 * The dispersion polynomials of the track (freq/dispersion.c) have roots
 * of very different sizes: at a low speed the sleepers' roots lie far out,
 * their leading coefficients a speed squared from zero. So the roots are
 * found by Aberth-Ehrlich's iteration, which takes all of them at once and
 * needs no deflation, started on the circles whose radii the Newton polygon
 * of |c_k| gives (Bini, Numer. Algorithms 13, 1996; MPSolve), and every
 * evaluation at |z| > 1 goes through the reversed polynomial in 1/z. */
#include "numeric/poly.h"

#include <assert.h>
#include <float.h>
#include <math.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

rw_poly rw_poly_const(double complex a)
{
	rw_poly p = {0, {a}};
	return p;
}

rw_poly rw_poly_linear(double complex a, double complex b)
{
	rw_poly p = {1, {a, b}};
	return p;
}

rw_poly rw_poly_add(const rw_poly *a, const rw_poly *b)
{
	rw_poly p = {a->n > b->n ? a->n : b->n, {0}};
	for (int k = 0; k <= a->n; k++)
		p.c[k] += a->c[k];
	for (int k = 0; k <= b->n; k++)
		p.c[k] += b->c[k];
	return p;
}

rw_poly rw_poly_scale(const rw_poly *a, double complex s)
{
	rw_poly p = *a;
	for (int k = 0; k <= p.n; k++)
		p.c[k] *= s;
	return p;
}

rw_poly rw_poly_mul(const rw_poly *a, const rw_poly *b)
{
	assert(a->n + b->n <= RW_POLY_MAX_DEGREE);
	rw_poly p = {a->n + b->n, {0}};
	for (int i = 0; i <= a->n; i++)
		for (int k = 0; k <= b->n; k++)
			p.c[i + k] += a->c[i] * b->c[k];
	return p;
}

rw_poly rw_poly_derivative(const rw_poly *a)
{
	rw_poly p = {a->n > 0 ? a->n - 1 : 0, {0}};
	for (int k = 1; k <= a->n; k++)
		p.c[k - 1] = (double)k * a->c[k];
	return p;
}

int rw_poly_degree(const rw_poly *a)
{
	int n = a->n;
	while (n > 0 && a->c[n] == 0.0)
		n--;
	return n;
}

double complex rw_poly_eval(const rw_poly *a, double complex z)
{
	double complex v = a->c[a->n];
	for (int k = a->n - 1; k >= 0; k--)
		v = v * z + a->c[k];
	return v;
}

/* The reversed polynomial at t = 1/z: sum c_k t^(n-k) = a(z) / z^n. */
static double complex reversed(const rw_poly *a, double complex t)
{
	double complex v = a->c[0];
	for (int k = 1; k <= a->n; k++)
		v = v * t + a->c[k];
	return v;
}

double complex rw_poly_quotient(const rw_poly *num, const rw_poly *den, double complex z)
{
	if (cabs(z) <= 1.0)
		return rw_poly_eval(num, z) / rw_poly_eval(den, z);
	const double complex t = 1.0 / z;
	double complex r = reversed(num, t) / reversed(den, t);
	/* times z^(num.n - den.n), as repeated products of t or z */
	for (int k = num->n; k < den->n; k++)
		r *= t;
	for (int k = den->n; k < num->n; k++)
		r *= z;
	return r;
}

/* Newton's correction p(z) / p'(z), and whether |p(z)| is within the
 * rounding error of its evaluation (Horner's bound, with a margin): then z
 * is a root to working precision and is kept. */
static double complex newton(const rw_poly *p, double complex z, bool *done)
{
	const int n = p->n;
	const double az = cabs(z);
	double complex v, d = 0.0;
	double bound;
	if (az <= 1.0) {
		v = p->c[n];
		bound = cabs(v);
		for (int k = n - 1; k >= 0; k--) {
			d = d * z + v;
			v = v * z + p->c[k];
			bound = bound * az + cabs(p->c[k]);
		}
		*done = cabs(v) <= 4.0 * (double)(n + 1) * DBL_EPSILON * bound;
		return d != 0.0 ? v / d : 0.0;
	}
	/* p(z) = z^n q(t), p'(z) = z^(n-1) (n q(t) - t q'(t)), t = 1/z */
	const double complex t = 1.0 / z;
	const double at = 1.0 / az;
	v = p->c[0];
	bound = cabs(v);
	for (int k = 1; k <= n; k++) {
		d = d * t + v;
		v = v * t + p->c[k];
		bound = bound * at + cabs(p->c[k]);
	}
	*done = cabs(v) <= 4.0 * (double)(n + 1) * DBL_EPSILON * bound;
	const double complex den = (double)n * v - t * d;
	return den != 0.0 ? z * v / den : 0.0;
}

/* Starting points: for each edge of the upper convex hull of the points
 * (k, log|c_k|), as many points as the edge spans on the circle of radius
 * (|c_i| / |c_j|)^(1/(j - i)), where that many roots lie in size. */
static void starting_points(const rw_poly *p, double complex *z)
{
	const int n = p->n;
	int hull[RW_POLY_MAX_DEGREE + 1], h = 0;
	double lc[RW_POLY_MAX_DEGREE + 1];
	for (int k = 0; k <= n; k++)
		lc[k] = p->c[k] != 0.0 ? log(cabs(p->c[k])) : -HUGE_VAL;
	for (int k = 0; k <= n; k++) {
		if (lc[k] == -HUGE_VAL)
			continue;
		/* pop while the last two and k do not turn clockwise */
		while (h >= 2) {
			int a = hull[h - 2], b = hull[h - 1];
			double cross = (double)(b - a) * (lc[k] - lc[a]) - (lc[b] - lc[a]) * (double)(k - a);
			if (cross < 0.0)
				break;
			h--;
		}
		hull[h++] = k;
	}
	int m = 0;
	for (int e = 0; e + 1 < h; e++) {
		const int a = hull[e], b = hull[e + 1], span = b - a;
		const double radius = exp((lc[a] - lc[b]) / (double)span);
		for (int j = 0; j < span; j++) {
			double angle = 2.0 * M_PI * ((double)j / span + (double)a / n) + 0.7;
			z[m++] = radius * (cos(angle) + J * sin(angle));
		}
	}
	assert(m == n);
}

rw_status rw_poly_roots(const rw_poly *p, double complex *z)
{
	const int n = p->n;
	assert(n >= 1 && n <= RW_POLY_MAX_DEGREE && p->c[n] != 0.0);
	/* roots at zero first: the constant and following coefficients 0 */
	int zeros = 0;
	while (p->c[zeros] == 0.0)
		zeros++;
	rw_poly q = {n - zeros, {0}};
	for (int k = zeros; k <= n; k++)
		q.c[k - zeros] = p->c[k];
	for (int k = 0; k < zeros; k++)
		z[q.n + k] = 0.0;
	if (q.n == 0)
		return RW_OK;
	starting_points(&q, z);
	bool done[RW_POLY_MAX_DEGREE] = {false};
	int left = q.n;
	for (int sweep = 0; sweep < RW_POLY_MAX_SWEEPS && left > 0; sweep++) {
		for (int i = 0; i < q.n; i++) {
			if (done[i])
				continue;
			double complex corr = newton(&q, z[i], &done[i]);
			if (done[i]) {
				left--;
				continue;
			}
			double complex sum = 0.0;
			for (int j = 0; j < q.n; j++)
				if (j != i)
					sum += 1.0 / (z[i] - z[j]);
			z[i] -= corr / (1.0 - corr * sum);
		}
	}
	/* polishing: one Newton step each, kept when it does not move the
	 * root away from where its residual is at rounding level */
	for (int i = 0; i < q.n; i++) {
		bool ok;
		double complex corr = newton(&q, z[i], &ok);
		double complex moved = z[i] - corr;
		bool ok2;
		(void)newton(&q, moved, &ok2);
		if (ok2 || !ok)
			z[i] = moved;
	}
	return left > 0 ? RW_ERR_ROOTS : RW_OK;
}
