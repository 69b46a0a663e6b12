/* The fused Newmark step over a twisted factor, internal to the core: in a
 * header so that it is compiled into the loop that calls it (as a function
 * of its own it took a fifth more instructions per step: the caller's
 * knowledge of its arrays does not cross a call), always, even where a
 * file calls it twice (the compiler would keep it out of line then). */
#ifndef RW_NUMERIC_NEWMARK_H
#define RW_NUMERIC_NEWMARK_H

#include "numeric/band.h"

#include <assert.h>

/* Row i of the right-hand side, -2 K u + 4/dt M v + F(n+1) + F(n). */
static inline double rhs_row(int i, const double *restrict krow, const double *restrict mrow,
                             const double *restrict u, const double *restrict v,
                             const double *restrict f)
{
	const double *kr = krow + i * RW_BAND_ROW, *mr = mrow + i * RW_BAND_ROW;
	const double *ui = u + i - RW_BAND_HALF, *vi = v + i - RW_BAND_HALF;
	double b = f[i];
	for (int d = 0; d < 7; d++)
		b += kr[d] * ui[d] + mr[d] * vi[d];
	return b;
}

/* One Newmark average-acceleration step of M u'' + C u' + K u = f in the
 * form without accelerations: the factor t is of K + 4/dt^2 M + 2/dt C,
 * krow holds -2 K and mrow 4/dt M (band rows), f = f(n) + f(n+1); then
 *   du = t^-1 (f - 2 K u + 4/dt M v),  u += du,  v = c2 du - v  (c2 = 2/dt).
 * y is scratch of n + 6 doubles; u, v, f are padded vectors.
 *
 * It runs in two passes over the twisted factor. The forward pass builds
 * the right-hand side row by row while it eliminates from both ends (the
 * independent work hides in the latency of the two recurrences); the
 * backward pass updates u and v as each increment appears. The last three
 * values of each recurrence ride in registers. */
#if defined(__GNUC__)
#define RW_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define RW_ALWAYS_INLINE inline
#endif

static RW_ALWAYS_INLINE void rw_twisted_newmark(const rw_twisted *t, const double *restrict krow,
                                                const double *restrict mrow, double *restrict u,
                                                double *restrict v, const double *restrict f,
                                                double *restrict y, double c2)
{
	const int n = t->n, m = t->m;
	const double *lt = t->lt, *lb = t->lb + 3, *dinv = t->dinv;
	assert(n - m - 3 == m + 1);
	double y1 = 0.0, y2 = 0.0, y3 = 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
	for (int k = 0; k <= m; k++) {
		if (k < m) {
			const double *li = lt + 3 * k;
			double b = rhs_row(k, krow, mrow, u, v, f);
			double yi = (b - li[2] * y3 - li[1] * y2) - li[0] * y1;
			y[k] = yi;
			y3 = y2, y2 = y1, y1 = yi;
		}
		const int j = n - 1 - k;
		const double *lj = lb + 3 * j;
		double b = rhs_row(j, krow, mrow, u, v, f);
		double zj = (b - lj[2] * z3 - lj[1] * z2) - lj[0] * z1;
		y[j] = zj;
		z3 = z2, z2 = z1, z1 = zj;
	}
	double g[3];
	for (int b = 0; b < 3; b++) {
		const int i = m + b;
		g[b] = rhs_row(i, krow, mrow, u, v, f);
		for (int d = 1; d <= 3; d++) {
			if (i - d < m)
				g[b] -= lt[3 * i + d - 1] * y[i - d];
			if (i + d >= m + 3)
				g[b] -= lb[3 * i + d - 1] * y[i + d];
		}
	}
	double xb[3];
	for (int b = 0; b < 3; b++) {
		xb[b] =
		    t->sinv[3 * b] * g[0] + t->sinv[3 * b + 1] * g[1] + t->sinv[3 * b + 2] * g[2];
		u[m + b] += xb[b];
		v[m + b] = c2 * xb[b] - v[m + b];
	}
	double x1 = xb[0], x2 = xb[1], x3 = xb[2]; /* x(i+1), x(i+2), x(i+3) */
	double w1 = xb[2], w2 = xb[1], w3 = xb[0]; /* x(j-1), x(j-2), x(j-3) */
	for (int k = 0; k <= m; k++) {
		if (k < m) {
			const int i = m - 1 - k;
			double du =
			    (y[i] * dinv[i] - lt[3 * (i + 3) + 2] * x3 - lt[3 * (i + 2) + 1] * x2) -
			    lt[3 * (i + 1)] * x1;
			x3 = x2, x2 = x1, x1 = du;
			u[i] += du;
			v[i] = c2 * du - v[i];
		}
		const int j = m + 3 + k;
		double du = (y[j] * dinv[j] - lb[3 * (j - 3) + 2] * w3 - lb[3 * (j - 2) + 1] * w2) -
		            lb[3 * (j - 1)] * w1;
		w3 = w2, w2 = w1, w1 = du;
		u[j] += du;
		v[j] = c2 * du - v[j];
	}
}

#endif
