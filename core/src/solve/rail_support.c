/* The nonlinear support's iteration on the rail (solve/rail_state.h): a
 * step's predictor, its corrections mixed by Anderson (numeric/anderson.h)
 * until they move no deflection by more than RW_SUPPORT_TOL of the peak,
 * and the statics by Newton's method with the tangent. Why the fixed step
 * matrix converges, and how fast: solve/README.md. */
#include "solve/rail_state.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/anderson.h"
#include "numeric/band.h"

#include <math.h>
#include <string.h>

double rw_rail_state_peak(const rw_rail_state *r, const double *x)
{
	double m = 0.0;
	for (int i = 0; i < r->win.n; i += 2)
		m = fmax(m, fabs(x[i]));
	return m;
}

void rw_rail_state_support_count(rw_rail_state *r, int iters)
{
	r->nl_steps++;
	r->nl_iters += iters;
	if (iters > r->nl_most)
		r->nl_most = iters;
}

void rw_rail_state_statics_count(rw_rail_state *r, int iters) { r->nl_statics = iters; }

void rw_rail_state_support_predict(rw_rail_state *r, double *f)
{
	const int n = r->win.n;
	double *qn = r->qn, *qold = r->qold;
	if (!r->history) {
		for (int i = 0; i < n; i++) {
			qold[i] = qn[i];
			f[i] = -2.0 * qn[i];
		}
		r->history = true;
		return;
	}
	for (int i = 0; i < n; i++) {
		const double now = qn[i], guess = 2.0 * now - qold[i];
		qold[i] = now;
		qn[i] = guess;
		f[i] = -(now + guess);
	}
}

/* Iterate (it = 0, 1, ... after the fused step): the remainder at the
 * state now, the state corrected for it (the change in r->y, zero on
 * return true with nothing to change); true when the plain correction was
 * within RW_SUPPORT_TOL of the peak (it is then the one applied). */
bool rw_rail_state_support_iterate(rw_rail_state *r, int it)
{
	const int n = r->win.n, depth = r->mix.depth;
	const double c2 = 2.0 / r->win.dt;
	double *y = r->y, *qn = r->qn, *g = r->g;
	rw_support_forces(&r->nl, &r->win, r->u, r->vel, g);
	/* the plain correction f = A^-1 (Q_guess - Q(u)) */
	bool any = false;
	for (int i = 0; i < n; i++) {
		y[i] = qn[i] - g[i];
		any = any || y[i] != 0.0;
	}
	if (!any)
		return true;
	rw_twisted_solve(&r->win.tw, y);
	const bool done = rw_rail_state_peak(r, y) <= RW_SUPPORT_TOL * rw_rail_state_peak(r, r->u);
	int m = 0, slot[RW_ANDERSON_MAX_DEPTH];
	double gamma[RW_ANDERSON_MAX_DEPTH];
	if (!done && depth > 0) {
		rw_anderson_record(&r->mix, it, y, g);
		m = rw_anderson_coefficients(&r->mix, it, y, gamma, slot);
	}
	/* the guess Q_mix = Q(u) - sum gamma dQ, and the state under it:
	 * u += f - sum gamma (p + df), p the past iterations' changes (A^-1 of
	 * dQ is -(p + df)) */
	for (int i = 0; i < n; i++) {
		double q = g[i], d = y[i];
		rw_anderson_mix(&r->mix, m, gamma, slot, i, &q, &d);
		qn[i] = q;
		y[i] = d;
		r->u[i] += d;
		r->vel[i] += c2 * d;
	}
	if (!done && depth > 0)
		rw_anderson_applied(&r->mix, it, y);
	return done;
}

rw_status rw_rail_state_support_finish(rw_rail_state *r)
{
	memset(r->f, 0, (size_t)r->win.n * sizeof *r->f);
	int it = 0;
	while (!rw_rail_state_support_iterate(r, it))
		if (++it >= r->max_iter)
			return RW_ERR_NOT_CONVERGED;
	rw_rail_state_support_count(r, it + 1);
	return RW_OK;
}

const double *rw_rail_state_support_begin(rw_rail_state *r)
{
	const int n = r->win.n;
	const double c2 = 2.0 / r->win.dt;
	double *y = r->y;
	rw_rail_state_support_predict(r, y);
	rw_twisted_solve(&r->win.tw, y);
	for (int k = 0; k < n; k++) {
		r->u[k] += y[k];
		r->vel[k] += c2 * y[k];
	}
	return y;
}

/* The static equilibrium on a nonlinear support, K u + Q(u) = F, by
 * Newton's method from the linear solution in u, the tangent K + T(u)
 * factored each iteration (a handful, once at the start). The remainder
 * is monotone in w, so the tangent stays positive definite. */
rw_status rw_rail_state_support_statics(rw_rail_state *r, const rw_nodal *load)
{
	rw_window *w = &r->win;
	const int n = w->n;
	double *res = r->y;
	for (int it = 1; it <= r->max_iter; it++) {
		rw_support_forces(&r->nl, w, r->u, NULL, r->g);
		rw_band_matvec(n, w->krow, r->u, res); /* -2 K u */
		for (int i = 0; i < n; i++)
			res[i] = -0.5 * res[i] + r->g[i];
		for (int i = 0; i < load->count; i++)
			if (load->idx[i] < n - 2)
				res[load->idx[i]] -= load->val[i];
		rw_status st = rw_window_factor_tangent(w, &r->nl, r->u);
		if (st != RW_OK)
			return st;
		rw_twisted_solve(&w->tw, res);
		for (int i = 0; i < n; i++)
			r->u[i] -= res[i];
		r->nl_statics = it;
		if (rw_rail_state_peak(r, res) <= RW_SUPPORT_TOL * rw_rail_state_peak(r, r->u))
			return RW_OK;
	}
	return RW_ERR_NOT_CONVERGED;
}

rw_status rw_rail_state_linearise(rw_rail_state *r, double *b)
{
	rw_window *w = &r->win;
	const int n = w->n;
	rw_support_forces(&r->nl, w, r->u, NULL, r->qn);
	rw_band_matvec(n, w->krow, r->u, b); /* -2 K u */
	for (int i = 0; i < n; i++)
		b[i] = 0.5 * b[i] - r->qn[i];
	return rw_window_factor_tangent(w, &r->nl, r->u);
}

void rw_rail_state_move(rw_rail_state *r, const double *du)
{
	for (int i = 0; i < r->win.n; i++)
		r->u[i] += du[i];
}
