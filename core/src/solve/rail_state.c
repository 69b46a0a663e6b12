/* The rail in a time-domain run (solve/rail_state.h): its state vectors,
 * the loads on it, the fused Newmark step under loads as given, the shift
 * of the window, and the primitives a load model's step is made of. */
#include "solve/rail_state.h"

#include "railwave/alloc.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/band.h"
#include "numeric/newmark.h"

#include <assert.h>
#include <math.h>
#include <string.h>

void rw_rail_state_init(rw_rail_state *r, const rw_track *track, const rw_loads *loads, double x,
                        double v, double target, double accel)
{
	r->loads = *loads;
	r->x = x;
	r->v = v;
	r->target = target;
	r->accel = accel;
	r->nl = rw_support_model_of(&track->def);
	r->nonlinear = !rw_support_is_linear(&r->nl);
	r->max_iter = RW_SUPPORT_MAX_ITER;
}

rw_status rw_rail_state_alloc(rw_rail_state *r)
{
	rw_status st = rw_window_alloc(&r->win);
	if (st != RW_OK)
		return st;
	const size_t vec = (size_t)r->win.n + 2 * RW_BAND_PAD;
	double **vecs[7] = {&r->u, &r->vel, &r->y, &r->f, &r->qn, &r->qold, &r->g};
	const int count = r->nonlinear ? 7 : 4;
	const size_t mix = r->nonlinear ? rw_anderson_size(r->win.n, RW_SUPPORT_DEPTH) : 0;
	r->mem = rw_alloc_zero((size_t)count * vec + mix, sizeof(double));
	if (!r->mem)
		return RW_ERR_NOMEM;
	for (int i = 0; i < count; i++)
		*vecs[i] = r->mem + (size_t)i * vec + RW_BAND_PAD;
	if (r->nonlinear)
		rw_anderson_init(&r->mix, r->win.n, RW_SUPPORT_DEPTH, r->mem + (size_t)count * vec);
	return RW_OK;
}

void rw_rail_state_free(rw_rail_state *r)
{
	rw_free(r->mem);
	r->mem = NULL;
	rw_window_free(&r->win);
}

void rw_rail_state_transfer(rw_rail_state *r, const rw_rail_state *old)
{
	const rw_window *w = &r->win;
	for (int i = 0; i <= w->elems; i++) {
		const double x = rw_window_x0(w) + i * w->h;
		double wv[RW_EVAL_COUNT], vv[RW_EVAL_COUNT];
		if (!rw_window_interpolate(&old->win, old->u, x, wv) ||
		    !rw_window_interpolate(&old->win, old->vel, x, vv))
			continue;
		r->u[2 * i] = wv[RW_EVAL_W];
		r->u[2 * i + 1] = wv[RW_EVAL_PSI];
		r->vel[2 * i] = vv[RW_EVAL_W];
		r->vel[2 * i + 1] = vv[RW_EVAL_PSI];
	}
	const int n = w->n;
	r->u[n - 2] = r->u[n - 1] = r->vel[n - 2] = r->vel[n - 1] = 0.0;
}

/* The nodal forces of the loads with the leading wheel at x. */
static void wheel_forces(rw_rail_state *r, double x, rw_nodal *out)
{
	for (int j = 0; j < r->loads.wheel_count; j++) {
		r->load_x[j] = x + r->loads.wheels[j].offset;
		r->load_p[j] = r->loads.wheels[j].load;
	}
	rw_window_point_loads(&r->win, r->load_x, r->load_p, r->loads.wheel_count, out);
}

void rw_rail_state_begin(rw_rail_state *r)
{
	wheel_forces(r, r->x, &r->f0);
	if (r->nonlinear)
		rw_support_forces(&r->nl, &r->win, r->u, r->vel, r->qn);
}

void rw_rail_state_set_loads(rw_rail_state *r, const double *p, double x)
{
	for (int j = 0; j < r->loads.wheel_count; j++)
		r->loads.wheels[j].load = p[j];
	wheel_forces(r, x, &r->f0);
}

void rw_rail_state_rest(rw_rail_state *r, const rw_nodal *f)
{
	const int n = r->win.n;
	memset(r->u - RW_BAND_PAD, 0, (size_t)(n + 2 * RW_BAND_PAD) * sizeof *r->u);
	memset(r->vel - RW_BAND_PAD, 0, (size_t)(n + 2 * RW_BAND_PAD) * sizeof *r->vel);
	for (int i = 0; i < f->count; i++)
		if (f->idx[i] < n - 2) /* the clamped front node */
			r->u[f->idx[i]] += f->val[i];
	rw_twisted_solve(&r->win.tw, r->u);
}

rw_status rw_rail_state_statics(rw_rail_state *r)
{
	rw_nodal f;
	wheel_forces(r, r->x, &f);
	rw_rail_state_rest(r, &f);
	if (rw_rail_state_law_at_rest(r))
		return rw_rail_state_support_statics(r, &f);
	return RW_OK;
}

/* Drops the rearmost element and adds one ahead; the nodes are points of the
 * track, so the state just moves over by one node. */
static rw_status shift(rw_rail_state *r)
{
	const int n = r->win.n;
	/* a nonlinear support: the remainder's forces as the new window's
	 * elements give them, without the element dropped behind and with the
	 * last one's on its front node, free from now on (the new element
	 * ahead is at rest and adds nothing) */
	double back[4] = {0.0}, front[4] = {0.0};
	if (r->nonlinear) {
		rw_support_element_forces(&r->nl, &r->win, 0, r->u, r->vel, back);
		rw_support_element_forces(&r->nl, &r->win, r->win.elems - 1, r->u, r->vel, front);
	}
	memmove(r->u, r->u + 2, (size_t)(n - 2) * sizeof(double));
	memmove(r->vel, r->vel + 2, (size_t)(n - 2) * sizeof(double));
	r->u[n - 2] = r->u[n - 1] = r->vel[n - 2] = r->vel[n - 1] = 0.0;
	int k = 0;
	for (int i = 0; i < r->f0.count; i++) {
		if (r->f0.idx[i] >= 2) {
			r->f0.idx[k] = r->f0.idx[i] - 2;
			r->f0.val[k] = r->f0.val[i];
			k++;
		}
	}
	r->f0.count = k;
	if (r->nonlinear) {
		double *q = r->qn, *old = r->qold;
		memmove(q, q + 2, (size_t)(n - 2) * sizeof(double));
		q[0] -= back[2];
		q[1] -= back[3];
		q[n - 4] += front[2];
		q[n - 3] += front[3];
		q[n - 2] = q[n - 1] = 0.0;
		/* the predictor's Q(n - 1) moves alone: it is only a guess */
		memmove(old, old + 2, (size_t)(n - 2) * sizeof(double));
		old[n - 2] = old[n - 1] = 0.0;
	}
	return rw_window_shift(&r->win);
}

rw_status rw_rail_state_advance(rw_rail_state *r, double x1, double v1)
{
	r->t += r->win.dt;
	r->x = x1;
	r->v = v1;
	r->steps++;
	while (rw_window_due(&r->win, r->x)) {
		rw_status st = shift(r);
		if (st != RW_OK)
			return st;
	}
	return RW_OK;
}

rw_status rw_rail_state_step(rw_rail_state *r, int steps)
{
	const double dt = r->win.dt;
	rw_nodal f1;
	/* one loop, and in it the one call of the fused step, for the linear
	 * support and the nonlinear one: with a second call the compiler keeps
	 * the step out of line, a fifth slower (numeric/newmark.h) */
	for (int s = 0; s < steps; s++) {
		double x1, v1;
		rw_rail_state_kinematics(r, dt, &x1, &v1);
		wheel_forces(r, x1, &f1);
		if (r->nonlinear)
			rw_rail_state_support_predict(r, r->f);
		for (int i = 0; i < f1.count; i++)
			r->f[f1.idx[i]] += f1.val[i];
		for (int i = 0; i < r->f0.count; i++)
			r->f[r->f0.idx[i]] += r->f0.val[i];
		/* the factor's fields copied, so that the compiler knows no store
		 * of the step's changes them (else it reloads them in the loop:
		 * 0.6 % more instructions a step, callgrind) */
		const rw_twisted tw = r->win.tw;
		rw_twisted_newmark(&tw, r->win.krow, r->win.mrow, r->u, r->vel, r->f, r->y,
		                   2.0 / dt);
		if (r->nonlinear) {
			rw_status st = rw_rail_state_support_finish(r);
			if (st != RW_OK)
				return st;
		} else {
			for (int i = 0; i < f1.count; i++)
				r->f[f1.idx[i]] = 0.0;
			for (int i = 0; i < r->f0.count; i++)
				r->f[r->f0.idx[i]] = 0.0;
		}
		r->f0.count = f1.count;
		memcpy(r->f0.idx, f1.idx, (size_t)f1.count * sizeof f1.idx[0]);
		memcpy(r->f0.val, f1.val, (size_t)f1.count * sizeof f1.val[0]);
		rw_status st = rw_rail_state_advance(r, x1, v1);
		if (st != RW_OK)
			return st;
	}
	return RW_OK;
}

void rw_rail_state_step_free(rw_rail_state *r)
{
	for (int i = 0; i < r->f0.count; i++)
		r->f[r->f0.idx[i]] += r->f0.val[i];
	const rw_twisted tw = r->win.tw; /* (as in rw_rail_state_step) */
	rw_twisted_newmark(&tw, r->win.krow, r->win.mrow, r->u, r->vel, r->f, r->y,
	                   2.0 / r->win.dt);
	for (int i = 0; i < r->f0.count; i++)
		r->f[r->f0.idx[i]] = 0.0;
}

void rw_rail_state_apply(rw_rail_state *r, double *y)
{
	const double c2 = 2.0 / r->win.dt;
	rw_twisted_solve(&r->win.tw, y);
	for (int i = 0; i < r->win.n; i++) {
		r->u[i] += y[i];
		r->vel[i] += c2 * y[i];
		y[i] = 0.0;
	}
}

void rw_rail_state_solve(const rw_rail_state *r, double *y) { rw_twisted_solve(&r->win.tw, y); }

bool rw_rail_state_finite(const rw_rail_state *r)
{
	double sum = 0.0;
	for (int i = 0; i < r->win.n; i++)
		sum += r->u[i];
	return isfinite(sum);
}

void rw_rail_state_eval(const rw_rail_state *r, double x, rw_point *out)
{
	double lx[RW_MAX_WHEELS], lp[RW_MAX_WHEELS];
	for (int j = 0; j < r->loads.wheel_count; j++) {
		lx[j] = r->x + r->loads.wheels[j].offset;
		lp[j] = r->loads.wheels[j].load;
	}
	rw_window_eval(&r->win, r->u, lx, lp, r->loads.wheel_count, x, out);
}
